#include "core/ply/ply_ascii_chunk.hpp"

#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include "core/load_error.hpp"
#include "core/ply/ply_ascii_numbers.hpp"

namespace igstudio {
namespace {

// The offending token as the user would see it in an editor, kept short.
std::string quoteToken(const char* token, const char* end) {
    std::string text;
    for (const char* q = token; q < end && text.size() < 32; ++q) {
        const char c = *q;
        if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
            break;
        }
        if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f) {
            static constexpr char kHex[] = "0123456789abcdef";
            text += "\\x";
            text += kHex[(static_cast<unsigned char>(c) >> 4) & 0xf];
            text += kHex[static_cast<unsigned char>(c) & 0xf];
        } else {
            text += c;
        }
    }
    return "'" + text + "'";
}

bool isLineBlank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

}  // namespace

AsciiChunk::AsciiChunk(const PlyBodyContext& context,
                       std::span<const std::uint64_t> elementFirstLines, std::uint64_t linesToRead,
                       const char* begin, const char* end, std::uint64_t firstLine, bool endsFile,
                       bool inMapping, TriangleSink& sink)
    : context_(context),
      elementFirstLines_(elementFirstLines),
      linesToRead_(linesToRead),
      begin_(begin),
      p_(begin),
      end_(end),
      line_(firstLine),
      endsFile_(endsFile),
      sink_(sink),
      pages_(begin, inMapping && context.fileDescriptor >= 0) {
    const PlyElement& vertex = context.header.elements[context.layout.vertexElement];
    const std::vector<VertexRole>& roles = context.layout.vertexRoles;
    xyzOnly_ = vertex.properties.size() == 3 && roles[0] == VertexRole::X &&
               roles[1] == VertexRole::Y && roles[2] == VertexRole::Z;
    for (const PlyProperty& property : vertex.properties) {
        xyzOnly_ = xyzOnly_ && !property.isList && property.type == PlyScalarType::Float32;
    }
    if (context.layout.faceElement != kNoIndex) {
        const std::vector<PlyProperty>& face =
            context.header.elements[context.layout.faceElement].properties;
        const PlyScalarType type = face[0].type;
        plainTriangles_ = face.size() == 1 && face[0].isList && !context.layout.faceStrips &&
                          (type == PlyScalarType::Int32 || type == PlyScalarType::UInt32);
        indexLimit_ = static_cast<std::uint32_t>(maximumOf(type));
    }
}

void AsciiChunk::parse() {
    const std::size_t elementCount = context_.header.elements.size();
    while (true) {
        if (line_ >= linesToRead_) {
            if (!context_.verticesOnly) {
                checkTrailing();
            }
            return;
        }
        if (p_ >= end_) {
            if (endsFile_) {
                while (element_ + 1 < elementCount && line_ >= elementFirstLines_[element_ + 1]) {
                    ++element_;
                }
                instance_ = line_ - elementFirstLines_[element_];
                const std::uint64_t missing = context_.header.elements[element_].count - instance_;
                fail("unexpected end of file: " + std::to_string(missing) +
                     (missing == 1 ? " more line" : " more lines") + " of element " +
                     context_.header.elements[element_].name + " expected");
            }
            return;
        }
        while (line_ >= elementFirstLines_[element_ + 1]) {
            ++element_;
        }
        instance_ = line_ - elementFirstLines_[element_];
        values_ = 0;
        pages_.consumedUpTo(p_);
        parseLine();
        ++line_;
    }
}

void AsciiChunk::parseLine() {
    if (element_ == context_.layout.vertexElement) {
        if (instance_ >= context_.target.vertexCapacity) {
            // Only a run that starts after an earlier run's error can get here.
            fail("more vertex lines than the file's size allows");
        }
        if (xyzOnly_) {
            parseXyzLine();
        } else {
            parseVertexLine();
        }
    } else if (element_ == context_.layout.faceElement) {
        if (plainTriangles_ && readPlainTriangleLine()) {
            return;
        }
        parseFaceLine();
    } else {
        parseOtherLine();
    }
    finishLine();
}

