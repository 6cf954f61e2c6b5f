#include "core/ply/ply_reader.hpp"

#include <optional>
#include <span>
#include <string>

#include "core/load_error.hpp"
#include "core/ply/ply_ascii.hpp"
#include "core/ply/ply_binary.hpp"
#include "core/ply/ply_body.hpp"
#include "core/ply/ply_layout.hpp"
#include "core/ply/ply_mapped_file.hpp"
#include "core/ply/ply_memory.hpp"
#include "core/ply/ply_size_check.hpp"
#include "core/polygon_triangulation.hpp"

namespace igstudio {
namespace {

// Reserves the mesh arrays from the header; only called once the file is known to be big
// enough for what is reserved.
void reserveMesh(const PlyMeshLayout& layout, std::size_t vertexSlots, std::size_t triangleSlots,
                 bool verticesOnly, Mesh& mesh) {
    reserveWithHugePages(mesh.positions, vertexSlots);
    if (verticesOnly) {
        return;
    }
    if (layout.hasNormals) {
        reserveWithHugePages(mesh.normals, vertexSlots);
    }
    if (layout.hasColors) {
        reserveWithHugePages(mesh.colors, vertexSlots);
    }
    if (layout.hasTexcoords) {
        reserveWithHugePages(mesh.texcoords, vertexSlots);
    }
    reserveWithHugePages(mesh.triangles, triangleSlots);
}

std::string shortageNote(const PlyHeader& header, std::size_t element) {
    return " (line " + std::to_string(header.elements[element].headerLine) + " declares " +
           std::to_string(header.elements[element].count) + " " + header.elements[element].name +
           ", more than the file can hold)";
}

// Bytes after the last element are not read: one warning that says where they start and how
// many there are. Most often a text tool's newline, or a face more than the header counts.
std::string trailingWarning(std::span<const char> bytes, const std::string& source,
                            const PlyTrailingBytes& trailing) {
    const std::size_t ignored = bytes.size() - trailing.offset;
    if (trailing.line == 0 && ignored == 1 && bytes[trailing.offset] == '\n') {
        return source + ": ignored one newline after the binary body (byte " +
               std::to_string(trailing.offset) + "); a binary PLY file ends with its last element";
    }
    std::string where = source + ": byte " + std::to_string(trailing.offset);
    if (trailing.line != 0) {
        where += " (line " + std::to_string(trailing.line) + ")";
    }
    return where + ": " + std::to_string(ignored) + (ignored == 1 ? " byte" : " bytes") +
           " after the last element the header declares " + (ignored == 1 ? "was" : "were") +
           " not read";
}

FaceDropStats readBody(const PlyBodyContext& context, const PlyReadOptions& options,
                       const PlyCapacity& capacity) {
    const bool ascii = context.header.format == PlyFormat::Ascii;
    if (capacity.firstShortElement == kNoIndex) {
        const PlyThreading threading{options.threads, options.minBytesPerThread};
        return ascii ? readAsciiBody(context, threading) : readBinaryBody(context, threading);
    }
    // The data must run out somewhere; the body reader finds exactly where.
    try {
        static_cast<void>(ascii ? readAsciiBody(context, {1, 0}) : readBinaryBody(context, {1, 0}));
    } catch (const LoadError& error) {
        throw LoadError(error.what() + shortageNote(context.header, capacity.firstShortElement));
    }
    throw LoadError(context.source + ": the file is too small for its header" +
                    shortageNote(context.header, capacity.firstShortElement));
}

PlyReadResult readBytes(std::span<const char> bytes, const std::string& sourceName,
                        const PlyReadOptions& options, int fileDescriptor,
                        std::uint32_t indexBase = 0) {
    PlyReadResult result;
    result.header = parsePlyHeader(bytes, sourceName);
    if (options.afterHeader) {
        options.afterHeader();
    }
    const PlyHeader& header = result.header;
    const PlyMeshLayout layout = planMeshLayout(header, sourceName, options.verticesOnly);
    const std::size_t lastElement =
        options.verticesOnly ? layout.vertexElement : header.elements.size() - 1;
    const PlyCapacity capacity = checkDeclaredCounts(header, bytes.size(), sourceName, lastElement);
    const auto vertexSlots = static_cast<std::size_t>(capacity.instances[layout.vertexElement]);
    const auto triangleSlots =
        layout.faceElement == kNoIndex
            ? std::size_t{0}
            : static_cast<std::size_t>(capacity.instances[layout.faceElement]);
    reserveMesh(layout, vertexSlots, triangleSlots, options.verticesOnly, result.mesh);

    std::optional<PlyTrailingBytes> trailing;
    const PlyBodyContext context{
        bytes,          header,        layout,
        sourceName,     result.mesh,   PlyMeshTarget(result.mesh, layout, vertexSlots),
        vertexSlots,    triangleSlots, options.verticesOnly,
        fileDescriptor, indexBase,     &trailing};
    const FaceDropStats dropped = readBody(context, options, capacity);
    if (indexBase == 0 && numbersVerticesFromOne(dropped, result.mesh.triangles)) {
        // Rare enough (a few course files) that reading the body again costs nothing that
        // matters, and the fast paths stay free of any bookkeeping for it.
        const std::uint32_t vertexCount = layout.vertexCount;
        result.mesh = Mesh{};  // the second read's arrays take its place, not add to it
        PlyReadResult fromOne = readBytes(bytes, sourceName, options, fileDescriptor, 1);
        fromOne.warnings.insert(
            fromOne.warnings.begin(),
            sourceName +
                ": the faces number the vertices from 1 (no index is 0 and the largest is " +
                std::to_string(vertexCount) +
                ", the vertex count): read them as 1-based, every index minus one");
        return fromOne;
    }
    triangulateConcavePolygons(result.mesh.positions, result.mesh.triangles, dropped.polygons);
    if (header.byteOrderMark) {
        result.warnings.push_back(sourceName +
                                  ": skipped a UTF-8 byte order mark before 'ply' (bytes 0-2)");
    }
    for (const PlyHeaderLine& line : header.skippedLines) {
        result.warnings.push_back(sourceName + ": line " + std::to_string(line.number) +
                                  ": skipped a header line that is no PLY keyword: '" + line.text +
                                  "'");
    }
    if (trailing) {
        result.warnings.push_back(trailingWarning(bytes, sourceName, *trailing));
    }

    result.droppedFaces = dropped.outOfRange + dropped.degenerate;
    if (layout.faceStrips) {
        // A strip's triangles are kept or dropped one by one, so they are its faces.
        result.faceCount = result.mesh.triangles.size() + result.droppedFaces;
    } else if (layout.faceElement != kNoIndex) {
        result.faceCount = header.elements[layout.faceElement].count;
    }
    for (std::string warning : {dropped.outOfRangeWarning(sourceName, layout.vertexCount),
                                dropped.degenerateWarning(sourceName)}) {
        if (!warning.empty()) {
            result.warnings.push_back(std::move(warning));
        }
    }
    return result;
}

}  // namespace

PlyReadResult readPlyFromMemory(std::span<const char> bytes, const std::string& sourceName,
                                const PlyReadOptions& options) {
    return readBytes(bytes, sourceName, options, -1);
}

PlyReadResult readPly(const std::filesystem::path& file, const PlyReadOptions& options) {
    const MappedFile mapped(file);
    PlyReadResult result;
    try {
        result = readBytes(mapped.bytes(), file.string(), options, mapped.descriptor());
    } catch (const LoadError&) {
        // A body error on a file that shrank meanwhile is the change, not the file's content.
        mapped.checkUnchanged();
        throw;
    }
    mapped.checkUnchanged();
    result.warnings.insert(result.warnings.begin(), mapped.warnings().begin(),
                           mapped.warnings().end());
    return result;
}

std::vector<glm::vec3> readPlyPoints(const std::filesystem::path& file) {
    PlyReadOptions options;
    options.verticesOnly = true;
    return std::move(readPly(file, options).mesh.positions);
}

}  // namespace igstudio
