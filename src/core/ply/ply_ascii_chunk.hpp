#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/ply/ply_body.hpp"
#include "core/ply/ply_faces.hpp"
#include "core/ply/ply_memory.hpp"

namespace igstudio {

// Parses a run of whole lines of an ascii body. `firstLine` is the body line (0-based) the run
// starts at, which with the header's counts tells which element each line belongs to.
// `elementFirstLines` has one entry per element plus the total; lines from `linesToRead` on
// are not parsed: the run only notes where they start and whether any of them is not blank.
// The run that ends the file also reports missing lines. `inMapping`: the run's bytes are
// those of the context's mapping, whose pages may be given back as it goes.
class AsciiChunk {
  public:
    AsciiChunk(const PlyBodyContext& context, std::span<const std::uint64_t> elementFirstLines,
               std::uint64_t linesToRead, const char* begin, const char* end,
               std::uint64_t firstLine, bool endsFile, bool inMapping, TriangleSink& sink);

    void parse();

    // Where the lines after the last element start, as an offset into the run, when this run
    // reached the end of the last element; nullopt otherwise. A run that ends right at it
    // and the run after, which starts there, both give the same byte of the file.
    [[nodiscard]] std::optional<std::size_t> trailingBegin() const { return trailingBegin_; }
    // Whether the run holds a byte after the last element that is not blank (a space, tab,
    // carriage return or line break); blank lines there are fine and not reported.
    [[nodiscard]] bool hasTrailingText() const { return trailingText_; }

  private:
    void parseLine();
    void parseXyzLine();
    void parseVertexLine();
    void parseFaceLine();
    bool readPlainTriangleLine();
    [[nodiscard]] const char* plainIndex(const char* q, std::uint32_t& index) const;
    void parseOtherLine();
    void skipList(std::size_t property);
    void finishLine();
    void checkTrailing();

    void skipBlanks() {
        while (p_ < end_ && (*p_ == ' ' || *p_ == '\t' || *p_ == '\r')) {
            ++p_;
        }
    }
    [[nodiscard]] bool atDelimiter(const char* q) const {
        return q == end_ || *q == ' ' || *q == '\t' || *q == '\r' || *q == '\n';
    }
    const char* tokenStart(std::size_t property, std::uint64_t itemsLeft);
    float parseFloat32(std::size_t property);
    double parseFloat64(std::size_t property);
    std::int64_t parseInteger(std::size_t property, PlyScalarType type, std::uint64_t itemsLeft);
    float parseKept(std::size_t property);  // a vertex value that goes into the mesh
    void skipValue(std::size_t property, PlyScalarType type, std::uint64_t itemsLeft);

    [[noreturn]] void fail(const std::string& what) const;
    [[noreturn]] void failTooFew(std::size_t property, std::uint64_t itemsLeft) const;
    [[noreturn]] void failTooMany();
    [[noreturn]] void failNotNumber(std::size_t property, const char* token,
                                    const char* kind) const;
    [[noreturn]] void failNotFinite(std::size_t property, const char* token) const;

    const PlyBodyContext& context_;
    std::span<const std::uint64_t> elementFirstLines_;
    std::uint64_t linesToRead_;
    const char* begin_;
    const char* p_;
    const char* end_;
    std::uint64_t line_;  // body line being parsed
    bool endsFile_;
    TriangleSink& sink_;
    ConsumedPages pages_;
    bool xyzOnly_;
    bool plainTriangles_ = false;  // faces are only a list of int or uint indices
    std::uint32_t indexLimit_ = 0;
    std::size_t element_ = 0;
    std::uint64_t instance_ = 0;
    std::size_t values_ = 0;  // values read so far on this line
    std::vector<std::int64_t> polygon_;
    std::optional<std::size_t> trailingBegin_;
    bool trailingText_ = false;
};

}  // namespace igstudio