void AsciiChunk::parseXyzLine() {
    glm::vec3& position = context_.target.positions[instance_];
    for (std::size_t i = 0; i < 3; ++i) {
        const char* token = tokenStart(i, 0);
        float value = 0.0F;
        const auto [next, error] = parseDecimal(token, end_, value);
        if (error != std::errc() || !atDelimiter(next)) {
            failNotNumber(i, token, "a number");
        }
        if (!std::isfinite(value)) {
            failNotFinite(i, token);
        }
        position[static_cast<glm::length_t>(i)] = value;
        p_ = next;
        ++values_;
    }
}

void AsciiChunk::parseVertexLine() {
    const PlyElement& vertex = context_.header.elements[element_];
    for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
        const PlyProperty& property = vertex.properties[i];
        const VertexRole role = context_.layout.vertexRoles[i];
        if (property.isList) {
            skipList(i);
        } else if (role == VertexRole::Skip) {
            skipValue(i, property.type, 0);
        } else {
            context_.target.store(role, instance_, parseKept(i));
        }
    }
}

void AsciiChunk::parseFaceLine() {
    const PlyElement& face = context_.header.elements[element_];
    for (std::size_t i = 0; i < face.properties.size(); ++i) {
        const PlyProperty& property = face.properties[i];
        if (i != context_.layout.faceIndexProperty) {
            if (property.isList) {
                skipList(i);
            } else {
                skipValue(i, property.type, 0);
            }
            continue;
        }
        const std::int64_t count = parseInteger(i, property.countType, 1);
        if (count < 0) {
            fail("negative list count " + std::to_string(count) + " (property " + property.name +
                 ")");
        }
        const auto items = static_cast<std::uint64_t>(count);
        if (items == 3 && !context_.layout.faceStrips) {
            const std::int64_t a = parseInteger(i, property.type, 3);
            const std::int64_t b = parseInteger(i, property.type, 2);
            const std::int64_t c = parseInteger(i, property.type, 1);
            constexpr std::int64_t kLimit = std::int64_t{1} << 32;
            if (a >= 0 && b >= 0 && c >= 0 && a < kLimit && b < kLimit && c < kLimit) {
                sink_.addTriangle(instance_, static_cast<std::uint32_t>(a),
                                  static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(c),
                                  false);
            } else {
                const std::int64_t corners[3] = {a, b, c};
                sink_.addPolygon(instance_, corners);
            }
            continue;
        }
        // Grown value by value: the count alone must not decide how much memory we take.
        polygon_.clear();
        for (std::uint64_t k = 0; k < items; ++k) {
            polygon_.push_back(parseInteger(i, property.type, items - k));
        }
        if (context_.layout.faceStrips) {
            sink_.addStrips(instance_, polygon_, context_.layout.stripRestart);
        } else {
            sink_.addPolygon(instance_, polygon_);
        }
    }
}

// Nearly every face line of nearly every file is "3 a b c": read here in one go, without the
// general path's per-value bookkeeping. Any other line (more spaces, a sign, another count, a
// value out of range, anything after the last index) is left untouched for the general path,
// which reads and judges it.
bool AsciiChunk::readPlainTriangleLine() {
    const char* q = p_;
    if (end_ - q < 7 || q[0] != '3' || q[1] != ' ') {
        return false;
    }
    q += 2;
    std::uint32_t corners[3] = {};
    for (int k = 0; k < 3; ++k) {
        q = plainIndex(q, corners[k]);
        if (q == nullptr) {
            return false;
        }
        if (k < 2) {
            if (q == end_ || *q != ' ') {
                return false;
            }
            ++q;
        }
    }
    if (q < end_ && *q == '\r') {
        ++q;
    }
    if (q < end_) {
        if (*q != '\n') {
            return false;
        }
        ++q;
    }
    sink_.addTriangle(instance_, corners[0], corners[1], corners[2], false);
    p_ = q;
    return true;
}

// The plain decimal index at q (1 to 10 digits, at most indexLimit_): the byte after it, or
// nullptr. One eight-byte step then single bytes: parseInteger's loop of eight-byte steps,
// shared here, made the whole ascii load 3-5 % slower.
const char* AsciiChunk::plainIndex(const char* q, std::uint32_t& index) const {
    const char* digits = q;
    std::uint64_t value = 0;
    if (end_ - q >= 8) {
        std::uint64_t word = 0;
        std::memcpy(&word, q, 8);
        const std::size_t run = leadingDigits(word);
        if (run < 8) {
            value = run == 0 ? 0 : digitValue(word, run);
            q += run;
        }
    }
    while (q < end_ && static_cast<unsigned char>(*q - '0') < 10 && q - digits < 11) {
        value = value * 10 + static_cast<unsigned char>(*q - '0');
        ++q;
    }
    if (q == digits || q - digits > 10 || value > indexLimit_) {
        return nullptr;
    }
    index = static_cast<std::uint32_t>(value);
    return q;
}

