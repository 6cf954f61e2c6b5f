#include "core/formats/obj_reader.hpp"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/formats/span_stream.hpp"
#include "core/formats/text_encoding.hpp"
#include "core/formats/text_scanner.hpp"
#include "core/load_error.hpp"
#include "core/ply/ply_mapped_file.hpp"
#include "core/polygon_triangulation.hpp"

namespace igstudio {
namespace {

// One output vertex per distinct (position, texcoord, normal, colour source) corner.
struct CornerKey {
    int position, texcoord, normal, material;
    bool operator==(const CornerKey& other) const = default;
};
struct CornerHash {
    std::size_t operator()(const CornerKey& key) const {
        std::uint64_t hash = static_cast<std::uint32_t>(key.position);
        for (const int part : {key.texcoord, key.normal, key.material}) {
            hash = hash * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(part);
        }
        return static_cast<std::size_t>(hash ^ (hash >> 31));
    }
};

// tinyobjloader says "... (line 12.)"; igstudio says "FILE: line 12: ...".
std::string locatedMessage(const std::string& source, const std::string& text) {
    std::string first = text.substr(0, text.find('\n'));
    const std::size_t at = first.rfind("line ");
    if (at != std::string::npos) {
        std::size_t end = at + 5;
        while (end < first.size() && first[end] >= '0' && first[end] <= '9') {
            ++end;
        }
        if (end > at + 5) {
            return source + ": " + first.substr(at, end - at) + ": " + first;
        }
    }
    return source + ": " + first;
}

std::filesystem::path materialFolder(const std::string& source) {
    const std::filesystem::path parent = std::filesystem::path(source).parent_path();
    return parent.empty() ? std::filesystem::path(".") : parent;
}

// Files written on Windows name their images with '\' between folders ("map_Kd .\wall.jpg");
// POSIX reads that as part of the name. No image name in an .mtl is expected to hold a real
// backslash, so every one is a folder separator. (tinyobjloader itself already reads a '\' in
// "mtllib" as an escape, which cannot be undone here.)
std::string withForwardSlashes(std::string path) {
    std::replace(path.begin(), path.end(), '\\', '/');
    return path;
}

// The .mtl files an OBJ names, read as every text file is (past a byte order mark, UTF-16
// converted) and parsed by tinyobjloader, their image names handed back with their folder
// separators mended.
class MaterialLibraryReader : public tinyobj::MaterialReader {
  public:
    explicit MaterialLibraryReader(std::filesystem::path folder) : folder_(std::move(folder)) {}
    bool operator()(const std::string& name, std::vector<tinyobj::material_t>* materials,
                    std::map<std::string, int>* names, std::string* warnings,
                    std::string* error) override {
        const std::filesystem::path file = folder_ / name;
        if (!std::filesystem::is_regular_file(file)) {
            *warnings +=
                "the material file " + file.string() + " (mtllib) " +
                (std::filesystem::exists(file) ? "is not a regular file" : "does not exist") + "\n";
            return false;
        }
        const MappedFile mapped(file);
        const Utf8Text text(mapped.bytes(), file.string());
        SpanStream stream(text.bytes());
        tinyobj::LoadMtl(names, materials, &stream, warnings, error);
        for (tinyobj::material_t& material : *materials) {
            material.diffuse_texname = withForwardSlashes(material.diffuse_texname);
        }
        return true;
    }

