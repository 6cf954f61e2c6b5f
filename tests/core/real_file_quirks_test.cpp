// What real files of other programs do that the format descriptions do not: OFF counts glued to
// the keyword (ModelNet), concave OBJ polygons, Windows folder separators in .mtl files.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <map>
#include <numbers>
#include <vector>

#include "../common/gltf_builder.hpp"
#include "core/formats/model_reader.hpp"
#include "core/formats/off_reader.hpp"
#include "core/formats/text_encoding.hpp"
#include "core/load_error.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace real_file_quirks_test {

std::span<const char> bytesOf(const std::string& text) {
    return {text.data(), text.size()};
}

std::string errorOf(const std::string& text) {
    try {
        static_cast<void>(readOff(bytesOf(text), "m.off"));
    } catch (const LoadError& error) {
        return error.what();
    }
    return {};
}

std::string errorOfLoading(const std::string& file) {
    try {
        static_cast<void>(loadModel(file));
    } catch (const LoadError& error) {
        return error.what();
    }
    return {};
}

class QuirksFolder : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/igstudio-quirks-XXXXXX";
        ASSERT_NE(mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }
    std::string write(const std::string& name, const std::string& bytes) const {
        const std::filesystem::path file = dir_ / name;
        std::filesystem::create_directories(file.parent_path());
        std::ofstream(file, std::ios::binary) << bytes;
        return file.string();
    }
    std::filesystem::path dir_;
};

double area(const Mesh& mesh) {
    double total = 0.0;
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 a = mesh.positions[t.x];
        total += 0.5 * glm::length(glm::cross(mesh.positions[t.y] - a, mesh.positions[t.z] - a));
    }
    return total;
}

TEST(OffQuirks, TheVertexCountMayBeGluedToTheKeyword) {
    const ModelReadResult result =
        readOff(bytesOf("OFF4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n3 0 1 2\n3 0 2 3\n"), "m.off");
    EXPECT_EQ(result.mesh.positions.size(), 4U);
    ASSERT_EQ(result.mesh.triangleCount(), 2U);
    EXPECT_EQ(result.mesh.triangles[1], glm::uvec3(0, 2, 3));
    EXPECT_TRUE(looksLikeOff(bytesOf("OFF4 2 0\n")));

    const ModelReadResult colored = readOff(
        bytesOf("COFF3 1 0\n0 0 0 255 0 0\n1 0 0 0 255 0\n0 1 0 0 0 255\n3 0 1 2\n"), "c.off");
    ASSERT_EQ(colored.mesh.colors.size(), 3U);
    EXPECT_EQ(colored.mesh.colors[2], glm::vec4(0, 0, 1, 1));
    const ModelReadResult withNormals =
        readOff(bytesOf("NOFF3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n"), "n.off");
    EXPECT_EQ(withNormals.mesh.normals.size(), 3U);
}

TEST(OffQuirks, OnlyDigitsMayFollowTheKeyword) {
    EXPECT_FALSE(looksLikeOff(bytesOf("OFFICE 4 2 0\n")));
    EXPECT_EQ(errorOf("OFF4x 2 0\n"),
              "m.off: line 1: not an OFF file: the first word must be OFF, COFF, NOFF or CNOFF, "
              "not 'OFF4x'");
    EXPECT_EQ(errorOf("OFF99999999999999999999 1 0\n"),
              "m.off: line 1: the vertex count '99999999999999999999' is out of range");
    EXPECT_EQ(errorOf("OFF999999 1 0\n0 0 0\n"),
              "m.off: line 1: the header's vertex count 999999 is negative or more than the "
              "file can hold");
}

