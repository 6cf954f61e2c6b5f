#include "app/launcher/info_command.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/formats/model_reader.hpp"
#include "core/load_error.hpp"
#include "core/mesh.hpp"
#include "core/ply/ply_reader.hpp"

namespace igstudio {
namespace {

constexpr const char* kUsage =
    "usage: igstudio info FILE\n"
    "Describes a model file (PLY, OBJ, STL, OFF, glTF: format, counts, bounding box; a PLY's\n"
    "elements and properties) and times its loading.\n";

std::string shortest(float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return {text, result.ptr};
}

// Appends each piece in turn; building lines with operator+ on short literals trips a GCC 12
// -Wrestrict false positive.
template <class... Pieces>
void appendLine(std::string& out, const Pieces&... pieces) {
    (out.append(pieces), ...);
    out += '\n';
}

// The `format:` line: the PLY encoding, else ascii or binary_little_endian (every binary
// format igstudio reads besides PLY is little endian).
std::string encodingName(const ModelReadResult& result) {
    if (result.plyHeader) {
        return formatName(result.plyHeader->format);
    }
    return result.binary ? "binary_little_endian" : "ascii";
}

void printReport(const std::string& file, const ModelReadResult& result, double seconds,
                 std::uintmax_t bytes) {
    const Mesh& mesh = result.mesh;
    std::string out;
    appendLine(out, "file: ", file);
    appendLine(out, "type: ", modelFormatName(result.format));
    appendLine(out, "format: ", encodingName(result));
    appendLine(out, "vertices: ", std::to_string(mesh.vertexCount()));
    // Faces the reader dropped (with a warning) are counted apart, so that the faces kept and
    // the triangles they give agree.
    appendLine(out, "faces: ", std::to_string(result.faceCount),
               result.droppedFaces == 0 ? std::string()
                                        : " (" + std::to_string(result.droppedFaces) + " dropped)");
    appendLine(out, "triangles: ", std::to_string(mesh.triangleCount()));
    const Bounds bounds = computeBounds(mesh);
    std::string box;
    for (const glm::vec3& corner : {bounds.min, bounds.max}) {
        for (int c = 0; c < 3; ++c) {
            box += ' ';
            box += shortest(corner[c]);
        }
    }
    appendLine(out, "bbox:", box);
    appendLine(out, "normals: ", mesh.hasNormals() ? "yes" : "no");
    // Colours spread from the materials are the mesh's, but not the file's vertex colours.
    appendLine(out, "colors: ",
               !mesh.hasColors()        ? "no"
               : result.materialColours ? "no (the materials' colours, per vertex)"
                                        : "yes");
    appendLine(out, "texcoords: ", mesh.hasTexcoords() ? "yes" : "no");
    // Named, not decoded: info reads no image.
    for (const ModelTexture& texture : result.textures) {
        appendLine(out, "texture: ", texture.origin);
    }
    if (result.mesh.materialRanges.size() > 1) {
        appendLine(out, "material ranges: ", std::to_string(result.mesh.materialRanges.size()));
    }
    const PlyHeader noHeader;
    const PlyHeader& header = result.plyHeader ? *result.plyHeader : noHeader;
    for (const std::string& comment : header.comments) {
        appendLine(out, "comment ", comment);
    }
    for (const std::string& info : header.objInfo) {
        appendLine(out, "obj_info ", info);
    }
    for (const PlyElement& element : header.elements) {
        appendLine(out, "element ", element.name, " ", std::to_string(element.count));
        for (const PlyProperty& property : element.properties) {
            if (property.isList) {
                appendLine(out, "  property list ", scalarTypeName(property.countType), " ",
                           scalarTypeName(property.type), " ", property.name);
            } else {
                appendLine(out, "  property ", scalarTypeName(property.type), " ", property.name);
            }
        }
    }
    const double megabytes = static_cast<double>(bytes) / 1e6;
    char timing[96];
    // Three significant digits: a small file read fast is a fraction of a MB/s, not 0.
    std::snprintf(timing, sizeof(timing), "load: %.1f ms (%.3g MB/s)", seconds * 1e3,
                  seconds > 0 ? megabytes / seconds : 0.0);
    appendLine(out, timing);
    std::cout << out;
}

}  // namespace

int runInfoCommand(const std::vector<std::string>& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << kUsage;
        return 0;
    }
    if (args.size() != 1 || (args[0].size() > 1 && args[0][0] == '-')) {
        std::cerr << "igstudio: info takes exactly one model file\n" << kUsage;
        return 2;
    }
    const std::string& file = args[0];
    try {
        const auto start = std::chrono::steady_clock::now();
        const ModelReadResult result = loadModel(file);
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        for (const std::string& warning : result.warnings) {
            std::cerr << "igstudio: warning: " << warning << "\n";
        }
        std::error_code error;
        const std::uintmax_t size = std::filesystem::file_size(file, error);
        // A .gltf's buffers and images are read too: the rate counts them.
        printReport(file, result, elapsed.count(), (error ? 0 : size) + result.externalBytes);
    } catch (const LoadError& error) {
        std::cerr << "igstudio: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace igstudio
