// Export then import is the identity, up to what each format holds: every object kind (meshes
// with and without each optional array, point clouds, a mesh with a vertex no face uses) is
// written in every format igstudio exports and read back by loadModel.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <tuple>
#include <vector>

#include "core/formats/mesh_writers.hpp"
#include "core/formats/model_reader.hpp"
#include "core/load_error.hpp"
#include "core/normals.hpp"
#include "core/primitives.hpp"
#include "core/solids.hpp"

namespace igstudio {
namespace {

struct Sample {
    std::string name;
    Mesh mesh;
};

// Colours a PLY or OBJ writes as text of a float: any value reads back as itself.
void paint(Mesh& mesh) {
    mesh.colors.clear();
    for (std::size_t i = 0; i < mesh.vertexCount(); ++i) {
        const float f = static_cast<float>(i % 7) / 7.0F;
        mesh.colors.emplace_back(f, 1.0F - f, 0.25F, 1.0F);
    }
}

Mesh pointsOf(const Mesh& mesh) {
    Mesh cloud = mesh;
    cloud.triangles.clear();
    return cloud;
}

std::vector<Sample> samples() {
    std::vector<Sample> all;
    all.push_back({"tetrahedron", makeTetrahedron()});
    all.push_back({"cube", makeCube()});
    all.push_back({"cone", makeCone(12)});
    all.push_back({"textured sphere", makeTexturedSphere(10, 6)});
    all.push_back({"chess board", makeChessBoard()});
    Mesh withNormals = makeCylinder(9);
    ensureVertexNormals(withNormals);
    all.push_back({"cylinder with normals", withNormals});
    Mesh painted = makeSphere(8, 5);
    paint(painted);
    all.push_back({"painted sphere", painted});
    // A vertex no face uses, in the middle and far out: it sets the box.
    Mesh unused = makeCube();
    unused.positions.insert(unused.positions.begin() + 3, glm::vec3(5.0F, -4.0F, 3.5F));
    for (glm::uvec3& triangle : unused.triangles) {
        for (int c = 0; c < 3; ++c) {
            triangle[c] += triangle[c] >= 3 ? 1U : 0U;
        }
    }
    all.push_back({"cube and a lone vertex", unused});
    all.push_back({"point cloud", pointsOf(makeSphere(7, 4))});
    all.push_back({"point cloud with normals", pointsOf(withNormals)});
    all.push_back({"painted point cloud", pointsOf(painted)});
    return all;
}

// One vertex as a sortable record of what `format` keeps of it.
using Record = std::array<float, 12>;
Record recordOf(const Mesh& mesh, std::size_t v, bool attributes) {
    Record record{};
    for (int c = 0; c < 3; ++c) {
        record[c] = mesh.positions[v][c];
    }
    if (attributes) {
        for (int c = 0; c < 3 && mesh.hasNormals(); ++c) {
            record[3 + c] = mesh.normals[v][c];
        }
        for (int c = 0; c < 2 && mesh.hasTexcoords(); ++c) {
            record[6 + c] = mesh.texcoords[v][c];
        }
        for (int c = 0; c < 4 && mesh.hasColors(); ++c) {
            record[8 + c] = mesh.colors[v][c];
        }
    }
    return record;
}

std::vector<Record> sortedVertices(const Mesh& mesh, bool attributes) {
    std::vector<Record> records;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        records.push_back(recordOf(mesh, v, attributes));
    }
    std::sort(records.begin(), records.end());
    return records;
}

// The triangles by their corners' records, each triangle turned to start at its least corner
// (a writer may renumber vertices but keeps the winding), sorted.
std::vector<std::array<Record, 3>> sortedTriangles(const Mesh& mesh, bool attributes) {
    std::vector<std::array<Record, 3>> triangles;
    for (const glm::uvec3& t : mesh.triangles) {
        std::array<Record, 3> corners = {recordOf(mesh, t.x, attributes),
                                         recordOf(mesh, t.y, attributes),
                                         recordOf(mesh, t.z, attributes)};
        const auto least = std::min_element(corners.begin(), corners.end());
        std::rotate(corners.begin(), least, corners.end());
        triangles.push_back(corners);
    }
    std::sort(triangles.begin(), triangles.end());
    return triangles;
}

class ExportRoundTrip : public ::testing::Test {
  protected:
    void SetUp() override {
        dir_ = std::filesystem::temp_directory_path() /
               ("igstudio-round-trip-" + std::to_string(getpid()));
        std::filesystem::create_directories(dir_);
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::filesystem::path dir_;
};

TEST_F(ExportRoundTrip, EveryObjectReadsBackAsWrittenInEveryFormat) {
    struct Format {
        const char* file;
        bool ascii;
        bool attributes;  // normals, texture coordinates and colours kept
        bool unusedVertices;
    };
    const std::vector<Format> formats = {{"out.ply", false, true, true},
                                         {"ascii.ply", true, true, true},
                                         {"out.obj", false, true, true},
                                         {"out.stl", false, false, false}};
    for (const Sample& sample : samples()) {
        for (const Format& format : formats) {
            SCOPED_TRACE(sample.name + " as " + format.file);
            const std::filesystem::path file = dir_ / format.file;
            const Mesh& mesh = sample.mesh;
            if (mesh.triangles.empty() && !format.unusedVertices) {
                // An STL holds triangles only: a point cloud is refused, and no file is made.
                EXPECT_THROW(writeMeshFile(mesh, file, format.ascii), LoadError);
                EXPECT_FALSE(std::filesystem::exists(file));
                continue;
            }
            writeMeshFile(mesh, file, format.ascii);
            const Mesh back = loadModel(file).mesh;
            EXPECT_EQ(describeInvalidMesh(back), "");
            EXPECT_EQ(back.triangleCount(), mesh.triangleCount());
            EXPECT_EQ(sortedTriangles(back, format.attributes),
                      sortedTriangles(mesh, format.attributes));
            if (format.unusedVertices) {
                EXPECT_EQ(back.vertexCount(), mesh.vertexCount());
                EXPECT_EQ(back.hasNormals(), mesh.hasNormals());
                EXPECT_EQ(back.hasTexcoords(), mesh.hasTexcoords());
                EXPECT_EQ(back.hasColors(), mesh.hasColors());
                EXPECT_EQ(sortedVertices(back, true), sortedVertices(mesh, true));
                const Bounds a = computeBounds(back);
                const Bounds b = computeBounds(mesh);
                EXPECT_EQ(a.min, b.min);
                EXPECT_EQ(a.max, b.max);
            }
            std::filesystem::remove(file);
        }
    }
}

// Line segments (a glTF lines primitive) are kept by OBJ's `l` lines: beside triangles, and
// alone over vertices no face uses.
TEST_F(ExportRoundTrip, LinesReadBackFromAnObj) {
    Mesh withLines = makeCube();
    withLines.lines = {{0, 1}, {1, 6}, {7, 2}};
    Mesh linesOnly = pointsOf(makeSphere(7, 4));
    linesOnly.lines = {{0, 5}, {5, 9}, {3, 2}};
    for (const Mesh& mesh : {withLines, linesOnly}) {
        const std::filesystem::path file = dir_ / "lines.obj";
        writeMeshFile(mesh, file, false);
        const Mesh back = loadModel(file).mesh;
        EXPECT_EQ(describeInvalidMesh(back), "");
        EXPECT_EQ(sortedTriangles(back, false), sortedTriangles(mesh, false));
        const auto segments = [](const Mesh& of) {
            std::vector<std::array<Record, 2>> all;
            for (const glm::uvec2& line : of.lines) {
                all.push_back({recordOf(of, line.x, false), recordOf(of, line.y, false)});
            }
            std::sort(all.begin(), all.end());
            return all;
        };
        ASSERT_EQ(back.lines.size(), mesh.lines.size());
        EXPECT_EQ(segments(back), segments(mesh));
    }
}

}  // namespace
}  // namespace igstudio
