#pragma once
// The mapper's command-line options, shared by `sistr map` and `sistr map-eval`.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <optional>
#include <string>

#include "sistr/mapping/mapping_run.hpp"

namespace sistr::cli {

struct MapOptions {
    std::string dof = "auto";
    std::string links = "consistent";
    bool no_prior = false;
    std::optional<double> prior_sd_m, prior_sd_rad, differential_sd_m, differential_sd_rad,
        point_sd_m, point_normal_sd_m, alpha, tolerance, pair_search_rad;
    std::optional<int> stride, max_iterations, link_every, links_per_scan;
    std::optional<double> link_max_distance_m, link_min_overlap, link_min_gap_s;
    std::optional<double> patch_size_m;
    double noise_sigma_m = 0.0;
    double noise_tau_s = 0.0;
    std::uint64_t noise_seed = 1;

    mapping::MappingOverrides Overrides() const;
    mapping::PositionNoise Noise() const { return {noise_sigma_m, noise_tau_s, noise_seed}; }
};

void AddMapOptions(CLI::App& command, MapOptions& options);

}  // namespace sistr::cli
