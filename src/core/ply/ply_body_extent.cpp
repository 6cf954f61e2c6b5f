#include "core/ply/ply_body_extent.hpp"

#include <algorithm>
#include <bit>
#include <cstring>
#include <limits>

#include "core/ply/ply_binary_values.hpp"
#include "core/ply/ply_size_check.hpp"

namespace igstudio {
namespace {

// Lists longer than this on average are not what real models hold (faces of 3 or 4, a few
// polygons of dozens); it bounds what a stream may send, not what a list may hold.
constexpr std::uint64_t kTypicalListItems = 255;
// The longest ascii number worth writing ("-1.2345678901234567e-308" and blanks).
constexpr std::uint64_t kAsciiValueBytes = 40;
// Room for one long polygon or unusual spacing on top of the per-instance figures.
constexpr std::uint64_t kMarginBytes = std::uint64_t{16} << 20;

std::uint64_t saturatingAdd(std::uint64_t a, std::uint64_t b) {
    return a > std::numeric_limits<std::uint64_t>::max() - b
               ? std::numeric_limits<std::uint64_t>::max()
               : a + b;
}

std::uint64_t saturatingMultiply(std::uint64_t a, std::uint64_t b) {
    return b != 0 && a > std::numeric_limits<std::uint64_t>::max() / b
               ? std::numeric_limits<std::uint64_t>::max()
               : a * b;
}

std::uint64_t largestInstanceBytes(const PlyElement& element, PlyFormat format) {
    std::uint64_t bytes = format == PlyFormat::Ascii ? 1 : 0;  // the line break
    for (const PlyProperty& property : element.properties) {
        if (format == PlyFormat::Ascii) {
            bytes += kAsciiValueBytes * (property.isList ? kTypicalListItems + 1 : 1);
        } else if (property.isList) {
            bytes += scalarSize(property.countType) + scalarSize(property.type) * kTypicalListItems;
        } else {
            bytes += scalarSize(property.type);
        }
    }
    return bytes;
}

std::int64_t loadCount(const char* p, PlyScalarType type, PlyFormat format) {
    const bool swap =
        (format == PlyFormat::BinaryBigEndian) != (std::endian::native == std::endian::big);
    return swap ? loadInteger<true>(p, type) : loadInteger<false>(p, type);
}

}  // namespace

PlyBodyExtent::PlyBodyExtent(const PlyHeader& header) : header_(header), allowed_(kMarginBytes) {
    for (const PlyElement& element : header.elements) {
        smallest_ = saturatingAdd(
            smallest_,
            saturatingMultiply(element.count, minimumInstanceBytes(element, header.format)));
        allowed_ = saturatingAdd(
            allowed_,
            saturatingMultiply(element.count, largestInstanceBytes(element, header.format)));
    }
}

std::optional<std::size_t> PlyBodyExtent::scan(std::span<const char> body) {
    if (!end_) {
        end_ = header_.format == PlyFormat::Ascii ? scanAscii(body) : scanBinary(body);
    }
    return end_;
}

std::optional<std::size_t> PlyBodyExtent::scanAscii(std::span<const char> body) {
    while (element_ < header_.elements.size()) {
        if (instance_ == header_.elements[element_].count) {
            ++element_;
            instance_ = 0;
            continue;
        }
        // A line longer than a block is searched once, not again from its start each time.
        const std::size_t from = std::max(position_, searched_);
        const void* lineEnd = std::memchr(body.data() + from, '\n', body.size() - from);
        if (lineEnd == nullptr) {
            searched_ = body.size();
            return std::nullopt;
        }
        position_ = static_cast<std::size_t>(static_cast<const char*>(lineEnd) - body.data()) + 1;
        ++instance_;
    }
    return position_;
}

bool PlyBodyExtent::skipBinaryInstance(std::span<const char> body, const PlyElement& element) {
    std::size_t at = position_;
    for (const PlyProperty& property : element.properties) {
        if (!property.isList) {
            at += scalarSize(property.type);
            continue;
        }
        const std::size_t countBytes = scalarSize(property.countType);
        if (body.size() - std::min(at, body.size()) < countBytes) {
            return false;
        }
        const std::int64_t count = loadCount(body.data() + at, property.countType, header_.format);
        if (count < 0) {
            // Not a body this header describes; the reader says so, at this byte.
            element_ = header_.elements.size();
            return true;
        }
        at += countBytes + static_cast<std::size_t>(count) * scalarSize(property.type);
    }
    if (at > body.size()) {
        return false;
    }
    position_ = at;
    return true;
}

std::optional<std::size_t> PlyBodyExtent::scanBinary(std::span<const char> body) {
    while (element_ < header_.elements.size()) {
        const PlyElement& element = header_.elements[element_];
        if (instance_ == element.count) {
            ++element_;
            instance_ = 0;
            continue;
        }
        const bool fixedSize = std::none_of(element.properties.begin(), element.properties.end(),
                                            [](const PlyProperty& p) { return p.isList; });
        if (fixedSize) {
            // Whole instances at once: a million vertices are one step, not a million.
            const std::uint64_t each = minimumInstanceBytes(element, header_.format);
            const std::uint64_t available =
                (body.size() - position_) / std::max<std::uint64_t>(each, 1);
            const std::uint64_t taken = std::min(available, element.count - instance_);
            position_ += static_cast<std::size_t>(taken * each);
            instance_ += taken;
            if (instance_ < element.count) {
                return std::nullopt;
            }
            continue;
        }
        if (!skipBinaryInstance(body, element)) {
            return std::nullopt;
        }
        ++instance_;
    }
    return position_;
}

}  // namespace igstudio
