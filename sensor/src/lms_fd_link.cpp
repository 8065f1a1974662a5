#include "lms_fd_link.hpp"

#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace sistr::sensor {

const char* LmsErrorKindName(LmsErrorKind kind) {
    switch (kind) {
        case LmsErrorKind::kNoSuchDevice:
            return "no such device";
        case LmsErrorKind::kNotSerial:
            return "not a serial device";
        case LmsErrorKind::kConnect:
            return "cannot connect";
        case LmsErrorKind::kIo:
            return "i/o error";
        case LmsErrorKind::kTimeout:
            return "timeout";
        case LmsErrorKind::kNak:
            return "NAK";
        case LmsErrorKind::kRejected:
            return "rejected";
        case LmsErrorKind::kUnexpectedReply:
            return "unexpected reply";
    }
    return "unknown";
}

namespace detail {

FdLink::~FdLink() {
    if (fd_ >= 0) ::close(fd_);
}

bool WriteAll(int fd, std::span<const std::uint8_t> bytes, double timeout_s) {
    std::size_t done = 0;
    bool socket = true;
    while (done < bytes.size()) {
        // A socket whose peer went away must fail the write, not raise SIGPIPE: the emulator
        // keeps serving the next client (a driver reconnecting) after one hangs up.
        const ssize_t n = socket
                              ? ::send(fd, bytes.data() + done, bytes.size() - done, MSG_NOSIGNAL)
                              : ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && socket && errno == ENOTSOCK) {
            socket = false;
            continue;
        }
        if (n > 0) {
            done += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR) continue;
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) return false;
        pollfd p{fd, POLLOUT, 0};
        if (::poll(&p, 1, static_cast<int>(timeout_s * 1000.0)) <= 0) return false;
    }
    return true;
}

void FdLink::Write(std::span<const std::uint8_t> bytes) {
    if (!WriteAll(fd_, bytes, 5.0)) {
        throw LmsError(LmsErrorKind::kIo, name_ + ": write failed: " + std::strerror(errno));
    }
}

std::size_t FdLink::Read(std::span<std::uint8_t> bytes, double timeout_s) {
    pollfd p{fd_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(timeout_s * 1000.0));
    if (ready < 0 && errno == EINTR) return 0;
    if (ready < 0)
        throw LmsError(LmsErrorKind::kIo, name_ + ": poll failed: " + std::strerror(errno));
    if (ready == 0) return 0;
    const ssize_t n = ::read(fd_, bytes.data(), bytes.size());
    if (n > 0) return static_cast<std::size_t>(n);
    if (n < 0 && (errno == EAGAIN || errno == EINTR)) return 0;
    throw LmsError(LmsErrorKind::kIo, name_ +
                                          (n == 0 ? ": closed by the peer" : ": read failed: ") +
                                          (n == 0 ? "" : std::strerror(errno)));
}

}  // namespace detail
}  // namespace sistr::sensor
