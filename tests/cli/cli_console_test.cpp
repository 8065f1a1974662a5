// `sistr run FILE --console`: a real run on the wall clock, watched and stopped over loopback HTTP
// as an operator's browser would.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// The run time the console reports, polled until it reaches `t_s` (at most 20 s).
double WaitForRunTime(httplib::Client& client, double t_s) {
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    double t = -1.0;
    while (t < t_s && std::chrono::steady_clock::now() < deadline) {
        if (const auto res = client.Get("/status"); res && res->status == 200) {
            const auto json = nlohmann::json::parse(res->body);
            if (!json["t"].is_null()) t = json["t"].get<double>();
        }
        std::this_thread::sleep_for(milliseconds(20));  // polling a live run, not synchronising
    }
    return t;
}

TEST(CliConsole, StopThroughTheConsoleEndsTheRunStoppedByTheOperatorWithItsSamplesKept) {
    const TempDir dir("console-stop");
    const auto out = dir / "rec";
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("flight_urban.yaml").string(), "--out",
                      out.string(), "--clock", "wall", "--console", "0"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);

    ASSERT_GE(WaitForRunTime(client, 0.5), 0.5);
    const auto status = nlohmann::json::parse(client.Get("/status")->body);
    EXPECT_EQ(status["run"], "flight-urban");
    EXPECT_EQ(status["state"], "running");

    // Without the token nothing stops.
    const auto refused = client.Post("/stop");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 403);
    const auto stop = client.Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);

    const auto exit_status = run.Wait(seconds(20));
    ASSERT_TRUE(exit_status.has_value());
    EXPECT_EQ(*exit_status, 4) << run.DrainStdout() << run.DrainStderr();  // as for Ctrl-C
    EXPECT_EQ(RunField(out, "status"), "interrupted");
    EXPECT_EQ(RunField(out, "stopped_by"), "operator");
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    // Every cycle up to the stop is kept: at least the 0.5 s seen at 100 Hz, far short of 64 s.
    EXPECT_GE(GantryRows(out), 50u);
    EXPECT_LT(GantryRows(out), 6000u);
    EXPECT_EQ(RunField(out, "cycles"), std::to_string(GantryRows(out)));
}

TEST(CliConsole, EventsFollowAnAcceleratedRunAtLeastTenTimesASecond) {
    const TempDir dir("console-events");
    const auto out = dir / "rec";
    // The 36.5 s sweep at 2000 Hz, 73,000 cycles, flies some 3 s on the accelerated clock: long
    // enough to watch for 1 s, then stop it mid-flight.
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("rig_sweep.yaml").string(), "--out",
                      out.string(), "--no-store", "--rate", "2000", "--console"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);
    client.set_read_timeout(5, 0);

    int moving_events = 0;
    double first_t = -1.0, last_t = -1.0;
    std::string buffer;
    auto start = std::chrono::steady_clock::now();
    client.Get("/events", [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
            const auto json = nlohmann::json::parse(buffer.substr(6, end - 6));  // "data: "
            buffer.erase(0, end + 2);
            if (json["t"].is_null()) {
                start = std::chrono::steady_clock::now();  // count from the first cycle
                continue;
            }
            ++moving_events;
            if (first_t < 0.0) first_t = json["t"].get<double>();
            last_t = json["t"].get<double>();
        }
        return std::chrono::steady_clock::now() - start < seconds(1);
    });
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto stop = client.Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);
    const auto exit_status = run.Wait(seconds(30));
    ASSERT_TRUE(exit_status.has_value());

    EXPECT_GE(moving_events / elapsed_s, 10.0) << moving_events << " in " << elapsed_s << " s";
    EXPECT_GT(last_t, first_t);  // the run's time advanced from event to event
    EXPECT_LT(last_t, 36.0);     // ... and was watched in flight, not after the motion
    EXPECT_EQ(*exit_status, 4) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out, "stopped_by"), "operator");
}

// Every status the events stream brings while `run` flies, until it ends or `enough` holds.
template <typename Enough>
std::vector<nlohmann::json> Watch(int port, Enough enough) {
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(10, 0);
    std::vector<nlohmann::json> seen;
    std::string buffer;
    client.Get("/events", [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
            seen.push_back(nlohmann::json::parse(buffer.substr(6, end - 6)));  // "data: "
            buffer.erase(0, end + 2);
        }
        return !enough(seen);
    });
    return seen;
}

