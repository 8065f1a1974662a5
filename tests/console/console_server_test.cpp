#include "sistr/console/console_server.hpp"

#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "sistr/core/error.hpp"

namespace sistr::console {
namespace {

using std::chrono::milliseconds;
using std::chrono::steady_clock;

ConsoleFrame FrameAt(double t, double total_s) {
    ConsoleFrame frame;
    frame.sample.t = t;
    frame.total_s = total_s;
    frame.sample.commanded[Axis::kX] = 1.0 + t;
    frame.sample.encoder[Axis::kX] = 1.0 + t - 0.001;
    frame.sample.commanded[Axis::kYaw] = 0.25;
    return frame;
}

// The newest status whose sequence is past `after`, read over HTTP (polls at most 2 s).
nlohmann::json StatusAfter(httplib::Client& client, std::uint64_t after) {
    const auto deadline = steady_clock::now() + std::chrono::seconds(2);
    for (;;) {
        const auto res = client.Get("/status");
        EXPECT_TRUE(res);
        if (!res) return {};
        const auto json = nlohmann::json::parse(res->body);
        if (json["sequence"].get<std::uint64_t>() > after || steady_clock::now() > deadline)
            return json;
        std::this_thread::sleep_for(milliseconds(5));  // one publish tick is 50 ms
    }
}

TEST(ConsoleServer, StatusReportsTheRunStateTimeProgressPoseAndLastEvent) {
    ConsoleConfig config;
    config.run_name = "long-sweep";
    ConsoleServer server(config);
    server.Start();
    ASSERT_GT(server.Port(), 0);
    httplib::Client client("127.0.0.1", server.Port());

    const auto before = StatusAfter(client, 0);
    EXPECT_EQ(before["run"], "long-sweep");
    EXPECT_EQ(before["state"], "starting");
    EXPECT_TRUE(before["t"].is_null());
    EXPECT_TRUE(before["last_event"].is_null());

    server.SetState("running");
    server.Publish(FrameAt(2.5, 10.0));
    StatusAfter(client, server.Status().sequence);  // a tick has taken the frame
    server.PostEvent("clipped: z at 2.5 s");
    const auto after = nlohmann::json::parse(client.Get("/status")->body);
    EXPECT_EQ(after["state"], "running");
    EXPECT_DOUBLE_EQ(after["t"].get<double>(), 2.5);
    EXPECT_DOUBLE_EQ(after["progress"].get<double>(), 0.25);
    EXPECT_DOUBLE_EQ(after["pose"]["commanded"]["x"].get<double>(), 3.5);
    EXPECT_DOUBLE_EQ(after["pose"]["encoder"]["x"].get<double>(), 3.499);
    EXPECT_DOUBLE_EQ(after["pose"]["commanded"]["yaw"].get<double>(), 0.25);
    EXPECT_EQ(after["last_event"]["text"], "clipped: z at 2.5 s");
    EXPECT_DOUBLE_EQ(after["last_event"]["t"].get<double>(), 2.5);
    server.Stop();
}

TEST(ConsoleServer, UrlNamesLoopbackThePortReadBackAndARandomToken) {
    ConsoleServer a(ConsoleConfig{});
    ConsoleServer b(ConsoleConfig{});
    a.Start();
    b.Start();
    EXPECT_EQ(a.Url(), "http://127.0.0.1:" + std::to_string(a.Port()) + "/?token=" + a.Token());
    EXPECT_EQ(a.Token().size(), 32u);
    EXPECT_NE(a.Token(), b.Token());
    EXPECT_NE(a.Port(), b.Port());
}

TEST(ConsoleServer, ControlsRefuseAMissingOrWrongTokenWith403AndAGetWith405) {
    int stops = 0;
    ConsoleConfig config;
    config.on_stop = [&stops] { ++stops; };
    ConsoleServer server(config);
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());

    for (const char* path : {"/stop", "/estop"}) {
        const auto missing = client.Post(path);
        ASSERT_TRUE(missing);
        EXPECT_EQ(missing->status, 403) << path;
        const auto wrong = client.Post(path, {{"X-Sistr-Token", server.Token() + "0"}}, "", "");
        ASSERT_TRUE(wrong);
        EXPECT_EQ(wrong->status, 403) << path;
        const auto get = client.Get(path, {{"X-Sistr-Token", server.Token()}});
        ASSERT_TRUE(get);
        EXPECT_EQ(get->status, 405) << path;
        EXPECT_EQ(get->get_header_value("Allow"), "POST");
    }
    EXPECT_EQ(stops, 0);

