#pragma once
// The emulator's TCP listening socket (the serial-to-Ethernet converter's side).
#include <string>

namespace sistr::sensor::detail {

struct TcpListener {
    int fd = -1;
    int port = 0;  // the bound port (read back when 0 was asked for)
};

TcpListener ListenTcp(const std::string& host, int port);  // throws sistr::Error
int AcceptClient(int listen_fd);                           // non-blocking client, or -1

}  // namespace sistr::sensor::detail
