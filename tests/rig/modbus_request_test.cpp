#include "modbus_request.hpp"

#include <gtest/gtest.h>
#include <modbus.h>

#include <vector>

#include "sistr/rig/register_map.hpp"

namespace sistr::rig {
namespace {

constexpr int kTcpHeader = 7;
const RegisterLayout kLayout;  // the default: command block at 0x0000, status block at 0x0100
const int kStatusBase = kLayout.status_base;

// A Modbus TCP ADU: MBAP (transaction 1, protocol 0, length, unit 1) then the PDU bytes.
std::vector<std::uint8_t> Adu(std::vector<std::uint8_t> pdu) {
    const auto length = static_cast<std::uint16_t>(pdu.size() + 1);
    pdu.insert(pdu.begin(), {0, 1, 0, 0, static_cast<std::uint8_t>(length >> 8),
                             static_cast<std::uint8_t>(length & 0xFF), 1});
    return pdu;
}
std::uint8_t Hi(int v) { return static_cast<std::uint8_t>(v >> 8); }
std::uint8_t Lo(int v) { return static_cast<std::uint8_t>(v & 0xFF); }

RequestCheck Check(const std::vector<std::uint8_t>& adu, const RegisterLayout& layout = kLayout) {
    return CheckRequest(adu.data(), static_cast<int>(adu.size()), kTcpHeader, layout);
}

TEST(ModbusRequest, AcceptsAReadOfTheStatusBlock) {
    const auto check = Check(Adu({0x03, Hi(kStatusBase), Lo(kStatusBase), 0, regs::kStatusCount}));
    EXPECT_EQ(check.action, RequestAction::kReply);
    EXPECT_EQ(check.write_count, 0);
}

TEST(ModbusRequest, AnswersException02ForAWriteIntoTheReadOnlyStatusBlock) {
    const int status_word = kLayout.StatusAddress(regs::kStatusWord);
    const auto check = Check(Adu({0x06, Hi(status_word), Lo(status_word), 0, 1}));
    EXPECT_EQ(check.action, RequestAction::kException);
    EXPECT_EQ(check.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
}

TEST(ModbusRequest, AnswersException02ForAReadRunningPastTheCommandBlockIntoTheGap) {
    const auto check = Check(Adu({0x03, 0, 0, 0, regs::kCommandCount + 1}));
    EXPECT_EQ(check.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
}

TEST(ModbusRequest, AnswersException03ForAQuantityBeyondTheProtocolLimit) {
    const auto check = Check(Adu({0x03, 0, 0, 0, 126}));  // MAP 6.3: 1..125
    EXPECT_EQ(check.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const auto zero = Check(Adu({0x03, 0, 0, 0, 0}));
    EXPECT_EQ(zero.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
}

TEST(ModbusRequest, AnswersException03WhenTheByteCountDisagreesWithTheQuantity) {
    const auto check = Check(Adu({0x10, 0, regs::kHeartbeat, 0, 2, 2, 0, 7, 0, 8}));
    EXPECT_EQ(check.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
}

TEST(ModbusRequest, AnswersException01ForAFunctionTheDrivesDoNotImplement) {
    const auto check = Check(Adu({0x04, 0, 0, 0, 1}));  // input registers: none mapped
    EXPECT_EQ(check.exception_code, MODBUS_EXCEPTION_ILLEGAL_FUNCTION);
}

TEST(ModbusRequest, LocatesTheValuesOfAWriteAndRead) {
    const auto check = Check(Adu(
        {0x17, Hi(kStatusBase), Lo(kStatusBase), 0, 4, 0, regs::kHeartbeat, 0, 1, 2, 0x12, 0x34}));
    ASSERT_EQ(check.action, RequestAction::kReply);
    EXPECT_EQ(check.write_address, regs::kHeartbeat);
    EXPECT_EQ(check.write_count, 1);
    EXPECT_EQ(check.write_values_offset, kTcpHeader + 10);
}

TEST(ModbusRequest, ServesTheBlocksWhereTheLayoutPutsThemAndAnswers02AtTheDefaultAddresses) {
    RegisterLayout moved;
    moved.command_base = 1000;
    moved.status_base = 2000;
    // Function 23 writing the cyclic part at 1006 and reading the status block at 2000.
    const auto moved_cycle = Check(Adu({0x17, Hi(2000), Lo(2000), 0, regs::kStatusCount, Hi(1006),
                                        Lo(1006), 0, 1, 2, 0x12, 0x34}),
                                   moved);
    ASSERT_EQ(moved_cycle.action, RequestAction::kReply);
    EXPECT_EQ(moved_cycle.write_address, 1006);
    // The default map's addresses are outside both moved blocks.
    const auto default_cycle = Check(Adu({0x17, Hi(kStatusBase), Lo(kStatusBase), 0,
                                          regs::kStatusCount, 0, 6, 0, 1, 2, 0x12, 0x34}),
                                     moved);
    EXPECT_EQ(default_cycle.exception_code, MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
    // Writes stay out of the status block wherever it is; the last status register is readable.
    EXPECT_EQ(Check(Adu({0x06, Hi(2000), Lo(2000), 0, 1}), moved).exception_code,
              MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
    EXPECT_EQ(Check(Adu({0x03, Hi(2028), Lo(2028), 0, 1}), moved).action, RequestAction::kReply);
    EXPECT_EQ(Check(Adu({0x03, Hi(2028), Lo(2028), 0, 2}), moved).exception_code,
              MODBUS_EXCEPTION_ILLEGAL_DATA_ADDRESS);
}

TEST(ModbusRequest, ClosesTheConnectionOnAnMbapHeaderThatIsNotModbus) {
    auto adu = Adu({0x03, 0, 0, 0, 1});
    adu[2] = 0x12;  // protocol id must be 0
    EXPECT_EQ(Check(adu).action, RequestAction::kCloseConnection);
    auto wrong_length = Adu({0x03, 0, 0, 0, 1});
    wrong_length[5] = 40;
    EXPECT_EQ(Check(wrong_length).action, RequestAction::kCloseConnection);
}

}  // namespace
}  // namespace sistr::rig
