// 0xB6, 0xB7 and 0xBF (lms_mode_messages.hpp).
#include "sistr/sensor/lms_mode_messages.hpp"

#include "lms_bytes.hpp"

namespace sistr::sensor {
namespace {

using detail::AppendValuesBlock;
using detail::DecodeValuesBlock;
using detail::Fail;
using detail::GetU16;
using detail::PutU16;

bool RangeMatches(std::uint16_t first, std::uint16_t last, std::size_t count) {
    return first >= 1 && first <= last && static_cast<std::size_t>(last - first + 1) == count;
}

}  // namespace

std::vector<std::uint8_t> Encode(const MeanValues& m) {
    std::vector<std::uint8_t> out{kLmsMeanValues, m.samples};
    AppendValuesBlock(m.block, out);
    return out;
}

std::vector<std::uint8_t> Encode(const SubRangeValues& m) {
    std::vector<std::uint8_t> out{kLmsSubRangeValues};
    PutU16(out, m.first);
    PutU16(out, m.last);
    AppendValuesBlock(m.block, out);
    return out;
}

std::vector<std::uint8_t> Encode(const MeanSubRangeValues& m) {
    std::vector<std::uint8_t> out{kLmsMeanSubRangeValues, m.samples};
    PutU16(out, m.first);
    PutU16(out, m.last);
    AppendValuesBlock(m.block, out);
    return out;
}

Decoded<MeanValues> DecodeMeanValues(Payload p) {
    if (p.empty() || p[0] != kLmsMeanValues) return Fail<MeanValues>(MessageError::kWrongCommand);
    if (p.size() < 2) return Fail<MeanValues>(MessageError::kBadSize);
    auto block = DecodeValuesBlock(p, 2);
    if (!block) return Fail<MeanValues>(block.error);
    return {MessageError::kOk, MeanValues{p[1], std::move(block.value)}};
}

Decoded<SubRangeValues> DecodeSubRangeValues(Payload p) {
    if (p.empty() || p[0] != kLmsSubRangeValues) {
        return Fail<SubRangeValues>(MessageError::kWrongCommand);
    }
    if (p.size() < 5) return Fail<SubRangeValues>(MessageError::kBadSize);
    auto block = DecodeValuesBlock(p, 5);
    if (!block) return Fail<SubRangeValues>(block.error);
    const std::uint16_t first = GetU16(p, 1);
    const std::uint16_t last = GetU16(p, 3);
    if (!RangeMatches(first, last, block.value.values.size())) {
        return Fail<SubRangeValues>(MessageError::kBadValue);
    }
    return {MessageError::kOk, SubRangeValues{first, last, std::move(block.value)}};
}

Decoded<MeanSubRangeValues> DecodeMeanSubRangeValues(Payload p) {
    if (p.empty() || p[0] != kLmsMeanSubRangeValues) {
        return Fail<MeanSubRangeValues>(MessageError::kWrongCommand);
    }
    if (p.size() < 6) return Fail<MeanSubRangeValues>(MessageError::kBadSize);
    auto block = DecodeValuesBlock(p, 6);
    if (!block) return Fail<MeanSubRangeValues>(block.error);
    const std::uint16_t first = GetU16(p, 2);
    const std::uint16_t last = GetU16(p, 4);
    if (!RangeMatches(first, last, block.value.values.size())) {
        return Fail<MeanSubRangeValues>(MessageError::kBadValue);
    }
    return {MessageError::kOk, MeanSubRangeValues{p[1], first, last, std::move(block.value)}};
}

}  // namespace sistr::sensor
