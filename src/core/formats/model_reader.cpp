#include "core/formats/model_reader.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "core/formats/gltf_reader.hpp"
#include "core/formats/obj_reader.hpp"
#include "core/formats/off_reader.hpp"
#include "core/formats/stl_reader.hpp"
#include "core/formats/text_encoding.hpp"
#include "core/load_error.hpp"
#include "core/ply/ply_mapped_file.hpp"
#include "core/ply/ply_reader.hpp"

namespace igstudio {
namespace {

std::string lowerSuffix(const std::string& name) {
    std::string suffix = std::filesystem::path(name).extension().string();
    std::transform(suffix.begin(), suffix.end(), suffix.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return suffix;
}

std::string_view afterSpace(std::span<const char> bytes) {
    std::size_t i = 0;
    while (i < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[i])) != 0) {
        ++i;
    }
    return {bytes.data() + i, bytes.size() - i};
}

// After a UTF-8 byte order mark too, which the PLY header parser skips itself, so that the
// byte offsets of a binary body stay the file's.
bool startsWithPly(std::span<const char> bytes) {
    std::string_view text(bytes.data(), bytes.size());
    if (byteOrderMarkOf(bytes) == ByteOrderMark::Utf8) {
        text.remove_prefix(3);
    }
    return text.starts_with("ply\n") || text.starts_with("ply\r") || text == "ply";
}

// A binary STL has no magic number: its size decides, unless the suffix names another format.
bool binaryStlBySize(std::span<const char> bytes, std::optional<ModelFormat> named) {
    return hasBinaryStlSize(bytes) && (!named || *named == ModelFormat::Stl);
}

}  // namespace

const char* modelFormatName(ModelFormat format) {
    switch (format) {
        case ModelFormat::Ply:
            return "PLY";
        case ModelFormat::Obj:
            return "OBJ";
        case ModelFormat::Stl:
            return "STL";
        case ModelFormat::Off:
            return "OFF";
        case ModelFormat::Gltf:
            return "glTF";
    }
    return "?";
}

std::optional<ModelFormat> modelFormatOfSuffix(std::string_view suffix) {
    for (const ModelSuffix& known : kModelSuffixes) {
        if (std::equal(
                known.suffix.begin(), known.suffix.end(), suffix.begin(), suffix.end(),
                [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); })) {
            return known.format;
        }
    }
    return std::nullopt;
}

ModelFormat detectModelFormat(std::span<const char> bytes, const std::string& suffixHint,
                              const std::string& sourceName) {
    const std::string suffix = lowerSuffix(suffixHint);
    const std::optional<ModelFormat> named = modelFormatOfSuffix(suffix);
    // Magic numbers and sizes first: they cannot be mistaken.
    if (startsWithPly(bytes)) {
        return ModelFormat::Ply;
    }
    if (isGlb(bytes)) {
        return ModelFormat::Gltf;
    }
    if (binaryStlBySize(bytes, named)) {
        return ModelFormat::Stl;
    }
    const std::string_view text = afterSpace(bytes);
    if (text.starts_with("{")) {
        return ModelFormat::Gltf;
    }
    if (text.starts_with("solid") || named == ModelFormat::Stl) {
        return ModelFormat::Stl;
    }
    if (looksLikeOff(bytes)) {
        return ModelFormat::Off;
    }
    if (named == ModelFormat::Obj || looksLikeObj(bytes)) {
        return ModelFormat::Obj;
    }
    if (named) {
        return *named;  // its reader says what is wrong with the start of the file
    }
    throw LoadError(sourceName +
                    ": not a model file igstudio reads: neither PLY, OBJ, STL, OFF nor glTF by "
                    "its content" +
                    (suffix.empty() ? std::string() : " or its suffix '" + suffix + "'"));
}

