#pragma once
// The LMS200 requests and replies the emulator and the logger exchange, as typed values with
// Encode (-> telegram payload) and Decode (payload -> value or a typed MessageError). Codes and
// layouts: SICK's LMS2xx telegram listing as the team's protocol notes quote it ("reference") and
// sicktoolbox's SickLMS2xx.cc, whose byte offsets are cited where the reference is silent. A
// payload is the telegram's LEN bytes: command code, data, and (replies) the trailing status byte.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor {

// Request codes (reference, "Requests and replies"); a reply's code is the request's + 0x80.
inline constexpr std::uint8_t kLmsModeChange = 0x20;
inline constexpr std::uint8_t kLmsScanRequest = 0x30;
inline constexpr std::uint8_t kLmsStatusRequest = 0x31;
inline constexpr std::uint8_t kLmsErrorRequest = 0x32;  // sicktoolbox _getSickErrors
inline constexpr std::uint8_t kLmsTypeRequest = 0x3A;
inline constexpr std::uint8_t kLmsVariantRequest = 0x3B;
inline constexpr std::uint8_t kLmsConfigRead = 0x74;
inline constexpr std::uint8_t kLmsConfigWrite = 0x77;
inline constexpr std::uint8_t kLmsMeasuredValues = 0xB0;  // reply to 0x30, and the stream
// The measured-value modes' telegrams (sicktoolbox GetSickMeanValues, GetSickScanSubrange,
// GetSickMeanValuesSubrange; layouts in lms_mode_messages.hpp).
inline constexpr std::uint8_t kLmsMeanValues = 0xB6;
inline constexpr std::uint8_t kLmsSubRangeValues = 0xB7;
inline constexpr std::uint8_t kLmsMeanSubRangeValues = 0xBF;
// The same three outputs on request, one telegram per request: the LMS2xx telegram listing's
// "request mean measured values", "request measured value sub-range" and "request mean
// measured value sub-range", whose codes gearbox's sickacfr driver (sickdefines.h) and other
// public LMS2xx drivers quote; the replies are the request's + 0x80, i.e. 0xB6, 0xB7, 0xBF.
// Their parameters (lms_output_mode.hpp) are assumed laid out as those of 0x20 26/27/28: no
// driver we could read builds these requests, and the team's reference lists only 0x30 01.
inline constexpr std::uint8_t kLmsMeanValuesRequest = 0x36;
inline constexpr std::uint8_t kLmsSubRangeRequest = 0x37;
inline constexpr std::uint8_t kLmsMeanSubRangeRequest = 0x3F;
inline constexpr std::uint8_t ReplyCode(std::uint8_t request) { return request + 0x80; }

// Mode bytes of 0x20 (reference; sicktoolbox sick_lms_2xx_operating_mode_t / _baud_t).
inline constexpr std::uint8_t kLmsModeInstallation = 0x00;  // + 8-byte password
inline constexpr std::uint8_t kLmsModeContinuous = 0x24;    // all values, continuously
inline constexpr std::uint8_t kLmsModeOnRequest = 0x25;     // values on request (0x30)
inline constexpr std::uint8_t kLmsModeMeanValues = 0x26;    // + sample count
inline constexpr std::uint8_t kLmsModeSubRange = 0x27;      // + start, stop (u16)
inline constexpr std::uint8_t kLmsModeMeanSubRange = 0x28;  // + sample count, start, stop
inline constexpr std::uint8_t kLmsModePartialScans = 0x2A;  // interlaced partial scans
inline constexpr std::uint8_t kLmsModeBaud38400 = 0x40;
inline constexpr std::uint8_t kLmsModeBaud19200 = 0x41;
inline constexpr std::uint8_t kLmsModeBaud9600 = 0x42;
inline constexpr std::uint8_t kLmsModeBaud500000 = 0x48;
inline constexpr char kLmsPassword[] = "SICK_LMS";  // DEFAULT_SICK_LMS_2XX_SICK_PASSWORD
inline constexpr std::size_t kLmsPasswordSize = 8;

// The baud a 0x20 mode byte selects, or 0 when it selects no baud rate; and back (throws
// sistr::Error for a rate the LMS200 does not offer).
int BaudOfMode(std::uint8_t mode);
std::uint8_t ModeOfBaud(int baud);

// Mode-change reply data (reference): 00 ok, 01 bad password, 02 fault.
inline constexpr std::uint8_t kLmsModeOk = 0x00;
inline constexpr std::uint8_t kLmsModeBadPassword = 0x01;
inline constexpr std::uint8_t kLmsModeFault = 0x02;
// The status byte closing every reply; 0x10 is what the reference's captured ACK + 0xA0 reply
// carries (device type bits 3-4, no error).
inline constexpr std::uint8_t kLmsStatusOk = 0x10;

