#pragma once

#include <istream>
#include <span>
#include <streambuf>

namespace igstudio {

// An istream over bytes already in memory (a mapped file), for libraries that read streams:
// no copy of the file.
class SpanStream : private std::streambuf, public std::istream {
  public:
    explicit SpanStream(std::span<const char> bytes) : std::istream(this) {
        char* begin = const_cast<char*>(bytes.data());  // the get area is only read
        setg(begin, begin, begin + bytes.size());
    }
};

}  // namespace igstudio
