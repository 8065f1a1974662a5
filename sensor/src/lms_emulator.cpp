#include "sistr/sensor/lms_emulator.hpp"

#include <poll.h>
#include <unistd.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "lms_fd_link.hpp"
#include "pty_master.hpp"
#include "sistr/core/error.hpp"
#include "tcp_listener.hpp"

namespace sistr::sensor {

int SweepsPerScan(const LmsVariant& variant) { return 100 / variant.resolution_cdeg; }
double ScanPeriodS(const LmsVariant& variant) { return SweepsPerScan(variant) / kLmsMirrorHz; }

struct LmsEmulator::Impl {
    Impl(ScanSource& s, LmsEmulatorConfig c, std::atomic<bool>& f)
        : source(s), config(c), finished(f), device(c.device) {}

    ScanSource& source;
    LmsEmulatorConfig config;
    std::atomic<bool>& finished;

    std::mutex mutex;  // device, counters, line_free_s
    std::condition_variable wake;
    LmsDevice device;
    LmsEmulatorCounters counters;
    double line_free_s = 0.0;  // run time at which the serial line is idle again
    std::atomic<bool> stop{false};
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();

    std::mutex write_mutex;  // output_fd and the bytes written to it
    int output_fd = -1;
    detail::PtyMaster pty;
    detail::TcpListener listener;
    std::thread io_thread;
    std::thread scan_thread;

    bool Wall() const { return config.clock == LmsClockMode::kWall; }
    double Now() const {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    // Wall clock only: waits until run time t_s (or Stop). `lock` holds `mutex`.
    void WaitUntil(std::unique_lock<std::mutex>& lock, double t_s) {
        if (!Wall()) return;
        const auto when = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(t_s));
        wake.wait_until(lock, when, [&] { return stop.load(); });
    }

    void Write(std::span<const std::uint8_t> bytes) {
        std::lock_guard<std::mutex> guard(write_mutex);
        if (output_fd < 0 || !detail::WriteAll(output_fd, bytes, 1.0)) {
            std::lock_guard<std::mutex> counters_guard(mutex);
            counters.bytes_dropped += bytes.size();
        }
    }

    // Occupies the line from start_s for the telegram's wire time and delivers it when its last
    // byte arrives. Called and returns with `lock` held.
    void Transmit(std::unique_lock<std::mutex>& lock, std::vector<std::uint8_t> bytes,
                  double start_s) {
        line_free_s = start_s + SerialSeconds(bytes.size(), device.Baud());
        const double deliver_s = line_free_s;
        WaitUntil(lock, deliver_s);
        lock.unlock();
        Write(bytes);
        lock.lock();
    }

    void HostBytes(std::span<const std::uint8_t> bytes) {
        std::unique_lock<std::mutex> lock(mutex);
        LmsDeviceOutput out = device.Receive(bytes);
        counters.naks = device.Counters().naks;
        if (!out.bytes.empty()) {
            // Replies share the line with the stream on the wall clock; in accelerated mode the
            // run clock does not advance during the handshake, so they take no line time.
            const double start_s = Wall() ? std::max(Now(), line_free_s) : line_free_s;
            if (Wall()) {
                Transmit(lock, std::move(out.bytes), start_s);
            } else {
                lock.unlock();
                Write(out.bytes);
                lock.lock();
            }
        }
        if (out.baud_after > 0) device.SetLineBaud(out.baud_after);
        wake.notify_all();  // continuous output may have been switched on
    }

    void ServeIo() {
        std::vector<std::uint8_t> buffer(4096);
        int client_fd = -1;
        while (!stop) {
            pollfd fds[2];
            nfds_t n = 0;
            const bool accepting = listener.fd >= 0 && client_fd < 0;
            if (accepting) fds[n++] = {listener.fd, POLLIN, 0};
            const int data_fd = pty.master_fd >= 0 ? pty.master_fd : client_fd;
            if (data_fd >= 0) fds[n++] = {data_fd, POLLIN, 0};
            if (::poll(fds, n, 50) <= 0) continue;
            if (accepting && (fds[0].revents & POLLIN) != 0) {
                client_fd = detail::AcceptClient(listener.fd);
                std::lock_guard<std::mutex> guard(write_mutex);
                output_fd = client_fd;
                continue;
            }
            const ssize_t got = ::read(data_fd, buffer.data(), buffer.size());
            if (got > 0) {
                HostBytes(std::span(buffer).first(static_cast<std::size_t>(got)));
            } else if (data_fd == client_fd && (got == 0 || (errno != EAGAIN && errno != EINTR))) {
                std::lock_guard<std::mutex> guard(write_mutex);
                ::close(client_fd);
                client_fd = output_fd = -1;
            }
        }
        if (client_fd >= 0) ::close(client_fd);
    }

