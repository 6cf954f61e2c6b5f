#include "app/info_command.hpp"

#include <charconv>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "core/load_error.hpp"
#include "core/mesh.hpp"
#include "core/ply_reader.hpp"

namespace igstudio {
namespace {

constexpr const char* kUsage =
    "usage: igstudio info FILE.ply\n"
    "Describes a PLY file (format, elements, properties, counts, bounding box) and times\n"
    "its loading.\n";

std::string shortest(float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    return {text, result.ptr};
}

std::string propertyLine(const PlyProperty& property) {
    if (property.isList) {
        return "  property list " + scalarTypeName(property.countType) + " " +
               scalarTypeName(property.type) + " " + property.name;
    }
    return "  property " + scalarTypeName(property.type) + " " + property.name;
}

void printReport(const std::string& file, const PlyReadResult& result, double seconds,
                 std::uintmax_t bytes) {
    const Mesh& mesh = result.mesh;
    std::string out;
    out += "file: " + file + "\n";
    out += "format: " + formatName(result.header.format) + "\n";
    out += "vertices: " + std::to_string(mesh.vertexCount()) + "\n";
    out += "faces: " + std::to_string(result.faceCount) + "\n";
    out += "triangles: " + std::to_string(mesh.triangleCount()) + "\n";
    const Bounds bounds = computeBounds(mesh);
    out += "bbox:";
    for (const glm::vec3& corner : {bounds.min, bounds.max}) {
        for (int c = 0; c < 3; ++c) {
            out += " " + shortest(corner[c]);
        }
    }
    out += "\n";
    out += std::string("normals: ") + (mesh.hasNormals() ? "yes" : "no") + "\n";
    out += std::string("colors: ") + (mesh.hasColors() ? "yes" : "no") + "\n";
    out += std::string("texcoords: ") + (mesh.hasTexcoords() ? "yes" : "no") + "\n";
    for (const std::string& comment : result.header.comments) {
        out += "comment " + comment + "\n";
    }
    for (const std::string& info : result.header.objInfo) {
        out += "obj_info " + info + "\n";
    }
    for (const PlyElement& element : result.header.elements) {
        out += "element " + element.name + " " + std::to_string(element.count) + "\n";
        for (const PlyProperty& property : element.properties) {
            out += propertyLine(property) + "\n";
        }
    }
    const double megabytes = static_cast<double>(bytes) / 1e6;
    char timing[96];
    std::snprintf(timing, sizeof(timing), "load: %.1f ms (%.0f MB/s)\n", seconds * 1e3,
                  seconds > 0 ? megabytes / seconds : 0.0);
    out += timing;
    std::cout << out;
}

}  // namespace

int runInfoCommand(const std::vector<std::string>& args) {
    if (args.size() == 1 && (args[0] == "--help" || args[0] == "-h")) {
        std::cout << kUsage;
        return 0;
    }
    if (args.size() != 1 || (args[0].size() > 1 && args[0][0] == '-')) {
        std::cerr << "igstudio: info takes exactly one PLY file\n" << kUsage;
        return 2;
    }
    const std::string& file = args[0];
    try {
        const auto start = std::chrono::steady_clock::now();
        const PlyReadResult result = readPly(file);
        const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
        for (const std::string& warning : result.warnings) {
            std::cerr << "igstudio: warning: " << warning << "\n";
        }
        std::error_code error;
        const std::uintmax_t size = std::filesystem::file_size(file, error);
        printReport(file, result, elapsed.count(), error ? 0 : size);
    } catch (const LoadError& error) {
        std::cerr << "igstudio: " << error.what() << "\n";
        return 1;
    }
    return 0;
}

}  // namespace igstudio
