#include "core/formats/mesh_writers.hpp"

#include <bit>
#include <charconv>
#include <cstring>
#include <set>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/formats/output_formats.hpp"
#include "core/load_error.hpp"
#include "core/normals.hpp"
#include "core/ply/ply_writer.hpp"
#include "core/write_error.hpp"

namespace igstudio {
namespace {

void checkValid(const Mesh& mesh) {
    const std::string problem = describeInvalidMesh(mesh);
    if (!problem.empty()) {
        throw std::invalid_argument("cannot write an invalid mesh: " + problem);
    }
}

// Shortest text that reads back as the same float.
void put(std::string& line, float value) {
    char text[32];
    const auto result = std::to_chars(text, text + sizeof(text), value);
    line += ' ';
    line.append(text, result.ptr);
}

void putLittleEndian(std::ostream& out, std::uint32_t value) {
    const char bytes[4] = {
        static_cast<char>(value & 0xFFU), static_cast<char>((value >> 8U) & 0xFFU),
        static_cast<char>((value >> 16U) & 0xFFU), static_cast<char>((value >> 24U) & 0xFFU)};
    out.write(bytes, 4);
}

// The material of texture `texture` of a mesh (-1: none, the colours alone).
std::string materialName(int texture) {
    return texture < 0 ? std::string("plain") : "texture" + std::to_string(texture);
}

// An OBJ with its .mtl and images, every file replacing its target only once all are written.
void writeObjWithImages(const Mesh& mesh, const std::filesystem::path& file,
                        const std::vector<ExportedImage>& images) {
    const std::filesystem::path folder = file.parent_path();
    const std::string library = materialLibraryName(file);
    const std::vector<std::string> names = exportedImageNames(file, images);
    std::vector<AtomicFileContents> files;
    for (std::size_t i = 0; i < images.size(); ++i) {
        if (!names[i].empty()) {
            files.push_back({folder / names[i], [&image = images[i]](std::ostream& out) {
                                 out.write(image.bytes.data(),
                                           static_cast<std::streamsize>(image.bytes.size()));
                             }});
        }
    }
    files.push_back({folder / library, [&](std::ostream& out) { writeMtl(mesh, names, out); }});
    // The OBJ last: once it names its library, the library and images are in place.
    files.push_back({file, [&](std::ostream& out) { writeObj(mesh, out, library); }});
    writeFilesAtomically(files);
}

void putLittleEndian(std::ostream& out, float value) {
    putLittleEndian(out, std::bit_cast<std::uint32_t>(value));
}

}  // namespace

void writeObj(const Mesh& mesh, std::ostream& out, const std::string& materialLibrary) {
    checkValid(mesh);
    out << "# written by igstudio\n";
    if (!materialLibrary.empty()) {
        out << "mtllib " << materialLibrary << "\n";
    }
    std::string line;
    for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
        line.clear();
        line.append("v");
        for (int c = 0; c < 3; ++c) {
            put(line, mesh.positions[i][c]);
        }
        if (mesh.hasColors()) {
            for (int c = 0; c < 3; ++c) {
                put(line, mesh.colors[i][c]);
            }
        }
        line += '\n';
        out << line;
    }
    for (const glm::vec2& uv : mesh.texcoords) {
        line.clear();
        line.append("vt");
        put(line, uv.x);
        put(line, uv.y);
        line += '\n';
        out << line;
    }
    for (const glm::vec3& normal : mesh.normals) {
        line.clear();
        line.append("vn");
        for (int c = 0; c < 3; ++c) {
            put(line, normal[c]);
        }
        line += '\n';
        out << line;
    }
    std::size_t range = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        const glm::uvec3& triangle = mesh.triangles[t];
        if (!materialLibrary.empty()) {
            if (mesh.materialRanges.empty() && t == 0) {
                out << "usemtl " << materialName(0) << "\n";
            } else if (range < mesh.materialRanges.size() &&
                       mesh.materialRanges[range].firstTriangle == t) {
                out << "usemtl " << materialName(mesh.materialRanges[range].texture) << "\n";
                ++range;
            }
        }
        line.clear();
        line.append("f");
        for (int c = 0; c < 3; ++c) {
            const std::string index = std::to_string(std::uint64_t{triangle[c]} + 1);
            line += ' ';
            line += index;
            if (mesh.hasTexcoords() || mesh.hasNormals()) {
                line += '/';
                if (mesh.hasTexcoords()) {
                    line += index;
                }
                if (mesh.hasNormals()) {
                    line += '/';
                    line += index;
                }
            }
        }
        line += '\n';
        out << line;
    }
    for (const glm::uvec2& segment : mesh.lines) {
        line.clear();
        line.append("l ");
        line += std::to_string(std::uint64_t{segment.x} + 1);
        line += ' ';
        line += std::to_string(std::uint64_t{segment.y} + 1);
        line += '\n';
        out << line;
    }
}

