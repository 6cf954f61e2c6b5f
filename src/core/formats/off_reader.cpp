#include "core/formats/off_reader.hpp"

#include <algorithm>
#include <charconv>
#include <optional>
#include <string_view>

#include "core/formats/text_scanner.hpp"

namespace igstudio {
namespace {

struct OffKind {
    bool colors = false;
    bool normals = false;
};

std::optional<OffKind> parseKeyword(std::string_view word) {
    if (word == "OFF") {
        return OffKind{};
    }
    if (word == "COFF") {
        return OffKind{true, false};
    }
    if (word == "NOFF") {
        return OffKind{false, true};
    }
    if (word == "CNOFF") {
        return OffKind{true, true};
    }
    return std::nullopt;
}

// The first word of the file: the keyword, and what follows it in the same word. ModelNet's
// files put the vertex count right after it ("OFF3514 3546 0").
struct OffHeaderWord {
    std::optional<OffKind> kind;
    std::string_view glued;
};

OffHeaderWord splitHeaderWord(std::string_view word) {
    const std::size_t digits = std::min(word.find_first_of("0123456789"), word.size());
    const std::optional<OffKind> kind = parseKeyword(word.substr(0, digits));
    if (!kind || (digits < word.size() &&
                  word.find_first_not_of("0123456789", digits) != std::string_view::npos)) {
        return {};
    }
    return {kind, word.substr(digits)};
}

// Each value needs at least two bytes ("0 "): a count above that cannot be in the file.
void checkCount(TextScanner& scanner, std::int64_t count, std::size_t valuesEach,
                const char* what) {
    if (count < 0 ||
        static_cast<std::uint64_t>(count) > scanner.remainingBytes() / (2 * valuesEach) + 1 ||
        count > 0xFFFFFFFFLL) {
        scanner.fail(std::string("the header's ") + what + " count " + std::to_string(count) +
                     " is negative or more than the file can hold");
    }
}

void readVertices(TextScanner& scanner, std::size_t count, const OffKind& kind, Mesh& mesh) {
    mesh.positions.reserve(count);
    if (kind.normals) {
        mesh.normals.reserve(count);
    }
    if (kind.colors) {
        mesh.colors.reserve(count);
    }
    bool bytesScale = false;  // colours given as 0-255
    std::vector<bool> givenAlpha;
    for (std::size_t i = 0; i < count; ++i) {
        glm::vec3 position;
        for (int c = 0; c < 3; ++c) {
            position[c] = scanner.nextFloat("a vertex coordinate");
        }
        mesh.positions.push_back(position);
        if (kind.normals) {
            glm::vec3 normal;
            for (int c = 0; c < 3; ++c) {
                normal[c] = scanner.nextFloat("a vertex normal coordinate");
            }
            mesh.normals.push_back(normal);
        }
        if (kind.colors) {
            glm::vec4 color{1.0F};
            for (int c = 0; c < 3; ++c) {
                color[c] = scanner.nextFloat("a vertex colour component");
            }
            // Alpha is optional: it is there when the line goes on.
            const std::string_view more = scanner.nextOnLine();
            givenAlpha.push_back(!more.empty());
            if (!more.empty()) {
                TextScanner alpha(std::span<const char>(more.data(), more.size()), "", false);
                try {
                    color.w = alpha.nextFloat("alpha");
                } catch (const LoadError&) {
                    scanner.fail("expected an alpha value or the end of the line, found " +
                                 describeWord(more));
                }
            }
            for (int c = 0; c < 4; ++c) {
                if (color[c] < 0.0F || color[c] > 255.0F) {
                    scanner.fail("colour component " + std::to_string(color[c]) +
                                 " is outside 0-1 and 0-255");
                }
                bytesScale = bytesScale || color[c] > 1.0F;
            }
            mesh.colors.push_back(color);
        }
    }
    if (bytesScale) {
        for (std::size_t i = 0; i < mesh.colors.size(); ++i) {
            mesh.colors[i] /= 255.0F;
            if (!givenAlpha[i]) {
                mesh.colors[i].w = 1.0F;
            }
        }
    }
}

}  // namespace

bool looksLikeOff(std::span<const char> bytes) {
    TextScanner scanner(bytes.first(std::min<std::size_t>(bytes.size(), 4096)), "", true);
    // Only the first word: some writers put the counts on its line ("OFF 8 6 0"), or in it.
    return splitHeaderWord(scanner.next()).kind.has_value();
}

ModelReadResult readOff(std::span<const char> bytes, const std::string& source) {
    TextScanner scanner(bytes, source, true);
    const std::string_view keyword = scanner.next();
    const auto [kind, glued] = splitHeaderWord(keyword);
    if (!kind) {
        scanner.fail("not an OFF file: the first word must be OFF, COFF, NOFF or CNOFF, not " +
                     describeWord(keyword));
    }
    std::int64_t vertexCount = 0;
    if (glued.empty()) {
        vertexCount = scanner.nextInteger("the vertex count");
    } else if (std::from_chars(glued.data(), glued.data() + glued.size(), vertexCount).ec !=
               std::errc()) {
        scanner.fail("the vertex count " + describeWord(glued) + " is out of range");
    }
    const std::int64_t faceCount = scanner.nextInteger("the face count");
    static_cast<void>(scanner.nextInteger("the edge count"));
    checkCount(scanner, vertexCount, 3, "vertex");
    checkCount(scanner, faceCount, 2, "face");

    ModelReadResult result;
    result.format = ModelFormat::Off;
    result.faceCount = static_cast<std::uint64_t>(faceCount);
    Mesh& mesh = result.mesh;
    readVertices(scanner, static_cast<std::size_t>(vertexCount), *kind, mesh);

    std::uint64_t outOfRange = 0;
    std::uint64_t firstOutOfRangeFace = 0;
    std::int64_t firstOutOfRangeIndex = 0;
    std::uint64_t degenerate = 0;
    std::uint64_t firstDegenerateFace = 0;
    std::vector<std::uint32_t> corners;
    mesh.triangles.reserve(static_cast<std::size_t>(faceCount));
    for (std::int64_t face = 0; face < faceCount; ++face) {
        const std::int64_t size = scanner.nextInteger("a face's vertex count");
        if (size < 0 || static_cast<std::uint64_t>(size) > scanner.remainingBytes() / 2 + 1) {
            scanner.fail("face " + std::to_string(face) + " declares " + std::to_string(size) +
                         " vertices, more than the file can hold");
        }
        corners.clear();
        bool inRange = true;
        for (std::int64_t k = 0; k < size; ++k) {
            const std::int64_t index = scanner.nextInteger("a vertex index");
            if (index < 0 || index >= vertexCount) {
                if (inRange && outOfRange++ == 0) {
                    firstOutOfRangeFace = static_cast<std::uint64_t>(face);
                    firstOutOfRangeIndex = index;
                }
                inRange = false;
            }
            corners.push_back(static_cast<std::uint32_t>(index));
        }
        // A face colour may follow on the same line; igstudio keeps vertex colours only.
        while (!scanner.nextOnLine().empty()) {
        }
        if (!inRange) {
            continue;
        }
        if (size < 3) {
            if (degenerate++ == 0) {
                firstDegenerateFace = static_cast<std::uint64_t>(face);
            }
            continue;
        }
        for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
            mesh.triangles.emplace_back(corners[0], corners[k], corners[k + 1]);
        }
    }
    result.droppedFaces = outOfRange + degenerate;
    if (outOfRange > 0) {
        result.warnings.push_back(source + ": dropped " + std::to_string(outOfRange) +
                                  (outOfRange == 1 ? " face" : " faces") +
                                  " referencing a vertex out of range; the first is face " +
                                  std::to_string(firstOutOfRangeFace) + " with vertex index " +
                                  std::to_string(firstOutOfRangeIndex) + " (the file has " +
                                  std::to_string(vertexCount) + " vertices)");
    }
    if (degenerate > 0) {
        result.warnings.push_back(source + ": dropped " + std::to_string(degenerate) +
                                  (degenerate == 1 ? " face" : " faces") +
                                  " with fewer than 3 vertices; the first is face " +
                                  std::to_string(firstDegenerateFace));
    }
    return result;
}

}  // namespace igstudio