// A ring as one polygon of 66 corners: the outer circle one way, a narrow slit, the inner circle
// back. Fanned around its first corner it is a filled disc; ear-clipped it keeps its hole.
TEST_F(QuirksFolder, ConcaveObjPolygonsAreEarClippedNotFanned) {
    constexpr int kSide = 33;
    constexpr double kSlit = 0.01;  // radians left open between the ring's two ends
    std::vector<glm::dvec2> ring;
    for (int i = 0; i < kSide; ++i) {
        const double angle = kSlit + (2.0 * std::numbers::pi - 2.0 * kSlit) * i / (kSide - 1);
        ring.emplace_back(2.0 * std::cos(angle), 2.0 * std::sin(angle));
    }
    for (int i = kSide - 1; i >= 0; --i) {
        ring.push_back(0.5 * ring[static_cast<std::size_t>(i)]);
    }
    std::string text;
    double ringArea = 0.0;  // the shoelace formula
    for (std::size_t i = 0; i < ring.size(); ++i) {
        const glm::dvec2 a = ring[i];
        const glm::dvec2 b = ring[(i + 1) % ring.size()];
        ringArea += 0.5 * (a.x * b.y - b.x * a.y);
        text += "v " + std::to_string(a.x) + " " + std::to_string(a.y) + " 0\n";
    }
    text += "f";
    for (std::size_t i = 1; i <= ring.size(); ++i) {
        text += ' ';
        text += std::to_string(i);
    }
    // An L of area 3 given from a corner whose fan leaves the L.
    text += "\nv 10 0 0\nv 12 0 0\nv 12 1 0\nv 11 1 0\nv 11 2 0\nv 10 2 0\n";
    text += "f 69 70 71 72 67 68\n";
    const ModelReadResult result = loadModel(write("ring.obj", text));
    ASSERT_EQ(result.mesh.triangleCount(), ring.size() - 2 + 4);
    // Triangles that overlap or leave the outline add up to more than the polygons' areas.
    EXPECT_NEAR(area(result.mesh), ringArea + 3.0, 1e-3);
    EXPECT_NEAR(ringArea, 0.75 * std::numbers::pi * 4.0, 0.1);
}

// A 4 x 4 square with a 2 x 2 hole as one polygon with a bridge, as LightWave writes it (and
// assimp's concave_polygon.obj is): round the outside, across from corner 0 to the hole's corner
// 4, round the hole the other way, and back. Its fan is the whole square and the hole again
// (area 20); ear-clipped, the hole stays open (16 - 4).
const std::vector<glm::vec3> kSquareWithHole = {{0, 0, 0}, {4, 0, 0}, {4, 4, 0}, {0, 4, 0},
                                                {1, 1, 0}, {3, 1, 0}, {3, 3, 0}, {1, 3, 0}};
const std::vector<double> kBridgedPolygon = {0, 1, 2, 3, 0, 4, 7, 6, 5, 4};

void expectHoleOpen(const Mesh& mesh) {
    ASSERT_EQ(mesh.triangleCount(), kBridgedPolygon.size() - 2);
    EXPECT_NEAR(area(mesh), 12.0, 1e-9);
    for (const glm::uvec3& t : mesh.triangles) {
        const glm::vec3 centre =
            (mesh.positions[t.x] + mesh.positions[t.y] + mesh.positions[t.z]) / 3.0F;
        EXPECT_FALSE(centre.x > 1.0F && centre.x < 3.0F && centre.y > 1.0F && centre.y < 3.0F)
            << "a triangle inside the hole, centred at " << centre.x << ", " << centre.y;
    }
}

TEST(BridgedHoles, AnObjPolygonWithABridgeKeepsItsHole) {
    std::string text;
    for (const glm::vec3& v : kSquareWithHole) {
        text += "v " + std::to_string(v.x) + " " + std::to_string(v.y) + " 0\n";
    }
    text += "f";
    for (const double corner : kBridgedPolygon) {
        text += ' ';
        text += std::to_string(static_cast<int>(corner) + 1);
    }
    text += "\n";
    expectHoleOpen(loadModelFromMemory(bytesOf(text), "bridged.obj").mesh);
}

TEST(BridgedHoles, APlyPolygonWithABridgeKeepsItsHole) {
    for (const PlyFormat format : test::kAllFormats) {
        const std::string text =
            test::verticesAndLists(format, kSquareWithHole, "face", {kBridgedPolygon},
                                   PlyScalarType::UInt8, PlyScalarType::Int32);
        expectHoleOpen(loadModelFromMemory(bytesOf(text), "bridged.ply").mesh);
    }
}

// Blender 2.4x's PLY exporter names itself on a header line of its own, without 'comment'
// (assimp's Wuson.ply).
constexpr const char* kBlenderLine =
    "Created by Blender3D 247 - www.blender.org, source file: 'wuson.blend'";

