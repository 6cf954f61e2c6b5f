#include "core/ply/ply_size_check.hpp"

#include <algorithm>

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

PlyCapacity checkDeclaredCounts(const PlyHeader& header, std::size_t fileSize,
                                const std::string& sourceName, std::size_t lastElement) {
    const std::uint64_t available = fileSize - header.dataOffset;
    // The last ascii line may end without a line break.
    const std::uint64_t limit = available + (header.format == PlyFormat::Ascii ? 1 : 0);
    std::uint64_t needed = 0;
    PlyCapacity capacity;
    for (std::size_t i = 0; i < header.elements.size(); ++i) {
        const PlyElement& element = header.elements[i];
        if (i > lastElement || capacity.firstShortElement != kNoIndex) {
            capacity.instances.push_back(0);
            continue;
        }
        if (element.count > 0 && element.properties.empty()) {
            throw LoadError(sourceName + ": line " + std::to_string(element.headerLine) +
                            ": element " + element.name + " declares " +
                            std::to_string(element.count) + " instances but no properties");
        }
        const std::uint64_t each = minimumInstanceBytes(element, header.format);
        const std::uint64_t fits = each == 0 ? element.count : (limit - needed) / each;
        if (element.count > fits) {
            capacity.firstShortElement = i;
        }
        capacity.instances.push_back(std::min(element.count, fits));
        needed += capacity.instances.back() * each;
    }
    return capacity;
}

}  // namespace igstudio
