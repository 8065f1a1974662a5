#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sistr/console/console_status.hpp"
#include "sistr/core/axis.hpp"

namespace sistr::console {
namespace {

nlohmann::ordered_json PoseJson(const Pose& pose) {
    nlohmann::ordered_json json;
    for (Axis axis : kAllAxes) json[std::string(AxisName(axis))] = pose[axis];
    return json;
}

// Millimetre precision is all a plot needs, and keeps an event of 361 beams near 10 kB.
nlohmann::ordered_json Rounded(const std::vector<double>& values) {
    nlohmann::ordered_json json = nlohmann::ordered_json::array();
    for (const double v : values) {
        if (std::isfinite(v)) {
            json.push_back(std::round(v * 1000.0) / 1000.0);
        } else {
            json.push_back(nullptr);
        }
    }
    return json;
}

nlohmann::ordered_json ScanJson(const ScanView& scan) {
    return {{"t", scan.t_s},
            {"start_deg", scan.start_deg},
            {"res_deg", scan.res_deg},
            {"ranges_m", Rounded(scan.ranges_m)},
            {"across_m", Rounded(scan.across_m)},
            {"height_m", Rounded(scan.height_m)},
            {"classes", scan.classes},
            {"flat", scan.flat},
            {"why", scan.why},
            {"sensor_height_m", scan.sensor_height_m},
            {"half_width_m", scan.half_width_m}};
}

nlohmann::ordered_json EventJson(const ConsoleEvent& event) {
    return {{"t", event.t_s}, {"text", event.text}};
}

nlohmann::ordered_json CampaignJson(const CampaignProgress& campaign) {
    nlohmann::ordered_json runs = nlohmann::ordered_json::array();
    for (const CampaignRunStatus& run : campaign.runs) {
        nlohmann::ordered_json swept = nlohmann::ordered_json::object();
        for (const auto& [key, value] : run.swept) swept[key] = value;
        runs.push_back({{"name", run.name},
                        {"swept", swept},
                        {"seed", run.seed ? nlohmann::ordered_json(*run.seed)
                                          : nlohmann::ordered_json(nullptr)},
                        {"status", run.status},
                        {"report", run.has_report ? nlohmann::ordered_json(RunReportLink(run.name))
                                                  : nlohmann::ordered_json(nullptr)}});
    }
    return {{"name", campaign.name},
            {"ended", campaign.ended},
            {"page", campaign.has_page ? nlohmann::ordered_json(CampaignPageLink())
                                       : nlohmann::ordered_json(nullptr)},
            {"runs", runs}};
}

}  // namespace

std::string RunReportLink(const std::string& run_name) {
    return "/runs/" + run_name + "/report/report.html";
}

std::string CampaignPageLink() { return "/campaign/report/campaign.html"; }

std::string StatusJson(const ConsoleStatus& status) {
    nlohmann::ordered_json json;
    json["run"] = status.run;
    json["state"] = status.state;
    json["t"] = nullptr;
    json["progress"] = nullptr;
    json["eta_s"] = nullptr;
    if (status.eta_s) json["eta_s"] = *status.eta_s;
    json["pose"] = nullptr;
    if (status.frame) {
        const ConsoleFrame& f = *status.frame;
        json["t"] = f.sample.t;
        json["progress"] = f.total_s > 0.0 ? std::clamp(f.sample.t / f.total_s, 0.0, 1.0) : 1.0;
        json["pose"] = {{"commanded", PoseJson(f.sample.commanded)},
                        {"encoder", PoseJson(f.sample.encoder)}};
    }
    json["obscurant"] = nullptr;
    if (status.obscurant) {
        json["obscurant"] = {{"kind", status.obscurant->kind},
                             {"since_t", status.obscurant->from_t_s},
                             {"text", status.obscurant->text}};
    }
    json["scan"] = status.scan ? ScanJson(*status.scan) : nlohmann::ordered_json(nullptr);
    json["link"] = nullptr;
    if (status.link) {
        json["link"] = {{"scans", status.link->scans},
                        {"crc_failures", status.link->crc_failures},
                        {"dropped_scans", status.link->dropped_scans},
                        {"garbage_bytes", status.link->garbage_bytes}};
    }
    json["last_event"] =
        status.last_event ? EventJson(*status.last_event) : nlohmann::ordered_json(nullptr);
    json["events"] = nlohmann::ordered_json::array();
    for (const ConsoleEvent& event : status.events) json["events"].push_back(EventJson(event));
    json["frames_dropped"] = status.frames_dropped;
    json["scans_dropped"] = status.scans_dropped;
    json["sequence"] = status.sequence;
    json["campaign"] =
        status.campaign ? CampaignJson(*status.campaign) : nlohmann::ordered_json(nullptr);
    return json.dump();
}

}  // namespace sistr::console
