#pragma once
// Numbers as people read them on pages, figure titles and the console: a fixed count of decimals
// (printf's "%.*f", so 2.005 with 2 digits prints as the double nearest 2.005 rounds). For numbers
// that must read back exactly (CSV, JSON) see recording::FormatNumber instead.
#include <string>

namespace sistr {

// `value` with `digits` (0-30) digits after the point; nan and inf as printf writes them.
std::string Fixed(double value, int digits);

}  // namespace sistr
