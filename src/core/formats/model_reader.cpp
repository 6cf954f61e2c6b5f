#include "core/formats/model_reader.hpp"

#include <algorithm>
#include <cctype>
#include <string_view>

#include "core/formats/gltf_reader.hpp"
#include "core/formats/obj_reader.hpp"
#include "core/formats/off_reader.hpp"
#include "core/formats/stl_reader.hpp"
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

bool startsWithPly(std::span<const char> bytes) {
    const std::string_view text(bytes.data(), bytes.size());
    return text.starts_with("ply\n") || text.starts_with("ply\r") || text == "ply";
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
    // A binary STL has no magic number: its size decides, unless the suffix names another format.
    const bool otherSuffix = named && *named != ModelFormat::Stl;
    if (hasBinaryStlSize(bytes) && !otherSuffix) {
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

ModelReadResult readBytes(std::span<const char> bytes, const std::string& source) {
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
            return fromPly(std::move(ply));
        }
    }
    // PLY reads its file itself: threads and block reads from the open file.
    return fromPly(readPly(file));
}

}  // namespace igstudio
