// sistr_bench_store: recording throughput into the native store (SQLite, WAL,
// synchronous=NORMAL) with the writer's 100 ms commit policy: LMS200 scans of 361 ranges plus
// the 732-byte raw telegram, per second, against the sensor's 75 Hz (goal >= 100x); and gantry
// samples per second. The store lives in the system's temporary directory and is removed.
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "sistr/rig/loop_benchmark.hpp"
#include "sistr/store/run_store.hpp"
#include "sistr/store/run_writer.hpp"

namespace {

constexpr double kLmsScanRateHz = 75.0;
constexpr int kBeams = 361;
constexpr std::size_t kTelegramBytes = 732;  // 180/0.5 deg measured values, mm, with framing
constexpr double kSeconds = 2.0;

const std::string kMetadata =
    R"({"format": "sistr-recording/1", "name": "bench", "sensor": {"model": "LMS200",)"
    R"( "fov_deg": 180.0, "res_deg": 0.5, "units": "mm", "max_range_m": 8.0,)"
    R"( "mount": {"xyz": [0, 0, 0], "rpy": [0, 1.5707963267948966, 0]}}})";

double Since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main() {
    namespace fs = std::filesystem;
    const fs::path file =
        fs::temp_directory_path() / ("sistr-bench-store-" + std::to_string(::getpid()) + ".sqlite");
    std::mt19937 rng(11);
    std::uniform_int_distribution<std::int32_t> range_mm(0, 8182);
    std::vector<std::vector<std::int32_t>> rows(64, std::vector<std::int32_t>(kBeams));
    for (auto& row : rows) {
        for (auto& r : row) r = range_mm(rng);
    }
    std::vector<std::uint8_t> telegram(kTelegramBytes);
    for (auto& b : telegram) b = static_cast<std::uint8_t>(rng());

    double scans_per_s = 0.0;
    double gantry_per_s = 0.0;
    {
        sistr::store::RunStore store(file);
        {
            sistr::store::RunWriter writer(store, {kMetadata, "", ""});
            const auto start = std::chrono::steady_clock::now();
            std::size_t n = 0;
            for (; n % 256 != 0 || Since(start) < kSeconds; ++n) {
                writer.AppendScan(static_cast<double>(n) / kLmsScanRateHz, rows[n % rows.size()],
                                  telegram);
            }
            writer.Close("completed");
            scans_per_s = static_cast<double>(writer.CommittedScans()) / Since(start);
        }
        {
            sistr::store::RunWriter writer(store, {kMetadata, "", ""});
            const auto start = std::chrono::steady_clock::now();
            sistr::GantrySample sample;
            for (std::size_t n = 0; n % 1024 != 0 || Since(start) < kSeconds; ++n) {
                sample.t = static_cast<double>(n) * 0.001;
                sample.encoder.values[0] = sample.t * 0.1;
                writer.AppendGantry(sample);
            }
            writer.Close("completed");
            gantry_per_s = static_cast<double>(writer.CommittedGantry()) / Since(start);
        }
    }
    // The same scan writer in a thread of its own while the gantry loop runs on the wall clock at
    // 1 kHz: does the loop keep its rate, and what does the store sustain meanwhile?
    const sistr::rig::LoopBenchmarkReport alone = sistr::rig::RunLoopBenchmark(2000, 3.0, 1000.0);
    std::atomic<bool> stop{false};
    std::atomic<std::size_t> concurrent_scans{0};
    double concurrent_s = 0.0;
    std::thread recorder([&] {
        sistr::store::RunStore store(file);
        sistr::store::RunWriter writer(store, {kMetadata, "", ""});
        const auto start = std::chrono::steady_clock::now();
        for (std::size_t n = 0; !stop.load(); ++n) {
            writer.AppendScan(static_cast<double>(n) / kLmsScanRateHz, rows[n % rows.size()],
                              telegram);
        }
        writer.Close("completed");
        concurrent_scans = writer.CommittedScans();
        concurrent_s = Since(start);
    });
    const sistr::rig::LoopBenchmarkReport loaded = sistr::rig::RunLoopBenchmark(2000, 3.0, 1000.0);
    stop = true;
    recorder.join();
    const double concurrent_per_s = static_cast<double>(concurrent_scans.load()) / concurrent_s;

    const auto bytes = fs::file_size(file);
    for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file.string() + suffix);
    std::printf(
        "store scans: %.0f scans/s (361 ranges + %zu-byte telegram, commits every 100 ms) "
        "= %.0fx the LMS200's %.0f Hz (goal >= 100x)\n",
        scans_per_s, kTelegramBytes, scans_per_s / kLmsScanRateHz, kLmsScanRateHz);
    std::printf("store gantry: %.0f samples/s = %.0fx a 1 kHz gantry loop (store file %.1f MB)\n",
                gantry_per_s, gantry_per_s / 1000.0, static_cast<double>(bytes) / 1e6);
    std::printf(
        "rig loop at 1 kHz (wall clock, 3 s): alone %.1f Hz, %zu missed deadlines, p99 jitter %.0f "
        "us; "
        "with the store recording meanwhile %.1f Hz, %zu missed, p99 jitter %.0f us (rate ratio "
        "%.3f)\n",
        alone.wall.achieved_hz, alone.wall.missed_deadlines, alone.wall.p99_jitter_us,
        loaded.wall.achieved_hz, loaded.wall.missed_deadlines, loaded.wall.p99_jitter_us,
        loaded.wall.achieved_hz / alone.wall.achieved_hz);
    std::printf(
        "store scans while the loop runs: %.0f scans/s = %.0fx the LMS200's %.0f Hz (goal >= "
        "100x)\n",
        concurrent_per_s, concurrent_per_s / kLmsScanRateHz, kLmsScanRateHz);
    const bool loop_kept = loaded.wall.achieved_hz >= 0.99 * alone.wall.achieved_hz;
    return scans_per_s >= 100.0 * kLmsScanRateHz && concurrent_per_s >= 100.0 * kLmsScanRateHz &&
                   loop_kept
               ? 0
               : 1;
}
