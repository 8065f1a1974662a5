#pragma once
// The project's one exception type: invalid construction, configuration or input that a user
// can act on. The message names where (file, line, field) and what was expected.
#include <stdexcept>
#include <string>

namespace sistr {

class Error : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace sistr
