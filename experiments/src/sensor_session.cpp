#include "sensor_session.hpp"

#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <vector>

#include "obscurant_factory.hpp"
#include "simulated_scan_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/sensor/lms_emulator.hpp"
#include "sistr/sensor/lms_logger.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"
#include "sistr/sensor/lms_messages.hpp"

namespace sistr::experiments {
namespace {

using Clock = std::chrono::steady_clock;

// Rows reach the disk at least this often, so a run that dies keeps what it recorded.
constexpr std::uint64_t kFlushEveryScans = 10;
// After the gantry stops, scans still on the line get this long to arrive.
constexpr double kDrainTimeoutS = 2.0;

sensor::LmsVariant VariantOf(const recording::SensorInfo& sensor) {
    return sensor::LmsVariant::FromDegrees(sensor.fov_deg, sensor.res_deg,
                                           sensor.units == recording::RangeUnit::kMillimetre);
}

bool Emulated(const SensorLink& link) {
    return link.type == SensorLinkType::kEmulatedTcp || link.type == SensorLinkType::kEmulatedPty;
}

}  // namespace

struct SensorSession::Impl {
    Impl(const Experiment& e, const std::vector<ObscurantChange>& o, TruePoseHistory* p, double end,
         std::function<void(const std::string&)> l)
        : experiment(e), obscurants(o), poses(p), end_t_s(end), log(std::move(l)) {}

    const Experiment& experiment;
    std::vector<ObscurantChange> obscurants;
    TruePoseHistory* poses;
    double end_t_s;
    std::function<void(const std::string&)> log;
    Clock::time_point start = Clock::now();

    Eigen::Vector3d rotor_hub_w = Eigen::Vector3d::Zero();  // set per scan by the source's thread
    std::unique_ptr<SimulatedScanSource> source;
    std::unique_ptr<sensor::LmsEmulator> emulator;
    std::unique_ptr<sensor::LmsLogger> logger;
    std::unique_ptr<recording::ScansCsvWriter> writer;
    std::thread thread;
    std::atomic<std::uint64_t> received{0};
    std::atomic<bool> logger_ended{false};
    std::atomic<bool> logging_failed{false};
    bool LoggerEnded() const { return logger_ended.load(); }
    std::mutex problem_mutex;
    std::string problem;
    SensorSummary summary;

    void Say(const std::string& line) const {
        if (log) log(line);
    }

    void SetProblem(const std::string& text) {
        const std::lock_guard lock(problem_mutex);
        if (problem.empty()) problem = text;
    }

    sensor::LmsEndpoint StartUnit() {
        const SensorLink& link = experiment.sensor_link;
        if (!Emulated(link)) {
            summary.unit = link.type == SensorLinkType::kSerialDevice
                               ? link.device
                               : link.host + ":" + std::to_string(link.port);
            return link.type == SensorLinkType::kSerialDevice
                       ? sensor::LmsEndpoint::Serial(link.device)
                       : sensor::LmsEndpoint{"", link.host, link.port};
        }
        if (poses == nullptr) {
            throw Error(
                "the simulated LMS200 needs the built-in gantry emulator (the true carriage "
                "pose); with a real rig, give a real LMS200 as sensor.device or sensor.host/port");
        }
        auto obscurant = MakeObscurantTimeline(obscurants, experiment.sensor.max_range_m,
                                               [this](double) { return rotor_hub_w; });
        sensor::MeasurementModel model(experiment.scene, experiment.sensor, std::move(obscurant));
        source = std::make_unique<SimulatedScanSource>(
            *poses, std::move(model), experiment.seed ^ 0x5157, end_t_s, &rotor_hub_w);
        sensor::LmsEmulatorConfig config;
        config.device.variant = VariantOf(experiment.sensor);
        config.clock = experiment.rig.controller.clock == rig::ClockMode::kWall
                           ? sensor::LmsClockMode::kWall
                           : sensor::LmsClockMode::kAccelerated;
        emulator = std::make_unique<sensor::LmsEmulator>(*source, config);
        if (link.type == SensorLinkType::kEmulatedPty) {
            const std::string path = emulator->StartPty();
            summary.unit = "built-in LMS200 emulator on pty " + path;
            return sensor::LmsEndpoint::Serial(path);
        }
        const int port = emulator->StartTcp(0, "127.0.0.1");
        summary.unit = "built-in LMS200 emulator on tcp 127.0.0.1:" + std::to_string(port);
        return {"", "127.0.0.1", port};
    }

    SensorSession::ScanSink also;
    std::function<void(const LiveScan&)> observe;

    void Record(const sensor::MeasuredScan& scan, const sensor::LmsScanInfo& info,
                std::vector<std::int32_t>& row) {
        row.resize(scan.values.size());
        for (std::size_t b = 0; b < row.size(); ++b)
            row[b] = sensor::RecordedRange(scan.values[b], info.measuring_mode);
        writer->Append(scan.t_s, row);
        if (also) also(scan.t_s, row, info.telegram);
        const std::uint64_t n = ++received;
        if (observe) {
            // On the logging thread, which runs the logger: its counters are its own to read.
            const sensor::LmsLoggerCounters counters = logger->Counters();
            observe({scan.t_s, row, n, counters.stream.crc_failures, counters.dropped_scans,
                     counters.stream.garbage_bytes});
        }
        if (n % kFlushEveryScans == 0) writer->Flush();
    }