void writeMtl(const Mesh& mesh, const std::vector<std::string>& imageNames, std::ostream& out) {
    std::set<int> textures;
    for (const MaterialRange& range : mesh.materialRanges) {
        textures.insert(range.texture);
    }
    if (textures.empty()) {
        textures.insert(0);
    }
    out << "# written by igstudio\n";
    for (const int texture : textures) {
        // White, so that the image (or the vertex colours) are the colour as they are.
        out << "newmtl " << materialName(texture) << "\nKd 1 1 1\n";
        if (texture >= 0 && static_cast<std::size_t>(texture) < imageNames.size() &&
            !imageNames[static_cast<std::size_t>(texture)].empty()) {
            out << "map_Kd " << imageNames[static_cast<std::size_t>(texture)] << "\n";
        }
    }
}

std::string materialLibraryName(const std::filesystem::path& obj) {
    return obj.stem().string() + ".mtl";
}

std::vector<std::string> exportedImageNames(const std::filesystem::path& obj,
                                            const std::vector<ExportedImage>& images) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < images.size(); ++i) {
        std::string name;
        if (!images[i].bytes.empty()) {
            name = obj.stem().string();
            name += "-texture";
            if (images.size() > 1) {
                name += '-';
                name += std::to_string(i);
            }
            name += images[i].suffix;
        }
        names.push_back(std::move(name));
    }
    return names;
}

void writeStl(const Mesh& mesh, std::ostream& out) {
    checkValid(mesh);
    if (mesh.triangles.size() > 0xFFFFFFFFULL) {
        throw std::invalid_argument("a binary STL holds at most 2^32 - 1 triangles");
    }
    char header[80] = {};
    const char title[] = "binary STL written by igstudio";
    std::memcpy(header, title, sizeof(title) - 1);
    out.write(header, sizeof(header));
    putLittleEndian(out, static_cast<std::uint32_t>(mesh.triangles.size()));
    const std::vector<glm::vec3> normals = faceNormals(mesh);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int c = 0; c < 3; ++c) {
            putLittleEndian(out, normals[t][c]);
        }
        for (int corner = 0; corner < 3; ++corner) {
            const glm::vec3& position = mesh.positions[mesh.triangles[t][corner]];
            for (int c = 0; c < 3; ++c) {
                putLittleEndian(out, position[c]);
            }
        }
        out.write("\0\0", 2);
    }
}

void writeMeshFile(const Mesh& mesh, const std::filesystem::path& file, bool asciiPly,
                   const std::vector<ExportedImage>& images) {
    const std::optional<OutputFormat> format = outputFormatOf(file.string(), OutputCommand::Export);
    if (format) {
        switch (format->writer) {
            case OutputWriter::Ply:
                writePly(mesh, file, asciiPly ? PlyFormat::Ascii : PlyFormat::BinaryLittleEndian);
                return;
            case OutputWriter::Obj:
                if (mesh.hasTexcoords() && !images.empty()) {
                    writeObjWithImages(mesh, file, images);
                } else {
                    writeFileAtomically(file, [&](std::ostream& out) { writeObj(mesh, out); });
                }
                return;
            case OutputWriter::Stl:
                if (mesh.triangles.empty()) {
                    // An empty STL would load as nothing, not as the points it was meant to keep.
                    throw LoadError(file.string() +
                                    ": cannot export: an STL holds only triangles and " +
                                    "this mesh has none (" + std::to_string(mesh.vertexCount()) +
                                    " vertices, a point cloud): export it as .ply or .obj");
                }
                writeFileAtomically(file, [&](std::ostream& out) { writeStl(mesh, out); });
                return;
            default:
                break;  // the table's export rows are the three above
        }
    }
    throw WriteError(file.string() + ": cannot export to '" + file.extension().string() +
                     "': the suffix must be " + outputSuffixList(OutputCommand::Export, " or "));
}

}  // namespace igstudio