namespace {

ModelReadResult fromPly(PlyReadResult ply) {
    ModelReadResult result;
    result.mesh = std::move(ply.mesh);
    result.binary = ply.header.format != PlyFormat::Ascii;
    result.faceCount = ply.faceCount;
    result.droppedFaces = ply.droppedFaces;
    result.warnings = std::move(ply.warnings);
    result.plyHeader = std::move(ply.header);
    return result;
}

ModelReadResult readFormat(std::span<const char> bytes, const std::string& source) {
    switch (detectModelFormat(bytes, source, source)) {
        case ModelFormat::Ply:
            return fromPly(readPlyFromMemory(bytes, source));
        case ModelFormat::Obj:
            return readObj(bytes, source);
        case ModelFormat::Stl:
            return readStl(bytes, source);
        case ModelFormat::Off:
            return readOff(bytes, source);
        case ModelFormat::Gltf:
            return readGltf(bytes, source);
    }
    throw LoadError(source + ": unknown format");
}

// What a file that gave no vertex holds instead, as its reader saw it.
std::string whatTheFileHolds(const ModelReadResult& result, std::span<const char> bytes) {
    switch (result.format) {
        case ModelFormat::Ply: {
            if (!result.plyHeader) {
                break;
            }
            std::string elements;
            for (const PlyElement& element : result.plyHeader->elements) {
                elements += (elements.empty() ? "" : ", ") + std::string("element ") +
                            element.name + " " + std::to_string(element.count);
            }
            return "its header declares " + elements;
        }
        case ModelFormat::Stl:
            return result.binary ? "its header announces 0 triangles (bytes 80-83)"
                                 : "it has no facet";
        case ModelFormat::Off:
            return "its header declares 0 vertices";
        case ModelFormat::Gltf:
            return "none of the primitives of its scene has positions";
        case ModelFormat::Obj:
            break;
    }
    if (bytes.empty()) {
        return "the file is empty";
    }
    if (holdsControlBytes(bytes.first(std::min<std::size_t>(bytes.size(), 512)))) {
        // A macOS "._name.obj" resource fork, or any binary file given an .obj suffix.
        return "it holds " + describeBinaryStart(bytes) + ", not OBJ text";
    }
    return "it has no 'v' line";
}

// A file that gives no vertex is no model, whatever its reader made of it (tinyobjloader reads
// any bytes as an OBJ of no lines): it fails, saying what the file holds instead. A file of
// vertices and no faces is a point cloud.
ModelReadResult withVertices(ModelReadResult result, std::span<const char> bytes,
                             const std::string& source) {
    if (result.mesh.positions.empty()) {
        throw LoadError(source + ": no vertex: " + whatTheFileHolds(result, bytes));
    }
    return result;
}

ModelReadResult readBytes(std::span<const char> bytes, const std::string& source) {
    const ByteOrderMark mark = byteOrderMarkOf(bytes);
    if (mark == ByteOrderMark::None || startsWithPly(bytes) ||
        binaryStlBySize(bytes, modelFormatOfSuffix(lowerSuffix(source)))) {
        return withVertices(readFormat(bytes, source), bytes, source);
    }
    // Every text format: read past a UTF-8 mark, UTF-16 converted.
    const Utf8Text text(bytes, source);
    ModelReadResult result = readFormat(text.bytes(), source);
    result.warnings.insert(result.warnings.begin(),
                           mark == ByteOrderMark::Utf8
                               ? source + ": skipped a UTF-8 byte order mark (bytes 0-2)"
                               : source + ": read as " + encodingName(mark) +
                                     " text (by its byte order mark, bytes 0-1)");
    return withVertices(std::move(result), text.bytes(), source);
}

}  // namespace

ModelReadResult loadModelFromMemory(std::span<const char> bytes, const std::string& sourceName) {
    return readBytes(bytes, sourceName);
}

ModelReadResult loadModel(const std::filesystem::path& file) {
    const std::string source = file.string();
    {
        const MappedFile mapped(file);
        if (!startsWithPly(mapped.bytes())) {
            return readBytes(mapped.bytes(), source);
        }
        if (!mapped.isMapping()) {
            // A pipe or a device: already read, as far as its header declares, and it cannot
            // be read again.
            PlyReadResult ply = readPlyFromMemory(mapped.bytes(), source);
            ply.warnings.insert(ply.warnings.begin(), mapped.warnings().begin(),
                                mapped.warnings().end());
            return withVertices(fromPly(std::move(ply)), {}, source);
        }
    }
    // PLY reads its file itself: threads and block reads from the open file.
    return withVertices(fromPly(readPly(file)), {}, source);
}

}  // namespace igstudio
