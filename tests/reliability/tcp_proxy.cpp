#include "tcp_proxy.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace sistr::testing {
namespace {

sockaddr_in Loopback(int port) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    return address;
}

void Fail(const std::string& what) {
    throw std::runtime_error("TcpProxy: " + what + ": " + std::strerror(errno));
}

// Closes with a reset rather than a FIN: the peer sees ECONNRESET, as when a cable or a
// converter fails.
void CloseWithReset(int fd) {
    if (fd < 0) return;
    const linger hard{1, 0};
    setsockopt(fd, SOL_SOCKET, SO_LINGER, &hard, sizeof(hard));
    close(fd);
}

bool SendAll(int fd, const std::uint8_t* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = send(fd, data, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        data += n;
        size -= static_cast<std::size_t>(n);
    }
    return true;
}

}  // namespace

TcpProxy::TcpProxy(int upstream_port, Tamper tamper)
    : tamper_(std::move(tamper)), upstream_port_(upstream_port) {
    listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (listen_fd_ < 0) Fail("socket");
    sockaddr_in address = Loopback(0);
    if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) Fail("bind");
    if (listen(listen_fd_, 1) != 0) Fail("listen");
    socklen_t length = sizeof(address);
    getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&address), &length);
    port_ = ntohs(address.sin_port);
    if (pipe2(wake_, O_CLOEXEC | O_NONBLOCK) != 0) Fail("pipe");
    thread_ = std::thread([this] { Forward(); });
}

TcpProxy::~TcpProxy() {
    Reset();
    if (thread_.joinable()) thread_.join();
    close(listen_fd_);
    close(wake_[0]);
    close(wake_[1]);
}

void TcpProxy::Reset() {
    reset_.store(true);
    const char byte = 1;
    [[maybe_unused]] const ssize_t n = write(wake_[1], &byte, 1);
}

std::vector<std::uint8_t> TcpProxy::ServerBytes() const {
    std::lock_guard lock(mutex_);
    return server_bytes_;
}

void TcpProxy::Forward() {
    // One client at a time, in turn (a controller may connect, close and connect again), until
    // Reset().
    pollfd waiting[2] = {{listen_fd_, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    while (!reset_.load()) {
        if (poll(waiting, 2, -1) < 0) {
            if (errno == EINTR) continue;
            return;
        }
        if (reset_.load()) return;
        if (!(waiting[0].revents & POLLIN)) continue;
        const int client = accept4(listen_fd_, nullptr, nullptr, SOCK_CLOEXEC);
        if (client < 0) continue;
        Pump(client);
    }
}

void TcpProxy::Pump(int client) {
    const int server = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    const sockaddr_in upstream = Loopback(upstream_port_);
    if (connect(server, reinterpret_cast<const sockaddr*>(&upstream), sizeof(upstream)) != 0) {
        CloseWithReset(client);
        close(server);
        return;
    }
    const int one = 1;
    setsockopt(client, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    setsockopt(server, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    std::uint8_t buffer[4096];
    pollfd fds[3] = {{client, POLLIN, 0}, {server, POLLIN, 0}, {wake_[0], POLLIN, 0}};
    bool open = true;
    while (open && !reset_.load()) {
        if (poll(fds, 3, -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (reset_.load()) break;
        if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) {
            const ssize_t n = recv(client, buffer, sizeof(buffer), 0);
            open = n > 0 && SendAll(server, buffer, static_cast<std::size_t>(n));
            if (n > 0) to_server_ += static_cast<std::uint64_t>(n);
        }
        if (open && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
            const ssize_t n = recv(server, buffer, sizeof(buffer), 0);
            if (n > 0) {
                const auto size = static_cast<std::size_t>(n);
                {
                    std::lock_guard lock(mutex_);
                    server_bytes_.insert(server_bytes_.end(), buffer, buffer + size);
                }
                if (tamper_) tamper_(std::span<std::uint8_t>(buffer, size), server_offset_);
                server_offset_ += size;
                open = SendAll(client, buffer, size);
                if (open) to_client_ += size;
            } else {
                open = false;
            }
        }
    }
    if (reset_.load()) {
        CloseWithReset(client);
        CloseWithReset(server);
    } else {
        close(client);
        close(server);
    }
}

}  // namespace sistr::testing