    void ServeScans() {
        std::optional<std::vector<std::uint8_t>> pending;  // the newest telegram not yet sent
        std::int64_t sweeps = 0;
        MeasuredScan scan;
        std::unique_lock<std::mutex> lock(mutex);
        while (!stop) {
            if (!Wall()) wake.wait(lock, [&] { return stop.load() || device.Streaming(); });
            if (stop) break;
            const LmsVariant variant = device.Variant();
            // Partial scans need every sweep; the other modes are built from complete scans.
            sweeps += device.SweepsPerMeasurement();
            const double t_s = static_cast<double>(sweeps) / kLmsMirrorHz;
            WaitUntil(lock, t_s);
            if (stop) break;
            lock.unlock();
            const bool more = source.Measure(t_s, variant, scan);
            lock.lock();
            if (!more) {
                finished = true;
                break;
            }
            scan.t_s = t_s;
            const auto index = static_cast<std::uint8_t>(sweeps & 0xFF);
            ++counters.scans_measured;
            const bool usable = static_cast<int>(scan.values.size()) == variant.BeamCount() &&
                                device.Variant() == variant;
            if (usable) device.SetLatestScan(scan, index);
            if (!device.Streaming() || !usable) {
                pending.reset();
                continue;
            }
            if (pending && line_free_s <= t_s) {
                ++counters.scans_sent;
                Transmit(lock, std::move(*pending), line_free_s);
                pending.reset();
            }
            std::optional<std::vector<std::uint8_t>> telegram = device.StreamTelegram(scan, sweeps);
            if (!telegram) continue;  // a mean still collecting scans
            if (line_free_s <= t_s) {
                ++counters.scans_sent;
                Transmit(lock, std::move(*telegram), t_s);
            } else {
                if (pending) ++counters.scans_skipped;
                pending = std::move(telegram);
            }
        }
    }

    void Run() {
        start = std::chrono::steady_clock::now();
        io_thread = std::thread([this] { ServeIo(); });
        scan_thread = std::thread([this] { ServeScans(); });
    }
};

LmsEmulator::LmsEmulator(ScanSource& source, LmsEmulatorConfig config)
    : impl_(std::make_unique<Impl>(source, config, finished_)) {}

LmsEmulator::~LmsEmulator() { Stop(); }

int LmsEmulator::StartTcp(int port, const std::string& host) {
    if (impl_->io_thread.joinable()) throw Error("LMS emulator: already started");
    impl_->listener = detail::ListenTcp(host, port);
    impl_->Run();
    return impl_->listener.port;
}

std::string LmsEmulator::StartPty() {
    if (impl_->io_thread.joinable()) throw Error("LMS emulator: already started");
    impl_->pty = detail::OpenPtyMaster();
    impl_->output_fd = impl_->pty.master_fd;
    impl_->Run();
    return impl_->pty.slave_path;
}

void LmsEmulator::Stop() {
    {
        std::lock_guard<std::mutex> lock(impl_->mutex);
        impl_->stop = true;
    }
    impl_->wake.notify_all();
    if (impl_->scan_thread.joinable()) impl_->scan_thread.join();
    if (impl_->io_thread.joinable()) impl_->io_thread.join();
    if (impl_->listener.fd >= 0) ::close(impl_->listener.fd);
    impl_->listener.fd = -1;
    detail::ClosePty(impl_->pty);
}

LmsEmulatorCounters LmsEmulator::Counters() const {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    return impl_->counters;
}

}  // namespace sistr::sensor
