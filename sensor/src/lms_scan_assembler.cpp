// Full-width scans from the measured-value modes' telegrams (lms_scan_assembler.hpp).
#include "lms_scan_assembler.hpp"

#include "sistr/sensor/lms_mode_messages.hpp"

namespace sistr::sensor::detail {

LmsScanAssembler::LmsScanAssembler(const LmsOutput& output, const LmsVariant& variant,
                                   std::uint8_t measuring_mode)
    : output_(output),
      variant_(variant),
      mode_(FindMeasuringMode(measuring_mode)),
      sweeps_per_scan_(100 / variant.resolution_cdeg) {
    if (mode_ == nullptr) mode_ = FindMeasuringMode(kLmsMeasuring8m80m);
}

std::vector<std::uint16_t> LmsScanAssembler::Widen(const MeasuredValues& block, int first) const {
    // "Not valid" in the mode's coding: the top of its range bits (8191 in the 13-bit modes).
    std::vector<std::uint16_t> full(static_cast<std::size_t>(variant_.BeamCount()),
                                    mode_->RangeMask());
    for (std::size_t i = 0; i < block.values.size(); ++i) {
        full[static_cast<std::size_t>(first - 1) + i] =
            static_cast<std::uint16_t>(block.values[i] & mode_->RangeMask());
    }
    return full;
}

LmsScanAssembler::Result LmsScanAssembler::Add(Payload payload, MeasuredValues& scan) {
    const auto n = static_cast<std::size_t>(variant_.BeamCount());
    const auto whole = [&](MeasuredValues block, int first, std::size_t count) {
        if (block.values.size() != count || first < 1 ||
            static_cast<std::size_t>(first - 1) + count > n) {
            return Result::kMalformed;
        }
        scan = block;
        scan.values = Widen(block, first);
        return Result::kScan;
    };
    // The count is read before the block moves: the order in which a call's arguments are
    // evaluated is unspecified (clang reads them left to right, GCC right to left).
    const auto sub_range = [&](int first, MeasuredValues block) {
        const std::size_t count = block.values.size();
        return whole(std::move(block), first, count);
    };
    switch (payload[0]) {
        case kLmsMeasuredValues: {
            auto d = DecodeMeasuredValues(payload);
            if (!d) return Result::kMalformed;
            if (output_.mode == LmsOutputMode::kPartialScans) return Merge(d.value, scan);
            return whole(std::move(d.value), 1, n);
        }
        case kLmsMeanValues: {
            auto d = DecodeMeanValues(payload);
            if (!d) return Result::kMalformed;
            return whole(std::move(d.value.block), 1, n);
        }
        case kLmsSubRangeValues: {
            auto d = DecodeSubRangeValues(payload);
            if (!d) return Result::kMalformed;
            return sub_range(d.value.first, std::move(d.value.block));
        }
        case kLmsMeanSubRangeValues: {
            auto d = DecodeMeanSubRangeValues(payload);
            if (!d) return Result::kMalformed;
            return sub_range(d.value.first, std::move(d.value.block));
        }
        default:
            return Result::kMalformed;
    }
}

LmsScanAssembler::Result LmsScanAssembler::Merge(const MeasuredValues& part, MeasuredValues& scan) {
    const int s = sweeps_per_scan_;
    if ((part.interlace_index * s) % 4 != 0) return Result::kMalformed;
    const int j = part.interlace_index * s / 4;
    const auto n = static_cast<std::size_t>(variant_.BeamCount());
    const std::size_t expected = (n - static_cast<std::size_t>(j) + s - 1) / s;
    if (part.values.size() != expected) return Result::kMalformed;
    if (j == 0) synchronised_ = true;
    if (!synchronised_) return Result::kPart;  // the scan began before the stream did
    if (j == 0 || merging_.values.size() != n) {
        merging_ = part;
        merging_.values.assign(n, mode_->RangeMask());
        received_ = 0;
    }
    for (std::size_t k = 0; k < part.values.size(); ++k) {
        merging_.values[static_cast<std::size_t>(j) + k * static_cast<std::size_t>(s)] =
            static_cast<std::uint16_t>(part.values[k] & mode_->RangeMask());
    }
    // In order only: sweep j completes the merge when 0..j-1 came before it.
    received_ = received_ == (1u << j) - 1u ? received_ | (1u << j) : 0u;
    if (j != s - 1) return Result::kPart;
    const bool complete = received_ == (1u << s) - 1u;
    received_ = 0;
    if (!complete) return Result::kIncomplete;
    scan = merging_;
    scan.interlace_index = 0;
    scan.real_time_index = part.real_time_index;
    scan.status = part.status;
    return Result::kScan;
}

}  // namespace sistr::sensor::detail
