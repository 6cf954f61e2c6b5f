#pragma once

#include <stdexcept>
#include <string>

namespace igstudio {

// A command line that cannot be understood: exit status 2.
class UsageError : public std::runtime_error {
  public:
    explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace igstudio
