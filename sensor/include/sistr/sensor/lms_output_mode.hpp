#pragma once
// What the LMS200 streams once a host switches it to a measured-value mode (0x20 with mode byte
// 0x24, 0x26, 0x27, 0x28 or 0x2A; reference "Requests and replies", sicktoolbox
// _switchSickOperatingMode for the parameter layouts):
//   all values     0x24              every complete scan, 0xB0
//   mean values    0x26 n            the mean of n consecutive complete scans, 0xB6 (n 2..250)
//   sub-range      0x27 first last   values first..last (1-based) of every scan, 0xB7
//   mean sub-range 0x28 n first last the mean of n scans over first..last, 0xBF
//   partial scans  0x2A              every mirror sweep as it is measured, 0xB0 with the count
//                                    word's interlace index (0.25 deg units: 0, 1, 2, 3 at
//                                    0.25 deg; 0, 2 at 0.5 deg; 0 at 1 deg)
// The three outputs that take parameters also come on request, one telegram per request
// (lms_messages.hpp): 0x36 n -> 0xB6, 0x37 first last -> 0xB7, 0x3F n first last -> 0xBF.
// The emulator, the logger and the recording share this description.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_variant.hpp"

namespace sistr::sensor {

enum class LmsOutputMode { kAllValues, kMeanValues, kSubRange, kMeanSubRange, kPartialScans };

// "all_values", "mean_values", "subrange", "mean_subrange", "partial_scans" (the recording's
// run.sensor.output.mode) and back.
const char* OutputModeName(LmsOutputMode mode);
std::optional<LmsOutputMode> OutputModeFromName(const std::string& name);

inline constexpr int kLmsMinMeanSamples = 2;  // sicktoolbox _setSickOpModeMonitorStreamMeanValues
inline constexpr int kLmsMaxMeanSamples = 250;

struct LmsOutput {
    LmsOutputMode mode = LmsOutputMode::kAllValues;
    int samples = 0;  // mean modes: scans per mean, 2..250
    int first = 0;    // sub-range modes: first and last value sent, 1 <= first <= last <= N
    int last = 0;

    bool Mean() const {
        return mode == LmsOutputMode::kMeanValues || mode == LmsOutputMode::kMeanSubRange;
    }
    bool SubRange() const {
        return mode == LmsOutputMode::kSubRange || mode == LmsOutputMode::kMeanSubRange;
    }
    friend bool operator==(const LmsOutput&, const LmsOutput&) = default;
};

// The output a user asks for: a mean over `mean_samples` scans (0: none), the values
// first..last (last 0: none), or partial scans; a mean and a sub-range together are the mean
// sub-range mode. Throws sistr::Error when partial scans are combined with either (the LMS200
// has no such mode); the ranges themselves are judged by OutputProblem.
LmsOutput MakeOutput(int mean_samples, int first, int last, bool partial_scans);

// For people: "all values", "mean of 10 scans", "values 1-10", "mean of 10 scans of values
// 1-10", "partial scans (merged)".
std::string DescribeOutput(const LmsOutput& output);

// The 0x20 mode byte and the reply code of the telegrams the mode streams.
std::uint8_t OperatingModeOf(LmsOutputMode mode);
std::uint8_t TelegramCodeOf(LmsOutputMode mode);
// The output a 0x20 request selects (nullopt: not a measured-value mode). Parameters are taken
// as sent; OutputProblem judges them.
std::optional<LmsOutput> OutputOfModeChange(const ModeChange& change);
ModeChange ModeChangeOf(const LmsOutput& output);

// The on-request telegram for a mean, sub-range or mean sub-range output (payload, command
// byte first: 36 n | 37 first(u16) last(u16) | 3F n first last); throws sistr::Error for the
// outputs that have none (all values: 30 01; partial scans: streamed only).
std::vector<std::uint8_t> EncodeOnRequest(const LmsOutput& output);
// The output such a request asks for (nullopt: another command, or the wrong size).
// Parameters are taken as sent; OutputProblem judges them.
std::optional<LmsOutput> OutputOfRequest(Payload request);

// Why the device refuses `output` for `variant` (empty: it accepts it): a sample count outside
// 2..250, a sub-range that is empty, starts at 0 or ends past the variant's last value.
std::string OutputProblem(const LmsOutput& output, const LmsVariant& variant);

// Mirror sweeps between two telegrams of the mode: one per partial scan, the variant's sweeps
// per scan (lms_emulator.hpp) per complete scan, samples times that per mean.
int SweepsPerTelegram(const LmsOutput& output, const LmsVariant& variant);

}  // namespace sistr::sensor
