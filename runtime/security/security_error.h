// A security file is missing, malformed, expired, mismatched or unsigned, or
// a security directory cannot be written. Ends a command with one message
// naming the file and what was expected.
#pragma once

#include <stdexcept>

namespace swarmrl::security {

class SecurityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swarmrl::security
