#include "sistr/sensor/calibration_file.hpp"

#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <sstream>

#include "calibration_embedded.hpp"
#include "sistr/core/error.hpp"

namespace sistr::sensor {
namespace {

double RequirePositive(const nlohmann::json& j, const char* key, const std::string& where) {
    if (!j.contains(key) || !j.at(key).is_number() || !(j.at(key).get<double>() > 0.0)) {
        throw Error(where + ": '" + key + "' must be a positive number");
    }
    return j.at(key).get<double>();
}

}  // namespace

ObscurantCalibration ParseObscurantCalibration(const std::string& json_text,
                                               const std::string& where) {
    nlohmann::json j;
    try {
        j = nlohmann::json::parse(json_text);
    } catch (const nlohmann::json::exception&
                 e) {  // parse_error, or out_of_range for a number too large
        throw Error(where + ": not JSON: " + e.what());
    }
    if (!j.is_object() || !j.contains("fitted") || !j.contains("predicted")) {
        throw Error(where + ": expected objects 'fitted' and 'predicted'");
    }
    ObscurantCalibration c;
    c.overlap_full_range_m = RequirePositive(j["fitted"], "overlap_full_range_m", where);
    c.fluctuation_log_sd = RequirePositive(j["fitted"], "fluctuation_log_sd", where);
    c.predicted_smoke_mean_m = RequirePositive(j["predicted"], "smoke_mean_m", where);
    c.predicted_smoke_sd_m = RequirePositive(j["predicted"], "smoke_sd_m", where);
    c.generated_by = j.value("generated_by", "");
    return c;
}

ObscurantCalibration ReadObscurantCalibration(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw Error(path + ": cannot open");
    std::stringstream text;
    text << in.rdbuf();
    return ParseObscurantCalibration(text.str(), path);
}

void WriteObscurantCalibration(const ObscurantCalibration& c, const std::string& path) {
    nlohmann::ordered_json j;
    j["generated_by"] = c.generated_by;
    j["fitted"]["overlap_full_range_m"] = c.overlap_full_range_m;
    j["fitted"]["fluctuation_log_sd"] = c.fluctuation_log_sd;
    j["predicted"]["smoke_mean_m"] = c.predicted_smoke_mean_m;
    j["predicted"]["smoke_sd_m"] = c.predicted_smoke_sd_m;
    std::ofstream out(path);
    if (!out) throw Error(path + ": cannot write");
    out << std::setw(2) << j << "\n";
    if (!out.flush()) throw Error(path + ": cannot write");
}

const ObscurantCalibration& EmbeddedObscurantCalibration() {
    static const ObscurantCalibration calibration = ParseObscurantCalibration(
        std::string(kEmbeddedObscurantCalibrationJson), kEmbeddedObscurantCalibrationPath);
    return calibration;
}

SmokeObscurantConfig ApplyCalibration(const ObscurantCalibration& calibration,
                                      SmokeObscurantConfig base) {
    base.power.overlap_full_range_m = calibration.overlap_full_range_m;
    base.fluctuation.log_sd = calibration.fluctuation_log_sd;
    return base;
}

}  // namespace sistr::sensor
