#pragma once
// A loopback TCP proxy for fault tests: it accepts clients on 127.0.0.1 one at a time, connects
// each to an upstream server and forwards both ways on a thread of its own. The bytes going from
// the server to the client can be altered on the way (bit flips), and the link can be cut with a
// TCP reset on both sides while the server itself lives on.
#include <atomic>
#include <cstdint>
#include <functional>
#include <mutex>
#include <span>
#include <thread>
#include <vector>

namespace sistr::testing {

class TcpProxy {
  public:
    // Alters bytes from the server before the client gets them; `offset` counts every byte
    // the server has sent through the proxy before this chunk.
    using Tamper = std::function<void(std::span<std::uint8_t> bytes, std::uint64_t offset)>;

    // Listens on 127.0.0.1 (a free port) for a client to forward to 127.0.0.1:upstream_port.
    explicit TcpProxy(int upstream_port, Tamper tamper = {});
    ~TcpProxy();
    TcpProxy(const TcpProxy&) = delete;
    TcpProxy& operator=(const TcpProxy&) = delete;

    int Port() const { return port_; }
    // Resets both connections (RST, no orderly close) and forwards nothing more; later clients
    // are accepted by the kernel but never served.
    void Reset();
    // Bytes that reached the clients from the server, and the server from the clients (all
    // connections in turn).
    std::uint64_t BytesToClient() const { return to_client_.load(); }
    std::uint64_t BytesToServer() const { return to_server_.load(); }
    // A copy of every byte the server sent, before any tampering.
    std::vector<std::uint8_t> ServerBytes() const;

  private:
    void Forward();
    void Pump(int client);

    Tamper tamper_;
    int upstream_port_ = 0;
    int listen_fd_ = -1;
    int port_ = 0;
    int wake_[2] = {-1, -1};
    std::atomic<bool> reset_{false};
    std::atomic<std::uint64_t> to_client_{0};
    std::atomic<std::uint64_t> to_server_{0};
    std::uint64_t server_offset_ = 0;  // the forwarding thread's own
    mutable std::mutex mutex_;
    std::vector<std::uint8_t> server_bytes_;
    std::thread thread_;
};

}  // namespace sistr::testing
