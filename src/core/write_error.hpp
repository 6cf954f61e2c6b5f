#pragma once

#include <stdexcept>
#include <string>

namespace igstudio {

// A file igstudio makes could not be written (a full disk, a size limit, a read-only folder, a
// helper program that failed). The message names the file and the reason:
// "FILE: cannot write: REASON". The old file, if any, is still as it was.
class WriteError : public std::runtime_error {
  public:
    explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace igstudio