// Measured values (reference, "Measured values").
inline constexpr std::uint16_t kLmsCountMask = 0x03FF;     // bits 0-9: number of values
inline constexpr int kLmsInterlaceShift = 11;              // bits 11-12: interlace index
inline constexpr std::uint16_t kLmsCountUnitsMm = 0x4000;  // bits 14-15 = 01: mm (00: cm)
inline constexpr std::uint16_t kLmsRangeMask = 0x1FFF;     // bits 0-12 of a value
inline constexpr std::uint16_t kLmsFlagFieldA = 0x2000;
inline constexpr std::uint16_t kLmsFlagFieldB = 0x4000;
inline constexpr std::uint16_t kLmsFlagDazzle = 0x8000;
// The 13-bit modes' special codes on the wire (a scan source speaks kScan*, scan_source.hpp;
// the device places them for its mode, lms_measuring_mode.hpp).
inline constexpr std::uint16_t kLmsAboveMaximum = 8183;
inline constexpr std::uint16_t kLmsChannelError = 8186;
inline constexpr std::uint16_t kLmsLowSignalToNoise = 8187;
inline constexpr std::uint16_t kLmsOverflow = 8189;
inline constexpr std::uint16_t kLmsDazzled = 8190;
inline constexpr std::uint16_t kLmsNotValid = 8191;
// Configuration availability flags (sicktoolbox SICK_FLAG_AVAILABILITY_*).
inline constexpr std::uint8_t kLmsAvailabilityHigh = 0x01;
inline constexpr std::uint8_t kLmsAvailabilityRealTimeIndices = 0x02;
inline constexpr std::uint8_t kLmsAvailabilityDazzleNoEffect = 0x04;
inline constexpr std::uint8_t kLmsUnitsCm = 0x00;  // configuration units byte
inline constexpr std::uint8_t kLmsUnitsMm = 0x01;
inline constexpr std::uint8_t kLmsMeasuring8m80m = 0x00;  // fields A, B and dazzle

// The recording's range of one value (recording format: 0 = no return): the 13 range bits,
// with every special code (>= 8183) mapped to 0 and the flag bits dropped.
std::uint16_t RecordedRange(std::uint16_t value);

enum class MessageError { kOk, kWrongCommand, kBadSize, kBadValue };
const char* MessageErrorName(MessageError error);

template <class T>
struct Decoded {
    MessageError error = MessageError::kOk;
    T value{};
    explicit operator bool() const { return error == MessageError::kOk; }
};

struct ModeChange {
    std::uint8_t mode = kLmsModeOnRequest;
    std::string password;                  // installation mode only, 8 characters
    std::vector<std::uint8_t> parameters;  // mean values, sub-range: as the mode defines them
};
struct ModeReply {
    std::uint8_t result = kLmsModeOk;
    std::uint8_t status = kLmsStatusOk;
};
struct ScanRequest {
    std::uint8_t kind = 0x01;
};  // 0x01: one complete scan (reference)
struct StatusRequest {};
struct ErrorRequest {};
struct TypeRequest {};
struct ConfigRead {};

// The 0xB1 reply: the fields sicktoolbox reads (_getSickStatus), at its payload offsets.
struct StatusReply {
    std::string version = "V02.10 ";                   // offsets 1-7
    std::uint8_t operating_mode = kLmsModeOnRequest;   // 8
    std::uint8_t device_error = 0;                     // 9 (0: ok)
    std::uint8_t variant_type = 1;                     // 18
    std::uint16_t motor_revolutions = 75 * 60;         // 67-68, per minute... as the unit reports
    std::uint8_t measuring_mode = kLmsMeasuring8m80m;  // 102
    std::uint16_t angle_deg = 180;                     // 107-108
    std::uint16_t resolution_cdeg = 50;                // 109-110
    std::uint8_t address = kLmsDeviceAddress;          // 120
    std::uint8_t units = kLmsUnitsMm;                  // 122
    std::uint8_t status = kLmsStatusOk;                // last byte
};
inline constexpr std::size_t kLmsStatusPayloadSize = 152;  // 0xB1 + 150 data + status

struct ErrorReply {
    std::vector<std::uint8_t> errors;  // pairs: type, number (empty: no errors)
    std::uint8_t status = kLmsStatusOk;
};
struct TypeReply {
    std::string type = "LMS200;30106";
    std::uint8_t status = kLmsStatusOk;
};
struct VariantRequest {
    std::uint16_t angle_deg = 180;
    std::uint16_t resolution_cdeg = 50;
};
struct VariantReply {
    bool accepted = true;
    std::uint16_t angle_deg = 180;
    std::uint16_t resolution_cdeg = 50;
    std::uint8_t status = kLmsStatusOk;
};