TEST(CliConsole, TheLatestScanIsJudgedFlatBeneathOverThePavedAreaAndPlacedInTheRigFrame) {
    const TempDir dir("console-scan");
    const auto out = dir / "rec";
    // The field test at 2000 Hz: some 76,000 cycles, seconds of scans over clutter and pavement.
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("field_smoke.yaml").string(), "--out",
                      out.string(), "--no-store", "--rate", "2000", "--console", "0"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    int flat = 0, not_flat = 0;
    const auto seen = Watch(console->port, [&](const std::vector<nlohmann::json>& s) {
        const auto& last = s.back();
        if (!last["scan"].is_null()) (last["scan"]["flat"].get<bool>() ? flat : not_flat) += 1;
        return (flat >= 3 && not_flat >= 3) || last["state"] != "running";
    });
    // Stopped once seen (the run may have ended by itself already: then this finds no server).
    httplib::Client("127.0.0.1", console->port)
        .Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(run.Wait(seconds(60)).has_value());
    EXPECT_GE(flat, 3);
    EXPECT_GE(not_flat, 3);

    std::size_t checked = 0;
    for (const auto& status : seen) {
        if (status["scan"].is_null()) continue;
        const auto& scan = status["scan"];
        const std::string classes = scan["classes"];
        ASSERT_EQ(classes.size(), 361u);
        EXPECT_EQ(classes.find('f') != std::string::npos, scan["flat"].get<bool>());
        EXPECT_EQ(status["link"]["crc_failures"], 0);
        const double h = scan["sensor_height_m"].get<double>();
        EXPECT_NEAR(h, 2.5, 0.01);  // the field test's flight height
        for (std::size_t i = 0; i < classes.size(); ++i) {
            const double r = scan["ranges_m"][i].get<double>();
            EXPECT_EQ(classes[i] == 'n', r == 0.0) << i;
            if (r == 0.0) {
                EXPECT_TRUE(scan["across_m"][i].is_null()) << i;
                continue;
            }
            // A level downward-looking sensor: beam angle a from the scan's right, so height
            // h - r sin a and across -r cos a; the carriage tilts by milliradians (encoder noise
            // and drive error), millimetres at 8 m.
            const double a = (scan["start_deg"].get<double>() +
                              static_cast<double>(i) * scan["res_deg"].get<double>()) *
                             M_PI / 180.0;
            EXPECT_NEAR(scan["height_m"][i].get<double>(), h - r * std::sin(a), 0.03) << i;
            EXPECT_NEAR(scan["across_m"][i].get<double>(), -r * std::cos(a), 0.03) << i;
            if (classes[i] == 'f' || classes[i] == 'b') {
                EXPECT_LE(std::abs(scan["across_m"][i].get<double>()),
                          scan["half_width_m"].get<double>() + 1e-3);
            }
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000u);
}

TEST(CliConsole, EStopThroughTheConsoleAssertsTheDrivesEStopAndEndsTheRunStoppedByTheOperator) {
    const TempDir dir("console-estop");
    const auto out = dir / "rec";
    // 73,000 cycles on the accelerated clock: some seconds, long enough to press the E-stop.
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("rig_sweep.yaml").string(), "--out",
                      out.string(), "--no-store", "--rate", "2000", "--console", "0"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);
    ASSERT_GE(WaitForRunTime(client, 0.5), 0.5);
    const auto estop = client.Post("/estop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(estop);
    EXPECT_EQ(estop->status, 202);

    const auto exit_status = run.Wait(seconds(30));
    ASSERT_TRUE(exit_status.has_value());
    const std::string err = run.DrainStderr();
    EXPECT_EQ(*exit_status, 3) << run.DrainStdout() << err;  // as for the rig's own e-stop
    EXPECT_EQ(RunField(out, "status"), "emergency_stop");
    EXPECT_EQ(RunField(out, "stopped_by"), "operator");
    // The drives confirmed the e-stop the controller asserted (register 0x0005).
    EXPECT_NE(err.find("emergency stop asserted on request"), std::string::npos) << err;
    EXPECT_NE(err.find("reports it"), std::string::npos) << err;
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    EXPECT_GE(GantryRows(out), 1000u);  // the 0.5 s seen, at 2000 Hz
    EXPECT_LT(GantryRows(out), 73000u);
    EXPECT_EQ(RunField(out, "cycles"), std::to_string(GantryRows(out)));
}

TEST(CliConsole, EStopWhileARealRigApproachesTheStartPoseStopsTheApproachAsAnEStop) {
    const TempDir dir("console-estop-approach");
    // A "real" rig left 4.5 m from the sweep's start: the controller first moves it there, on
    // the wall clock, for some seconds.
    ChildProcess rig({SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--home", "5.0", "5.0", "1.0",
                      "0", "0", "0"});
    const auto banner = rig.ReadLine(seconds(10));
    ASSERT_TRUE(banner.has_value());
    const auto colon = banner->rfind(':', banner->find(" (Modbus"));
    const std::string port = banner->substr(colon + 1, banner->find(' ', colon) - colon - 1);
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("rig_sweep.yaml").string(), "--out",
                      (dir / "rec").string(), "--no-store", "--rig", "127.0.0.1:" + port,
                      "--console", "0"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);
    const auto estop = client.Post("/estop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(estop);
    EXPECT_EQ(estop->status, 202);

    const auto exit_status = run.Wait(seconds(30));
    ASSERT_TRUE(exit_status.has_value());
    const std::string err = run.DrainStderr();
    EXPECT_EQ(*exit_status, 3) << run.DrainStdout() << err;
    EXPECT_NE(err.find("moving to the start pose failed"), std::string::npos) << err;
    EXPECT_NE(err.find("emergency stop asserted on request"), std::string::npos) << err;
    EXPECT_NE(err.find("reports it"), std::string::npos) << err;        // the drives latched it
    EXPECT_FALSE(std::filesystem::exists(dir / "rec" / "gantry.csv"));  // nothing recorded
}

TEST(CliConsole, ConsoleBindListensOnTheAddressGivenAndNoOther) {
    const TempDir dir("console-bind");
    const auto out = dir / "rec";
    // 127.0.0.2 is loopback too, but another address: the listener must hold it alone.
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("flight_urban.yaml").string(), "--out",
                      out.string(), "--no-store", "--clock", "wall", "--console", "0",
                      "--console-bind", "127.0.0.2"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    EXPECT_EQ(console->host, "127.0.0.2");
    httplib::Client given("127.0.0.2", console->port);
    const auto status = given.Get("/status");
    ASSERT_TRUE(status);
    EXPECT_EQ(status->status, 200);
    httplib::Client other("127.0.0.1", console->port);
    other.set_connection_timeout(2, 0);
    EXPECT_FALSE(other.Get("/status")) << "the console answered on 127.0.0.1 too";

    const auto stop = given.Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);
    const auto exit_status = run.Wait(seconds(20));
    ASSERT_TRUE(exit_status.has_value());
    EXPECT_EQ(*exit_status, 4) << run.DrainStdout() << run.DrainStderr();
}

TEST(CliConsole, ConsoleBindWithoutConsoleOrWithAMalformedAddressIsAUsageError) {
    const TempDir dir("console-bind-usage");
    const auto example = ExamplePath("rig_sweep.yaml").string();
    const CommandResult alone =
        RunSistr({"run", example, "--out", (dir / "a").string(), "--console-bind", "127.0.0.1"});
    EXPECT_NE(alone.status, 0);
    EXPECT_NE(alone.err.find("--console"), std::string::npos) << alone.err;
    const CommandResult malformed = RunSistr({"run", example, "--out", (dir / "b").string(),
                                              "--console", "--console-bind", "localhost:80"});
    EXPECT_NE(malformed.status, 0);
    EXPECT_NE(malformed.err.find("--console-bind"), std::string::npos) << malformed.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "a" / "recording.json"));
    EXPECT_FALSE(std::filesystem::exists(dir / "b" / "recording.json"));
}

}  // namespace
}  // namespace sistr::testing
