#include "sistr/console/console_token.hpp"

#include <cstdint>
#include <random>

namespace sistr::console {

std::string RandomToken() {
    constexpr char kHex[] = "0123456789abcdef";
    std::random_device device;  // the OS's entropy: a seeded generator would repeat across runs
    std::string token;
    for (int word = 0; word < 4; ++word) {
        std::uint32_t bits = device();
        for (int nibble = 0; nibble < 8; ++nibble, bits >>= 4) token += kHex[bits & 0xFu];
    }
    return token;
}

}  // namespace sistr::console