    const auto stop = client.Post("/stop", {{"X-Sistr-Token", server.Token()}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);
    EXPECT_EQ(stops, 1);
    // No e-stop handler given: said so, nothing pretended.
    const auto estop = client.Post("/estop", {{"X-Sistr-Token", server.Token()}}, "", "");
    ASSERT_TRUE(estop);
    EXPECT_EQ(estop->status, 501);
}

TEST(ConsoleServer, AnEStopWithTheTokenReachesTheHandlerGivenOnceAndIsAccepted) {
    int estops = 0, stops = 0;
    ConsoleConfig config;
    config.on_stop = [&stops] { ++stops; };
    config.on_estop = [&estops] { ++estops; };
    ConsoleServer server(config);
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    EXPECT_EQ(client.Post("/estop")->status, 403);
    EXPECT_EQ(estops, 0);
    const auto estop = client.Post("/estop", {{"X-Sistr-Token", server.Token()}}, "", "");
    ASSERT_TRUE(estop);
    EXPECT_EQ(estop->status, 202);
    EXPECT_EQ(nlohmann::json::parse(estop->body)["accepted"], "estop");
    EXPECT_EQ(estops, 1);
    EXPECT_EQ(stops, 0);
}

TEST(ConsoleServer, EventsDeliverAtLeastTenUpdatesASecondWhileTheLoopRunsFlatOut) {
    ConsoleServer server(ConsoleConfig{});
    server.Start();
    std::atomic<bool> running{true};
    std::atomic<std::uint64_t> pushed{0};
    // An accelerated run: frames as fast as one core makes them, never waiting.
    std::thread loop([&] {
        for (double t = 0.0; running; t += 0.01) {
            server.Publish(FrameAt(t, 1e9));
            ++pushed;
        }
    });

    httplib::Client client("127.0.0.1", server.Port());
    client.set_read_timeout(5, 0);
    int events = 0;
    double first_t = -1.0, last_t = -1.0;
    std::string buffer;
    const auto start = steady_clock::now();
    client.Get("/events", [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
            const std::string event = buffer.substr(0, end);
            buffer.erase(0, end + 2);
            if (event.rfind("data: ", 0) != 0) continue;
            const auto json = nlohmann::json::parse(event.substr(6));
            if (json["t"].is_null()) continue;
            ++events;
            if (first_t < 0.0) first_t = json["t"].get<double>();
            last_t = json["t"].get<double>();
        }
        return steady_clock::now() - start < std::chrono::seconds(1);
    });
    const double elapsed_s = std::chrono::duration<double>(steady_clock::now() - start).count();
    running = false;
    loop.join();
    EXPECT_GE(events / elapsed_s, 10.0) << events << " events in " << elapsed_s << " s";
    EXPECT_GT(last_t, first_t);  // the stream moves with the run, not a repeated snapshot
    // The loop outran the console by far and lost frames, not time: the queue dropped them.
    EXPECT_GT(pushed.load(), 100u * static_cast<std::uint64_t>(events));
    EXPECT_GT(server.Status().frames_dropped, 0u);
}

// A raw client that sends its request for the stream and then never reads a byte.
class StalledClient {
  public:
    explicit StalledClient(int port) : fd_(::socket(AF_INET, SOCK_STREAM, 0)) {
        const int small = 1024;  // a small window, so the server's writes back up early
        ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &small, sizeof(small));
        sockaddr_in addr{};
        addr.sin_family = AF_INET;
        addr.sin_port = htons(static_cast<std::uint16_t>(port));
        addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) == 0;
        const std::string request = "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
        connected_ = connected_ && ::send(fd_, request.data(), request.size(), 0) ==
                                       static_cast<ssize_t>(request.size());
    }
    ~StalledClient() { ::close(fd_); }
    StalledClient(const StalledClient&) = delete;
    StalledClient& operator=(const StalledClient&) = delete;
    bool Connected() const { return connected_; }

  private:
    int fd_;
    bool connected_ = false;
};

// Events with a run time seen by a reading client in one second.
int MovingEventsInOneSecond(int port) {
    httplib::Client client("127.0.0.1", port);
    client.set_read_timeout(5, 0);
    int events = 0;
    std::string buffer;
    const auto start = steady_clock::now();
    client.Get("/events", [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
            if (!nlohmann::json::parse(buffer.substr(6, end - 6))["t"].is_null()) ++events;
            buffer.erase(0, end + 2);
        }
        return steady_clock::now() - start < std::chrono::seconds(1);
    });
    return events;
}

TEST(ConsoleServer, ClientsThatNeverReadCostOthersNoEventsAndDoNotHoldUpTheStop) {
    auto server = std::make_unique<ConsoleServer>(ConsoleConfig{});
    server->Start();
    std::atomic<bool> running{true};
    std::thread loop([&] {
        for (double t = 0.0; running; t += 0.01) server->Publish(FrameAt(t, 1e9));
    });
    std::vector<std::unique_ptr<StalledClient>> stalled;
    for (int i = 0; i < 3; ++i) {
        stalled.push_back(std::make_unique<StalledClient>(server->Port()));
        ASSERT_TRUE(stalled.back()->Connected());
    }
    EXPECT_GE(MovingEventsInOneSecond(server->Port()), 10);

    // Stop ends the stalled streams too: within the 2 s write timeout of one blocked write.
    const auto stop_start = steady_clock::now();
    server->Stop();
    EXPECT_LT(steady_clock::now() - stop_start, std::chrono::seconds(3));
    running = false;
    loop.join();
}

TEST(ConsoleServer, RefusesAPortInUseNamingTheAddress) {
    ConsoleServer first(ConsoleConfig{});
    first.Start();
    ConsoleConfig config;
    config.port = first.Port();
    ConsoleServer second(config);
    try {
        second.Start();
        FAIL() << "a second server bound a port in use";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(first.Port())),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sistr::console