std::string triangleWithHeaderLine(PlyFormat format, int lineAfter) {
    test::TestPly ply(format);
    const std::vector<std::string> lines = {
        "element vertex 3", "property float x", "property float y",
        "property float z", "element face 1",   "property list uchar int vertex_indices"};
    for (int i = 0; i <= static_cast<int>(lines.size()); ++i) {
        if (i == lineAfter) {
            ply.line(kBlenderLine);
        }
        if (i < static_cast<int>(lines.size())) {
            ply.line(lines[static_cast<std::size_t>(i)]);
        }
    }
    ply.endHeader();
    for (const glm::vec3& v : {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0)}) {
        for (int c = 0; c < 3; ++c) {
            ply.value(PlyScalarType::Float32, v[c]);
        }
        ply.endLine();
    }
    ply.value(PlyScalarType::UInt8, 3).value(PlyScalarType::Int32, 0);
    ply.value(PlyScalarType::Int32, 1).value(PlyScalarType::Int32, 2).endLine();
    return ply.str();
}

TEST(BlenderPly, ANameLineBeforeTheFirstElementIsSkippedWithAWarning) {
    for (const PlyFormat format : test::kAllFormats) {
        const std::string text = triangleWithHeaderLine(format, 0);
        const ModelReadResult result = loadModelFromMemory(bytesOf(text), "wuson.ply");
        EXPECT_EQ(result.mesh.positions.size(), 3U);
        ASSERT_EQ(result.mesh.triangleCount(), 1U);
        EXPECT_EQ(result.mesh.triangles[0], glm::uvec3(0, 1, 2));
        ASSERT_EQ(result.warnings.size(), 1U);
        EXPECT_EQ(result.warnings[0], std::string("wuson.ply: line 3: skipped a header line that "
                                                  "is no PLY keyword: '") +
                                          kBlenderLine + "'");
    }
}

TEST(BlenderPly, AnUnknownWordAfterTheFirstElementStaysAnError) {
    const std::string text = triangleWithHeaderLine(PlyFormat::Ascii, 1);
    try {
        static_cast<void>(loadModelFromMemory(bytesOf(text), "wuson.ply"));
        ADD_FAILURE() << "read";
    } catch (const LoadError& error) {
        EXPECT_STREQ(error.what(), "wuson.ply: line 4: unknown header keyword 'Created'");
    }
}

TEST_F(QuirksFolder, BackslashesInMtlFilesAreFolderSeparators) {
    write("textures/wall.jpg", "not decoded here");
    write("wall.mtl", "newmtl wall\nmap_Kd .\\textures\\wall.jpg\n");
    const std::string obj =
        write("wall.obj",
              "mtllib wall.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n"
              "usemtl wall\nf 1/1 2/2 3/3\n");
    const ModelReadResult result = loadModel(obj);
    EXPECT_TRUE(result.warnings.empty()) << result.warnings.front();
    ASSERT_TRUE(result.textureFile.has_value());
    EXPECT_EQ(std::filesystem::canonical(*result.textureFile),
              std::filesystem::canonical(dir_ / "textures/wall.jpg"));
}

// One triangle, (0 0 0) (1 0 0) (0 1 0), in each text format igstudio reads, by suffix.
const std::map<std::string, std::string> kTextTriangles = {
    {".ply",
     "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
     "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
     "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
    {".obj", "# a triangle\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"},
    {".stl",
     "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
     "endloop\nendfacet\nendsolid t\n"},
    {".off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"},
    {".gltf",
     R"({"asset":{"version":"2.0"},"meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
     R"("buffers":[{"byteLength":36,"uri":"data:application/octet-stream;base64,)"
     R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],)"
     R"("bufferViews":[{"buffer":0,"byteLength":36}],)"
     R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3"}]})"
     "\n"},
};
// The suffixes of binary formats, which have no byte order mark.
const std::vector<std::string> kBinaryOnlySuffixes = {".glb"};

std::string withMark(ByteOrderMark mark, const std::u16string& text) {
    std::string bytes;
    if (mark == ByteOrderMark::Utf8) {
        bytes = "\xEF\xBB\xBF";
        for (const char16_t unit : text) {
            EXPECT_LT(unit, 0x80) << "UTF-8 samples are ascii";
            bytes += static_cast<char>(unit);
        }
        return bytes;
    }
    const bool big = mark == ByteOrderMark::Utf16BigEndian;
    for (const char16_t unit : u"\uFEFF" + text) {
        const auto high = static_cast<char>(unit >> 8U);
        const auto low = static_cast<char>(unit & 0xFFU);
        bytes += big ? high : low;
        bytes += big ? low : high;
    }
    return bytes;
}

