// The emulators listen on 127.0.0.1 unless told otherwise: the listening socket's local address
// is read back from the kernel (/proc/net/tcp) for `sistr rig-emulator` (default and --host) and
// `sistr lms-emulator --tcp` (which has no other address to be told).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "cli_support.hpp"

namespace sistr::testing {
namespace {

using std::chrono::seconds;

// The local address (8 hex digits, as the kernel prints it: 0100007F is 127.0.0.1) of the
// listening IPv4 socket on `port`, if there is one.
std::optional<std::string> ListeningAddress(int port) {
    std::ifstream in("/proc/net/tcp");
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::string slot, local, remote, state;
        fields >> slot >> local >> remote >> state;
        const auto colon = local.find(':');
        if (state == "0A" && std::stoi(local.substr(colon + 1), nullptr, 16) == port) {
            return local.substr(0, colon);
        }
    }
    return std::nullopt;
}

int PortAfterLastColon(const std::string& banner) {
    const auto colon = banner.rfind(':');
    return std::stoi(banner.substr(colon + 1));
}

TEST(EmulatorBind, TheRigEmulatorListensOnLoopbackUnlessGivenAHost) {
    {
        ChildProcess emulator({SISTR_CLI_PATH, "rig-emulator", "--port", "0"});
        const auto banner = emulator.ReadLine(seconds(10));
        ASSERT_TRUE(banner.has_value());
        const auto colon = banner->rfind(':', banner->find(" (Modbus"));
        const int port = std::stoi(banner->substr(colon + 1));
        EXPECT_EQ(ListeningAddress(port), "0100007F") << *banner;
    }
    {
        ChildProcess emulator({SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--host", "0.0.0.0"});
        const auto banner = emulator.ReadLine(seconds(10));
        ASSERT_TRUE(banner.has_value());
        const auto colon = banner->rfind(':', banner->find(" (Modbus"));
        const int port = std::stoi(banner->substr(colon + 1));
        EXPECT_EQ(ListeningAddress(port), "00000000") << *banner;  // as told: every interface
    }
}

TEST(EmulatorBind, TheLmsEmulatorListensOnLoopback) {
    ChildProcess emulator({SISTR_CLI_PATH, "lms-emulator", "--tcp", "0"});
    const auto banner = emulator.ReadLine(seconds(10));
    ASSERT_TRUE(banner.has_value());
    EXPECT_EQ(ListeningAddress(PortAfterLastColon(*banner)), "0100007F") << *banner;
}

}  // namespace
}  // namespace sistr::testing
