#pragma once
// A scripted campaign (docs/campaigns.md): one base experiment run over a sweep of values (any
// key of the experiment file, e.g. the obscurant block or its visibility), each value with
// every seed, repeated. It expands, when read, into the list of runs it stands for, so that
// `sistr check` validates every one and `--shard K/N` can take a disjoint part of it.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sistr/experiments/experiment.hpp"

namespace sistr::experiments {

struct CampaignRun {
    std::string name;        // "<campaign>-003": also the run's recording folder
    std::string conditions;  // "obscurant={type: uniform, visibility_m: 15}, seed=2"
    // Each swept key with the value this run has, as YAML flow text, in the file's order:
    // {"obscurant", "{type: uniform, visibility_m: 15}"}. What a campaign report groups by.
    std::vector<std::pair<std::string, std::string>> swept;
    std::optional<long long> seed;  // the campaign's seed for this run, when it lists seeds
    int repeat = 1;                 // 1..repeat
    Experiment experiment;
};

struct Campaign {
    std::filesystem::path file;
    std::string name;
    std::vector<CampaignRun>
        runs;  // in the order the file implies: sweep values, then seeds, then repeats
};

// True for a YAML file whose top level has the key `campaign`.
bool IsCampaignFile(const std::filesystem::path& file);

// Reads FILE and every run it implies. Errors name the campaign file (or the base experiment
// file, for a value that makes the experiment invalid), the line, the key and the run.
Campaign LoadCampaign(const std::filesystem::path& file);

// The K-th of N disjoint parts of a campaign: run i belongs to shard (i mod N) + 1.
struct Shard {
    int index = 1;  // 1..count
    int count = 1;
    // "K/N"; throws sistr::Error naming the text.
    static Shard Parse(const std::string& text);
    bool Owns(std::size_t run) const {
        return static_cast<int>(run % static_cast<std::size_t>(count)) == index - 1;
    }
};

}  // namespace sistr::experiments
