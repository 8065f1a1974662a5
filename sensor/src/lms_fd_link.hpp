#pragma once
// A ByteLink over a file descriptor (serial device or socket): poll-based reads with a timeout,
// complete writes. The subclasses open the descriptor and set the baud rate.
#include <string>

#include "sistr/sensor/lms_link.hpp"

namespace sistr::sensor::detail {

class FdLink : public ByteLink {
  public:
    FdLink(int fd, std::string name) : fd_(fd), name_(std::move(name)) {}
    ~FdLink() override;
    FdLink(const FdLink&) = delete;
    FdLink& operator=(const FdLink&) = delete;

    void Write(std::span<const std::uint8_t> bytes) override;
    std::size_t Read(std::span<std::uint8_t> bytes, double timeout_s) override;
    const std::string& Name() const override { return name_; }

  protected:
    int fd_;
    std::string name_;
};

// Writes all of `bytes` to a non-blocking descriptor, waiting for room at most `timeout_s` per
// chunk; false when the peer is gone or the wait ran out.
bool WriteAll(int fd, std::span<const std::uint8_t> bytes, double timeout_s);

}  // namespace sistr::sensor::detail
