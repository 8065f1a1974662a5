// Status, error and configuration telegrams (lms_messages.hpp): the larger fixed layouts, with
// the byte offsets sicktoolbox's SickLMS2xx.cc reads them at.
#include <algorithm>

#include "lms_bytes.hpp"
#include "sistr/sensor/lms_messages.hpp"

namespace sistr::sensor {
namespace {

using detail::Fail;
using detail::GetU16;
using detail::PutU16;
using detail::PutU16At;

// Offsets into the 0xB1 payload (command byte at 0), from sicktoolbox _getSickStatus.
constexpr std::size_t kStatusVersionAt = 1;
constexpr std::size_t kStatusVersionSize = 7;
constexpr std::size_t kStatusModeAt = 8;
constexpr std::size_t kStatusErrorAt = 9;
constexpr std::size_t kStatusVariantTypeAt = 18;
constexpr std::size_t kStatusMotorRevsAt = 67;
constexpr std::size_t kStatusMeasuringModeAt = 102;
constexpr std::size_t kStatusAngleAt = 107;
constexpr std::size_t kStatusResolutionAt = 109;
constexpr std::size_t kStatusAddressAt = 120;
constexpr std::size_t kStatusUnitsAt = 122;

void AppendConfig(const LmsConfig& c, std::vector<std::uint8_t>& out) {
    PutU16(out, c.blanking);
    out.push_back(c.stop_threshold);
    out.push_back(c.peak_threshold);
    out.push_back(c.availability);
    out.push_back(c.measuring_mode);
    out.push_back(c.units);
    out.push_back(c.temporary_field);
    out.push_back(c.subtractive_fields);
    out.push_back(c.multiple_evaluation);
    out.push_back(c.restart);
    out.push_back(c.restart_time);
    out.push_back(c.multiple_evaluation_suppressed);
    out.insert(out.end(), c.contours.begin(), c.contours.end());
    out.push_back(c.pixel_oriented_evaluation);
    out.push_back(c.single_value_evaluation_mode);
    PutU16(out, c.fields_b_c_restart_times);
    PutU16(out, c.dazzling_multiple_evaluation);
}

// `b` holds exactly kLmsConfigSize bytes (checked by the callers).
LmsConfig ParseConfig(std::span<const std::uint8_t> b) {
    LmsConfig c;
    c.blanking = GetU16(b, 0);
    c.stop_threshold = b[2];
    c.peak_threshold = b[3];
    c.availability = b[4];
    c.measuring_mode = b[5];
    c.units = b[6];
    c.temporary_field = b[7];
    c.subtractive_fields = b[8];
    c.multiple_evaluation = b[9];
    c.restart = b[10];
    c.restart_time = b[11];
    c.multiple_evaluation_suppressed = b[12];
    std::copy_n(b.begin() + 13, c.contours.size(), c.contours.begin());
    c.pixel_oriented_evaluation = b[28];
    c.single_value_evaluation_mode = b[29];
    c.fields_b_c_restart_times = GetU16(b, 30);
    c.dazzling_multiple_evaluation = GetU16(b, 32);
    return c;
}

}  // namespace

std::vector<std::uint8_t> Encode(const StatusRequest&) { return {kLmsStatusRequest}; }
std::vector<std::uint8_t> Encode(const ErrorRequest&) { return {kLmsErrorRequest}; }
std::vector<std::uint8_t> Encode(const ConfigRead&) { return {kLmsConfigRead}; }

std::vector<std::uint8_t> Encode(const StatusReply& m) {
    std::vector<std::uint8_t> out(kLmsStatusPayloadSize, 0);
    out[0] = ReplyCode(kLmsStatusRequest);
    std::copy_n(m.version.begin(), std::min(m.version.size(), kStatusVersionSize),
                out.begin() + kStatusVersionAt);
    out[kStatusModeAt] = m.operating_mode;
    out[kStatusErrorAt] = m.device_error;
    out[kStatusVariantTypeAt] = m.variant_type;
    PutU16At(out, kStatusMotorRevsAt, m.motor_revolutions);
    out[kStatusMeasuringModeAt] = m.measuring_mode;
    PutU16At(out, kStatusAngleAt, m.angle_deg);
    PutU16At(out, kStatusResolutionAt, m.resolution_cdeg);
    out[kStatusAddressAt] = m.address;
    out[kStatusUnitsAt] = m.units;
    out.back() = m.status;
    return out;
}

Decoded<StatusReply> DecodeStatusReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsStatusRequest)) {
        return Fail<StatusReply>(MessageError::kWrongCommand);
    }
    if (p.size() != kLmsStatusPayloadSize) return Fail<StatusReply>(MessageError::kBadSize);
    Decoded<StatusReply> d;
    auto& s = d.value;
    s.version.assign(p.begin() + kStatusVersionAt,
                     p.begin() + kStatusVersionAt + kStatusVersionSize);
    s.operating_mode = p[kStatusModeAt];
    s.device_error = p[kStatusErrorAt];
    s.variant_type = p[kStatusVariantTypeAt];
    s.motor_revolutions = GetU16(p, kStatusMotorRevsAt);
    s.measuring_mode = p[kStatusMeasuringModeAt];
    s.angle_deg = GetU16(p, kStatusAngleAt);
    s.resolution_cdeg = GetU16(p, kStatusResolutionAt);
    s.address = p[kStatusAddressAt];
    s.units = p[kStatusUnitsAt];
    s.status = p.back();
    return d;
}