void AsciiChunk::parseOtherLine() {
    const PlyElement& element = context_.header.elements[element_];
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
        if (element.properties[i].isList) {
            skipList(i);
        } else {
            skipValue(i, element.properties[i].type, 0);
        }
    }
}

void AsciiChunk::skipList(std::size_t property) {
    const PlyProperty& list = context_.header.elements[element_].properties[property];
    const std::int64_t count = parseInteger(property, list.countType, 1);
    if (count < 0) {
        fail("negative list count " + std::to_string(count) + " (property " + list.name + ")");
    }
    for (auto k = static_cast<std::uint64_t>(count); k > 0; --k) {
        skipValue(property, list.type, k);
    }
}

void AsciiChunk::finishLine() {
    skipBlanks();
    if (p_ == end_) {
        return;
    }
    if (*p_ != '\n') {
        failTooMany();
    }
    ++p_;
}

// The lines after the last element are not the model's: they are only looked at for a byte
// that is not blank, up to the first one, never parsed.
void AsciiChunk::checkTrailing() {
    if (line_ == linesToRead_) {
        trailingBegin_ = static_cast<std::size_t>(p_ - begin_);
    }
    for (; p_ < end_; ++p_) {
        if (*p_ != '\n' && !isLineBlank(*p_)) {
            trailingText_ = true;
            return;
        }
    }
}

const char* AsciiChunk::tokenStart(std::size_t property, std::uint64_t itemsLeft) {
    skipBlanks();
    if (p_ == end_ || *p_ == '\n') {
        failTooFew(property, itemsLeft);
    }
    return p_;
}

float AsciiChunk::parseFloat32(std::size_t property) {
    const char* token = tokenStart(property, 0);
    float value = 0.0F;
    const auto [next, error] = parseDecimal(token, end_, value);
    if (error != std::errc() || !atDelimiter(next)) {
        failNotNumber(property, token, "a number");
    }
    p_ = next;
    ++values_;
    return value;
}

double AsciiChunk::parseFloat64(std::size_t property) {
    const char* token = tokenStart(property, 0);
    double value = 0.0;
    const auto [next, error] = parseDecimal(token, end_, value);
    if (error != std::errc() || !atDelimiter(next)) {
        failNotNumber(property, token, "a number");
    }
    p_ = next;
    ++values_;
    return value;
}

std::int64_t AsciiChunk::parseInteger(std::size_t property, PlyScalarType type,
                                      std::uint64_t itemsLeft) {
    const char* token = tokenStart(property, itemsLeft);
    const char* q = token;
    const bool negative = *q == '-';
    if (negative || *q == '+') {
        ++q;
    }
    // Indices are most of an ascii mesh's tokens, so digits are read here, eight at a time
    // where the buffer allows; more than 18 digits cannot be in range for any PLY integer
    // type anyway.
    const char* digits = q;
    std::uint64_t magnitude = 0;
    while (end_ - q >= 8 && q - digits < 16) {
        std::uint64_t word = 0;
        std::memcpy(&word, q, 8);
        const std::size_t run = leadingDigits(word);
        if (run == 0) {
            break;
        }
        magnitude = magnitude * kPowersOfTen[run] + digitValue(word, run);
        q += run;
        if (run < 8) {
            break;
        }
    }
    while (q < end_ && static_cast<unsigned char>(*q - '0') < 10 && q - digits < 19) {
        magnitude = magnitude * 10 + static_cast<unsigned char>(*q - '0');
        ++q;
    }
    const bool tooLong = q < end_ && static_cast<unsigned char>(*q - '0') < 10;
    while (q < end_ && static_cast<unsigned char>(*q - '0') < 10) {
        ++q;
    }
    if (q == digits || !atDelimiter(q)) {
        failNotNumber(property, token, "an integer");
    }
    const std::int64_t value =
        negative ? -static_cast<std::int64_t>(magnitude) : static_cast<std::int64_t>(magnitude);
    if (tooLong || value < minimumOf(type) || value > maximumOf(type)) {
        fail("value " + quoteToken(token, end_) + " is out of range for " + scalarTypeName(type) +
             " (property " + context_.header.elements[element_].properties[property].name + ")");
    }
    p_ = q;
    ++values_;
    return value;
}

