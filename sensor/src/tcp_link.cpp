// The TCP link to a serial-to-Ethernet converter (or the emulator's TCP port).
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "lms_fd_link.hpp"

namespace sistr::sensor {
namespace {

class TcpLink : public detail::FdLink {
  public:
    using FdLink::FdLink;
    void SetBaud(int) override {}  // the converter's serial side is configured on the converter
};

}  // namespace

std::unique_ptr<ByteLink> OpenTcpLink(const std::string& host, int port) {
    const std::string name = host + ":" + std::to_string(port);
    addrinfo hints{};
    hints.ai_family = AF_UNSPEC;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* found = nullptr;
    if (const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found);
        rc != 0) {
        throw LmsError(LmsErrorKind::kConnect,
                       "cannot resolve " + name + ": " + ::gai_strerror(rc));
    }
    int fd = -1;
    int last_errno = 0;
    for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
        fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
        if (fd < 0) continue;
        if (::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
            last_errno = errno;
            ::close(fd);
            fd = -1;
        }
    }
    ::freeaddrinfo(found);
    if (fd < 0) {
        throw LmsError(LmsErrorKind::kConnect,
                       "cannot connect to " + name + ": " + std::strerror(last_errno));
    }
    const int one = 1;
    ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
    return std::make_unique<TcpLink>(fd, name);
}

}  // namespace sistr::sensor
