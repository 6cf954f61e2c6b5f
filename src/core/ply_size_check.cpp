#include "core/ply_size_check.hpp"

#include <cstdint>

#include "core/load_error.hpp"

namespace igstudio {

std::size_t minimumInstanceBytes(const PlyElement& element, PlyFormat format) {
    std::size_t bytes = 0;
    for (const PlyProperty& property : element.properties) {
        if (format == PlyFormat::Ascii) {
            bytes += 2;  // one digit and one separator or line end, even for an empty list
        } else {
            bytes += scalarSize(property.isList ? property.countType : property.type);
        }
    }
    return bytes;
}

void checkDeclaredCounts(const PlyHeader& header, std::size_t fileSize,
                         const std::string& sourceName, std::size_t lastElement) {
    const std::uint64_t available = fileSize - header.dataOffset;
    // The last ascii line may end without a line break.
    const std::uint64_t limit = available + (header.format == PlyFormat::Ascii ? 1 : 0);
    std::uint64_t needed = 0;
    for (std::size_t i = 0; i <= lastElement && i < header.elements.size(); ++i) {
        const PlyElement& element = header.elements[i];
        const std::string where = sourceName + ": line " + std::to_string(element.headerLine) +
                                  ": element " + element.name + " " +
                                  std::to_string(element.count) + ": ";
        if (element.count > 0 && element.properties.empty()) {
            throw LoadError(where + "the element has no properties");
        }
        const std::uint64_t each = minimumInstanceBytes(element, header.format);
        if (each > 0 && element.count > (limit - needed) / each) {
            throw LoadError(where + "the file is too small for the declared counts: " +
                            std::to_string(element.count) + " instances of at least " +
                            std::to_string(each) + " bytes, but only " + std::to_string(available) +
                            " bytes follow the header");
        }
        needed += element.count * each;
    }
}

}  // namespace igstudio