std::u16string widened(const std::string& ascii) {
    return {ascii.begin(), ascii.end()};
}

// UTF-8 with its mark, as Windows editors save it, glued the mark to the first OBJ 'v' (that
// vertex was lost); UTF-16 read as 0 vertices with no word. Every text reader is tried, so
// that a new one cannot miss it.
TEST_F(QuirksFolder, EveryTextReaderReadsPastAByteOrderMarkAndReadsUtf16) {
    for (const ModelSuffix& known : kModelSuffixes) {
        const std::string suffix(known.suffix);
        if (std::find(kBinaryOnlySuffixes.begin(), kBinaryOnlySuffixes.end(), suffix) !=
            kBinaryOnlySuffixes.end()) {
            continue;
        }
        const auto sample = kTextTriangles.find(suffix);
        if (sample == kTextTriangles.end()) {
            ADD_FAILURE() << "no text sample for " << suffix << ": add one, or list it as binary";
            continue;
        }
        for (const ByteOrderMark mark : {ByteOrderMark::Utf8, ByteOrderMark::Utf16LittleEndian,
                                         ByteOrderMark::Utf16BigEndian}) {
            SCOPED_TRACE(suffix + " " + encodingName(mark));
            const std::string file = write("m" + suffix, withMark(mark, widened(sample->second)));
            const ModelReadResult result = loadModel(file);
            ASSERT_EQ(result.mesh.positions.size(), 3U);
            ASSERT_EQ(result.mesh.triangleCount(), 1U);
            EXPECT_EQ(result.mesh.positions[0], glm::vec3(0, 0, 0));
            EXPECT_EQ(result.mesh.positions[2], glm::vec3(0, 1, 0));
            ASSERT_FALSE(result.warnings.empty());
            const std::string expected =
                mark != ByteOrderMark::Utf8 ? ": read as " + encodingName(mark) +
                                                  " text (by its byte order mark, bytes 0-1)"
                : suffix == ".ply" ? ": skipped a UTF-8 byte order mark before 'ply' "
                                     "(bytes 0-2)"
                                   : ": skipped a UTF-8 byte order mark (bytes 0-2)";
            EXPECT_EQ(result.warnings[0], file + expected);
        }
    }
}

// The .mtl an OBJ names is a text file too, and UTF-16 holds names past ascii: the OBJ (big
// endian) names "café😀.mtl" (a surrogate pair), whose Kd (little endian) colours the face.
TEST_F(QuirksFolder, MaterialFilesAndNamesPastAsciiAreReadFromUtf16) {
    write("caf\xC3\xA9\xF0\x9F\x98\x80.mtl",
          withMark(ByteOrderMark::Utf16LittleEndian, u"newmtl red\nKd 1 0 0\n"));
    const std::string obj =
        write("m.obj", withMark(ByteOrderMark::Utf16BigEndian,
                                u"mtllib caf\u00e9\U0001F600.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\n"
                                u"usemtl red\nf 1 2 3\n"));
    const ModelReadResult result = loadModel(obj);
    ASSERT_EQ(result.warnings.size(), 1U) << result.warnings.back();
    ASSERT_EQ(result.mesh.colors.size(), 3U);
    EXPECT_EQ(result.mesh.colors[0], glm::vec4(1, 0, 0, 1));
}

