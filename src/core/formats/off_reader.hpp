#pragma once

#include <span>
#include <string>

#include "core/formats/model_reader.hpp"

namespace igstudio {

// Whether `bytes` start (after blank lines and comments) with an OFF keyword.
[[nodiscard]] bool looksLikeOff(std::span<const char> bytes);

// Ascii OFF with its variants OFF, COFF (vertex colours, 0-1 floats or 0-255 integers), NOFF
// (vertex normals) and CNOFF; '#' comments. Polygons are split into fans; faces referencing a
// vertex out of range, or with fewer than 3, are dropped with one warning each. Throws
// LoadError "SOURCE: line N: ...".
[[nodiscard]] ModelReadResult readOff(std::span<const char> bytes, const std::string& source);

}  // namespace igstudio
