// sistr_bench_mapping RECORDING...: scans aligned per second by the mapper of eqs. 1-5, single
// core, each recording in both forms of eq. 3: the consistent map (`sistr map`'s default, the
// links between scans that see the same surfaces) against its goal of 750 scans/s (10x the
// LMS200's 75 Hz), and the paper's consecutive-only form against 1000 scans/s, each with the
// time per stage (planar pair search, association, optimisation) and the ratio of the two forms
// measured in the same run. Each recording is mapped as `sistr map` maps it (defaults; a
// recording whose scans carry 361 beams is the goals' case); the Fig. 2 noise with
// SISTR_BENCH_NOISE=1. Build the Fig. 2 recording with
//   sistr run experiments/examples/rig_sweep.yaml --out /tmp/sweep --no-store
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "sistr/mapping/mapping_run.hpp"

namespace {

void MapRecording(benchmark::State& state, std::string dir, sistr::mapping::MappingLinks links,
                  double goal_scans_per_s) {
    sistr::mapping::MappingOverrides overrides;
    overrides.links = links;
    sistr::mapping::PositionNoise noise;
    if (const char* fig2 = std::getenv("SISTR_BENCH_NOISE"); fig2 && std::string(fig2) == "1") {
        noise.sigma_m = 0.03;
        overrides.prior_sd_m = 0.03;
        overrides.differential_sd_m = 0.05;
    }
    double scans = 0, total = 0, pair_search = 0, association = 0, optimisation = 0, beams = 0;
    for (auto _ : state) {
        const auto mapped = sistr::mapping::MapRecording(dir, overrides, noise);
        scans += static_cast<double>(mapped.result.poses.size());
        total += mapped.total_s;
        pair_search += mapped.result.pair_search_s;
        association += mapped.result.association_s;
        optimisation += mapped.result.optimisation_s;
        beams = mapped.recording.scans.beams;
    }
    state.counters["beams"] = beams;
    state.counters["scans_per_s"] = scans / total;
    state.counters["goal_ratio"] = scans / total / goal_scans_per_s;
    state.counters["pair_search_ms_per_scan"] = 1e3 * pair_search / scans;
    state.counters["association_ms_per_scan"] = 1e3 * association / scans;
    state.counters["optimisation_ms_per_scan"] = 1e3 * optimisation / scans;
}

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    for (int k = 1; k < argc; ++k) {
        using sistr::mapping::MappingLinks;
        benchmark::RegisterBenchmark(("map/consistent/" + std::string(argv[k])).c_str(),
                                     MapRecording, std::string(argv[k]), MappingLinks::kConsistent,
                                     750.0)
            ->Unit(benchmark::kSecond)
            ->Iterations(3);
        benchmark::RegisterBenchmark(("map/consecutive/" + std::string(argv[k])).c_str(),
                                     MapRecording, std::string(argv[k]), MappingLinks::kConsecutive,
                                     1000.0)
            ->Unit(benchmark::kSecond)
            ->Iterations(3);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
