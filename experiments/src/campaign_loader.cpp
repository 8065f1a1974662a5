#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <system_error>

#include "experiment_sections.hpp"
#include "sistr/core/error.hpp"
#include "sistr/experiments/campaign.hpp"

namespace sistr::experiments {
namespace {

// Leaves room for "-NNN" in the 64-byte run name.
constexpr std::size_t kMaxCampaignName = 48;
// Sweeps multiply: a few short lines could ask for billions of runs, each loaded here.
constexpr std::size_t kMaxCampaignRuns = 10000;

struct SweepAxis {
    std::vector<std::string> key_path;  // "obscurant.visibility_m" -> {"obscurant", "visibility_m"}
    std::string key;
    std::vector<YAML::Node> values;
};

std::vector<std::string> SplitKey(const std::string& key) {
    std::vector<std::string> parts;
    std::stringstream in(key);
    std::string part;
    while (std::getline(in, part, '.')) parts.push_back(part);
    return parts;
}

std::string Flow(const YAML::Node& node) {
    YAML::Emitter out;
    out << YAML::Flow << node;
    return out.c_str();
}

SweepAxis ReadSweepAxis(const YamlFields& y, const YAML::Node& node, const std::string& where) {
    y.ExpectMap(node, where, {"key", "values", "range"});
    SweepAxis axis;
    axis.key = y.String(y.Required(node, where, "key"), where + ".key");
    axis.key_path = SplitKey(axis.key);
    if (axis.key_path.empty() || axis.key_path.front() == "name") {
        y.Fail(node["key"], where + ".key",
               "expected a key of the experiment file (e.g. obscurant.visibility_m)");
    }
    if (node["values"] && node["range"]) y.Fail(node, where, "give values or range, not both");
    if (node["values"]) {
        y.ExpectSequence(node["values"], where + ".values");
        for (const auto& v : node["values"]) axis.values.push_back(v);
    } else {
        const YAML::Node r = y.Required(node, where, "range");
        y.ExpectMap(r, where + ".range", {"from", "to", "step"});
        const double from =
            y.Number(y.Required(r, where + ".range", "from"), where + ".range.from");
        const double to = y.Number(y.Required(r, where + ".range", "to"), where + ".range.to");
        const double step =
            y.Number(y.Required(r, where + ".range", "step"), where + ".range.step");
        if (step == 0.0 || (to - from) / step < 0.0)
            y.Fail(r, where + ".range", "step must lead from `from` to `to`");
        const auto count = static_cast<long>(std::floor((to - from) / step + 1e-9)) + 1;
        if (count > 10000) y.Fail(r, where + ".range", "more than 10000 values");
        for (long i = 0; i < count; ++i)
            axis.values.emplace_back(from + static_cast<double>(i) * step);
    }
    if (axis.values.empty()) y.Fail(node, where, "expected at least one value");
    return axis;
}

void SetAt(YAML::Node root, const std::vector<std::string>& path, const YAML::Node& value) {
    YAML::Node node = root;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
        if (!node[path[i]] || !node[path[i]].IsMap())
            node[path[i]] = YAML::Node(YAML::NodeType::Map);
        node.reset(node[path[i]]);
    }
    node[path.back()] = YAML::Clone(value);
}

}  // namespace

bool IsCampaignFile(const std::filesystem::path& file) {
    const YamlFields y(file);
    const YAML::Node root = y.Load();
    return root.IsMap() && root["campaign"].IsDefined();
}