float AsciiChunk::parseKept(std::size_t property) {
    const PlyScalarType type = context_.header.elements[element_].properties[property].type;
    skipBlanks();
    const char* token = p_;
    float value = 0.0F;
    if (type == PlyScalarType::Float32) {
        value = parseFloat32(property);
    } else if (type == PlyScalarType::Float64) {
        value = static_cast<float>(parseFloat64(property));
    } else {
        value = static_cast<float>(parseInteger(property, type, 0)) /
                context_.layout.vertexDivisors[property];
    }
    if (!std::isfinite(value)) {
        failNotFinite(property, token);
    }
    return value;
}

void AsciiChunk::skipValue(std::size_t property, PlyScalarType type, std::uint64_t itemsLeft) {
    if (type == PlyScalarType::Float32) {
        static_cast<void>(parseFloat32(property));
    } else if (type == PlyScalarType::Float64) {
        static_cast<void>(parseFloat64(property));
    } else {
        static_cast<void>(parseInteger(property, type, itemsLeft));
    }
}

void AsciiChunk::fail(const std::string& what) const {
    std::string where = context_.source + ": line " +
                        std::to_string(context_.header.headerLines + line_ + 1) + ": ";
    if (element_ < context_.header.elements.size()) {
        where += context_.header.elements[element_].name + " " + std::to_string(instance_) + ": ";
    }
    throw LoadError(where + what);
}

void AsciiChunk::failTooFew(std::size_t property, std::uint64_t itemsLeft) const {
    const std::vector<PlyProperty>& properties = context_.header.elements[element_].properties;
    std::uint64_t expected = values_ + (itemsLeft > 0 ? itemsLeft : 1);
    bool exact = true;
    for (std::size_t i = property + 1; i < properties.size(); ++i) {
        expected += 1;
        exact = exact && !properties[i].isList;
    }
    if (itemsLeft == 0 && properties[property].isList) {
        exact = false;
    }
    fail(std::string("too few values on the line: expected ") + (exact ? "" : "at least ") +
         std::to_string(expected) + ", found " + std::to_string(values_));
}

void AsciiChunk::failTooMany() {
    std::size_t found = values_;
    const char* extra = p_;
    while (p_ < end_ && *p_ != '\n') {
        ++found;
        while (p_ < end_ && !atDelimiter(p_)) {
            ++p_;
        }
        skipBlanks();
    }
    fail("too many values on the line: expected " + std::to_string(values_) + ", found " +
         std::to_string(found) + " (first extra value " + quoteToken(extra, end_) + ")");
}

void AsciiChunk::failNotNumber(std::size_t property, const char* token, const char* kind) const {
    const std::string& name = context_.header.elements[element_].properties[property].name;
    if (*token == '\0') {
        fail("NUL byte where a value was expected (property " + name + ")");
    }
    fail(quoteToken(token, end_) + " is not " + kind + " (property " + name + ")");
}

void AsciiChunk::failNotFinite(std::size_t property, const char* token) const {
    const std::string& name = context_.header.elements[element_].properties[property].name;
    // A number too large for a float (1e39) is not "not a number": say what is wrong with it.
    const char* digits = *token == '+' ? token + 1 : token;
    const char* stop = digits;
    while (stop < end_ && *stop != '\0' && !isLineBlank(*stop) && *stop != '\n') {
        ++stop;
    }
    double value = 0.0;
    const auto [last, error] = std::from_chars(digits, stop, value);
    if (last == stop && (error == std::errc::result_out_of_range ||
                         (error == std::errc() && std::isfinite(value)))) {
        fail("property " + name + " is out of the float range (at most about 3.4e38 either way): " +
             quoteToken(token, end_));
    }
    fail("property " + name + " is not a finite number: " + quoteToken(token, end_));
}

}  // namespace igstudio
