#pragma once
// The gantry controller: a libmodbus TCP client that plays a setpoint trajectory at a fixed
// rate, writing the six setpoints and reading the six encoders in one transaction per cycle
// (Modbus function 23, write-and-read multiple registers), and reports every cycle as a sample.
//
// Two clocks: kWall paces cycles by the wall clock (a real rig); kAccelerated runs each cycle as
// soon as the rig has answered the previous one. The run's clock advances by exactly one period
// per cycle in both, and the emulator's drives are stepped by the cycle counter the controller
// writes, so both clocks give the same recording against the emulator.
#include <atomic>
#include <cstddef>
#include <functional>
#include <string>
#include <string_view>

#include "sistr/core/trajectory.hpp"
#include "sistr/rig/gantry_sample.hpp"
#include "sistr/rig/register_map.hpp"

namespace sistr::rig {

struct RigEndpoint {
    std::string host = "127.0.0.1";
    int port = 502;
    int unit_id = 1;
    double response_timeout_s = 0.1;  // a cycle without an answer by then is a lost link
    RegisterLayout layout;            // the rig's register map: block addresses and position unit
};

enum class ClockMode { kWall, kAccelerated };

struct ControllerConfig {
    double rate_hz = 100.0;
    ClockMode clock = ClockMode::kAccelerated;
    // The drives in the emulator advance by the cycle counter (stepped); a real rig runs on its
    // own time and ignores it.
    bool stepped_drives = true;
    // Heartbeat timeout written to the rig's watchdog (s, in (0, 65.535], at least two
    // periods): the drives stop by themselves when this controller stops answering.
    double watchdog_s = 0.2;
};

enum class RunStatus {
    kCompleted,
    kConnectionFailed,  // never connected
    kConnectionLost,    // the link dropped mid-run
    kEmergencyStop,     // the rig reported its e-stop
    kDriveFault,        // the rig reported a fault (watchdog, following error, limit)
    kInterrupted,       // stop requested by the caller (e.g. SIGINT)
    kRecordingFailed,   // the sample sink threw (disk full, ...): the drives were stopped
};

struct RunOutcome {
    RunStatus status = RunStatus::kCompleted;
    std::string message;     // for the user: what happened, where, what to check
    std::size_t cycles = 0;  // samples delivered to the sink
};

class GantryController {
  public:
    // Throws sistr::Error for a rate outside (0, 10000] Hz, a watchdog shorter than two
    // periods or beyond 65.535 s, or an endpoint layout that fails RegisterLayout::Validate.
    GantryController(RigEndpoint endpoint, ControllerConfig config);

    // Reads the encoders once (connecting if needed). Throws sistr::Error when the rig cannot be
    // reached, naming host and port.
    Pose ReadEncoders();

    // Plays `setpoints` (world frame, times from 0) sampled at the loop rate, from t = 0 to its
    // last time; each cycle's sample goes to `on_sample` before the next cycle starts. Stops at
    // the first failure or when `stop_requested` becomes true, bringing the rig to a controlled
    // stop where the link still allows. When `estop_requested` becomes true the controller
    // asserts the drives' e-stop (command register kEmergencyStop = 1; it never releases it) and
    // the run ends kEmergencyStop, as when the rig's own e-stop is pressed.
    RunOutcome Run(const Trajectory& setpoints,
                   const std::function<void(const GantrySample&)>& on_sample,
                   const std::atomic<bool>* stop_requested = nullptr,
                   const std::atomic<bool>* estop_requested = nullptr);

  private:
    RigEndpoint endpoint_;
    ControllerConfig config_;
};

std::string_view RunStatusName(RunStatus status);

}  // namespace sistr::rig
