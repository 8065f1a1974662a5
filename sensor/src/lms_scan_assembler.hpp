#pragma once
// The logger's side of the measured-value modes: every scan telegram (0xB0, 0xB6, 0xB7, 0xBF)
// becomes a scan of the variant's full width, so a recording's rows always hold N beams:
//   sub-ranges: the values outside first..last are "not valid" (recorded as 0, no return);
//   partial scans: the S interlaced sweeps of one scan (interlace index i places its values at
//     beams j, j + S, ... with j = i * S / 4) merge into one scan once all S have arrived in
//     order; a scan missing a sweep is not delivered and counts as incomplete. A stream that
//     starts mid-scan (the first sweep that arrives is not offset 0) is not a loss: its sweeps
//     are skipped until the first offset-0 sweep, which starts the first merge.
// Values keep the measuring mode's range bits, flags dropped, the mode's special codes kept
// (RecordedRange(v, mode) maps them for the recording).
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_measuring_mode.hpp"
#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::sensor::detail {

class LmsScanAssembler {
  public:
    enum class Result { kScan, kPart, kMalformed, kIncomplete };

    LmsScanAssembler(const LmsOutput& output, const LmsVariant& variant,
                     std::uint8_t measuring_mode);

    // `payload` is a telegram's, command byte first. kScan: `scan` holds the full scan, with
    // the real-time index and status of its last telegram.
    Result Add(Payload payload, MeasuredValues& scan);

  private:
    Result Merge(const MeasuredValues& part, MeasuredValues& scan);
    std::vector<std::uint16_t> Widen(const MeasuredValues& block, int first) const;

    LmsOutput output_;
    LmsVariant variant_;
    const LmsMeasuringMode* mode_;
    int sweeps_per_scan_;
    MeasuredValues merging_;
    unsigned received_ = 0;      // bit j: sweep j of the scan being merged
    bool synchronised_ = false;  // an offset-0 sweep has arrived
};

}  // namespace sistr::sensor::detail
