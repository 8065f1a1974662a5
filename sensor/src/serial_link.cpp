// The serial device link: raw termios at the LMS baud rates (8N1, no flow control).
#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "lms_fd_link.hpp"

namespace sistr::sensor {
namespace {

speed_t SpeedOf(int baud, const std::string& name) {
    switch (baud) {
        case 9600:
            return B9600;
        case 19200:
            return B19200;
        case 38400:
            return B38400;
#ifdef B500000
        case 500000:
            return B500000;
#endif
        default:
            throw LmsError(LmsErrorKind::kConnect,
                           name + ": baud " + std::to_string(baud) + " is not supported here");
    }
}

class SerialLink : public detail::FdLink {
  public:
    using FdLink::FdLink;
    void SetBaud(int baud) override {
        termios t{};
        if (::tcgetattr(fd_, &t) != 0) {
            throw LmsError(LmsErrorKind::kIo,
                           name_ + ": tcgetattr failed: " + std::strerror(errno));
        }
        ::cfmakeraw(&t);
        t.c_cflag |= CLOCAL | CREAD;
        t.c_cflag &= ~static_cast<tcflag_t>(CSTOPB | PARENB | CRTSCTS);
        t.c_cc[VMIN] = 0;
        t.c_cc[VTIME] = 0;
        const speed_t speed = SpeedOf(baud, name_);
        ::cfsetispeed(&t, speed);
        ::cfsetospeed(&t, speed);
        if (::tcsetattr(fd_, TCSANOW, &t) != 0) {
            throw LmsError(LmsErrorKind::kIo,
                           name_ + ": tcsetattr failed: " + std::strerror(errno));
        }
    }
};

}  // namespace

std::unique_ptr<ByteLink> OpenSerialLink(const std::string& path, int baud) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0 && errno == ENOENT) {
        throw LmsError(LmsErrorKind::kNoSuchDevice, "no such device " + path);
    }
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0) {
        throw LmsError(LmsErrorKind::kConnect, "cannot open " + path + ": " + std::strerror(errno));
    }
    if (::isatty(fd) != 1) {
        ::close(fd);
        throw LmsError(LmsErrorKind::kNotSerial, path + " is not a serial device (isatty failed)");
    }
    auto link = std::make_unique<SerialLink>(fd, path);
    link->SetBaud(baud);
    ::tcflush(fd, TCIOFLUSH);
    return link;
}

}  // namespace sistr::sensor
