#include "sistr/diagnose/nominal_model.hpp"

#include "sistr/config/yaml_fields.hpp"

namespace sistr::diagnose {
namespace {

using config::YamlFields;

void ReadAxes(const YamlFields& y, const YAML::Node& node, const std::string& at,
              std::array<double, 3>& out) {
    y.ExpectMap(node, at, {"x", "y", "z"});
    const char* names[] = {"x", "y", "z"};
    for (int i = 0; i < 3; ++i) {
        if (node[names[i]]) out[i] = y.PositiveNumber(node[names[i]], at + "." + names[i]);
    }
}

}  // namespace

NominalModel LoadNominalModel(const std::filesystem::path& file) {
    const YamlFields y(file);
    const YAML::Node root = y.Load();
    NominalModel m;
    m.file = file;
    y.ExpectMap(root, "", {"range", "gantry", "diagnose"});
    if (const YAML::Node r = root["range"]) {
        y.ExpectMap(r, "range", {"sd_m", "bias_m"});
        if (r["sd_m"]) m.range_sd_m = y.PositiveNumber(r["sd_m"], "range.sd_m");
        if (r["bias_m"]) m.range_bias_m = y.Number(r["bias_m"], "range.bias_m");
    }
    if (const YAML::Node g = root["gantry"]) {
        y.ExpectMap(g, "gantry",
                    {"encoder_sd_m", "encoder_sd_rad", "min_speed_mps", "max_speed_mps"});
        if (g["encoder_sd_m"])
            m.encoder_sd_m = y.PositiveNumber(g["encoder_sd_m"], "gantry.encoder_sd_m");
        if (g["encoder_sd_rad"])
            m.encoder_sd_rad = y.PositiveNumber(g["encoder_sd_rad"], "gantry.encoder_sd_rad");
        if (g["min_speed_mps"])
            ReadAxes(y, g["min_speed_mps"], "gantry.min_speed_mps", m.min_speed_mps);
        if (g["max_speed_mps"])
            ReadAxes(y, g["max_speed_mps"], "gantry.max_speed_mps", m.max_speed_mps);
    }
    if (const YAML::Node d = root["diagnose"]) {
        y.ExpectMap(d, "diagnose",
                    {"outlier_fraction", "min_delta_bic", "max_effects", "min_effect"});
        if (const YAML::Node e = d["min_effect"]) {
            auto& m_e = m.min_effect;
            y.ExpectMap(e, "diagnose.min_effect",
                        {"bias_m", "scale", "drift_amplitude_m", "noise_ratio", "latency_s",
                         "misalignment_rad", "divergence_rad", "lag_time_constant_s", "speed_ratio",
                         "half_angle_deg"});
            const std::pair<const char*, double*> keys[] = {
                {"bias_m", &m_e.bias_m},
                {"scale", &m_e.scale},
                {"drift_amplitude_m", &m_e.drift_amplitude_m},
                {"noise_ratio", &m_e.noise_ratio},
                {"latency_s", &m_e.latency_s},
                {"misalignment_rad", &m_e.misalignment_rad},
                {"divergence_rad", &m_e.divergence_rad},
                {"lag_time_constant_s", &m_e.lag_time_constant_s},
                {"speed_ratio", &m_e.speed_ratio},
                {"half_angle_deg", &m_e.half_angle_deg}};
            for (const auto& [key, value] : keys) {
                if (e[key])
                    *value = y.PositiveNumber(e[key], std::string("diagnose.min_effect.") + key);
            }
        }
        if (d["outlier_fraction"]) {
            m.outlier_fraction =
                y.PositiveNumber(d["outlier_fraction"], "diagnose.outlier_fraction");
            if (m.outlier_fraction >= 0.5)
                y.Fail(d["outlier_fraction"], "diagnose.outlier_fraction", "expected < 0.5");
        }
        if (d["min_delta_bic"]) {
            m.min_delta_bic = y.Number(d["min_delta_bic"], "diagnose.min_delta_bic");
            if (m.min_delta_bic > 0)
                y.Fail(d["min_delta_bic"], "diagnose.min_delta_bic", "expected <= 0");
        }
        if (d["max_effects"]) {
            const long long n = y.Integer(d["max_effects"], "diagnose.max_effects");
            if (n < 0 || n > 12) y.Fail(d["max_effects"], "diagnose.max_effects", "expected 0-12");
            m.max_effects = static_cast<int>(n);
        }
    }
    return m;
}

}  // namespace sistr::diagnose
