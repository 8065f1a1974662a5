#pragma once
// An emulated LMS200: the protocol state machine (lms_device.hpp), the unit's timing, and a
// transport: a TCP server (the field set-up reached the unit through a serial-to-Ethernet
// converter) or a pseudo-terminal that an unmodified LMS2xx driver opens by path.
//
// Timing (docs/lms200.md): the mirror turns at 75 Hz; a 1 deg scan is one sweep, 0.5 deg two
// interlaced sweeps, 0.25 deg four. Scan k completes at t_k = sweeps_k / 75 s on the run clock
// (the recording treats a scan as taken at that instant); its real-time index is sweeps_k mod
// 256. A telegram of B bytes occupies the serial line B * 10 / baud s and arrives when its last
// byte does; when the line is busy the device keeps only the newest complete scan and skips
// older ones (counted). Over TCP the same serial limit applies: the converter sits on the
// unit's serial port.
//
// Clocks: kWall runs scans at wall time since Start (= run time 0) and paces bytes in wall time.
// kAccelerated waits for nothing: while the host has continuous output on, it asks the source
// for scan k at t_k as fast as the source answers and applies the baud limit in run time, so
// the same scans are skipped as on the wall clock.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {

enum class LmsClockMode { kWall, kAccelerated };

inline constexpr double kLmsMirrorHz = 75.0;  // reference, "Measured values"

// Mirror sweeps per complete scan: 1 at 1 deg, 2 at 0.5 deg, 4 at 0.25 deg (interlaced).
int SweepsPerScan(const LmsVariant& variant);
double ScanPeriodS(const LmsVariant& variant);

struct LmsEmulatorConfig {
    LmsDeviceConfig device;
    LmsClockMode clock = LmsClockMode::kWall;
};

struct LmsEmulatorCounters {
    std::uint64_t scans_measured = 0;  // scans the source answered
    std::uint64_t scans_sent = 0;      // 0xB0 telegrams streamed
    std::uint64_t scans_skipped = 0;   // complete scans not sent: the serial line was busy
    std::uint64_t bytes_dropped = 0;   // output with no client to take it
    std::uint64_t naks = 0;
};

class LmsEmulator {
  public:
    // `source` must outlive the emulator; Stop() waits for a Measure() in progress to return.
    LmsEmulator(ScanSource& source, LmsEmulatorConfig config = {});
    ~LmsEmulator();
    LmsEmulator(const LmsEmulator&) = delete;
    LmsEmulator& operator=(const LmsEmulator&) = delete;

    // Start one transport (once). StartTcp returns the bound port (0 picks a free one);
    // StartPty returns the slave path a driver opens (e.g. /dev/pts/3).
    int StartTcp(int port = 0, const std::string& host = "127.0.0.1");
    std::string StartPty();
    void Stop();

    bool SourceFinished() const { return finished_.load(); }  // Measure returned false
    LmsEmulatorCounters Counters() const;

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
    std::atomic<bool> finished_{false};
};

}  // namespace sistr::sensor
