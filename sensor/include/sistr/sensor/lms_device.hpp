#pragma once
// The emulated LMS200's protocol state machine, without transport or timing: host bytes in,
// sensor bytes out. Power-on: 9600 baud, values on request, the configured variant and units.
// Every complete request is answered with ACK and its reply; an unknown command, a request of
// the wrong size and a request with a bad CRC are answered with NAK (0x15), as the unit does.
// A baud change takes effect after its reply has been sent (LmsDeviceOutput::baud_after).
// The configuration can be written in installation mode only (entered with the password); it
// lives as long as the device object, so it survives a host's reconnect as the unit's EEPROM
// does. The measured-value modes (lms_output_mode.hpp) are switched to with 0x20; a request the
// unit refuses (a parameter out of range, a mode change or configuration it does not take) is
// answered with its refusal code and noted for the error request 0x32.
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sistr/sensor/lms_field_flags.hpp"
#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_output_mode.hpp"
#include "sistr/sensor/lms_stream.hpp"
#include "sistr/sensor/lms_variant.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {
namespace detail {
class LmsOutputComposer;
struct ComposeContext;
}  // namespace detail

// The 0x32 reply's (type, number) pairs the emulator notes. The reference gives the pairs'
// layout only; these numbers are the emulator's own, one per kind of refusal.
inline constexpr std::uint8_t kLmsErrorTypeTelegram = 0x01;
inline constexpr std::uint8_t kLmsErrorBadCrc = 0x01;           // a request failed its CRC
inline constexpr std::uint8_t kLmsErrorModeRejected = 0x02;     // 0x20 answered 01 or 02
inline constexpr std::uint8_t kLmsErrorConfigRejected = 0x03;   // 0x77 answered 00
inline constexpr std::uint8_t kLmsErrorRequestRejected = 0x04;  // 0x36/37/3F NAKed: bad range
inline constexpr std::size_t kLmsMaxErrorEntries = 16;          // older ones are dropped

struct LmsDeviceConfig {
    LmsVariant variant;        // angle, resolution and units at power-on
    int power_on_baud = 9600;  // reference: "Power-on baud rate 9600"
    std::string type = "LMS200;30106";
    std::uint8_t availability = 0;  // configuration block C at power-on
    LmsFields fields{};             // what sets the field bits (lms_field_flags.hpp)
};

struct LmsDeviceOutput {
    std::vector<std::uint8_t> bytes;
    int baud_after = 0;  // > 0: the line switches to this baud once `bytes` are sent
};

struct LmsDeviceCounters {
    std::uint64_t requests = 0;  // answered with ACK
    std::uint64_t naks = 0;
};

class LmsDevice {
  public:
    explicit LmsDevice(LmsDeviceConfig config = {});
    ~LmsDevice();
    LmsDevice(const LmsDevice&) = delete;
    LmsDevice& operator=(const LmsDevice&) = delete;

    LmsDeviceOutput Receive(std::span<const std::uint8_t> host_bytes);

    int Baud() const { return baud_; }
    // The line has switched to `baud` (called by the transport once a baud change's reply is out).
    void SetLineBaud(int baud) { baud_ = baud; }
    std::uint8_t Mode() const { return mode_; }
    // Continuous output in any measured-value mode (0x24, 0x26, 0x27, 0x28, 0x2A).
    bool Streaming() const;
    const LmsOutput& Output() const;
    // Mirror sweeps from one measured scan to the next the stream needs: 1 in partial-scan
    // mode (every sweep is sent), else the variant's sweeps per complete scan.
    int SweepsPerMeasurement() const;
    LmsVariant Variant() const;  // angle and resolution, units from the configuration
    const LmsConfig& Config() const { return config_; }
    bool SendsRealTimeIndex() const {
        return (config_.availability & kLmsAvailabilityRealTimeIndices) != 0;
    }
    const LmsDeviceCounters& Counters() const { return counters_; }
    const LmsStreamCounters& InputCounters() const { return input_.Counters(); }

    // The framed 0xB0 telegram for one complete scan (values in the variant's units, special
    // codes applied); the real-time index is appended when the configuration asks for it.
    // Throws sistr::Error when the scan does not have the variant's beam count.
    std::vector<std::uint8_t> ScanTelegram(const MeasuredScan& scan,
                                           std::uint8_t real_time_index) const;
    // The streamed telegram (framed) for the full scan measured at mirror sweep `sweep`
    // (counted from 1) in the current mode, or nullopt while a mean is still incomplete.
    std::optional<std::vector<std::uint8_t>> StreamTelegram(const MeasuredScan& scan,
                                                            std::int64_t sweep);
    // The scan a 0x30 request is answered with (none yet: every value 8191, not valid). The
    // newest 250 are kept for the on-request means (0x36, 0x3F: the newest n of them).
    void SetLatestScan(const MeasuredScan& scan, std::uint8_t real_time_index);

  private:
    void Answer(std::span<const std::uint8_t> request, LmsDeviceOutput& out);
    ModeReply ChangeMode(const ModeChange& change, LmsDeviceOutput& out);
    void Reply(std::span<const std::uint8_t> payload, LmsDeviceOutput& out);
    std::vector<std::uint8_t> OnRequestTelegram(const LmsOutput& output) const;
    void NoteError(std::uint8_t number);
    detail::ComposeContext Context(std::uint8_t real_time_index) const;
    bool AcceptsConfig(const LmsConfig& c) const;

    LmsDeviceConfig device_config_;
    LmsStreamDecoder input_{kLmsDeviceAddress};
    int baud_;
    std::uint8_t mode_ = kLmsModeOnRequest;
    std::uint16_t angle_deg_;
    std::uint16_t resolution_cdeg_;
    LmsConfig config_;
    std::deque<MeasuredScan> history_;  // newest last, at most kLmsMaxMeanSamples
    std::uint8_t latest_index_ = 0;
    LmsDeviceCounters counters_;
    std::unique_ptr<detail::LmsOutputComposer> composer_;
    std::vector<std::uint8_t> errors_;  // (type, number) pairs since the last 0x32
};

}  // namespace sistr::sensor
