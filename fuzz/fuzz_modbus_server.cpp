// libFuzzer target: the gantry drive emulator's handling of raw Modbus TCP bytes, end to end.
// One DriveEmulatorServer runs in this process on 127.0.0.1 (coverage and the sanitizers see its
// thread); every input goes to it over a fresh loopback connection, the client half-closes, and
// the target reads whatever comes back until the server closes. The server must answer or
// close, never crash, hang or stop serving: each run ends with a valid request on a new
// connection that must be answered.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "sistr/rig/drive_emulator_server.hpp"

namespace {

constexpr int kReplyTimeoutMs = 2000;

// libFuzzer's -timeout alarm (SIGALRM, every second) interrupts this thread's system calls:
// retried, or an EINTR would look like a server that stopped answering.
int PollRetrying(pollfd* p, int timeout_ms) {
    int n;
    do {
        n = poll(p, 1, timeout_ms);
    } while (n < 0 && errno == EINTR);
    return n;
}

ssize_t RecvRetrying(int fd, std::uint8_t* buffer, std::size_t size) {
    ssize_t n;
    do {
        n = recv(fd, buffer, size, 0);
    } while (n < 0 && errno == EINTR);
    return n;
}

int Connect(int port) {
    const int fd = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
        // Interrupted, the connection still completes in the background: wait for it.
        pollfd p{fd, POLLOUT, 0};
        int error = errno;
        socklen_t length = sizeof(error);
        if (error == EINTR && PollRetrying(&p, kReplyTimeoutMs) > 0) {
            getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &length);
        }
        if (error != 0) {
            std::fprintf(stderr, "fuzz_modbus_server: connect: %s\n", std::strerror(error));
            std::abort();
        }
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    return fd;
}

void SendAll(int fd, const std::uint8_t* data, std::size_t size) {
    while (size > 0) {
        const ssize_t n = send(fd, data, size, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return;  // the server closed early: allowed
        data += n;
        size -= static_cast<std::size_t>(n);
    }
}

// Reads until the server closes or goes quiet for the timeout; the number of bytes received.
std::size_t Drain(int fd) {
    std::uint8_t buffer[512];
    std::size_t total = 0;
    pollfd p{fd, POLLIN, 0};
    while (PollRetrying(&p, kReplyTimeoutMs) > 0) {
        const ssize_t n = RecvRetrying(fd, buffer, sizeof(buffer));
        if (n <= 0) break;
        total += static_cast<std::size_t>(n);
    }
    return total;
}

sistr::rig::DriveEmulatorServer& Server() {
    static sistr::rig::DriveEmulatorServer* server = [] {
        auto* s = new sistr::rig::DriveEmulatorServer(sistr::rig::DriveEmulatorConfig{});
        s->Start();
        return s;
    }();
    return *server;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const int port = Server().Port();
    const int fd = Connect(port);
    SendAll(fd, data, size);
    shutdown(fd, SHUT_WR);
    Drain(fd);
    close(fd);
    // Still serving: read the status block's first register (function 3, unit 1).
    static const std::uint8_t kProbe[] = {0x00, 0x01, 0x00, 0x00, 0x00, 0x06,
                                          0x01, 0x03, 0x01, 0x00, 0x00, 0x01};
    const int probe = Connect(port);
    SendAll(probe, kProbe, sizeof(kProbe));
    std::uint8_t reply[16];
    pollfd p{probe, POLLIN, 0};
    std::size_t got = 0;
    bool closed = false;
    while (got < 11) {
        if (PollRetrying(&p, kReplyTimeoutMs) <= 0) break;
        const ssize_t n = RecvRetrying(probe, reply + got, sizeof(reply) - got);
        if (n <= 0) {
            closed = true;
            break;
        }
        got += static_cast<std::size_t>(n);
    }
    close(probe);
    if (got < 11) {
        std::fprintf(stderr, "fuzz_modbus_server: the probe got %zu bytes: %s\n", got,
                     closed ? "the server closed the connection" : "no answer within 2 s");
        std::abort();
    }
    return 0;
}
