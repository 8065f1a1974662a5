#include "sistr/core/number_format.hpp"

#include <cassert>
#include <cstdio>

namespace sistr {

std::string Fixed(double value, int digits) {
    assert(digits >= 0 && digits <= 30);
    // 1e308 with 30 decimals is 340 characters; the length is asked for first.
    const int length = std::snprintf(nullptr, 0, "%.*f", digits, value);
    std::string text(static_cast<std::size_t>(length) + 1, '\0');
    std::snprintf(text.data(), text.size(), "%.*f", digits, value);
    text.pop_back();
    return text;
}

}  // namespace sistr
