// The Modbus link drops mid-run while the drive emulator lives on: `sistr run` talks to a
// `sistr rig-emulator` process through a loopback proxy that resets both connections after half
// a second of motion. The controller notices at the first cycle without an answer, every
// answered cycle is recorded, the rig stops by its own watchdog, the recording says
// connection_lost and the exit status is 3. (The emulator process killed outright is
// CliRun.LinkLostMidRunKeepsEverySampleReceivedAndExitsNonZero.)
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "../rig/raw_client.hpp"
#include "cli_support.hpp"
#include "tcp_proxy.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using rig::testing::RawClient;
using std::chrono::milliseconds;
using std::chrono::seconds;
using Clock = std::chrono::steady_clock;
namespace regs = rig::regs;

std::string BannerPort(const std::string& banner) {
    const auto colon = banner.rfind(':', banner.find(" (Modbus"));
    return banner.substr(colon + 1, banner.find(' ', colon) - colon - 1);
}

// Modbus TCP answers of function 23 (one per controller cycle) among the first `size` bytes
// the rig sent.
std::size_t CycleAnswers(const std::vector<std::uint8_t>& bytes, std::size_t size) {
    std::size_t answers = 0;
    std::size_t at = 0;
    while (at + 8 <= size) {
        const std::size_t length = (static_cast<std::size_t>(bytes[at + 4]) << 8) | bytes[at + 5];
        if (at + 6 + length > size) break;
        if (bytes[at + 7] == 23) ++answers;
        at += 6 + length;
    }
    return answers;
}

TEST(LinkDrop, AResetMidRunIsNoticedAtOnceTheWatchdogStopsTheRigAndTheRunIsMarkedIncomplete) {
    const TempDir dir("link-drop");
    const auto file = dir.Write("long.yaml", kLongSweep);
    ChildProcess emulator({SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--home", "1.0", "1.0",
                           "2.0", "0", "0", "0"});
    const auto banner = emulator.ReadLine(seconds(10));
    ASSERT_TRUE(banner.has_value());
    const int rig_port = std::stoi(BannerPort(*banner));
    TcpProxy proxy(rig_port);

    const auto out = dir / "rec";
    ChildProcess run({SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--rig",
                      "127.0.0.1:" + std::to_string(proxy.Port()), "--no-store"});
    const auto deadline = Clock::now() + seconds(20);
    while (GantryRows(out) < 50 && Clock::now() < deadline)
        std::this_thread::sleep_for(milliseconds(10));
    ASSERT_GE(GantryRows(out), 50u);
    RawClient observer(
        rig_port);  // the operator's own connection to the rig, not through the proxy
    ASSERT_GT(std::abs(RawClient::Velocity(observer.ReadStatus(), Axis::kX)), 0.05);  // moving
    proxy.Reset();
    const auto reset = Clock::now();

    // The rig stops by itself: watchdog (0.2 s without a heartbeat), then a controlled stop.
    double tripped_s = -1.0, stopped_s = -1.0;
    while (Clock::now() - reset < seconds(2)) {
        const RawClient::Status status = observer.ReadStatus();
        const double since = std::chrono::duration<double>(Clock::now() - reset).count();
        if (tripped_s < 0.0 &&
            (RawClient::At(status, regs::kStatusWord) & regs::kStatusWatchdogTripped)) {
            tripped_s = since;
        }
        bool still = true;
        for (Axis axis : kAllAxes) still = still && RawClient::Velocity(status, axis) == 0.0;
        if (tripped_s >= 0.0 && still) {
            stopped_s = since;
            break;
        }
        std::this_thread::sleep_for(milliseconds(2));
    }
    ASSERT_GE(tripped_s, 0.0) << "the watchdog never tripped";
    EXPECT_LE(tripped_s, 0.2 + 0.05);
    ASSERT_GE(stopped_s, 0.0) << "the rig never stopped";
    EXPECT_LE(stopped_s, tripped_s + 0.4 / 1.0 + 0.05);  // from 0.3 m/s at 1 m/s^2 (x)

    const auto status = run.Wait(seconds(10));
    ASSERT_TRUE(status.has_value());
    const std::string err = run.DrainStderr();
    EXPECT_EQ(*status, 3) << run.DrainStdout() << err;
    EXPECT_EQ(RunField(out, "status"), "connection_lost");
    // Every cycle the rig answered is in the recording, and the loss was noticed at the very
    // next one (its number is the count of answered cycles).
    const std::size_t answered = CycleAnswers(proxy.ServerBytes(), proxy.BytesToClient());
    const std::size_t rows = GantryRows(out);
    EXPECT_EQ(rows, answered);
    EXPECT_EQ(RunField(out, "cycles"), std::to_string(rows));
    EXPECT_NE(RunField(out, "message").find("cycle " + std::to_string(rows) + " "),
              std::string::npos)
        << RunField(out, "message");
    EXPECT_EQ(RecordingError(out), "");
}

}  // namespace
}  // namespace sistr::testing
