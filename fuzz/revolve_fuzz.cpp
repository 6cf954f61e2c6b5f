// libFuzzer target for profile -> solid of revolution -> normals (scripts/fuzz.sh runs it).
// Input: byte 0 picks the axis, bytes 1-2 the side count, the rest are float (x, y, z) triples
// of the profile. Any profile must either make a valid solid with finite unit normals or be
// refused with a LoadError, and the textured variant must agree. Anything else aborts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <glm/geometric.hpp>
#include <vector>

#include "core/load_error.hpp"
#include "core/normals.hpp"
#include "core/revolution/revolution.hpp"
#include "core/topology.hpp"

namespace {

using igstudio::Mesh;

void check(bool condition) {
    if (!condition) {
        std::abort();
    }
}

bool finite(const glm::vec3& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

bool unitOrZero(const glm::vec3& v) {
    const float length = glm::length(v);
    return finite(v) && (length == 0.0F || std::abs(length - 1.0F) < 1e-4F);
}

// Revolves, or returns false when the profile is refused.
bool tryRevolve(const std::vector<glm::vec3>& profile, const igstudio::RevolutionOptions& options,
                bool textured, Mesh& out) {
    try {
        out = textured ? igstudio::revolveTextured(profile, options)
                       : igstudio::revolve(profile, options);
        return true;
    } catch (const igstudio::LoadError& error) {
        check(std::strncmp(error.what(), "solid of revolution: ", 21) == 0);
        return false;
    }
}

void checkSolid(Mesh& mesh, bool textured) {
    check(igstudio::describeInvalidMesh(mesh).empty());
    check(mesh.triangleCount() > 0);
    for (const glm::vec3& p : mesh.positions) {
        check(finite(p));
    }
    for (const glm::uvec3& t : mesh.triangles) {
        check(t.x != t.y && t.y != t.z && t.x != t.z);
    }
    if (textured) {
        check(mesh.hasNormals() && mesh.hasTexcoords());
        for (const glm::vec2& uv : mesh.texcoords) {
            check(std::isfinite(uv.x) && std::isfinite(uv.y));
        }
    }
    const std::vector<glm::vec3> faces = igstudio::faceNormals(mesh);
    check(faces.size() == mesh.triangleCount());
    for (const glm::vec3& n : faces) {
        check(unitOrZero(n));
    }
    const std::vector<glm::vec3> vertices = igstudio::vertexNormals(mesh, faces);
    check(vertices.size() == mesh.vertexCount());
    igstudio::ensureVertexNormals(mesh);
    check(mesh.normals.size() == mesh.vertexCount());
    for (std::size_t i = 0; i < vertices.size(); ++i) {
        check(finite(vertices[i]) && std::abs(glm::length(vertices[i]) - 1.0F) < 1e-4F);
        check(finite(mesh.normals[i]) && std::abs(glm::length(mesh.normals[i]) - 1.0F) < 1e-4F);
    }
    for (const glm::uvec2& edge : igstudio::uniqueEdges(mesh)) {
        check(edge.x < mesh.vertexCount() && edge.y < mesh.vertexCount() && edge.x != edge.y);
    }
    check(igstudio::chessColouring(mesh).size() == mesh.triangleCount());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 3) {
        return 0;
    }
    constexpr igstudio::Axis kAxes[] = {igstudio::Axis::X, igstudio::Axis::Y, igstudio::Axis::Z};
    igstudio::RevolutionOptions options;
    options.axis = kAxes[data[0] % 3];
    // Small side counts keep runs fast; counts past the limit must be refused cleanly.
    const int raw = data[1] | (data[2] << 8);
    options.sides = raw >= 0xfff0 ? igstudio::kMaxRevolutionSides + 1 + (raw - 0xfff0) : raw % 64;
    std::vector<glm::vec3> profile((size - 3) / sizeof(glm::vec3));
    if (!profile.empty()) {
        std::memcpy(profile.data(), data + 3, profile.size() * sizeof(glm::vec3));
    }

    Mesh plain;
    Mesh textured;
    const bool madePlain = tryRevolve(profile, options, false, plain);
    const bool madeTextured = tryRevolve(profile, options, true, textured);
    check(madePlain == madeTextured);
    if (madePlain) {
        checkSolid(plain, false);
        checkSolid(textured, true);
    }
    return 0;
}
