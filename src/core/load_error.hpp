#pragma once

#include <stdexcept>
#include <string>

namespace igstudio {

// Bad input: a file or a value that cannot be used. The message is complete and meant for a
// person: it names what is wrong and where (file, line or byte offset, element and index).
class LoadError : public std::runtime_error {
  public:
    explicit LoadError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace igstudio
