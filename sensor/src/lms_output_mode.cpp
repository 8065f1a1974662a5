// Measured-value modes: names, mode bytes, parameter rules (lms_output_mode.hpp).
#include "sistr/sensor/lms_output_mode.hpp"

#include <array>
#include <utility>

#include "lms_bytes.hpp"
#include "sistr/core/error.hpp"

namespace sistr::sensor {
namespace {

using detail::GetU16;
using detail::PutU16;

constexpr std::array<std::pair<LmsOutputMode, const char*>, 5> kNames{{
    {LmsOutputMode::kAllValues, "all_values"},
    {LmsOutputMode::kMeanValues, "mean_values"},
    {LmsOutputMode::kSubRange, "subrange"},
    {LmsOutputMode::kMeanSubRange, "mean_subrange"},
    {LmsOutputMode::kPartialScans, "partial_scans"},
}};

}  // namespace

const char* OutputModeName(LmsOutputMode mode) {
    for (const auto& [m, name] : kNames) {
        if (m == mode) return name;
    }
    return "unknown";
}

std::optional<LmsOutputMode> OutputModeFromName(const std::string& name) {
    for (const auto& [m, n] : kNames) {
        if (name == n) return m;
    }
    return std::nullopt;
}

LmsOutput MakeOutput(int mean_samples, int first, int last, bool partial_scans) {
    const bool mean = mean_samples != 0;
    const bool sub_range = last != 0 || first != 0;
    if (partial_scans && (mean || sub_range)) {
        throw Error("LMS200 output: partial scans come as measured, without a mean or a sub-range");
    }
    LmsOutput out;
    out.samples = mean_samples;
    out.first = first;
    out.last = last;
    out.mode = partial_scans       ? LmsOutputMode::kPartialScans
               : mean && sub_range ? LmsOutputMode::kMeanSubRange
               : mean              ? LmsOutputMode::kMeanValues
               : sub_range         ? LmsOutputMode::kSubRange
                                   : LmsOutputMode::kAllValues;
    return out;
}

std::string DescribeOutput(const LmsOutput& output) {
    const std::string values =
        "values " + std::to_string(output.first) + "-" + std::to_string(output.last);
    const std::string mean = "mean of " + std::to_string(output.samples) + " scans";
    switch (output.mode) {
        case LmsOutputMode::kAllValues:
            return "all values";
        case LmsOutputMode::kMeanValues:
            return mean;
        case LmsOutputMode::kSubRange:
            return values;
        case LmsOutputMode::kMeanSubRange:
            return mean + " of " + values;
        case LmsOutputMode::kPartialScans:
            return "partial scans (merged)";
    }
    return "unknown";
}

std::uint8_t OperatingModeOf(LmsOutputMode mode) {
    switch (mode) {
        case LmsOutputMode::kAllValues:
            return kLmsModeContinuous;
        case LmsOutputMode::kMeanValues:
            return kLmsModeMeanValues;
        case LmsOutputMode::kSubRange:
            return kLmsModeSubRange;
        case LmsOutputMode::kMeanSubRange:
            return kLmsModeMeanSubRange;
        case LmsOutputMode::kPartialScans:
            return kLmsModePartialScans;
    }
    return kLmsModeContinuous;
}

std::uint8_t TelegramCodeOf(LmsOutputMode mode) {
    switch (mode) {
        case LmsOutputMode::kMeanValues:
            return kLmsMeanValues;
        case LmsOutputMode::kSubRange:
            return kLmsSubRangeValues;
        case LmsOutputMode::kMeanSubRange:
            return kLmsMeanSubRangeValues;
        default:
            return kLmsMeasuredValues;
    }
}

std::optional<LmsOutput> OutputOfModeChange(const ModeChange& change) {
    const auto& p = change.parameters;
    LmsOutput out;
    switch (change.mode) {
        case kLmsModeContinuous:
            return out;
        case kLmsModePartialScans:
            out.mode = LmsOutputMode::kPartialScans;
            return out;
        case kLmsModeMeanValues:
            if (p.size() != 1) return std::nullopt;
            out.mode = LmsOutputMode::kMeanValues;
            out.samples = p[0];
            return out;
        case kLmsModeSubRange:
            if (p.size() != 4) return std::nullopt;
            out.mode = LmsOutputMode::kSubRange;
            out.first = GetU16(p, 0);
            out.last = GetU16(p, 2);
            return out;
        case kLmsModeMeanSubRange:
            if (p.size() != 5) return std::nullopt;
            out.mode = LmsOutputMode::kMeanSubRange;
            out.samples = p[0];
            out.first = GetU16(p, 1);
            out.last = GetU16(p, 3);
            return out;
        default:
            return std::nullopt;
    }
}

ModeChange ModeChangeOf(const LmsOutput& output) {
    ModeChange change{OperatingModeOf(output.mode), "", {}};
    if (output.Mean()) change.parameters.push_back(static_cast<std::uint8_t>(output.samples));
    if (output.SubRange()) {
        PutU16(change.parameters, static_cast<std::uint16_t>(output.first));
        PutU16(change.parameters, static_cast<std::uint16_t>(output.last));
    }
    return change;
}

std::vector<std::uint8_t> EncodeOnRequest(const LmsOutput& output) {
    const std::uint8_t code = output.mode == LmsOutputMode::kMeanValues ? kLmsMeanValuesRequest
                              : output.mode == LmsOutputMode::kSubRange ? kLmsSubRangeRequest
                              : output.mode == LmsOutputMode::kMeanSubRange
                                  ? kLmsMeanSubRangeRequest
                                  : std::uint8_t{0};
    if (code == 0) {
        throw Error(std::string("LMS200 output: ") + DescribeOutput(output) +
                    " has no on-request telegram (all values: 30 01; partial scans: streamed)");
    }
    std::vector<std::uint8_t> request = Encode(ModeChangeOf(output));
    request.erase(request.begin(), request.begin() + 2);  // 20 and the mode byte
    request.insert(request.begin(), code);
    return request;
}

std::optional<LmsOutput> OutputOfRequest(Payload request) {
    if (request.empty()) return std::nullopt;
    const std::uint8_t mode = request[0] == kLmsMeanValuesRequest     ? kLmsModeMeanValues
                              : request[0] == kLmsSubRangeRequest     ? kLmsModeSubRange
                              : request[0] == kLmsMeanSubRangeRequest ? kLmsModeMeanSubRange
                                                                      : std::uint8_t{0};
    if (mode == 0) return std::nullopt;
    ModeChange change{mode, "", {request.begin() + 1, request.end()}};
    return OutputOfModeChange(change);
}

std::string OutputProblem(const LmsOutput& output, const LmsVariant& variant) {
    if (output.Mean() &&
        (output.samples < kLmsMinMeanSamples || output.samples > kLmsMaxMeanSamples)) {
        return "a mean over " + std::to_string(output.samples) +
               " scans (the LMS200 averages 2 to 250)";
    }
    if (output.SubRange()) {
        const int n = variant.BeamCount();
        if (output.first < 1 || output.first > output.last || output.last > n) {
            return "sub-range " + std::to_string(output.first) + "-" + std::to_string(output.last) +
                   " (the " + std::to_string(variant.fov_deg) + " deg / " +
                   std::to_string(variant.resolution_cdeg) + " cdeg variant has values 1 to " +
                   std::to_string(n) + ")";
        }
    }
    return {};
}

int SweepsPerTelegram(const LmsOutput& output, const LmsVariant& variant) {
    const int per_scan = 100 / variant.resolution_cdeg;
    if (output.mode == LmsOutputMode::kPartialScans) return 1;
    return output.Mean() ? per_scan * output.samples : per_scan;
}

}  // namespace sistr::sensor
