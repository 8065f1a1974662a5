// What a stock client gets for requests the drives refuse, with the emulator in another process.
#include <gtest/gtest.h>
#include <modbus.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <memory>
#include <vector>

#include "emulator_process.hpp"
#include "raw_client.hpp"

namespace sistr::rig {
namespace {

using testing::EmulatorProcess;
using testing::RawClient;

const RegisterLayout kDefaultMap;  // the default map

TEST(ModbusExceptions, AWriteToAReadOnlyStatusRegisterGetsException02) {
    EmulatorProcess emulator;
    RawClient client(emulator.Port());
    EXPECT_EQ(modbus_write_register(client.get(), kDefaultMap.StatusAddress(regs::kStatusWord), 1),
              -1);
    EXPECT_EQ(errno, EMBXILADD);
    const std::uint16_t values[2] = {0, 0};
    EXPECT_EQ(
        modbus_write_registers(client.get(), kDefaultMap.StatusAddress(regs::kEncoders), 2, values),
        -1);
    EXPECT_EQ(errno, EMBXILADD);
}

TEST(ModbusExceptions, ARequestBeyondTheMapGetsException02) {
    EmulatorProcess emulator;
    RawClient client(emulator.Port());
    std::uint16_t value = 0;
    EXPECT_EQ(modbus_read_registers(client.get(), kDefaultMap.MapEnd(), 1, &value), -1);
    EXPECT_EQ(errno, EMBXILADD);
    EXPECT_EQ(modbus_read_registers(client.get(), 0x0050, 1, &value), -1);  // between the blocks
    EXPECT_EQ(errno, EMBXILADD);
    EXPECT_EQ(
        modbus_write_register(client.get(), kDefaultMap.CommandAddress(regs::kCommandCount), 1),
        -1);
    EXPECT_EQ(errno, EMBXILADD);
}

TEST(ModbusExceptions, ACountOverTheProtocolLimitGetsException03) {
    EmulatorProcess emulator;
    RawClient client(emulator.Port());
    // libmodbus will not send more than 125 registers itself, so build the request by hand:
    // unit 1, function 3, address 0x0100, quantity 126 (MAP 6.3 allows 1..125).
    const std::uint8_t request[] = {1, MODBUS_FC_READ_HOLDING_REGISTERS, 0x01, 0x00, 0x00, 126};
    ASSERT_GT(modbus_send_raw_request(client.get(), request, sizeof(request)), 0);
    std::uint8_t response[MODBUS_TCP_MAX_ADU_LENGTH];
    ASSERT_EQ(modbus_receive_confirmation(client.get(), response), 9);
    EXPECT_EQ(response[7], MODBUS_FC_READ_HOLDING_REGISTERS | 0x80);
    EXPECT_EQ(response[8], MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
}

TEST(ModbusExceptions, AnInvalidValueGetsException03AndChangesNothing) {
    EmulatorProcess emulator;
    RawClient client(emulator.Port());
    EXPECT_EQ(modbus_write_register(client.get(), kDefaultMap.CommandAddress(regs::kClockMode), 7),
              -1);
    EXPECT_EQ(errno, EMBXILVAL);
    std::uint16_t clock_mode = 99;
    ASSERT_EQ(modbus_read_registers(client.get(), kDefaultMap.CommandAddress(regs::kClockMode), 1,
                                    &clock_mode),
              1);
    EXPECT_EQ(clock_mode, static_cast<std::uint16_t>(regs::ClockModeValue::kFreeRunning));
}

// A connected raw TCP socket to 127.0.0.1:port, with a receive timeout so a failing test ends.
int RawSocket(int port) {
    const int fd = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    EXPECT_EQ(connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)), 0);
    timeval timeout{2, 0};
    setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof(timeout));
    return fd;
}

TEST(ModbusExceptions, AMalformedMbapHeaderClosesThatConnectionWhileOthersAreStillServed) {
    EmulatorProcess emulator;
    RawClient other(emulator.Port());
    const int fd = RawSocket(emulator.Port());
    // Protocol id 0x1234 instead of 0 (Modbus), then a read of one register.
    const std::uint8_t bad[] = {0, 1, 0x12, 0x34, 0, 6, 1, 3, 0, 0, 0, 1};
    ASSERT_EQ(send(fd, bad, sizeof(bad), 0), static_cast<ssize_t>(sizeof(bad)));
    std::uint8_t reply[16];
    EXPECT_EQ(recv(fd, reply, sizeof(reply), 0), 0);  // orderly close, no answer
    close(fd);
    EXPECT_NO_THROW(other.ReadStatus());
}

TEST(ModbusExceptions, ConnectionsBeyondTheBoundAreRefusedUntilOneCloses) {
    EmulatorProcess emulator;  // max_connections = 8
    std::vector<std::unique_ptr<RawClient>> clients;
    for (int i = 0; i < 8; ++i) {
        clients.push_back(std::make_unique<RawClient>(emulator.Port()));
        ASSERT_NO_THROW(clients.back()->ReadStatus());
    }
    RawClient ninth(emulator.Port());  // the kernel completes the handshake; the server closes it
    EXPECT_THROW(ninth.ReadStatus(), std::runtime_error);
    clients.pop_back();
    RawClient replacement(emulator.Port());
    EXPECT_NO_THROW(replacement.ReadStatus());
}

}  // namespace
}  // namespace sistr::rig