// The LMS2xx configuration block (34 bytes; blocks A..A4 of sicktoolbox _parseSickConfigProfile
// / _setSickConfig, in that order).
struct LmsConfig {
    std::uint16_t blanking = 0;                        // A
    std::uint8_t stop_threshold = 0;                   // B
    std::uint8_t peak_threshold = 0;                   // B
    std::uint8_t availability = 0;                     // C
    std::uint8_t measuring_mode = kLmsMeasuring8m80m;  // D
    std::uint8_t units = kLmsUnitsMm;                  // E
    std::uint8_t temporary_field = 0;                  // F
    std::uint8_t subtractive_fields = 0;               // G
    std::uint8_t multiple_evaluation = 0;              // H
    std::uint8_t restart = 0;                          // I
    std::uint8_t restart_time = 0;                     // J
    std::uint8_t multiple_evaluation_suppressed = 0;   // K
    std::array<std::uint8_t, 15> contours{};           // L..Z: contours A, B, C (5 bytes each)
    std::uint8_t pixel_oriented_evaluation = 0;        // A1
    std::uint8_t single_value_evaluation_mode = 0;     // A2
    std::uint16_t fields_b_c_restart_times = 0;        // A3
    std::uint16_t dazzling_multiple_evaluation = 0;    // A4
    friend bool operator==(const LmsConfig&, const LmsConfig&) = default;
};
inline constexpr std::size_t kLmsConfigSize = 34;

struct ConfigReply {
    LmsConfig config;
    std::uint8_t status = kLmsStatusOk;
};
struct ConfigWrite {
    LmsConfig config;
};
struct ConfigWriteReply {
    bool accepted = true;
    LmsConfig config;
    std::uint8_t status = kLmsStatusOk;
};

// 0xB0: count word, N values (flags included), [real-time index], status. Whether the index is
// present follows from LEN (4 + 2N or 5 + 2N), so decoding needs no configuration.
struct MeasuredValues {
    int interlace_index = 0;  // 0..3: offset 0, 0.25, 0.5, 0.75 deg
    bool millimetres = true;
    std::vector<std::uint16_t> values;
    std::optional<std::uint8_t> real_time_index;
    std::uint8_t status = kLmsStatusOk;
};
inline constexpr std::size_t kLmsMaxValues = 401;  // 100 deg at 0.25 deg (reference, variants)

std::vector<std::uint8_t> Encode(const ModeChange& m);
std::vector<std::uint8_t> Encode(const ModeReply& m);
std::vector<std::uint8_t> Encode(const ScanRequest& m);
std::vector<std::uint8_t> Encode(const StatusRequest& m);
std::vector<std::uint8_t> Encode(const StatusReply& m);
std::vector<std::uint8_t> Encode(const ErrorRequest& m);
std::vector<std::uint8_t> Encode(const ErrorReply& m);
std::vector<std::uint8_t> Encode(const TypeRequest& m);
std::vector<std::uint8_t> Encode(const TypeReply& m);
std::vector<std::uint8_t> Encode(const VariantRequest& m);
std::vector<std::uint8_t> Encode(const VariantReply& m);
std::vector<std::uint8_t> Encode(const ConfigRead& m);
std::vector<std::uint8_t> Encode(const ConfigReply& m);
std::vector<std::uint8_t> Encode(const ConfigWrite& m);
std::vector<std::uint8_t> Encode(const ConfigWriteReply& m);
std::vector<std::uint8_t> Encode(const MeasuredValues& m);

using Payload = std::span<const std::uint8_t>;
Decoded<ModeChange> DecodeModeChange(Payload p);
Decoded<ModeReply> DecodeModeReply(Payload p);
Decoded<ScanRequest> DecodeScanRequest(Payload p);
Decoded<StatusReply> DecodeStatusReply(Payload p);
Decoded<ErrorReply> DecodeErrorReply(Payload p);
Decoded<TypeReply> DecodeTypeReply(Payload p);
Decoded<VariantRequest> DecodeVariantRequest(Payload p);
Decoded<VariantReply> DecodeVariantReply(Payload p);
Decoded<ConfigReply> DecodeConfigReply(Payload p);
Decoded<ConfigWrite> DecodeConfigWrite(Payload p);
Decoded<ConfigWriteReply> DecodeConfigWriteReply(Payload p);
Decoded<MeasuredValues> DecodeMeasuredValues(Payload p);

}  // namespace sistr::sensor
