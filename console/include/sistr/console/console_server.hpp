#pragma once
// The operator's console: an HTTP server (on 127.0.0.1 unless told otherwise) that shows a run
// while it flies and relays the operator's Stop and E-stop (docs/console.md).
//
//   GET  /         the page (console.html with /console.js and /console.css)
//   GET  /status   the run as last seen (console_status.hpp), JSON
//   GET  /events   server-sent events, one status per publish tick (20 per second)
//   POST /stop     the controlled stop Ctrl-C gives; header X-Sistr-Token required (else 403)
//   POST /estop    the drives' e-stop; the same token rule; 501 while no handler is given
//   GET  on /stop or /estop: 405
//   GET  /runs/<name>/report/<file>, /campaign/report/<file>   a campaign's reports, read from
//        its --out directory (reports_root): only files inside that report directory, else 404
//
// The control loop and the sensor's logging thread only call Publish, which never waits
// (frame_queue.hpp). A publisher thread drains the queues every tick into the status that
// requests read (describing the newest scan there); each events client waits for the next tick on
// its own server thread, so a slow or vanished client loses ticks, and nothing else.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "sistr/console/console_frame.hpp"
#include "sistr/console/console_status.hpp"
#include "sistr/console/frame_queue.hpp"

namespace sistr::console {

class PoseHistory;  // src/pose_history.hpp

// Turns the newest scan into what the page draws, given the carriage's encoder pose nearest the
// scan's time; called on the publisher thread, at most once per tick.
using ScanDescriber = std::function<ScanView(const ConsoleScan& scan, const Pose& encoder)>;

struct ConsoleConfig {
    std::string bind_address = "127.0.0.1";  // an IPv4 address; loopback: the controls move a rig
    int port = 0;                            // in [0, 65535]; 0 = a free port
    std::string run_name;                    // shown as "run"
    std::string token;                       // "" = RandomToken()
    std::function<void()> on_stop;           // POST /stop; called on a server thread
    std::function<void()> on_estop;          // POST /estop; empty = answered 501
    ScanDescriber describe_scan;             // empty: scans give the link counters only
    std::filesystem::path reports_root;      // a campaign's --out directory; empty: no reports
    std::size_t queue_capacity = 1024;       // frames between two ticks; the oldest go first
    std::size_t scan_queue_capacity = 8;     // scans between two ticks (the newest is shown)
    std::chrono::milliseconds tick{50};      // publish period: 20 updates per second
};

class ConsoleServer {
  public:
    // Throws sistr::Error for a port outside [0, 65535] or an empty bind address.
    explicit ConsoleServer(ConsoleConfig config);
    ~ConsoleServer();  // Stop()
    ConsoleServer(const ConsoleServer&) = delete;
    ConsoleServer& operator=(const ConsoleServer&) = delete;

    // Binds and starts serving. Throws sistr::Error naming the address when it cannot listen
    // (the port in use: choose another, or 0 for a free one).
    void Start();
    // Ends every events stream and request, then the server. Idempotent.
    void Stop();

    int Port() const { return port_; }
    const std::string& Token() const { return config_.token; }
    // http://ADDRESS:PORT/?token=T, the line the operator opens.
    std::string Url() const;

    // Control loop side: never blocks (a frame may be lost, a cycle never).
    void Publish(const ConsoleFrame& frame) { queue_.Push(frame); }
    // Sensor side: never blocks either.
    void Publish(const ConsoleScan& scan) { scans_.Push(scan); }
    // Rare updates from the run's thread (start, end, log lines, the plan): they take the status
    // lock.
    void SetState(const std::string& state);
    void PostEvent(const std::string& text);
    // The obscurant's phases, by start time; each one reached is posted as an event.
    void SetObscurantPlan(std::vector<ObscurantPhase> phases);

    // A campaign: the next run begins. The live view (frame, scan, link, obscurant, ETA) starts
    // afresh under `run_name`, its scans described by `describe` (may be empty); frames of the
    // run before that the publisher still held are dropped, not shown as this run's.
    void BeginRun(const std::string& run_name, ScanDescriber describe);
    // The campaign's runs, all pending; then each run's status as it moves, by its index there.
    void SetCampaign(CampaignProgress campaign);
    void SetCampaignRun(std::size_t index, const std::string& status, bool has_report);
    // No run is left to start; `has_page`: its own page is written.
    void EndCampaign(bool has_page);

    // A copy of the status as requests see it now.
    ConsoleStatus Status() const;

  private:
    struct Http;  // the httplib server, kept out of this header
    void PublishLoop();
    // One tick's update of status_ from what the queues held (the status lock held); `view`:
    // the newest scan described.
    void Update(const std::vector<ConsoleFrame>& frames, const ConsoleScan* newest_scan,
                std::optional<ScanView> view);
    void AddEvent(ConsoleEvent event);
    void RegisterRoutes();
    void RegisterReportRoutes();
    // Is `name` a run of the campaign served (so a report directory may be read)?
    bool IsCampaignRun(const std::string& name) const;
    // Waits until a status newer than `seen` is published (or the server stops); false once
    // stopped.
    bool WaitForUpdate(std::uint64_t seen, ConsoleStatus& out);

    ConsoleConfig config_;
    FrameQueue queue_;
    ScanQueue scans_;
    std::unique_ptr<Http> http_;
    int port_ = 0;
    std::thread listener_;
    std::thread publisher_;

    mutable std::mutex mutex_;
    std::condition_variable updated_;
    ConsoleStatus status_;
    bool stopping_ = false;
    std::vector<ObscurantPhase> obscurant_plan_;
    std::chrono::steady_clock::time_point first_frame_wall_{};  // for the ETA
    bool seen_frame_ = false;
    std::uint64_t run_generation_ = 0;    // BeginRun's count: frames of older runs are dropped
    std::unique_ptr<PoseHistory> poses_;  // the publisher thread's own
    std::uint64_t poses_generation_ = 0;  // the run poses_ holds frames of (publisher's own)
    std::mutex describe_mutex_;           // BeginRun swaps the describer the publisher calls
    ScanDescriber describe_scan_;
};

}  // namespace sistr::console