    void Log() {
        std::vector<std::int32_t> row;
        const std::uint64_t max_scans =
            experiment.scan_count ? static_cast<std::uint64_t>(*experiment.scan_count) : 0;
        try {
            logger->Run([&](const sensor::MeasuredScan& scan,
                            const sensor::LmsScanInfo& info) { Record(scan, info, row); },
                        max_scans, /*idle_timeout_s=*/1e9);
            writer->Flush();
        } catch (const std::exception& e) {
            SetProblem(std::string("LMS200 logging stopped: ") + e.what());
            logging_failed = true;
        }
        logger_ended = true;
    }
};

SensorSession::SensorSession(const Experiment& experiment,
                             const std::vector<ObscurantChange>& obscurants, TruePoseHistory* poses,
                             double end_t_s, std::function<void(const std::string&)> log)
    : impl_(std::make_unique<Impl>(experiment, obscurants, poses, end_t_s, std::move(log))) {}

SensorSession::~SensorSession() {
    if (impl_->thread.joinable()) {
        if (impl_->logger) impl_->logger->Stop();
        impl_->thread.join();
    }
    if (impl_->emulator) impl_->emulator->Stop();
}

void SensorSession::Connect() {
    Impl& s = *impl_;
    sensor::LmsLoggerConfig config;
    config.endpoint = s.StartUnit();
    config.baud = s.experiment.sensor_link.baud;
    config.variant = VariantOf(s.experiment.sensor);
    config.output = s.experiment.sensor_link.output;
    config.measuring_mode = s.experiment.sensor_link.measuring_mode;
    s.summary.output = config.output;
    if (Emulated(s.experiment.sensor_link)) {
        // The emulated unit counts sweeps from the run's t = 0; in-process no scan is lost, so
        // the 8-bit counter's wraps follow from the sequence alone.
        config.anchor = sensor::LmsAnchor::AtRunTime(0.0);
        config.unwrap_by_arrival = false;
    } else {
        config.anchor = sensor::LmsAnchor::AtFirstArrival();
        config.clock = [start = s.start] {
            return std::chrono::duration<double>(Clock::now() - start).count();
        };
    }
    s.logger = std::make_unique<sensor::LmsLogger>(config);
    s.logger->Connect();
    const sensor::LmsHandshake& handshake = s.logger->Handshake();
    s.summary.type = handshake.type;
    s.summary.measuring_mode = handshake.config.measuring_mode;
    s.Say("sensor: " + s.summary.unit + " (" + handshake.type + ", " +
          std::to_string(handshake.baud) + " baud" +
          (handshake.real_time_indices ? ", real-time indices" : "") + ", " +
          sensor::DescribeOutput(config.output) + ", measuring mode " +
          sensor::DescribeMeasuringMode(handshake.config.measuring_mode) + ")");
}

void SensorSession::StartLogging(const std::filesystem::path& scans_csv, ScanSink also,
                                 std::function<void(const LiveScan&)> observe) {
    Impl& s = *impl_;
    s.also = std::move(also);
    s.observe = std::move(observe);
    s.writer =
        std::make_unique<recording::ScansCsvWriter>(scans_csv, s.experiment.sensor.BeamCount());
    s.thread = std::thread([&s] { s.Log(); });
}

const std::string& SensorSession::Unit() const { return impl_->summary.unit; }

std::optional<std::string> SensorSession::LoggingFailure() const {
    if (!impl_->logging_failed.load()) return std::nullopt;
    const std::lock_guard lock(impl_->problem_mutex);
    return impl_->problem;
}

SensorSummary SensorSession::Finish() {
    Impl& s = *impl_;
    if (s.emulator) {
        // The emulated unit may still be simulating (smoke is costly): wait until it has measured
        // its last scan, then (bounded) until the logger has taken every scan it sent.
        const auto finished = [&] {
            return s.emulator->SourceFinished() ||
                   (s.experiment.scan_count &&
                    s.received.load() >= static_cast<std::uint64_t>(*s.experiment.scan_count));
        };
        while (!finished() && s.thread.joinable() && !s.LoggerEnded()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
        const auto deadline = Clock::now() + std::chrono::duration<double>(kDrainTimeoutS);
        // Partial scans: S telegrams make one recorded scan.
        const std::uint64_t per_scan =
            s.experiment.sensor_link.output.mode == sensor::LmsOutputMode::kPartialScans
                ? static_cast<std::uint64_t>(sensor::SweepsPerScan(VariantOf(s.experiment.sensor)))
                : 1;
        while (Clock::now() < deadline &&
               s.received.load() < s.emulator->Counters().scans_sent / per_scan &&
               !s.LoggerEnded()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
        }
    }
    if (!s.logger) return s.summary;
    s.logger->Stop();
    if (s.thread.joinable()) s.thread.join();
    if (s.emulator) s.emulator->Stop();
    const sensor::LmsLoggerCounters counters = s.logger->Counters();
    // After a failed write scans.csv keeps whole rows only: count what it kept.
    s.summary.scans_recorded = s.writer ? s.writer->Rows() : s.received.load();
    s.summary.crc_failures = counters.stream.crc_failures;
    s.summary.garbage_bytes = counters.stream.garbage_bytes;
    s.summary.dropped_scans = counters.dropped_scans;
    {
        const std::lock_guard lock(s.problem_mutex);
        s.summary.problem = s.problem;
    }
    if (s.source && !s.source->Problem().empty() && s.summary.problem.empty())
        s.summary.problem = s.source->Problem();
    if (s.experiment.scan_count &&
        s.summary.scans_recorded < static_cast<std::uint64_t>(*s.experiment.scan_count) &&
        s.summary.problem.empty()) {
        s.summary.problem = "recorded " + std::to_string(s.summary.scans_recorded) + " of the " +
                            std::to_string(*s.experiment.scan_count) +
                            " scans asked for (is the hold long enough?)";
    }
    return s.summary;
}

}  // namespace sistr::experiments
