// The logger's links: a device path that does not exist, a file that is not a serial device, a
// TCP port nobody listens on: typed errors naming the place.
#include "sistr/sensor/lms_link.hpp"

#include <gtest/gtest.h>

#include "sistr/sensor/lms_logger.hpp"
#include "temp_dir.hpp"

namespace sistr::sensor {
namespace {

LmsErrorKind KindOf(const std::function<void()>& f, std::string& message) {
    try {
        f();
    } catch (const LmsError& e) {
        message = e.what();
        return e.Kind();
    }
    ADD_FAILURE() << "no LmsError";
    return LmsErrorKind::kIo;
}

TEST(LmsLink, ADevicePathThatDoesNotExistIsNoSuchDevice) {
    testing::TempDir dir("lms_link");
    const std::string path = (dir / "ttyUSB9").string();
    std::string message;
    EXPECT_EQ(KindOf([&] { OpenSerialLink(path); }, message), LmsErrorKind::kNoSuchDevice);
    EXPECT_EQ(message, "no such device " + path);
}

TEST(LmsLink, ARegularFileIsNotASerialDevice) {
    testing::TempDir dir("lms_link");
    const std::string path = dir.Write("scans.bin", "not a tty").string();
    std::string message;
    EXPECT_EQ(KindOf([&] { OpenSerialLink(path); }, message), LmsErrorKind::kNotSerial);
    EXPECT_EQ(message, path + " is not a serial device (isatty failed)");
}

TEST(LmsLink, TheLoggerReportsTheMissingDeviceOnConnect) {
    testing::TempDir dir("lms_link");
    LmsLoggerConfig config;
    config.endpoint = LmsEndpoint::Serial((dir / "ttyS99").string());
    LmsLogger logger(config);
    std::string message;
    EXPECT_EQ(KindOf([&] { logger.Connect(); }, message), LmsErrorKind::kNoSuchDevice);
}

TEST(LmsLink, AClosedTcpPortIsAConnectErrorNamingHostAndPort) {
    // Port 1 on loopback: privileged and not served in the test environment.
    std::string message;
    EXPECT_EQ(KindOf([&] { OpenTcpLink("127.0.0.1", 1); }, message), LmsErrorKind::kConnect);
    EXPECT_NE(message.find("127.0.0.1:1"), std::string::npos) << message;
}

TEST(LmsLink, AnEndpointWithoutAPortIsAConfigurationError) {
    EXPECT_THROW(LmsEndpoint::Tcp("localhost"), Error);
    EXPECT_THROW(LmsEndpoint::Tcp("localhost:99999"), Error);
    EXPECT_EQ(LmsEndpoint::Tcp("10.0.0.7:4001").port, 4001);
}

}  // namespace
}  // namespace sistr::sensor
