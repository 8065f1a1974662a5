// Mode changes, scan requests, type, variant and measured values (lms_messages.hpp).
#include "sistr/sensor/lms_messages.hpp"

#include <string>

#include "lms_bytes.hpp"
#include "sistr/core/error.hpp"

namespace sistr::sensor {
namespace {

using detail::Fail;
using detail::GetU16;
using detail::PutU16;

// The data bytes a mode change carries (sicktoolbox _switchSickOperatingMode).
std::size_t ModeDataSize(std::uint8_t mode) {
    switch (mode) {
        case kLmsModeInstallation:
            return kLmsPasswordSize;
        case kLmsModeMeanValues:
            return 1;
        case kLmsModeSubRange:
            return 4;
        case kLmsModeMeanSubRange:
            return 5;
        default:
            return 0;
    }
}

}  // namespace

int BaudOfMode(std::uint8_t mode) {
    switch (mode) {
        case kLmsModeBaud9600:
            return 9600;
        case kLmsModeBaud19200:
            return 19200;
        case kLmsModeBaud38400:
            return 38400;
        case kLmsModeBaud500000:
            return 500000;
        default:
            return 0;
    }
}

std::uint8_t ModeOfBaud(int baud) {
    switch (baud) {
        case 9600:
            return kLmsModeBaud9600;
        case 19200:
            return kLmsModeBaud19200;
        case 38400:
            return kLmsModeBaud38400;
        case 500000:
            return kLmsModeBaud500000;
        default:
            throw Error("LMS200 baud rate " + std::to_string(baud) +
                        ": expected 9600, 19200, 38400 or 500000");
    }
}

std::uint16_t RecordedRange(std::uint16_t value) {
    const auto range = static_cast<std::uint16_t>(value & kLmsRangeMask);
    return range >= kLmsAboveMaximum ? std::uint16_t{0} : range;
}

const char* MessageErrorName(MessageError error) {
    switch (error) {
        case MessageError::kOk:
            return "ok";
        case MessageError::kWrongCommand:
            return "wrong command code";
        case MessageError::kBadSize:
            return "payload size does not match the command";
        case MessageError::kBadValue:
            return "field out of range";
    }
    return "unknown";
}

std::vector<std::uint8_t> Encode(const ModeChange& m) {
    std::vector<std::uint8_t> out;
    out.reserve(2 + kLmsPasswordSize + m.parameters.size());  // reserved: GCC 12 -Warray-bounds
    out.push_back(kLmsModeChange);
    out.push_back(m.mode);
    if (m.mode == kLmsModeInstallation) {
        if (m.password.size() != kLmsPasswordSize) {
            throw Error("LMS installation mode: the password must have 8 characters");
        }
        out.insert(out.end(), m.password.begin(), m.password.end());
    } else {
        out.insert(out.end(), m.parameters.begin(), m.parameters.end());
    }
    return out;
}

Decoded<ModeChange> DecodeModeChange(Payload p) {
    if (p.empty() || p[0] != kLmsModeChange) return Fail<ModeChange>(MessageError::kWrongCommand);
    if (p.size() < 2 || p.size() != 2 + ModeDataSize(p[1])) {
        return Fail<ModeChange>(MessageError::kBadSize);
    }
    Decoded<ModeChange> d;
    d.value.mode = p[1];
    if (p[1] == kLmsModeInstallation) {
        d.value.password.assign(p.begin() + 2, p.end());
    } else {
        d.value.parameters.assign(p.begin() + 2, p.end());
    }
    return d;
}

std::vector<std::uint8_t> Encode(const ModeReply& m) {
    return {ReplyCode(kLmsModeChange), m.result, m.status};
}

Decoded<ModeReply> DecodeModeReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsModeChange)) {
        return Fail<ModeReply>(MessageError::kWrongCommand);
    }
    if (p.size() != 3) return Fail<ModeReply>(MessageError::kBadSize);
    return {MessageError::kOk, ModeReply{p[1], p[2]}};
}

std::vector<std::uint8_t> Encode(const ScanRequest& m) { return {kLmsScanRequest, m.kind}; }

Decoded<ScanRequest> DecodeScanRequest(Payload p) {
    if (p.empty() || p[0] != kLmsScanRequest) return Fail<ScanRequest>(MessageError::kWrongCommand);
    if (p.size() != 2) return Fail<ScanRequest>(MessageError::kBadSize);
    return {MessageError::kOk, ScanRequest{p[1]}};
}

std::vector<std::uint8_t> Encode(const TypeRequest&) { return {kLmsTypeRequest}; }

std::vector<std::uint8_t> Encode(const TypeReply& m) {
    std::vector<std::uint8_t> out;
    out.reserve(m.type.size() + 2);
    out.push_back(ReplyCode(kLmsTypeRequest));
    out.insert(out.end(), m.type.begin(), m.type.end());
    out.push_back(m.status);
    return out;
}

