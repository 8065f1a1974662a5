#pragma once
// The byte transport under the LMS protocol, apart from it: a serial device (termios, raw, at
// the LMS baud rates; on a pseudo-terminal the rate is nominal) or a TCP connection to a
// serial-to-Ethernet converter (the rate is the converter's business). Wire and link failures
// are LmsError values with a kind and the device path or host:port in the message.
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::sensor {

enum class LmsErrorKind {
    kNoSuchDevice,     // the device path does not exist
    kNotSerial,        // the path exists but is not a terminal (isatty failed)
    kConnect,          // open / connect failed otherwise
    kIo,               // read or write failed, or the peer closed the link
    kTimeout,          // no reply within the protocol's time
    kNak,              // the unit answered NAK
    kRejected,         // the unit answered, refusing (bad password, variant, configuration)
    kUnexpectedReply,  // a reply that does not decode as the request's
};
const char* LmsErrorKindName(LmsErrorKind kind);

class LmsError : public Error {
  public:
    LmsError(LmsErrorKind kind, const std::string& message) : Error(message), kind_(kind) {}
    LmsErrorKind Kind() const { return kind_; }

  private:
    LmsErrorKind kind_;
};

class ByteLink {
  public:
    virtual ~ByteLink() = default;
    virtual void Write(std::span<const std::uint8_t> bytes) = 0;  // all of them, or LmsError
    // Up to bytes.size() bytes; 0 when none arrived within timeout_s. LmsError(kIo) on EOF.
    virtual std::size_t Read(std::span<std::uint8_t> bytes, double timeout_s) = 0;
    virtual void SetBaud(int baud) = 0;           // 9600, 19200, 38400, 500000
    virtual const std::string& Name() const = 0;  // the path or host:port, for messages
};

std::unique_ptr<ByteLink> OpenSerialLink(const std::string& path, int baud = 9600);
std::unique_ptr<ByteLink> OpenTcpLink(const std::string& host, int port);

}  // namespace sistr::sensor
