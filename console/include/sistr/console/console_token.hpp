#pragma once
// The token a control request must carry (header X-Sistr-Token): random per run, so only someone
// shown the console's line (the operator at the terminal) can stop the rig from a browser.
#include <string>

namespace sistr::console {

// 32 hexadecimal digits (128 bits) from std::random_device.
std::string RandomToken();

}  // namespace sistr::console