Campaign LoadCampaign(const std::filesystem::path& file) {
    const YamlFields y(file);
    const YAML::Node root = y.Load();
    y.ExpectMap(root, "", {"campaign", "experiment", "sweep", "seeds", "repeat"});
    Campaign campaign;
    campaign.file = file;
    campaign.name = y.String(y.Required(root, "", "campaign"), "campaign");
    // Each run is recorded in OUT/<campaign>-NNN: the name must be one plain folder name, so
    // that no file can put a run outside the output directory (or two runs in one folder).
    const bool plain =
        !campaign.name.empty() && campaign.name.size() <= kMaxCampaignName &&
        campaign.name.front() != '.' &&
        std::all_of(campaign.name.begin(), campaign.name.end(), [](char c) {
            return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
        });
    if (!plain) {
        y.Fail(root["campaign"], "campaign",
               "'" + campaign.name +
                   "' is not a plain folder name (letters, digits, '-', '_', '.'; "
                   "not starting with '.'; at most " +
                   std::to_string(kMaxCampaignName) + " characters)");
    }
    std::filesystem::path base = y.String(y.Required(root, "", "experiment"), "experiment");
    if (base.is_relative()) base = file.parent_path() / base;
    std::error_code error;  // a name the OS refuses (too long, say) is no such file either
    if (!std::filesystem::is_regular_file(base, error))
        y.Fail(root["experiment"], "experiment", "no such file " + base.string());
    const YamlFields base_fields(base);
    const YAML::Node base_root = base_fields.Load();
    if (base_root.IsMap() && base_root["campaign"])
        y.Fail(root["experiment"], "experiment", "names another campaign");

    std::vector<SweepAxis> axes;
    if (root["sweep"]) {
        const YAML::Node sweep = root["sweep"];
        if (sweep.IsSequence()) {
            for (std::size_t i = 0; i < sweep.size(); ++i)
                axes.push_back(ReadSweepAxis(y, sweep[i], "sweep[" + std::to_string(i) + "]"));
        } else {
            axes.push_back(ReadSweepAxis(y, sweep, "sweep"));
        }
    }
    std::vector<long long> seeds;
    if (root["seeds"]) {
        y.ExpectSequence(root["seeds"], "seeds");
        for (std::size_t i = 0; i < root["seeds"].size(); ++i) {
            const long long seed = y.Integer(root["seeds"][i], "seeds[" + std::to_string(i) + "]");
            if (seed < 0)
                y.Fail(root["seeds"][i], "seeds[" + std::to_string(i) + "]", "expected >= 0");
            seeds.push_back(seed);
        }
    }
    long long repeat = 1;
    if (root["repeat"]) {
        repeat = y.Integer(root["repeat"], "repeat");
        if (repeat < 1 || repeat > 10000) y.Fail(root["repeat"], "repeat", "expected 1-10000");
    }

    // Every combination of the sweep values (the first axis slowest), then seeds, then repeats.
    std::vector<std::size_t> at(axes.size(), 0);
    std::size_t combinations = 1;
    const std::size_t seed_count = seeds.empty() ? 1 : seeds.size();
    std::size_t total = seed_count * static_cast<std::size_t>(repeat);  // repeat <= 10000
    for (const SweepAxis& a : axes) {
        combinations *= a.values.size();
        total *= a.values.size();
        if (total > kMaxCampaignRuns) break;  // and before it can overflow
    }
    if (total > kMaxCampaignRuns) {
        y.Fail(root["campaign"], "campaign",
               "its sweep, seeds and repeat make more than " + std::to_string(kMaxCampaignRuns) +
                   " runs; split it into smaller campaigns");
    }
    for (std::size_t c = 0; c < combinations; ++c) {
        std::size_t rest = c;
        for (std::size_t a = axes.size(); a-- > 0;) {
            at[a] = rest % axes[a].values.size();
            rest /= axes[a].values.size();
        }
        for (std::size_t s = 0; s < seed_count; ++s) {
            for (long long r = 0; r < repeat; ++r) {
                YAML::Node run_root = YAML::Clone(base_root);
                std::string conditions;
                CampaignRun run;
                for (std::size_t a = 0; a < axes.size(); ++a) {
                    SetAt(run_root, axes[a].key_path, axes[a].values[at[a]]);
                    run.swept.emplace_back(axes[a].key, Flow(axes[a].values[at[a]]));
                    conditions += (conditions.empty() ? "" : ", ") + axes[a].key + "=" +
                                  run.swept.back().second;
                }
                if (!seeds.empty()) run.seed = seeds[s];
                run.repeat = static_cast<int>(r + 1);
                if (!seeds.empty()) {
                    run_root["seed"] = seeds[s];
                    conditions += (conditions.empty() ? "" : ", ") + std::string("seed=") +
                                  std::to_string(seeds[s]);
                }
                if (repeat > 1)
                    conditions += (conditions.empty() ? "" : ", ") + std::string("repeat=") +
                                  std::to_string(r + 1);
                char name[64];
                std::snprintf(name, sizeof(name), "%s-%03zu", campaign.name.c_str(),
                              campaign.runs.size() + 1);
                run_root["name"] = std::string(name);
                run.name = name;
                run.conditions = conditions;
                try {
                    run.experiment = ReadExperiment(base_fields, run_root);
                } catch (const Error& e) {
                    throw Error(file.string() + ": run " + run.name + " (" + conditions +
                                "): " + e.what());
                }
                campaign.runs.push_back(std::move(run));
            }
        }
    }
    return campaign;
}

Shard Shard::Parse(const std::string& text) {
    Shard shard;
    char slash = 0;
    std::stringstream in(text);
    if (!(in >> shard.index >> slash >> shard.count) || slash != '/' || !in.eof() ||
        shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
        throw Error("--shard: expected K/N with 1 <= K <= N, got '" + text + "'");
    }
    return shard;
}

}  // namespace sistr::experiments
