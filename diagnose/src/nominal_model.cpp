// experiments/models/nominal.yaml into NominalModel: one table of its keys, each with the field
// it fills and the values it accepts. The built-in model is the committed file as compiled in
// (every key must be there); a --model file is read over it key by key.
#include "sistr/diagnose/nominal_model.hpp"

#include <algorithm>
#include <set>
#include <string_view>
#include <vector>

#include "nominal_model_embedded.hpp"
#include "sistr/config/yaml_fields.hpp"
#include "sistr/core/error.hpp"

namespace sistr::diagnose {
namespace {

using config::YamlFields;

enum class Accepts {
    kAnyNumber,
    kPositive,
    kAtMostZero,
    kBelowHalf,
    kFraction,
    kEffectCount,
    kCount
};

struct Key {
    std::string_view path;  // in nominal.yaml, dotted
    Accepts accepts;
    double* (*number)(NominalModel&) = nullptr;  // one of number, count
    int* (*count)(NominalModel&) = nullptr;
};

constexpr Key Number(std::string_view path, Accepts a, double* (*field)(NominalModel&)) {
    return {path, a, field, nullptr};
}
constexpr Key Count(std::string_view path, Accepts a, int* (*field)(NominalModel&)) {
    return {path, a, nullptr, field};
}

using M = NominalModel&;
using enum Accepts;
const Key kKeys[] = {
    Number("range.sd_m", kPositive, [](M m) { return &m.range_sd_m; }),
    Number("range.bias_m", kAnyNumber, [](M m) { return &m.range_bias_m; }),
    Number("gantry.encoder_sd_m", kPositive, [](M m) { return &m.encoder_sd_m; }),
    Number("gantry.encoder_sd_rad", kPositive, [](M m) { return &m.encoder_sd_rad; }),
    Number("gantry.min_speed_mps.x", kPositive, [](M m) { return &m.min_speed_mps[0]; }),
    Number("gantry.min_speed_mps.y", kPositive, [](M m) { return &m.min_speed_mps[1]; }),
    Number("gantry.min_speed_mps.z", kPositive, [](M m) { return &m.min_speed_mps[2]; }),
    Number("diagnose.min_duration_s", kPositive, [](M m) { return &m.min_duration_s; }),
    Count("diagnose.min_scans", kCount, [](M m) { return &m.min_scans; }),
    Number("diagnose.outlier_fraction", kBelowHalf, [](M m) { return &m.outlier_fraction; }),
    Number("diagnose.min_delta_bic", kAtMostZero, [](M m) { return &m.min_delta_bic; }),
    Count("diagnose.max_effects", kEffectCount, [](M m) { return &m.max_effects; }),
    Count("diagnose.candidates_tried", kCount, [](M m) { return &m.candidates_tried; }),
    Number("diagnose.min_effect.bias_m", kPositive, [](M m) { return &m.min_effect.bias_m; }),
    Number("diagnose.min_effect.scale", kPositive, [](M m) { return &m.min_effect.scale; }),
    Number("diagnose.min_effect.drift_amplitude_m", kPositive,
           [](M m) { return &m.min_effect.drift_amplitude_m; }),
    Number("diagnose.min_effect.drift_time_constant_fraction", kPositive,
           [](M m) { return &m.min_effect.drift_time_constant_fraction; }),
    Number("diagnose.min_effect.noise_ratio", kPositive,
           [](M m) { return &m.min_effect.noise_ratio; }),
    Number("diagnose.min_effect.latency_s", kPositive, [](M m) { return &m.min_effect.latency_s; }),
    Number("diagnose.min_effect.misalignment_rad", kPositive,
           [](M m) { return &m.min_effect.misalignment_rad; }),
    Number("diagnose.min_effect.divergence_rad", kPositive,
           [](M m) { return &m.min_effect.divergence_rad; }),
    Number("diagnose.min_effect.lag_time_constant_s", kPositive,
           [](M m) { return &m.min_effect.lag_time_constant_s; }),
    Number("diagnose.min_effect.speed_ratio", kPositive,
           [](M m) { return &m.min_effect.speed_ratio; }),
    Number("diagnose.min_effect.stiction_margin_mps", kPositive,
           [](M m) { return &m.min_effect.stiction_margin_mps; }),
    Number("diagnose.min_effect.half_angle_deg", kPositive,
           [](M m) { return &m.min_effect.half_angle_deg; }),
    Number("diagnose.min_effect.empirical_rms_m", kPositive,
           [](M m) { return &m.min_effect.empirical_rms_m; }),
    Count("diagnose.locate.block_beams", kCount, [](M m) { return &m.locate.block_beams; }),
    Number("diagnose.locate.block_s", kPositive, [](M m) { return &m.locate.block_s; }),
    Count("diagnose.locate.block_min_scans", kCount, [](M m) { return &m.locate.block_min_scans; }),
    Number("diagnose.locate.improbable_nll", kPositive,
           [](M m) { return &m.locate.improbable_nll; }),
    Number("diagnose.locate.improbable_rate", kBelowHalf,
           [](M m) { return &m.locate.improbable_rate; }),
    Count("diagnose.locate.min_improbable", kCount, [](M m) { return &m.locate.min_improbable; }),
    Number("diagnose.locate.sigmas", kPositive, [](M m) { return &m.locate.sigmas; }),
    Number("diagnose.locate.spread_ratio", kPositive, [](M m) { return &m.locate.spread_ratio; }),
    Count("diagnose.locate.min_residuals", kCount, [](M m) { return &m.locate.min_residuals; }),
    Count("diagnose.locate.min_blocks", kCount, [](M m) { return &m.locate.min_blocks; }),
    Count("diagnose.locate.overwhelming_ratio", kCount,
          [](M m) { return &m.locate.overwhelming_ratio; }),
    Number("diagnose.locate.short_sigmas", kPositive, [](M m) { return &m.locate.short_sigmas; }),
    Number("diagnose.locate.short_fraction", kPositive,
           [](M m) { return &m.locate.short_fraction; }),
    Number("diagnose.locate.gantry_window_s", kPositive,
           [](M m) { return &m.locate.gantry_window_s; }),
    Number("diagnose.locate.gantry_sigmas", kPositive, [](M m) { return &m.locate.gantry_sigmas; }),
    Count("diagnose.locate.gantry_min_beyond", kCount,
          [](M m) { return &m.locate.gantry_min_beyond; }),
    Number("diagnose.locate.gantry_join_s", kPositive, [](M m) { return &m.locate.gantry_join_s; }),
    Number("diagnose.search.smoke_min_fraction", kPositive,
           [](M m) { return &m.search.smoke_min_fraction; }),
    Number("diagnose.search.smoke_margin_s", kPositive,
           [](M m) { return &m.search.smoke_margin_s; }),
    Number("diagnose.search.latency_s", kPositive, [](M m) { return &m.search.latency_s; }),
    Number("diagnose.search.misalignment_rad", kPositive,
           [](M m) { return &m.search.misalignment_rad; }),
    Number("diagnose.search.lag_min_s", kPositive, [](M m) { return &m.search.lag_min_s; }),
    Number("diagnose.search.lag_max_s", kPositive, [](M m) { return &m.search.lag_max_s; }),
    Number("diagnose.search.velocity_min", kPositive, [](M m) { return &m.search.velocity_min; }),
    Number("diagnose.search.velocity_over_command", kPositive,
           [](M m) { return &m.search.velocity_over_command; }),
    Number("diagnose.mixed_pixels.min_between_share", kPositive,
           [](M m) { return &m.mixed_pixels.min_between_share; }),
    Number("diagnose.mixed_pixels.between_margin_sd", kPositive,
           [](M m) { return &m.mixed_pixels.between_margin_sd; }),
    Number("diagnose.mixed_pixels.chance_factor", kPositive,
           [](M m) { return &m.mixed_pixels.chance_factor; }),
    Number("diagnose.mixed_pixels.chance_extra", kPositive,
           [](M m) { return &m.mixed_pixels.chance_extra; }),
    Number("diagnose.empirical.min_explained_fraction", kFraction,
           [](M m) { return &m.empirical.min_explained_fraction; }),
    Number("diagnose.identify.noise_max_explained_fraction", kFraction,
           [](M m) { return &m.identify.noise_max_explained_fraction; }),
    Number("diagnose.identify.shape_max_excess_fraction", kFraction,
           [](M m) { return &m.identify.shape_max_excess_fraction; }),
    Number("diagnose.identify.mount_max_explained_fraction", kFraction,
           [](M m) { return &m.identify.mount_max_explained_fraction; }),
    Number("diagnose.identify.latency_moved_sigmas", kPositive,
           [](M m) { return &m.identify.latency_moved_sigmas; }),
    Count("diagnose.identify.latency_min_moved", kCount,
          [](M m) { return &m.identify.latency_min_moved; }),
    Number("diagnose.identify.latency_motion_window_s", kPositive,
           [](M m) { return &m.identify.latency_motion_window_s; }),
    Number("diagnose.identify.latency_motion_sigmas", kPositive,
           [](M m) { return &m.identify.latency_motion_sigmas; }),
    Number("diagnose.identify.edge_step_m", kPositive, [](M m) { return &m.identify.edge_step_m; }),
    Count("diagnose.identify.mixed_min_edge_beams", kCount,
          [](M m) { return &m.identify.mixed_min_edge_beams; }),
    Number("diagnose.identify.mixed_max_edge_asymmetry", kFraction,
           [](M m) { return &m.identify.mixed_max_edge_asymmetry; }),
    Number("diagnose.identify.mixed_edge_asymmetry_sigmas", kPositive,
           [](M m) { return &m.identify.mixed_edge_asymmetry_sigmas; }),
    Number("diagnose.identify.smoke_min_shortfall", kFraction,
           [](M m) { return &m.identify.smoke_min_shortfall; }),
    Number("diagnose.identify.stiction_max_moved_fraction", kFraction,
           [](M m) { return &m.identify.stiction_max_moved_fraction; }),
    Number("diagnose.identify.stiction_min_sigmas", kPositive,
           [](M m) { return &m.identify.stiction_min_sigmas; }),
};

std::string Joined(const std::vector<std::string>& words) {
    std::string out;
    for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
    return out;
}

// The names allowed directly under `prefix` ("" for the top): the next path component of every
// key below it, in the table's order.
std::vector<std::string> ChildrenOf(const std::string& prefix) {
    std::vector<std::string> out;
    for (const Key& k : kKeys) {
        if (!k.path.starts_with(prefix)) continue;
        const std::string_view rest = k.path.substr(prefix.size());
        const std::string child(rest.substr(0, rest.find('.')));
        if (std::find(out.begin(), out.end(), child) == out.end()) out.push_back(child);
    }
    return out;
}

const Key* KeyAt(std::string_view path) {
    for (const Key& k : kKeys) {
        if (k.path == path) return &k;
    }
    return nullptr;
}

void ReadValue(const YamlFields& y, const YAML::Node& node, const Key& k, NominalModel& m) {
    const std::string path(k.path);
    if (k.count) {
        const long long n = y.Integer(node, path);
        const long long lowest = k.accepts == kEffectCount ? 0 : 1;
        const long long highest = k.accepts == kEffectCount ? 12 : 1000000;
        if (n < lowest || n > highest) {
            y.Fail(node, path,
                   "expected a whole number " + std::to_string(lowest) + "-" +
                       std::to_string(highest) + ", got " + std::to_string(n));
        }
        *k.count(m) = static_cast<int>(n);
        return;
    }
    const double v = k.accepts == kPositive || k.accepts == kBelowHalf || k.accepts == kFraction
                         ? y.PositiveNumber(node, path)
                         : y.Number(node, path);
    if (k.accepts == kBelowHalf && v >= 0.5) y.Fail(node, path, "expected < 0.5");
    if (k.accepts == kFraction && v >= 1.0) y.Fail(node, path, "expected a fraction < 1");
    if (k.accepts == kAtMostZero && v > 0) y.Fail(node, path, "expected <= 0");
    *k.number(m) = v;
}

// Every key of the map `node` at `prefix` read into `m` (recursively), its path added to `seen`.
void ReadMap(const YamlFields& y, const YAML::Node& node, const std::string& at, NominalModel& m,
             std::set<std::string_view>& seen) {
    const std::string prefix = at.empty() ? "" : at + ".";
    const std::vector<std::string> allowed = ChildrenOf(prefix);
    if (!node.IsMap()) y.Fail(node, at, "expected a map with keys " + Joined(allowed));
    for (const auto& entry : node) {
        if (!entry.first.IsScalar()) y.Fail(entry.first, at, "expected a plain key name");
        const std::string path = prefix + entry.first.as<std::string>();
        if (std::find(allowed.begin(), allowed.end(), entry.first.as<std::string>()) ==
            allowed.end()) {
            y.Fail(entry.first, path, "unknown key (expected one of " + Joined(allowed) + ")");
        }
        if (const Key* k = KeyAt(path)) {
            ReadValue(y, entry.second, *k, m);
            seen.insert(k->path);
        } else {
            ReadMap(y, entry.second, path, m, seen);
        }
    }
}

NominalModel ReadBuiltIn() {
    const YamlFields y(kEmbeddedNominalModelPath);
    const YAML::Node root = y.LoadText(kEmbeddedNominalModelYaml);
    NominalModel m;
    std::set<std::string_view> seen;
    ReadMap(y, root, "", m, seen);
    for (const Key& k : kKeys) {
        // The build compiled a nominal.yaml that lacks a key this program decides with.
        if (!seen.count(k.path))
            throw Error(std::string(kEmbeddedNominalModelPath) + ": " + std::string(k.path) +
                        ": missing (the built-in model needs every key)");
    }
    return m;
}

}  // namespace

const NominalModel& BuiltInNominalModel() {
    static const NominalModel model = ReadBuiltIn();
    return model;
}

NominalModel LoadNominalModel(const std::filesystem::path& file) {
    const YamlFields y(file);
    NominalModel m = BuiltInNominalModel();
    std::set<std::string_view> seen;
    ReadMap(y, y.Load(), "", m, seen);
    m.file = file;
    return m;
}

}  // namespace sistr::diagnose
