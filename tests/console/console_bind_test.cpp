// Where the console listens: loopback only unless told otherwise, for its controls move a rig.
// Checked by connecting to this machine's own non-loopback address, as another host would.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <ifaddrs.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <optional>
#include <string>

#include "sistr/console/console_server.hpp"
#include "sistr/core/error.hpp"

namespace sistr::console {
namespace {

// An IPv4 address of this machine that is not loopback (none on a machine without a network).
std::optional<std::string> NonLoopbackAddress() {
    ifaddrs* list = nullptr;
    if (::getifaddrs(&list) != 0) return std::nullopt;
    std::optional<std::string> found;
    for (const ifaddrs* a = list; a != nullptr && !found; a = a->ifa_next) {
        if (a->ifa_addr == nullptr || a->ifa_addr->sa_family != AF_INET) continue;
        const auto* in = reinterpret_cast<const sockaddr_in*>(a->ifa_addr);
        if ((ntohl(in->sin_addr.s_addr) >> 24) == 127) continue;
        char text[INET_ADDRSTRLEN];
        if (::inet_ntop(AF_INET, &in->sin_addr, text, sizeof(text))) found = text;
    }
    ::freeifaddrs(list);
    return found;
}

// Whether a TCP connection to address:port is accepted.
bool Connects(const std::string& address, int port) {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(static_cast<std::uint16_t>(port));
    ::inet_pton(AF_INET, address.c_str(), &to.sin_addr);
    const bool connected = ::connect(fd, reinterpret_cast<const sockaddr*>(&to), sizeof(to)) == 0;
    ::close(fd);
    return connected;
}

TEST(ConsoleBind, ByDefaultTheListenerAcceptsLoopbackAndRefusesThisMachinesOtherAddresses) {
    const auto other = NonLoopbackAddress();
    if (!other) GTEST_SKIP() << "this machine has no non-loopback IPv4 address to try";
    ConsoleServer server(ConsoleConfig{});
    server.Start();
    EXPECT_TRUE(Connects("127.0.0.1", server.Port()));
    EXPECT_FALSE(Connects(*other, server.Port())) << "reachable on " << *other;
}

TEST(ConsoleBind, ABindAddressGivenIsListenedOnAndNamedInTheUrl) {
    const auto other = NonLoopbackAddress();
    if (!other) GTEST_SKIP() << "this machine has no non-loopback IPv4 address to try";
    ConsoleConfig config;
    config.bind_address = *other;
    ConsoleServer server(config);
    server.Start();
    EXPECT_TRUE(Connects(*other, server.Port()));
    EXPECT_FALSE(Connects("127.0.0.1", server.Port()));  // that address only
    EXPECT_EQ(server.Url().rfind("http://" + *other + ":" + std::to_string(server.Port()) + "/", 0),
              0u)
        << server.Url();
}

TEST(ConsoleBind, AnAddressThatIsNotThisMachinesIsAnErrorNamingIt) {
    ConsoleConfig config;
    config.bind_address = "198.51.100.254";  // TEST-NET-2 (RFC 5737), no interface of ours
    if (NonLoopbackAddress() == config.bind_address) GTEST_SKIP() << "this machine holds it";
    ConsoleServer server(config);
    try {
        server.Start();
        FAIL() << "listened on " << config.bind_address;
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("198.51.100.254"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace sistr::console