  private:
    std::filesystem::path folder_;
};

struct ObjData {
    tinyobj::attrib_t attrib;
    std::vector<tinyobj::shape_t> shapes;
    std::vector<tinyobj::material_t> materials;
    std::string warnings;
};

ObjData parse(std::span<const char> bytes, const std::string& source) {
    ObjData data;
    std::string error;
    SpanStream stream(bytes);
    MaterialLibraryReader materials(materialFolder(source));
    // Polygons are split here, not by tinyobjloader, so that faces with bad indices can be
    // dropped before any of their corners is looked up.
    const bool ok = tinyobj::LoadObj(&data.attrib, &data.shapes, &data.materials, &data.warnings,
                                     &error, &stream, &materials, false, false);
    if (!ok || !error.empty()) {
        throw LoadError(locatedMessage(source, error.empty() ? "cannot be read as OBJ" : error));
    }
    return data;
}

bool inRange(int index, std::size_t count) {
    return index >= 0 && static_cast<std::size_t>(index) < count;
}

}  // namespace

bool looksLikeObj(std::span<const char> bytes) {
    TextScanner scanner(bytes.first(std::min<std::size_t>(bytes.size(), 4096)), "", true);
    const std::string_view word = scanner.next();
    for (const std::string_view keyword :
         {"v", "vt", "vn", "vp", "f", "o", "g", "s", "l", "p", "mtllib", "usemtl"}) {
        if (word == keyword) {
            return true;
        }
    }
    return false;
}

ModelReadResult readObj(std::span<const char> bytes, const std::string& source) {
    const ObjData data = parse(bytes, source);
    const tinyobj::attrib_t& attrib = data.attrib;
    const std::size_t positionCount = attrib.vertices.size() / 3;
    const std::size_t normalCount = attrib.normals.size() / 3;
    const std::size_t texcoordCount = attrib.texcoords.size() / 2;
    const bool vertexColors =
        !attrib.colors.empty() && attrib.colors.size() == attrib.vertices.size();
    // tinyobjloader reads "1e39" as infinity: every value that reaches the mesh must be finite.
    const auto requireFinite = [&source](const std::vector<tinyobj::real_t>& values,
                                         std::size_t stride, const char* what, const char* lines) {
        for (std::size_t i = 0; i < values.size(); ++i) {
            if (!std::isfinite(values[i])) {
                throw LoadError(source + ": " + what + " " + std::to_string(i / stride) +
                                " (the '" + lines + "' lines counted from 0) has a value that " +
                                "is not finite or is out of the float range");
            }
        }
    };
    requireFinite(attrib.vertices, 3, "vertex", "v");
    requireFinite(attrib.normals, 3, "normal", "vn");
    requireFinite(attrib.texcoords, 2, "texture coordinate", "vt");
    requireFinite(attrib.colors, 3, "vertex colour", "v");

    ModelReadResult result;
    result.format = ModelFormat::Obj;
    const std::filesystem::path folder = materialFolder(source);
    // Each material's image is a model texture (the first is also result.textureFile).
    std::vector<int> textureOfMaterial(data.materials.size(), -1);
    for (std::size_t m = 0; m < data.materials.size(); ++m) {
        const tinyobj::material_t& material = data.materials[m];
        if (!material.diffuse_texname.empty()) {
            const std::filesystem::path image = folder / material.diffuse_texname;
            if (std::filesystem::exists(image)) {
                if (!result.textureFile) {
                    result.textureFile = image;
                }
                textureOfMaterial[m] = static_cast<int>(result.textures.size());
                result.textures.push_back({image.string(), image, {}, {}});
            } else {
                result.warnings.push_back(source + ": the texture " + image.string() +
                                          " (map_Kd of material '" + material.name +
                                          "') does not exist");
            }
        }
    }
    const auto hasImage = [&](int material) {
        return inRange(material, data.materials.size()) &&
               !data.materials[static_cast<std::size_t>(material)].diffuse_texname.empty();
    };

    // Which optional arrays the mesh gets: those every kept corner can fill.
    bool allNormals = true;
    bool anyTexcoords = false;
    bool kdColors = false;
    for (const tinyobj::shape_t& shape : data.shapes) {
        for (const tinyobj::index_t& index : shape.mesh.indices) {
            allNormals = allNormals && inRange(index.normal_index, normalCount);
            anyTexcoords = anyTexcoords || inRange(index.texcoord_index, texcoordCount);
        }
        for (const int material : shape.mesh.material_ids) {
            kdColors =
                kdColors || (inRange(material, data.materials.size()) && !hasImage(material));
        }
    }

    Mesh& mesh = result.mesh;
    // Most positions are used with one texcoord/normal/material: the first output vertex of
    // each position is found by array; only the other combinations go through the hash map
    // (a hash map for all made loading twice as slow as tinyobjloader's own parse).
    constexpr std::uint32_t kNone = 0xFFFFFFFFU;
    std::vector<std::uint32_t> firstVertex(positionCount, kNone);
    std::vector<CornerKey> keys;
    std::unordered_map<CornerKey, std::uint32_t, CornerHash> vertices;
    const auto vertexFor = [&](const CornerKey& key) -> std::pair<std::uint32_t, bool> {
        const auto next = static_cast<std::uint32_t>(mesh.positions.size());
        std::uint32_t& first = firstVertex[static_cast<std::size_t>(key.position)];
        if (first == kNone) {
            first = next;
            keys.push_back(key);
            return {next, true};
        }
        if (keys[first] == key) {
            return {first, false};
        }
        const auto [entry, inserted] = vertices.try_emplace(key, next);
        if (inserted) {
            keys.push_back(key);
        }
        return {entry->second, inserted};
    };
    std::size_t cornerCount = 0;
    for (const tinyobj::shape_t& shape : data.shapes) {
        cornerCount += shape.mesh.indices.size();
    }
    mesh.positions.reserve(positionCount);
    mesh.triangles.reserve(cornerCount / 3 + 1);
    std::uint64_t outOfRange = 0;
    std::uint64_t firstFace = 0;
    std::int64_t firstIndex = 0;
    std::uint64_t degenerate = 0;
    std::uint64_t firstDegenerate = 0;
    std::uint64_t face = 0;
    std::vector<std::uint32_t> corners;
    std::vector<FannedPolygon> polygons;
    std::vector<MaterialRange> ranges;
    for (const tinyobj::shape_t& shape : data.shapes) {
        std::size_t next = 0;
        for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f, ++face) {
            const std::size_t size = shape.mesh.num_face_vertices[f];
            const int material =
                f < shape.mesh.material_ids.size() ? shape.mesh.material_ids[f] : -1;
            corners.clear();
            bool keep = true;
            for (std::size_t k = 0; k < size; ++k) {
                const tinyobj::index_t& index = shape.mesh.indices[next + k];
                if (!inRange(index.vertex_index, positionCount) ||
                    (index.normal_index >= 0 && !inRange(index.normal_index, normalCount)) ||
                    (index.texcoord_index >= 0 && !inRange(index.texcoord_index, texcoordCount))) {
                    if (keep && outOfRange++ == 0) {
                        firstFace = face;
                        firstIndex = index.vertex_index;
                    }
                    keep = false;
                    break;
                }
                const CornerKey key{index.vertex_index, anyTexcoords ? index.texcoord_index : -1,
                                    allNormals ? index.normal_index : -1, kdColors ? material : -1};
                const auto [vertex, inserted] = vertexFor(key);
                if (inserted) {
                    const auto p = static_cast<std::size_t>(key.position) * 3;
                    mesh.positions.emplace_back(attrib.vertices[p], attrib.vertices[p + 1],
                                                attrib.vertices[p + 2]);
                    if (allNormals) {
                        const auto n = static_cast<std::size_t>(key.normal) * 3;
                        mesh.normals.emplace_back(attrib.normals[n], attrib.normals[n + 1],
                                                  attrib.normals[n + 2]);
                    }
                    if (anyTexcoords) {
                        const auto t = static_cast<std::size_t>(key.texcoord) * 2;
                        mesh.texcoords.push_back(
                            key.texcoord < 0
                                ? glm::vec2(0.0F)
                                : glm::vec2(attrib.texcoords[t], attrib.texcoords[t + 1]));
                    }
                    if (vertexColors) {
                        mesh.colors.emplace_back(attrib.colors[p], attrib.colors[p + 1],
                                                 attrib.colors[p + 2], 1.0F);
                    } else if (kdColors) {
                        glm::vec4 color{1.0F};
                        if (inRange(material, data.materials.size()) && !hasImage(material)) {
                            const float* kd =
                                data.materials[static_cast<std::size_t>(material)].diffuse;
                            // An .mtl's Kd is taken within 0..1, and not at all if not finite.
                            const auto unit = [](float value) {
                                return std::isfinite(value) ? std::clamp(value, 0.0F, 1.0F) : 1.0F;
                            };
                            color = glm::vec4(unit(kd[0]), unit(kd[1]), unit(kd[2]), 1.0F);
                        }
                        mesh.colors.push_back(color);
                    }
                }
                corners.push_back(vertex);
            }
            next += size;
            if (!keep) {
                continue;
            }
            if (size < 3) {
                if (degenerate++ == 0) {
                    firstDegenerate = face;
                }
                continue;
            }
            // Fanned here; the concave ones are ear-clipped below, as the PLY reader does. A
            // file of quads is one run.
            if (size > 3) {
                if (!polygons.empty() && polygons.back().corners == size &&
                    polygons.back().firstTriangle + polygons.back().count * (size - 2) ==
                        mesh.triangles.size()) {
                    ++polygons.back().count;
                } else {
                    polygons.push_back(
                        {mesh.triangles.size(), static_cast<std::uint32_t>(size), 1});
                }
            }
            for (std::size_t k = 1; k + 1 < corners.size(); ++k) {
                mesh.triangles.emplace_back(corners[0], corners[k], corners[k + 1]);
            }
            // One range per run of faces whose materials have the same image.
            const int texture = inRange(material, data.materials.size())
                                    ? textureOfMaterial[static_cast<std::size_t>(material)]
                                    : -1;
            const auto added = static_cast<std::uint32_t>(corners.size() - 2);
            if (!ranges.empty() && ranges.back().texture == texture) {
                ranges.back().triangleCount += added;
            } else {
                ranges.push_back(
                    {static_cast<std::uint32_t>(mesh.triangles.size()) - added, added, texture});
            }
        }
    }
    triangulateConcavePolygons(mesh.positions, mesh.triangles, polygons);
    // Vertices no face uses are kept, after the others, as a PLY's are: a file of `v` lines
    // alone is a point cloud, and a mesh's box and framing are those of all its vertices. A
    // `vn` or `vt` at a vertex's own index goes with it (as igstudio writes them).
    const bool noCorners = cornerCount == 0;
    const bool withNormals = noCorners ? normalCount >= positionCount : allNormals;
    const bool withTexcoords = noCorners ? texcoordCount >= positionCount : anyTexcoords;
    for (std::size_t p = 0; p < positionCount; ++p) {
        if (firstVertex[p] != kNone) {
            continue;
        }
        firstVertex[p] = static_cast<std::uint32_t>(mesh.positions.size());
        mesh.positions.emplace_back(attrib.vertices[3 * p], attrib.vertices[3 * p + 1],
                                    attrib.vertices[3 * p + 2]);
        if (withNormals) {
            mesh.normals.push_back(p < normalCount
                                       ? glm::vec3(attrib.normals[3 * p], attrib.normals[3 * p + 1],
                                                   attrib.normals[3 * p + 2])
                                       : glm::vec3(0.0F));
        }
        if (withTexcoords) {
            mesh.texcoords.push_back(
                p < texcoordCount ? glm::vec2(attrib.texcoords[2 * p], attrib.texcoords[2 * p + 1])
                                  : glm::vec2(0.0F));
        }
        if (vertexColors) {
            mesh.colors.emplace_back(attrib.colors[3 * p], attrib.colors[3 * p + 1],
                                     attrib.colors[3 * p + 2], 1.0F);
        } else if (kdColors) {
            mesh.colors.emplace_back(1.0F);
        }
    }
    // `l` polylines, one segment per pair of neighbours, at their positions' first vertices.
    std::uint64_t droppedLines = 0;
    for (const tinyobj::shape_t& shape : data.shapes) {
        std::size_t next = 0;
        for (const int size : shape.lines.num_line_vertices) {
            const auto count = static_cast<std::size_t>(std::max(size, 0));
            for (std::size_t k = 0; k + 1 < count && next + k + 1 < shape.lines.indices.size();
                 ++k) {
                const int a = shape.lines.indices[next + k].vertex_index;
                const int b = shape.lines.indices[next + k + 1].vertex_index;
                if (!inRange(a, positionCount) || !inRange(b, positionCount)) {
                    ++droppedLines;
                    continue;
                }
                mesh.lines.emplace_back(firstVertex[static_cast<std::size_t>(a)],
                                        firstVertex[static_cast<std::size_t>(b)]);
            }
            next += count;
        }
    }
    if (droppedLines > 0) {
        result.warnings.push_back(source + ": dropped " + std::to_string(droppedLines) +
                                  (droppedLines == 1 ? " line segment" : " line segments") +
                                  " referencing a vertex out of range (the file has " +
                                  std::to_string(positionCount) + " vertices)");
    }
    // Ranges only where some material has an image: the rest is one colour per vertex.
    if (std::any_of(ranges.begin(), ranges.end(),
                    [](const MaterialRange& range) { return range.texture >= 0; })) {
        mesh.materialRanges = std::move(ranges);
    }
    result.materialColours = kdColors && !vertexColors;
    result.faceCount = face;
    result.droppedFaces = outOfRange + degenerate;
    if (outOfRange > 0) {
        result.warnings.push_back(source + ": dropped " + std::to_string(outOfRange) +
                                  (outOfRange == 1 ? " face" : " faces") +
                                  " referencing a vertex out of range; the first is face " +
                                  std::to_string(firstFace) + " with vertex index " +
                                  std::to_string(firstIndex) + " (counted from 0; the file has " +
                                  std::to_string(positionCount) + " vertices)");
    }
    if (degenerate > 0) {
        result.warnings.push_back(source + ": dropped " + std::to_string(degenerate) +
                                  (degenerate == 1 ? " face" : " faces") +
                                  " with fewer than 3 vertices; the first is face " +
                                  std::to_string(firstDegenerate));
    }
    std::istringstream lines(data.warnings);
    for (std::string line; std::getline(lines, line);) {
        if (!line.empty() && line.find("out of bounds") == std::string::npos &&
            line.find("Degenerated face") == std::string::npos) {
            result.warnings.push_back(source + ": " + line);
        }
    }
    return result;
}

}  // namespace igstudio
