#pragma once
// printf formatting into a std::string, for the sentences diagnose writes (numbers in a fixed
// number of digits, as a lab reads them).
#include <cstdio>
#include <string>

namespace sistr::diagnose {

template <typename... Args>
std::string PrintfText(const char* format, Args... args) {
    const int size = std::snprintf(nullptr, 0, format, args...);
    if (size <= 0) return {};
    std::string text(static_cast<std::size_t>(size) + 1, '\0');
    std::snprintf(text.data(), text.size(), format, args...);
    text.resize(static_cast<std::size_t>(size));
    return text;
}

}  // namespace sistr::diagnose