TEST_F(QuirksFolder, AMaterialFileThatIsNotThereIsAWarningNamingItsPath) {
    const std::string obj = write("m.obj", "mtllib gone.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const ModelReadResult result = loadModel(obj);
    EXPECT_EQ(result.mesh.triangleCount(), 1U);
    ASSERT_FALSE(result.warnings.empty());
    EXPECT_EQ(result.warnings[0], obj + ": the material file " + (dir_ / "gone.mtl").string() +
                                      " (mtllib) does not exist");
}

TEST_F(QuirksFolder, BrokenUtf16NamesItsByte) {
    std::string bytes = withMark(ByteOrderMark::Utf16LittleEndian, u"v 0 0 0\n");
    const std::string odd = write("odd.obj", bytes + "v");
    EXPECT_EQ(errorOfLoading(odd), odd +
                                       ": byte 18: the file is UTF-16 little endian text (by its "
                                       "byte order mark), but it ends in half a character (an odd "
                                       "number of bytes)");
    const std::string lone = write("lone.obj", bytes + std::string("\x00\xD8v\x00", 4));
    EXPECT_EQ(errorOfLoading(lone), lone +
                                        ": byte 18: the file is UTF-16 little endian text (by its "
                                        "byte order mark), but a high surrogate comes without its "
                                        "low one");
}

// A GLB of one accessor no mesh uses (tinygltf refuses an empty BIN chunk).
std::string unusedBufferGlb() {
    testing::GltfBuilder gltf;
    static_cast<void>(gltf.floats({0, 0, 0}, "VEC3"));
    return gltf.glb(R"("asset":{"version":"2.0"},)");
}

// Files that give no vertex, by suffix, and what the message says each holds instead.
const std::map<std::string, std::vector<std::pair<std::string, std::string>>> kNoVertex = {
    {".ply",
     {{"ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
       "property float z\nelement face 0\nproperty list uchar int vertex_indices\nend_header\n",
       "its header declares element vertex 0, element face 0"}}},
    {".obj",
     {{"", "the file is empty"},
      {"# nothing yet\ng empty\n", "it has no 'v' line"},
      {std::string("\x00\x05\x16\x07\x00\x02\x00\x00Mac OS X        \x00\x02", 26),
       "it holds binary data (its first bytes: 00 05 16 07 00 02 00 00), not OBJ text"}}},
    {".stl",
     {{std::string(84, '\0'), "its header announces 0 triangles (bytes 80-83)"},
      {"solid empty\nendsolid empty\n", "it has no facet"}}},
    {".off", {{"OFF\n0 0 0\n", "its header declares 0 vertices"}}},
    {".gltf",
     {{R"({"asset":{"version":"2.0"}})", "none of the primitives of its scene has positions"}}},
    {".glb", {{unusedBufferGlb(), "none of the primitives of its scene has positions"}}},
};

// A macOS resource fork ("._name.obj": binary, beginning with AppleDouble's magic number) was
// read as an OBJ of 0 vertices with exit status 0. No reader gives an empty model: each names
// the file and what it found instead, and a file of vertices alone stays a point cloud.
TEST_F(QuirksFolder, EveryReaderRefusesAFileThatGivesNoVertex) {
    std::string fork = std::string("\x00\x05\x16\x07\x00\x02\x00\x00Mac OS X        ", 24);
    fork.resize(4096, '\0');
    for (const ModelSuffix& known : kModelSuffixes) {
        const std::string suffix(known.suffix);
        SCOPED_TRACE(suffix);
        const std::string forkFile = write("._m" + suffix, fork);
        EXPECT_EQ(errorOfLoading(forkFile).rfind(forkFile + ": ", 0), 0U)
            << errorOfLoading(forkFile);
        const auto cases = kNoVertex.find(suffix);
        if (cases == kNoVertex.end()) {
            ADD_FAILURE() << "no vertex-less sample for " << suffix << ": add one";
            continue;
        }
        for (const auto& [bytes, found] : cases->second) {
            const std::string file = write("empty" + suffix, bytes);
            EXPECT_EQ(errorOfLoading(file), file + ": no vertex: " + found);
        }
    }
    // What a text reader found is shown without its control bytes.
    const std::string off = (dir_ / "._m.off").string();
    EXPECT_EQ(errorOfLoading(off), off +
                                       ": line 1: not an OFF file: the first word must be OFF, "
                                       "COFF, NOFF or CNOFF, not "
                                       "'\\x00\\x05\\x16\\x07\\x00\\x02\\x00\\x00Mac'");
    const ModelReadResult cloud = loadModel(write("cloud.obj", "v 0 0 0\nv 1 2 3\n"));
    EXPECT_EQ(cloud.mesh.positions.size(), 2U);
    EXPECT_EQ(cloud.mesh.triangleCount(), 0U);
}

}  // namespace real_file_quirks_test
}  // namespace igstudio
