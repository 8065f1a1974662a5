// The measured-value modes' telegrams from the emulated sweeps (lms_output_composer.hpp).
#include "lms_output_composer.hpp"

#include "sistr/sensor/lms_mode_messages.hpp"

namespace sistr::sensor::detail {

void LmsOutputComposer::Reset(const LmsOutput& output) {
    output_ = output;
    sums_.clear();
    counts_.clear();
    last_.clear();
    samples_ = 0;
}

MeasuredValues LmsOutputComposer::Block(std::vector<std::uint16_t> source_values,
                                        const ComposeContext& context, int interlace_index) const {
    MeasuredValues block;
    block.interlace_index = interlace_index;
    block.millimetres = context.variant.millimetres;
    for (std::uint16_t& v : source_values) {
        v = EncodeValueForMode(v, *context.measuring_mode, context.flags);
    }
    block.values = std::move(source_values);
    block.real_time_index = context.real_time_index;
    return block;
}

std::vector<std::uint16_t> LmsOutputComposer::Slice(const std::vector<std::uint16_t>& v) const {
    if (!output_.SubRange()) return v;
    return {v.begin() + (output_.first - 1), v.begin() + output_.last};
}

bool LmsOutputComposer::Accumulate(const std::vector<std::uint16_t>& values,
                                   const LmsMeasuringMode& mode) {
    if (sums_.size() != values.size()) {
        sums_.assign(values.size(), 0);
        counts_.assign(values.size(), 0);
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!IsScanCode(values[i]) && values[i] <= mode.MaxRange()) {
            sums_[i] += values[i];
            ++counts_[i];
        }
    }
    last_ = values;
    return ++samples_ >= output_.samples;
}

std::optional<std::vector<std::uint8_t>> LmsOutputComposer::Compose(const MeasuredScan& scan,
                                                                    std::int64_t sweep,
                                                                    const ComposeContext& context) {
    const int per_scan = 100 / context.variant.resolution_cdeg;
    switch (output_.mode) {
        case LmsOutputMode::kAllValues:
            return Encode(Block(scan.values, context));
        case LmsOutputMode::kSubRange:
            return Encode(SubRangeValues{static_cast<std::uint16_t>(output_.first),
                                         static_cast<std::uint16_t>(output_.last),
                                         Block(Slice(scan.values), context)});
        case LmsOutputMode::kPartialScans: {
            // Sweep j of a scan measures beams j, j + S, j + 2S, ...: at 0.25 deg offsets 0,
            // 0.25, 0.5, 0.75 deg (interlace index 0..3), at 0.5 deg 0 and 0.5 (index 0, 2).
            const int j = static_cast<int>((sweep - 1) % per_scan);
            std::vector<std::uint16_t> share;
            for (std::size_t b = static_cast<std::size_t>(j); b < scan.values.size();
                 b += static_cast<std::size_t>(per_scan)) {
                share.push_back(scan.values[b]);
            }
            return Encode(Block(std::move(share), context, j * 4 / per_scan));
        }
        case LmsOutputMode::kMeanValues:
        case LmsOutputMode::kMeanSubRange: {
            if (!Accumulate(Slice(scan.values), *context.measuring_mode)) return std::nullopt;
            std::vector<std::uint16_t> mean(sums_.size());
            for (std::size_t i = 0; i < mean.size(); ++i) {
                mean[i] = counts_[i] == 0 ? last_[i]
                                          : static_cast<std::uint16_t>((2 * sums_[i] + counts_[i]) /
                                                                       (2 * counts_[i]));
            }
            const auto samples = static_cast<std::uint8_t>(output_.samples);
            Reset(output_);
            if (output_.mode == LmsOutputMode::kMeanValues) {
                return Encode(MeanValues{samples, Block(std::move(mean), context)});
            }
            return Encode(MeanSubRangeValues{samples, static_cast<std::uint16_t>(output_.first),
                                             static_cast<std::uint16_t>(output_.last),
                                             Block(std::move(mean), context)});
        }
    }
    return std::nullopt;
}

}  // namespace sistr::sensor::detail