Decoded<TypeReply> DecodeTypeReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsTypeRequest)) {
        return Fail<TypeReply>(MessageError::kWrongCommand);
    }
    if (p.size() < 2) return Fail<TypeReply>(MessageError::kBadSize);
    Decoded<TypeReply> d;
    d.value.type.assign(p.begin() + 1, p.end() - 1);
    d.value.status = p.back();
    return d;
}

std::vector<std::uint8_t> Encode(const VariantRequest& m) {
    std::vector<std::uint8_t> out{kLmsVariantRequest};
    PutU16(out, m.angle_deg);
    PutU16(out, m.resolution_cdeg);
    return out;
}

Decoded<VariantRequest> DecodeVariantRequest(Payload p) {
    if (p.empty() || p[0] != kLmsVariantRequest) {
        return Fail<VariantRequest>(MessageError::kWrongCommand);
    }
    if (p.size() != 5) return Fail<VariantRequest>(MessageError::kBadSize);
    return {MessageError::kOk, VariantRequest{GetU16(p, 1), GetU16(p, 3)}};
}

std::vector<std::uint8_t> Encode(const VariantReply& m) {
    std::vector<std::uint8_t> out{ReplyCode(kLmsVariantRequest),
                                  static_cast<std::uint8_t>(m.accepted ? 1 : 0)};
    PutU16(out, m.angle_deg);
    PutU16(out, m.resolution_cdeg);
    out.push_back(m.status);
    return out;
}

Decoded<VariantReply> DecodeVariantReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsVariantRequest)) {
        return Fail<VariantReply>(MessageError::kWrongCommand);
    }
    if (p.size() != 7) return Fail<VariantReply>(MessageError::kBadSize);
    if (p[1] > 1) return Fail<VariantReply>(MessageError::kBadValue);
    return {MessageError::kOk, VariantReply{p[1] == 1, GetU16(p, 2), GetU16(p, 4), p[6]}};
}

void detail::AppendValuesBlock(const MeasuredValues& m, std::vector<std::uint8_t>& out) {
    if (m.values.size() > kLmsMaxValues || m.interlace_index < 0 || m.interlace_index > 3) {
        throw Error("LMS measured values: " + std::to_string(m.values.size()) +
                    " values, interlace index " + std::to_string(m.interlace_index) +
                    " (expected at most 401 values and an index 0..3)");
    }
    const auto count = static_cast<std::uint16_t>(
        m.values.size() | (static_cast<unsigned>(m.interlace_index) << kLmsInterlaceShift) |
        (m.millimetres ? kLmsCountUnitsMm : 0u));
    PutU16(out, count);
    for (const std::uint16_t value : m.values) PutU16(out, value);
    if (m.real_time_index) out.push_back(*m.real_time_index);
    out.push_back(m.status);
}

Decoded<MeasuredValues> detail::DecodeValuesBlock(Payload p, std::size_t at) {
    if (p.size() < at + 3) return Fail<MeasuredValues>(MessageError::kBadSize);
    const std::uint16_t count = GetU16(p, at);
    const std::size_t n = count & kLmsCountMask;
    const unsigned units = count >> 14;
    if (n > kLmsMaxValues || units > 1) return Fail<MeasuredValues>(MessageError::kBadValue);
    // The count is checked against the payload before any value is read.
    const std::size_t without_index = at + 2 + 2 * n + 1;
    if (p.size() != without_index && p.size() != without_index + 1) {
        return Fail<MeasuredValues>(MessageError::kBadSize);
    }
    Decoded<MeasuredValues> d;
    d.value.interlace_index = (count >> kLmsInterlaceShift) & 0x3;
    d.value.millimetres = units == 1;
    d.value.values.resize(n);
    for (std::size_t i = 0; i < n; ++i) d.value.values[i] = GetU16(p, at + 2 + 2 * i);
    if (p.size() == without_index + 1) d.value.real_time_index = p[without_index - 1];
    d.value.status = p.back();
    return d;
}

std::vector<std::uint8_t> Encode(const MeasuredValues& m) {
    std::vector<std::uint8_t> out;
    out.reserve(5 + 2 * m.values.size());
    out.push_back(kLmsMeasuredValues);
    detail::AppendValuesBlock(m, out);
    return out;
}

Decoded<MeasuredValues> DecodeMeasuredValues(Payload p) {
    if (p.empty() || p[0] != kLmsMeasuredValues) {
        return Fail<MeasuredValues>(MessageError::kWrongCommand);
    }
    return detail::DecodeValuesBlock(p, 1);
}

}  // namespace sistr::sensor
