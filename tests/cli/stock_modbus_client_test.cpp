// `sistr rig-emulator` served to stock Modbus clients that share no code with the project:
// mbpoll and pymodbus (Debian packages), each in a process of its own.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"

namespace sistr::testing {
namespace {

using std::chrono::seconds;

class StockModbusClient : public ::testing::Test {
  protected:
    void SetUp() override {
        emulator_ = std::make_unique<ChildProcess>(
            std::vector<std::string>{SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--seed", "5"});
        const auto banner = emulator_->ReadLine(seconds(10));
        ASSERT_TRUE(banner.has_value());
        std::smatch m;
        ASSERT_TRUE(std::regex_search(*banner, m, std::regex("127\\.0\\.0\\.1:(\\d+)"))) << *banner;
        port_ = m[1];
    }
    CommandResult Mbpoll(const std::vector<std::string>& args) {
        std::vector<std::string> argv{
            "/usr/bin/mbpoll", "-m", "tcp", "-p", port_, "-a", "1", "-0", "-1"};
        argv.insert(argv.end(), args.begin(), args.end());
        return RunCommand(argv, seconds(10));
    }
    std::unique_ptr<ChildProcess> emulator_;
    std::string port_;
};

TEST_F(StockModbusClient, MbpollCommandsAPoseAndReadsTheEncodersBack) {
    ASSERT_EQ(Mbpoll({"-r", "4", "-t", "4", "127.0.0.1", "0"}).status, 0);  // watchdog off
    ASSERT_EQ(Mbpoll({"-r", "0", "-t", "4", "127.0.0.1", "3"}).status, 0);  // enable + reset
    ASSERT_EQ(Mbpoll({"-r", "9", "-t", "4:int", "-B", "127.0.0.1", "3200000"}).status, 0);
    // 0.3 m from the 2.9 m home at 1 m/s^2 takes 1.1 s; poll (bounded) until it is there.
    long x_um = 0;
    const auto deadline = std::chrono::steady_clock::now() + seconds(10);
    while (std::chrono::steady_clock::now() < deadline) {
        const CommandResult read =
            Mbpoll({"-r", "261", "-c", "1", "-t", "4:int", "-B", "127.0.0.1"});
        ASSERT_EQ(read.status, 0) << read.out << read.err;
        std::smatch m;
        ASSERT_TRUE(std::regex_search(read.out, m, std::regex("\\[261\\]:\\s+(-?\\d+)")))
            << read.out;
        x_um = std::stol(m[1]);
        if (std::abs(x_um - 3200000) < 5000) break;
    }
    EXPECT_NEAR(static_cast<double>(x_um), 3.2e6, 5000.0);  // 5 encoder sd
    const CommandResult refused = Mbpoll({"-r", "256", "-t", "4", "127.0.0.1", "5"});
    EXPECT_NE(refused.status, 0);
    EXPECT_NE((refused.out + refused.err).find("Illegal data address"), std::string::npos)
        << refused.out << refused.err;
}

TEST_F(StockModbusClient, PymodbusReachesTheCommandedPoseAndIsRefusedAReadOnlyWrite) {
    const CommandResult py = RunCommand(
        {SISTR_PYTHON, std::string(SISTR_SOURCE_DIR) + "/tests/cli/pymodbus_client.py", port_},
        seconds(30));
    ASSERT_EQ(py.status, 0) << py.out << py.err;
    const auto result = nlohmann::json::parse(py.out);
    const std::vector<long> target{3000000, 2500000, 2200000, 0, 0, 100000};
    for (std::size_t i = 0; i < 6; ++i) {
        EXPECT_NEAR(result["encoders_um"][i].get<double>(), static_cast<double>(target[i]), 5000.0)
            << i;
    }
    EXPECT_EQ(result["fault"], 0);
    EXPECT_EQ(result["readonly_write_exception"], 2);  // illegal data address
}

}  // namespace
}  // namespace sistr::testing
