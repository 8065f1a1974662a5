// What the page draws besides the pose: the newest scan (described at the carriage pose nearest
// its time), the LMS link's counters, the obscurant in force with an event at each change, and
// the ETA; all through the queues that never make a producer wait.
// clang-format off
// First: httplib.h includes <resolv.h>, whose macro `_res` breaks Eigen's headers (pose.hpp).
#include "sistr/console/console_server.hpp"
// clang-format on

#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace sistr::console {
namespace {

using std::chrono::milliseconds;

ConsoleFrame LiveFrameAt(double t, double total_s) {
    ConsoleFrame frame;
    frame.sample.t = t;
    frame.total_s = total_s;
    frame.sample.encoder[Axis::kX] = t;  // the carriage's x tells the time it was there
    return frame;
}

// Polls /status (every 5 ms, at most 3 s) until `ready` holds of it.
template <typename Ready>
nlohmann::json StatusWhen(httplib::Client& client, Ready ready) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(3);
    nlohmann::json json;
    do {
        if (const auto res = client.Get("/status"); res && res->status == 200) {
            json = nlohmann::json::parse(res->body);
            if (ready(json)) return json;
        }
        std::this_thread::sleep_for(milliseconds(5));  // a tick is 50 ms
    } while (std::chrono::steady_clock::now() < deadline);
    return json;
}

TEST(ConsoleLiveStatus, TheNewestScanIsDescribedAtTheEncoderPoseNearestItsTimeWithTheLinkCounters) {
    std::mutex mutex;
    double described_at_x = -1.0;
    ConsoleConfig config;
    config.describe_scan = [&](const ConsoleScan& scan, const Pose& encoder) {
        const std::lock_guard lock(mutex);
        described_at_x = encoder[Axis::kX];
        ScanView view;
        view.t_s = scan.t_s;
        view.res_deg = 0.5;
        view.ranges_m = {scan.ranges[0] * 0.001, 0.0};
        view.across_m = {0.25, std::nan("")};
        view.height_m = {0.01, std::nan("")};
        view.classes = "fn";
        view.flat = true;
        return view;
    };
    ConsoleServer server(config);
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    // The loop is 1.2 s ahead of the logger, as on the accelerated clock.
    for (int k = 0; k <= 200; ++k) server.Publish(LiveFrameAt(0.01 * k, 10.0));
    ConsoleScan older, newest;
    older.t_s = 0.4;
    newest.t_s = 0.8;
    newest.beams = older.beams = 2;
    newest.ranges = {2100, 0};
    newest.link = {57, 3, 2, 11};
    server.Publish(older);
    server.Publish(newest);

    const auto status = StatusWhen(client, [](const auto& j) { return !j["scan"].is_null(); });
    ASSERT_FALSE(status["scan"].is_null()) << status.dump();
    {
        const std::lock_guard lock(mutex);
        EXPECT_NEAR(described_at_x, 0.8, 0.0051);  // the frames are kept 5 ms apart at most
    }
    const auto& scan = status["scan"];
    EXPECT_DOUBLE_EQ(scan["t"].get<double>(), 0.8);
    EXPECT_DOUBLE_EQ(scan["ranges_m"][0].get<double>(), 2.1);
    EXPECT_TRUE(scan["across_m"][1].is_null());  // no return: no place in the rig frame
    EXPECT_EQ(scan["classes"], "fn");
    EXPECT_EQ(scan["flat"], true);
    EXPECT_EQ(status["link"]["scans"], 57);
    EXPECT_EQ(status["link"]["crc_failures"], 3);
    EXPECT_EQ(status["link"]["dropped_scans"], 2);
    EXPECT_EQ(status["link"]["garbage_bytes"], 11);
    EXPECT_EQ(status["scans_dropped"], 0);
}

TEST(ConsoleLiveStatus, TheObscurantInForceIsShownAndEachChangePostedAsAnEvent) {
    ConsoleServer server(ConsoleConfig{});
    server.SetObscurantPlan({{12.0, "candle", "candle lit at 12.0 s"}, {0.0, "none", "clear air"}});
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    server.Publish(LiveFrameAt(5.0, 20.0));
    const auto clear = StatusWhen(client, [](const auto& j) { return !j["obscurant"].is_null(); });
    EXPECT_EQ(clear["obscurant"]["kind"], "none");
    server.Publish(LiveFrameAt(12.5, 20.0));
    const auto lit = StatusWhen(
        client, [](const auto& j) { return j["obscurant"].value("kind", "") == "candle"; });
    EXPECT_EQ(lit["obscurant"]["text"], "candle lit at 12.0 s");
    EXPECT_DOUBLE_EQ(lit["obscurant"]["since_t"].get<double>(), 12.0);
    ASSERT_EQ(lit["events"].size(), 2u) << lit.dump();
    EXPECT_EQ(lit["events"][0]["text"], "obscurant: clear air");
    EXPECT_EQ(lit["events"][1]["text"], "obscurant: candle lit at 12.0 s");
    EXPECT_DOUBLE_EQ(lit["events"][1]["t"].get<double>(), 12.5);
    EXPECT_EQ(lit["last_event"], lit["events"][1]);
}

TEST(ConsoleLiveStatus, TheEtaIsTheWallTimeSoFarCarriedToTheEndAndZeroThere) {
    ConsoleServer server(ConsoleConfig{});
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    EXPECT_TRUE(StatusWhen(client, [](const auto&) { return true; })["eta_s"].is_null());
    const auto start = std::chrono::steady_clock::now();
    server.Publish(LiveFrameAt(0.01, 2.0));
    StatusWhen(client, [](const auto& j) { return !j["t"].is_null(); });
    std::this_thread::sleep_for(milliseconds(300));  // the run's pace: 0.5 run s per wall s
    server.Publish(LiveFrameAt(0.16, 2.0));
    const auto half = StatusWhen(client, [](const auto& j) { return j["t"] == 0.16; });
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // elapsed x (2.0 - 0.16) / 0.16, with elapsed between 0.3 s and the time read back.
    EXPECT_GE(half["eta_s"].get<double>(), 0.25 * 1.84 / 0.16);
    EXPECT_LE(half["eta_s"].get<double>(), elapsed_s * 1.84 / 0.16);
    server.Publish(LiveFrameAt(2.0, 2.0));
    const auto done = StatusWhen(client, [](const auto& j) { return j["t"] == 2.0; });
    EXPECT_DOUBLE_EQ(done["eta_s"].get<double>(), 0.0);
}

}  // namespace
}  // namespace sistr::console
