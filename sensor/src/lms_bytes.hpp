#pragma once
// Little-endian helpers for the LMS codec (the LMS200 sends every word low byte first).
#include <cstdint>
#include <span>
#include <vector>

#include "sistr/sensor/lms_messages.hpp"

namespace sistr::sensor::detail {

// A decoding failure: the error and an empty message.
template <class T>
Decoded<T> Fail(MessageError error) {
    return {error, T{}};
}

inline void PutU16(std::vector<std::uint8_t>& out, std::uint16_t value) {
    out.push_back(static_cast<std::uint8_t>(value & 0xFF));
    out.push_back(static_cast<std::uint8_t>(value >> 8));
}

inline std::uint16_t GetU16(std::span<const std::uint8_t> bytes, std::size_t at) {
    return static_cast<std::uint16_t>(bytes[at] | (bytes[at + 1] << 8));
}

inline void PutU16At(std::span<std::uint8_t> bytes, std::size_t at, std::uint16_t value) {
    bytes[at] = static_cast<std::uint8_t>(value & 0xFF);
    bytes[at + 1] = static_cast<std::uint8_t>(value >> 8);
}

// The measured-value block the 0xB0, 0xB6, 0xB7 and 0xBF telegrams end with (count word, values,
// optional real-time index, status), appended to `out` / read from `p` at offset `at`. The
// decoder checks the count against the payload's size before it reads a value.
void AppendValuesBlock(const MeasuredValues& m, std::vector<std::uint8_t>& out);
Decoded<MeasuredValues> DecodeValuesBlock(Payload p, std::size_t at);

}  // namespace sistr::sensor::detail
