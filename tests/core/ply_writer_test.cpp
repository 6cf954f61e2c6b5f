#include "core/ply/ply_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/primitives.hpp"
#include "core/write_error.hpp"

namespace igstudio {
namespace {

template <class T>
bool sameBits(const std::vector<T>& a, const std::vector<T>& b) {
    return a.size() == b.size() &&
           (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

void expectSameMesh(const Mesh& read, const Mesh& written) {
    EXPECT_TRUE(sameBits(read.positions, written.positions));
    EXPECT_TRUE(sameBits(read.triangles, written.triangles));
    EXPECT_TRUE(sameBits(read.normals, written.normals));
    EXPECT_TRUE(sameBits(read.colors, written.colors));
    EXPECT_TRUE(sameBits(read.texcoords, written.texcoords));
}

// Floats with every kind of bit pattern a finite value can have: tiny, huge, subnormal,
// negative zero, long mantissas.
Mesh awkwardMesh(bool attributes) {
    std::mt19937 random(7);
    std::uniform_int_distribution<std::uint32_t> bits;
    auto finite = [&] {
        for (;;) {
            const auto value = std::bit_cast<float>(bits(random));
            if (std::isfinite(value)) {
                return value;
            }
        }
    };
    Mesh mesh;
    for (int i = 0; i < 300; ++i) {
        mesh.positions.emplace_back(finite(), finite(), finite());
        if (attributes) {
            mesh.normals.emplace_back(finite(), finite(), finite());
            mesh.colors.emplace_back(finite(), finite(), finite(), finite());
            mesh.texcoords.emplace_back(finite(), finite());
        }
    }
    mesh.positions[0] = glm::vec3(-0.0F, 1e-45F, 3.4028235e38F);
    for (unsigned t = 0; t + 2 < 300; ++t) {
        mesh.triangles.emplace_back(t, t + 1, t + 2);
    }
    return mesh;
}

TEST(PlyWriter, ReadingWhatWasWrittenGivesTheSameBits) {
    for (bool attributes : {false, true}) {
        const Mesh mesh = awkwardMesh(attributes);
        for (PlyFormat format :
             {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian, PlyFormat::BinaryBigEndian}) {
            SCOPED_TRACE(formatName(format));
            const std::string text = writePlyToString(mesh, format);
            const PlyReadResult result = readPlyFromMemory({text.data(), text.size()}, "w.ply");
            EXPECT_EQ(result.header.format, format);
            expectSameMesh(result.mesh, mesh);
        }
    }
}

TEST(PlyWriter, WritesAFileAndReadsItBack) {
    const Mesh cube = makeCube();
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "igstudio_ply_writer_test.ply";
    for (PlyFormat format : {PlyFormat::Ascii, PlyFormat::BinaryLittleEndian}) {
        writePly(cube, file, format);
        expectSameMesh(readPly(file).mesh, cube);
    }
    std::filesystem::remove(file);
}

TEST(PlyWriter, AsciiHeaderAndLines) {
    Mesh mesh;
    mesh.positions = {{0.5F, -1.0F, 2.0F}, {0, 0, 0}, {1, 1, 1}};
    mesh.triangles = {{0, 1, 2}};
    EXPECT_EQ(writePlyToString(mesh, PlyFormat::Ascii),
              "ply\nformat ascii 1.0\ncomment written by igstudio\nelement vertex 3\n"
              "property float x\nproperty float y\nproperty float z\nelement face 1\n"
              "property list uchar uint vertex_indices\nend_header\n0.5 -1 2\n0 0 0\n1 1 1\n"
              "3 0 1 2\n");
}

TEST(PlyWriter, FailuresAreReported) {
    EXPECT_THROW(writePly(makeCube(), "/nonexistent-dir/x.ply", PlyFormat::Ascii), WriteError);
    Mesh broken = makeCube();
    broken.triangles.emplace_back(0, 1, 99);
    EXPECT_THROW(static_cast<void>(writePlyToString(broken, PlyFormat::Ascii)),
                 std::invalid_argument);
}

}  // namespace
}  // namespace igstudio
