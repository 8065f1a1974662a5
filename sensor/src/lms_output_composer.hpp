#pragma once
// Turns the emulated unit's sweeps into the telegrams of its measured-value mode
// (lms_output_mode.hpp): every scan, a slice of it, the mean of n scans, or one mirror sweep's
// interlaced share. Values are re-encoded for the configured measuring mode, with its flags.
//
// Means are of the scans the source measured (smoke returns included), per beam over the
// samples that carry a range, rounded half up to the unit; a beam with no range in any sample
// sends the last sample's special code. (The telegram listing does not say how the unit
// averages error codes; this keeps a beam that was blind throughout reported as such.)
#include <cstdint>
#include <optional>
#include <vector>

#include "sistr/sensor/lms_field_flags.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"
#include "sistr/sensor/lms_output_mode.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor::detail {

struct ComposeContext {
    LmsVariant variant;
    const LmsMeasuringMode* measuring_mode = nullptr;
    LmsFlagRule flags;                            // field and dazzle bits (lms_field_flags.hpp)
    std::optional<std::uint8_t> real_time_index;  // appended when the configuration asks
};

class LmsOutputComposer {
  public:
    void Reset(const LmsOutput& output);  // a new mode: a mean in progress starts over
    const LmsOutput& Output() const { return output_; }

    // The telegram payload (command byte first) for the full scan measured at mirror sweep
    // `sweep` (counted from 1; sweep % sweeps-per-scan == 0 completes a scan), or nullopt while
    // a mean is incomplete. `scan` holds the variant's beam count.
    std::optional<std::vector<std::uint8_t>> Compose(const MeasuredScan& scan, std::int64_t sweep,
                                                     const ComposeContext& context);

  private:
    MeasuredValues Block(std::vector<std::uint16_t> source_values, const ComposeContext& context,
                         int interlace_index = 0) const;
    std::vector<std::uint16_t> Slice(const std::vector<std::uint16_t>& values) const;
    // true: the mean is complete. Only what `mode` sends as a range enters the mean.
    bool Accumulate(const std::vector<std::uint16_t>& values, const LmsMeasuringMode& mode);

    LmsOutput output_;
    std::vector<std::uint32_t> sums_;
    std::vector<std::uint32_t> counts_;
    std::vector<std::uint16_t> last_;
    int samples_ = 0;
};

}  // namespace sistr::sensor::detail
