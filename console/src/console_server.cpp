#include "sistr/console/console_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <algorithm>
#include <atomic>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "console_page.hpp"
#include "pose_history.hpp"
#include "report_files.hpp"
#include "sistr/console/console_token.hpp"
#include "sistr/core/error.hpp"
#include "uncompressed_content.hpp"

namespace sistr::console {
namespace {

constexpr const char* kTokenHeader = "X-Sistr-Token";
// A client that stops reading holds only its own server thread, and only this long.
constexpr int kWriteTimeoutS = 2;
constexpr int kKeepAliveS = 1;

void Reply(httplib::Response& res, int status, const nlohmann::json& body) {
    res.status = status;
    res.set_header("Cache-Control", "no-store");
    SetUncompressedContent(res, body.dump(), "application/json");
}

}  // namespace

struct ConsoleServer::Http {
    httplib::Server server;
    std::atomic<bool> listening_done{false};
};

ConsoleServer::ConsoleServer(ConsoleConfig config)
    : config_(std::move(config)),
      queue_(config_.queue_capacity),
      scans_(config_.scan_queue_capacity),
      http_(std::make_unique<Http>()),
      poses_(std::make_unique<PoseHistory>()) {
    if (config_.bind_address.empty())
        throw Error("console: the bind address is empty (give an IPv4 address, e.g. 127.0.0.1)");
    if (config_.port < 0 || config_.port > 65535) {
        throw Error("console: port " + std::to_string(config_.port) +
                    " is outside 0-65535 (0 picks a free port)");
    }
    if (config_.token.empty()) config_.token = RandomToken();
    describe_scan_ = config_.describe_scan;
    status_.run = config_.run_name;
    status_.state = "starting";
}

ConsoleServer::~ConsoleServer() { Stop(); }

std::string ConsoleServer::Url() const {
    return "http://" + config_.bind_address + ":" + std::to_string(port_) +
           "/?token=" + config_.token;
}

void ConsoleServer::Start() {
    RegisterRoutes();
    http_->server.set_write_timeout(kWriteTimeoutS, 0);
    // An idle kept-alive connection holds a server thread until this runs out, and so holds up
    // Stop (httplib's default is 5 s).
    http_->server.set_keep_alive_timeout(kKeepAliveS);
    // httplib's default also sets SO_REUSEPORT, which lets a second server (another run, another
    // program of the same user) bind the same port and take half the connections: the console
    // must own its port or say it cannot.
    http_->server.set_socket_options([](socket_t sock) {
        const int yes = 1;
        ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    });
    if (config_.port == 0) {
        port_ = http_->server.bind_to_any_port(config_.bind_address);
    } else {
        port_ = http_->server.bind_to_port(config_.bind_address, config_.port) ? config_.port : -1;
    }
    if (port_ <= 0) {
        throw Error("console: cannot listen on " + config_.bind_address + ":" +
                    std::to_string(config_.port) +
                    " (in use? give another port to --console, or 0 for a free one; an address "
                    "not of this machine? check --console-bind)");
    }
    listener_ = std::thread([this] {
        http_->server.listen_after_bind();
        http_->listening_done = true;
    });
    publisher_ = std::thread([this] { PublishLoop(); });
}

void ConsoleServer::Stop() {
    {
        const std::lock_guard lock(mutex_);
        if (stopping_) return;
        stopping_ = true;
    }
    updated_.notify_all();
    if (publisher_.joinable()) publisher_.join();
    if (listener_.joinable()) {
        // httplib's stop() is a no-op until its accept loop runs; the socket is already bound, so
        // that is a matter of the thread being scheduled.
        while (!http_->server.is_running() && !http_->listening_done) std::this_thread::yield();
        http_->server.stop();
        listener_.join();
    }
}

void ConsoleServer::SetState(const std::string& state) {
    {
        const std::lock_guard lock(mutex_);
        status_.state = state;
        ++status_.sequence;
    }
    updated_.notify_all();
}

void ConsoleServer::PostEvent(const std::string& text) {
    const std::lock_guard lock(mutex_);
    AddEvent({status_.frame ? status_.frame->sample.t : 0.0, text});
}

void ConsoleServer::AddEvent(ConsoleEvent event) {
    status_.last_event = event;
    status_.events.push_back(std::move(event));
    if (status_.events.size() > kEventsKept) status_.events.pop_front();
}

void ConsoleServer::SetObscurantPlan(std::vector<ObscurantPhase> phases) {
    std::sort(phases.begin(), phases.end(), [](const ObscurantPhase& a, const ObscurantPhase& b) {
        return a.from_t_s < b.from_t_s;
    });
    const std::lock_guard lock(mutex_);
    obscurant_plan_ = std::move(phases);
}

void ConsoleServer::BeginRun(const std::string& run_name, ScanDescriber describe) {
    {
        const std::lock_guard describe_lock(describe_mutex_);
        describe_scan_ = std::move(describe);
    }
    std::vector<ConsoleFrame> stale_frames;
    std::vector<ConsoleScan> stale_scans;
    queue_.DrainInto(stale_frames);
    scans_.DrainInto(stale_scans);
    {
        const std::lock_guard lock(mutex_);
        ++run_generation_;
        status_.run = run_name;
        status_.state = "starting";
        status_.frame.reset();
        status_.scan.reset();
        status_.link.reset();
        status_.obscurant.reset();
        status_.eta_s.reset();
        obscurant_plan_.clear();
        seen_frame_ = false;
        ++status_.sequence;
    }
    updated_.notify_all();
}

void ConsoleServer::SetCampaign(CampaignProgress campaign) {
    {
        const std::lock_guard lock(mutex_);
        status_.campaign = std::move(campaign);
        ++status_.sequence;
    }
    updated_.notify_all();
}

void ConsoleServer::SetCampaignRun(std::size_t index, const std::string& status, bool has_report) {
    {
        const std::lock_guard lock(mutex_);
        if (!status_.campaign || index >= status_.campaign->runs.size()) {
            throw Error("console: campaign run " + std::to_string(index) + " set to '" + status +
                        "', but the campaign lists " +
                        std::to_string(status_.campaign ? status_.campaign->runs.size() : 0) +
                        " runs");
        }
        CampaignRunStatus& run = status_.campaign->runs[index];
        run.status = status;
        run.has_report = has_report;
        ++status_.sequence;
    }
    updated_.notify_all();
}

void ConsoleServer::EndCampaign(bool has_page) {
    {
        const std::lock_guard lock(mutex_);
        if (!status_.campaign) throw Error("console: EndCampaign without a campaign set");
        status_.campaign->ended = true;
        status_.campaign->has_page = has_page;
        ++status_.sequence;
    }
    updated_.notify_all();
}

bool ConsoleServer::IsCampaignRun(const std::string& name) const {
    const std::lock_guard lock(mutex_);
    if (!status_.campaign) return false;
    const auto& runs = status_.campaign->runs;
    return std::any_of(runs.begin(), runs.end(),
                       [&name](const CampaignRunStatus& run) { return run.name == name; });
}

ConsoleStatus ConsoleServer::Status() const {
    const std::lock_guard lock(mutex_);
    ConsoleStatus copy = status_;
    copy.frames_dropped = queue_.Dropped();
    copy.scans_dropped = scans_.Dropped();
    return copy;
}

void ConsoleServer::Update(const std::vector<ConsoleFrame>& frames, const ConsoleScan* newest_scan,
                           std::optional<ScanView> view) {
    const auto now = std::chrono::steady_clock::now();
    if (!frames.empty()) {
        if (!seen_frame_) first_frame_wall_ = now;
        seen_frame_ = true;
        status_.frame = frames.back();
    }
    if (status_.frame) {
        const ConsoleFrame& f = *status_.frame;
        // The rate so far (run seconds per wall second) carried to the end.
        const double elapsed_s = std::chrono::duration<double>(now - first_frame_wall_).count();
        if (f.sample.t > 0.0 && f.total_s > 0.0)
            status_.eta_s = std::max(0.0, elapsed_s * (f.total_s - f.sample.t) / f.sample.t);
        // The phase in force at t: the last one that began by then.
        const ObscurantPhase* phase = nullptr;
        for (const ObscurantPhase& p : obscurant_plan_)
            if (p.from_t_s <= f.sample.t) phase = &p;
        if (phase && (!status_.obscurant || status_.obscurant->from_t_s != phase->from_t_s)) {
            status_.obscurant = *phase;
            AddEvent({f.sample.t, "obscurant: " + phase->text});
        }
    }
    if (newest_scan) status_.link = newest_scan->link;
    if (view) status_.scan = std::move(view);
}

void ConsoleServer::PublishLoop() {
    std::vector<ConsoleFrame> frames;
    std::vector<ConsoleScan> scans;
    std::unique_lock lock(mutex_);
    while (!stopping_) {
        const std::uint64_t generation = run_generation_;
        lock.unlock();
        frames.clear();
        scans.clear();
        queue_.DrainInto(frames);
        scans_.DrainInto(scans);
        if (generation != poses_generation_) {
            // A campaign's next run: its clock starts again at 0.
            *poses_ = PoseHistory{};
            poses_generation_ = generation;
        }
        for (const ConsoleFrame& frame : frames) poses_->Add(frame);
        // Described before the status lock is taken: log lines from the run wait for nothing.
        std::optional<ScanView> view;
        Pose encoder;
        if (!scans.empty() && poses_->EncoderAt(scans.back().t_s, encoder)) {
            const std::lock_guard describe_lock(describe_mutex_);
            if (describe_scan_) view = describe_scan_(scans.back(), encoder);
        }
        lock.lock();
        // Frames taken before BeginRun are the previous run's.
        if (generation == run_generation_)
            Update(frames, scans.empty() ? nullptr : &scans.back(), std::move(view));
        // Every tick is an update, frames or not: a stream that goes quiet means a dead server.
        ++status_.sequence;
        updated_.notify_all();
        updated_.wait_for(lock, config_.tick, [this] { return stopping_; });
    }
}

bool ConsoleServer::WaitForUpdate(std::uint64_t seen, ConsoleStatus& out) {
    std::unique_lock lock(mutex_);
    updated_.wait(lock, [&] { return stopping_ || status_.sequence > seen; });
    if (stopping_) return false;
    out = status_;
    out.frames_dropped = queue_.Dropped();
    out.scans_dropped = scans_.Dropped();
    return true;
}

void ConsoleServer::RegisterRoutes() {
    httplib::Server& server = http_->server;
    AddPageRoutes(server);
    server.Get("/status", [this](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-store");
        SetUncompressedContent(res, StatusJson(Status()), "application/json");
    });
    server.Get("/events", [this](const httplib::Request&, httplib::Response& res) {
        res.set_header("Cache-Control", "no-store");
        auto seen = std::make_shared<std::uint64_t>(0);
        res.set_chunked_content_provider(
            "text/event-stream", [this, seen](std::size_t, httplib::DataSink& sink) {
                ConsoleStatus status;
                if (!WaitForUpdate(*seen, status)) {
                    sink.done();
                    return true;
                }
                *seen = status.sequence;
                const std::string event = "data: " + StatusJson(status) + "\n\n";
                // A failed write (client gone, or not reading within the write timeout) ends
                // this stream only.
                return sink.write(event.data(), event.size());
            });
    });
    // `action` is copied: config_ is fixed once the routes are registered.
    const auto control = [this](const char* what, std::function<void()> action) {
        return [this, what, action](const httplib::Request& req, httplib::Response& res) {
            if (req.get_header_value(kTokenHeader) != config_.token) {
                Reply(res, 403,
                      {{"error", std::string(what) + " needs the run's token in the header " +
                                     kTokenHeader + " (it is in the console line sistr printed)"}});
                return;
            }
            if (!action) {
                Reply(res, 501,
                      {{"error", std::string(what) +
                                     " is not wired to the rig by this console: use the rig's "
                                     "own controls (its e-stop button, or Ctrl-C for a stop)"}});
                return;
            }
            action();
            Reply(res, 202, {{"accepted", what}});
        };
    };
    const auto only_post = [](const httplib::Request&, httplib::Response& res) {
        res.set_header("Allow", "POST");
        Reply(res, 405, {{"error", "controls are POST requests with the header X-Sistr-Token"}});
    };
    server.Post("/stop", control("stop", config_.on_stop));
    server.Post("/estop", control("estop", config_.on_estop));
    server.Get("/stop", only_post);
    server.Get("/estop", only_post);
    if (!config_.reports_root.empty()) RegisterReportRoutes();
}

void ConsoleServer::RegisterReportRoutes() {
    httplib::Server& server = http_->server;
    const auto serve = [](const std::filesystem::path& report_dir, const std::string& relative,
                          httplib::Response& res) {
        const auto file = FileUnder(report_dir, relative);
        std::ifstream in;
        if (file) in.open(*file, std::ios::binary);
        if (!file || !in) {
            // The server's own paths stay out of the answer: it may be read from another machine.
            Reply(res, 404,
                  {{"error", "no report file '" + relative +
                                 "' (only files inside the report directory are served)"}});
            return;
        }
        res.set_header("Cache-Control", "no-store");
        SetUncompressedContent(res, std::string(std::istreambuf_iterator<char>(in), {}),
                               ReportContentType(*file));
    };
    // httplib matches the decoded path, so "%2e%2e" arrives here as ".." and FileUnder refuses it.
    server.Get(R"(/runs/([^/]+)/report/(.+))",
               [this, serve](const httplib::Request& req, httplib::Response& res) {
                   const std::string run = req.matches[1].str();
                   if (!IsCampaignRun(run)) {
                       Reply(res, 404, {{"error", "'" + run + "' is not a run of this campaign"}});
                       return;
                   }
                   serve(config_.reports_root / run / "report", req.matches[2].str(), res);
               });
    server.Get(R"(/campaign/report/(.+))",
               [this, serve](const httplib::Request& req, httplib::Response& res) {
                   serve(config_.reports_root / "report", req.matches[1].str(), res);
               });
}

}  // namespace sistr::console
