#include "core/formats/stl_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string_view>

#include "core/formats/position_welder.hpp"
#include "core/formats/text_encoding.hpp"
#include "core/formats/text_scanner.hpp"

namespace igstudio {
namespace {

constexpr std::size_t kHeaderBytes = 84;
constexpr std::size_t kTriangleBytes = 50;

std::uint32_t triangleCountField(std::span<const char> bytes) {
    std::uint8_t field[4];
    std::memcpy(field, bytes.data() + 80, 4);
    return std::uint32_t{field[0]} | (std::uint32_t{field[1]} << 8U) |
           (std::uint32_t{field[2]} << 16U) | (std::uint32_t{field[3]} << 24U);
}

float littleEndianFloat(const char* data) {
    std::uint8_t b[4];
    std::memcpy(b, data, 4);
    const std::uint32_t bits = std::uint32_t{b[0]} | (std::uint32_t{b[1]} << 8U) |
                               (std::uint32_t{b[2]} << 16U) | (std::uint32_t{b[3]} << 24U);
    float value = 0.0F;
    std::memcpy(&value, &bits, 4);
    return value;
}

bool startsWithSolid(std::span<const char> bytes) {
    std::size_t i = 0;
    while (i < bytes.size() &&
           (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) {
        ++i;
    }
    return std::string_view(bytes.data() + i, bytes.size() - i).starts_with("solid");
}

// Many binary writers start the 80-byte header with "solid" too; one cut short has not the
// size of a binary STL, but it still holds bytes no text has (the header's NUL padding, the
// triangle count, the floats), where an ascii one has none.
bool binaryAfterSolid(std::span<const char> bytes) {
    return holdsControlBytes(bytes.first(std::min(bytes.size(), kHeaderBytes + kTriangleBytes)));
}

ModelReadResult readBinary(std::span<const char> bytes, const std::string& source) {
    if (bytes.size() < kHeaderBytes) {
        throw LoadError(source + ": byte " + std::to_string(bytes.size()) +
                        ": the file ends inside the 84-byte binary STL header");
    }
    const std::uint32_t count = triangleCountField(bytes);
    const std::uint64_t expected = kHeaderBytes + std::uint64_t{count} * kTriangleBytes;
    if (bytes.size() < expected) {
        const std::uint64_t whole = (bytes.size() - kHeaderBytes) / kTriangleBytes;
        throw LoadError(source + ": byte " + std::to_string(kHeaderBytes + whole * kTriangleBytes) +
                        ": a binary STL whose header announces " + std::to_string(count) +
                        " triangles (84 + 50 x " + std::to_string(count) + " = " +
                        std::to_string(expected) + " bytes) in a file of " +
                        std::to_string(bytes.size()) + " bytes: it ends inside triangle " +
                        std::to_string(whole) +
                        (startsWithSolid(bytes) ? " (its header begins with 'solid', as an ascii "
                                                  "STL does)"
                                                : ""));
    }
    ModelReadResult result;
    result.format = ModelFormat::Stl;
    result.binary = true;
    result.faceCount = count;
    if (bytes.size() > expected) {
        result.warnings.push_back(source + ": byte " + std::to_string(expected) + ": " +
                                  std::to_string(bytes.size() - expected) +
                                  " bytes after the last triangle are ignored");
    }
    Mesh& mesh = result.mesh;
    mesh.triangles.reserve(count);
    mesh.positions.reserve(count / 2 + 3);
    PositionWelder welder(mesh.positions, std::size_t{count} * 3);
    for (std::uint32_t t = 0; t < count; ++t) {
        // Each record: normal (ignored), three corners, a 2-byte attribute.
        const std::size_t record = kHeaderBytes + std::size_t{t} * kTriangleBytes;
        glm::uvec3 triangle;
        for (int corner = 0; corner < 3; ++corner) {
            const std::size_t at = record + 12 + static_cast<std::size_t>(corner) * 12;
            glm::vec3 position;
            for (int c = 0; c < 3; ++c) {
                position[c] =
                    littleEndianFloat(bytes.data() + at + static_cast<std::size_t>(c) * 4);
                if (!std::isfinite(position[c])) {
                    throw LoadError(
                        source + ": byte " + std::to_string(at + static_cast<std::size_t>(c) * 4) +
                        ": triangle " + std::to_string(t) + " corner " + std::to_string(corner) +
                        " has a coordinate that is not finite");
                }
            }
            triangle[corner] = welder.index(position);
        }
        mesh.triangles.push_back(triangle);
    }
    return result;
}

void expectWord(TextScanner& scanner, std::string_view word) {
    const std::string_view found = scanner.next();
    if (found != word) {
        scanner.fail("expected '" + std::string(word) + "', found " + describeWord(found));
    }
}

void skipRestOfLine(TextScanner& scanner) {
    while (!scanner.nextOnLine().empty()) {
    }
}

ModelReadResult readAscii(std::span<const char> bytes, const std::string& source) {
    ModelReadResult result;
    result.format = ModelFormat::Stl;
    Mesh& mesh = result.mesh;
    // An ascii facet takes at least 60 bytes.
    PositionWelder welder(mesh.positions, bytes.size() / 20);
    TextScanner scanner(bytes, source, false);
    expectWord(scanner, "solid");
    skipRestOfLine(scanner);  // the solid's name, if any
    bool seenEnd = false;
    for (std::string_view word = scanner.next(); !word.empty(); word = scanner.next()) {
        if (word == "endsolid") {
            skipRestOfLine(scanner);
            seenEnd = true;
            continue;
        }
        if (word == "solid") {  // files that hold several solids
            skipRestOfLine(scanner);
            seenEnd = false;
            continue;
        }
        if (word != "facet") {
            scanner.fail("expected 'facet' or 'endsolid', found " + describeWord(word));
        }
        expectWord(scanner, "normal");
        for (int c = 0; c < 3; ++c) {
            static_cast<void>(scanner.nextFloat("a facet normal coordinate"));
        }
        expectWord(scanner, "outer");
        expectWord(scanner, "loop");
        glm::uvec3 triangle;
        for (int corner = 0; corner < 3; ++corner) {
            const std::string_view vertex = scanner.next();
            if (vertex != "vertex") {
                scanner.fail("a facet needs 3 vertices: expected 'vertex', found " +
                             describeWord(vertex));
            }
            glm::vec3 position;
            for (int c = 0; c < 3; ++c) {
                position[c] = scanner.nextFloat("a vertex coordinate");
            }
            triangle[corner] = welder.index(position);
        }
        const std::string_view end = scanner.next();
        if (end != "endloop") {
            scanner.fail("a facet has 3 vertices: expected 'endloop', found " + describeWord(end));
        }
        expectWord(scanner, "endfacet");
        mesh.triangles.push_back(triangle);
    }
    if (!seenEnd) {
        scanner.fail("the file ends before 'endsolid'");
    }
    result.faceCount = mesh.triangles.size();
    return result;
}

}  // namespace

bool hasBinaryStlSize(std::span<const char> bytes) {
    return bytes.size() >= kHeaderBytes &&
           bytes.size() == kHeaderBytes + std::uint64_t{triangleCountField(bytes)} * kTriangleBytes;
}

ModelReadResult readStl(std::span<const char> bytes, const std::string& source) {
    if (startsWithSolid(bytes) && !hasBinaryStlSize(bytes) && !binaryAfterSolid(bytes)) {
        return readAscii(bytes, source);
    }
    return readBinary(bytes, source);
}

}  // namespace igstudio
