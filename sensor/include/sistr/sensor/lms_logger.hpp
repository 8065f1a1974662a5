#pragma once
// Logs a real or emulated LMS200: connects by serial device path (termios) or TCP host:port,
// performs the initialisation handshake, decodes the continuous stream (resynchronising after
// garbage, counting CRC failures and dropped scans) and timestamps every scan on the run's clock.
//
// Handshake (the order sicktoolbox's Initialize uses, docs/lms200.md): values-on-request mode
// at 9600 baud (else at 19200, 38400, 500000: the unit keeps its rate until power-off), the
// session baud, the type string, the variant, the configuration (units and the real-time-index
// availability flag written in installation mode when they differ), continuous output in the
// measured-value mode asked for (all values, mean values, a sub-range, partial scans merged
// into full scans: lms_output_mode.hpp). Every delivered scan has the variant's full width.
//
// Timestamps without a side channel: with real-time indices on, the unit appends its sweep
// counter (mod 256) to every scan, so scan time = anchor + (index - index_anchor) / 75 Hz, and
// gaps in the counter are scans the logger did not get. The anchor is the caller's:
//   AtRunTime(T): sweep 0 was at run time T (an emulator started with the run); the wrap count
//     of the first index is taken from its arrival time on the caller's clock.
//   AtFirstArrival(): a real unit: the first scan was taken when its telegram's transmission
//     began, i.e. its arrival time minus its wire time at the session baud.
#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "sistr/sensor/lms_link.hpp"
#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_output_mode.hpp"
#include "sistr/sensor/lms_stream.hpp"
#include "sistr/sensor/lms_variant.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {
namespace detail {
class LmsScanAssembler;
}

struct LmsEndpoint {
    std::string device;  // a serial device path, or
    std::string host;    // a TCP host and port
    int port = 0;
    // "HOST:PORT" (throws sistr::Error when the port is not a number in 1..65535).
    static LmsEndpoint Tcp(const std::string& host_port);
    static LmsEndpoint Serial(const std::string& path) { return {path, "", 0}; }
    std::string Name() const;
};

struct LmsAnchor {
    enum class Kind { kRunTime, kFirstArrival };
    Kind kind = Kind::kFirstArrival;
    double sweep0_t_s = 0.0;  // kRunTime: run time of sweep 0
    static LmsAnchor AtRunTime(double t_s = 0.0) { return {Kind::kRunTime, t_s}; }
    static LmsAnchor AtFirstArrival() { return {Kind::kFirstArrival, 0.0}; }
};

struct LmsLoggerConfig {
    LmsEndpoint endpoint;
    int baud = 500000;              // session baud: 9600, 19200, 38400, 500000
    LmsVariant variant;             // angle, resolution and units to set
    bool real_time_indices = true;  // enable them in the configuration
    LmsOutput output;               // the measured-value mode to stream in
    // The measuring mode to set (configuration block D, lms_measuring_mode.hpp), nullopt: keep
    // the unit's. Ranges beyond 8.18 m in mm need a 16 m or 32 m mode.
    std::optional<std::uint8_t> measuring_mode;
    // Poll instead of streaming: the unit stays in "values on request" (0x25) and Run asks for
    // each scan (30 01, or 36 / 37 / 3F for a mean, a sub-range, a mean sub-range; partial
    // scans are streamed only and refused), the next request once the reply came (or after
    // reply_timeout_s). A reply with the previous one's real-time index is the same scan again
    // and is not delivered, nor is an all-"not valid" reply (the unit has no scan yet).
    bool on_request = false;
    LmsAnchor anchor;
    std::function<double()> clock;  // the run's clock, s (default: steady time since construction)
    bool unwrap_by_arrival = true;  // resolve index wraps from arrival times (wall-clock links)
    // Reply timeouts (reference: 1 s, 3 s for a mode change, 15 s for a configuration write).
    double reply_timeout_s = 1.0;
    double mode_timeout_s = 3.0;
    double config_timeout_s = 15.0;
};

struct LmsHandshake {
    std::string type;  // e.g. "LMS200;30106"
    int baud = 9600;
    LmsVariant variant;
    LmsConfig config;
    bool real_time_indices = false;
    bool configuration_written = false;
};

struct LmsScanInfo {
    double arrival_s = 0.0;                       // caller's clock, when decoded
    std::optional<std::uint8_t> real_time_index;  // as sent
    std::int64_t sweep = -1;                      // unwrapped sweep count (-1: no index)
    std::uint8_t status = 0;
    bool millimetres = true;
    std::uint8_t measuring_mode = kLmsMeasuring8m80m;  // how to read the values (RecordedRange)
    // The telegram as it came off the wire (STX to CRC): what the native store keeps as evidence.
    std::vector<std::uint8_t> telegram;
};

struct LmsLoggerCounters {
    LmsStreamCounters stream;         // telegrams, CRC failures, bad lengths, garbage bytes
    std::uint64_t scans = 0;          // delivered
    std::uint64_t dropped_scans = 0;  // gaps in the real-time index, partial merges missing a sweep
    std::uint64_t malformed_scans = 0;  // 0xB0 telegrams with a valid CRC that did not decode
    std::uint64_t other_telegrams = 0;  // valid telegrams that were not scans
};

enum class LmsRunEnd { kScanCount, kStopped, kSilent };

class LmsLogger {
  public:
    using ScanCallback = std::function<void(const MeasuredScan&, const LmsScanInfo&)>;

    explicit LmsLogger(LmsLoggerConfig config);
    ~LmsLogger();

    void Connect();                   // throws LmsError (kNoSuchDevice, kNotSerial, kConnect)
    const LmsHandshake& Handshake();  // throws LmsError (kTimeout, kNak, kRejected, ...)
    // Decodes scans until max_scans (0: no limit) were delivered, Stop() was called, or no
    // telegram came for idle_timeout_s. MeasuredScan::values: the measuring mode's range bits
    // (flags dropped, special codes kept; RecordedRange(v, info.measuring_mode) maps them for
    // the recording), beams outside a sub-range "not valid". These are the wire's values, not a
    // scan source's kScan* convention (scan_source.hpp).
    LmsRunEnd Run(const ScanCallback& on_scan, std::uint64_t max_scans = 0,
                  double idle_timeout_s = 2.0);
    void Stop() { stop_ = true; }  // from any thread
    LmsLoggerCounters Counters() const;

  private:
    std::vector<std::uint8_t> Transact(const std::vector<std::uint8_t>& request, double timeout_s);
    void Deliver(const MeasuredValues& values, std::span<const std::uint8_t> payload,
                 const ScanCallback& on_scan);
    bool IsScanTelegram(std::uint8_t code) const;
    std::vector<std::uint8_t> PollRequest() const;  // on_request: the request for one scan
    bool NothingMeasuredYet(const MeasuredValues& scan) const;
    double Now() const;

    LmsLoggerConfig config_;
    std::unique_ptr<ByteLink> link_;
    std::unique_ptr<detail::LmsScanAssembler> assembler_;
    LmsStreamDecoder decoder_;
    LmsHandshake handshake_;
    LmsLoggerCounters counters_;
    std::atomic<bool> stop_{false};
    std::optional<std::int64_t> last_sweep_;
    double last_arrival_s_ = 0.0;
    double first_anchor_t_s_ = 0.0;
    std::int64_t first_sweep_ = 0;
    std::optional<std::uint8_t> last_polled_index_;  // on_request: the last delivered scan's
};

}  // namespace sistr::sensor