std::vector<std::uint8_t> Encode(const ErrorReply& m) {
    std::vector<std::uint8_t> out;
    out.reserve(m.errors.size() + 2);
    out.push_back(ReplyCode(kLmsErrorRequest));
    out.insert(out.end(), m.errors.begin(), m.errors.end());
    out.push_back(m.status);
    return out;
}

Decoded<ErrorReply> DecodeErrorReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsErrorRequest)) {
        return Fail<ErrorReply>(MessageError::kWrongCommand);
    }
    if (p.size() < 2 || p.size() % 2 != 0) return Fail<ErrorReply>(MessageError::kBadSize);
    Decoded<ErrorReply> d;
    d.value.errors.assign(p.begin() + 1, p.end() - 1);
    d.value.status = p.back();
    return d;
}

std::vector<std::uint8_t> Encode(const ConfigReply& m) {
    std::vector<std::uint8_t> out{ReplyCode(kLmsConfigRead)};
    AppendConfig(m.config, out);
    out.push_back(m.status);
    return out;
}

Decoded<ConfigReply> DecodeConfigReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsConfigRead)) {
        return Fail<ConfigReply>(MessageError::kWrongCommand);
    }
    if (p.size() != 1 + kLmsConfigSize + 1) return Fail<ConfigReply>(MessageError::kBadSize);
    return {MessageError::kOk, ConfigReply{ParseConfig(p.subspan(1, kLmsConfigSize)), p.back()}};
}

std::vector<std::uint8_t> Encode(const ConfigWrite& m) {
    std::vector<std::uint8_t> out{kLmsConfigWrite};
    AppendConfig(m.config, out);
    return out;
}

Decoded<ConfigWrite> DecodeConfigWrite(Payload p) {
    if (p.empty() || p[0] != kLmsConfigWrite) return Fail<ConfigWrite>(MessageError::kWrongCommand);
    if (p.size() != 1 + kLmsConfigSize) return Fail<ConfigWrite>(MessageError::kBadSize);
    return {MessageError::kOk, ConfigWrite{ParseConfig(p.subspan(1, kLmsConfigSize))}};
}

std::vector<std::uint8_t> Encode(const ConfigWriteReply& m) {
    std::vector<std::uint8_t> out{ReplyCode(kLmsConfigWrite),
                                  static_cast<std::uint8_t>(m.accepted ? 1 : 0)};
    AppendConfig(m.config, out);
    out.push_back(m.status);
    return out;
}

Decoded<ConfigWriteReply> DecodeConfigWriteReply(Payload p) {
    if (p.empty() || p[0] != ReplyCode(kLmsConfigWrite)) {
        return Fail<ConfigWriteReply>(MessageError::kWrongCommand);
    }
    if (p.size() != 2 + kLmsConfigSize + 1) return Fail<ConfigWriteReply>(MessageError::kBadSize);
    if (p[1] > 1) return Fail<ConfigWriteReply>(MessageError::kBadValue);
    return {MessageError::kOk,
            ConfigWriteReply{p[1] == 1, ParseConfig(p.subspan(2, kLmsConfigSize)), p.back()}};
}

}  // namespace sistr::sensor
