// `igstudio export` keeps what each format holds of what is shown: every object (keys 1 to 8,
// plain and in a textured style) in every format of the output table, read back by loadModel
// and held against the viewer's own flattened mesh; textured models and --texture as OBJ
// with their .mtl and image; and a failed write of any of an OBJ's files replaces none.
#include <algorithm>
#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "core/formats/model_reader.hpp"
#include "core/formats/output_formats.hpp"
#include "core/normals.hpp"
#include "scene/flatten.hpp"
#include "scene/viewer.hpp"

namespace igstudio::cli {
namespace {

std::string fileBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A vertex as the fields a format keeps of it: position, normal, texture coordinates, colour
// (RGB; alpha only where `alpha`).
using VertexRecord = std::array<float, 12>;

std::vector<VertexRecord> sortedVertices(const Mesh& mesh, bool alpha) {
    std::vector<VertexRecord> records;
    for (std::size_t v = 0; v < mesh.vertexCount(); ++v) {
        VertexRecord record{};
        for (int c = 0; c < 3; ++c) {
            record[c] = mesh.positions[v][c];
            record[3 + c] = mesh.hasNormals() ? mesh.normals[v][c] : 0.0F;
        }
        for (int c = 0; c < 2 && mesh.hasTexcoords(); ++c) {
            record[6 + c] = mesh.texcoords[v][c];
        }
        for (int c = 0; c < (alpha ? 4 : 3) && mesh.hasColors(); ++c) {
            record[8 + c] = mesh.colors[v][c];
        }
        records.push_back(record);
    }
    std::sort(records.begin(), records.end());
    records.erase(std::unique(records.begin(), records.end()), records.end());
    return records;
}

// The facet normals of a binary STL, in its order.
std::vector<glm::vec3> stlFacetNormals(const std::string& bytes) {
    std::vector<glm::vec3> normals;
    for (std::size_t at = 84; at + 50 <= bytes.size(); at += 50) {
        glm::vec3 normal;
        std::memcpy(&normal, bytes.data() + at, sizeof(normal));
        normals.push_back(normal);
    }
    return normals;
}

// What the viewer shows after `keys`, flattened as export flattens it.
Mesh shownMesh(const std::vector<std::string>& keys) {
    Viewer viewer;
    for (const std::string& key : keys) {
        viewer.pressKey(key);
    }
    return flattenItems(viewer.currentObjectItems());
}

class ExportKeeps : public CliTest {};

TEST_F(ExportKeeps, EveryObjectInEveryFormatComesBackWithWhatTheFormatHolds) {
    int formats = 0;
    for (const OutputFormat& format : kOutputFormats) {
        if (format.command != OutputCommand::Export) {
            continue;
        }
        ++formats;
        for (int object = 1; object <= Viewer::kObjectCount; ++object) {
            // F5: the textured meshes, with their texture coordinates.
            for (const std::string style : {"F4", "F5"}) {
                const std::vector<std::string> keys = {std::to_string(object), style};
                const std::string out =
                    path("object" + std::to_string(object) + style + std::string(format.suffix));
                SCOPED_TRACE(out);
                const ProcessResult run = igstudio(
                    {"export", "--size", "64x48", "--keys", keys[0] + " " + keys[1], "-o", out});
                ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
                const Mesh shown = shownMesh(keys);
                ASSERT_TRUE(shown.hasNormals());
                EXPECT_EQ(shown.hasColors(), object == 7);  // the crane's parts' own colours
                const ModelReadResult back = loadModel(out);
                EXPECT_EQ(back.mesh.triangleCount(), shown.triangleCount());
                switch (format.writer) {
                    case OutputWriter::Ply:
                    case OutputWriter::Obj: {
                        const bool ply = format.writer == OutputWriter::Ply;
                        EXPECT_EQ(back.mesh.hasColors(), shown.hasColors());
                        EXPECT_EQ(back.mesh.hasTexcoords(), shown.hasTexcoords());
                        EXPECT_TRUE(sortedVertices(back.mesh, ply) == sortedVertices(shown, ply));
                        // An OBJ with texture coordinates names the image the view shows.
                        const bool textured = !ply && shown.hasTexcoords();
                        EXPECT_EQ(back.textures.size(), textured ? 1U : 0U);
                        if (textured && !back.textures.empty() && back.textures[0].file) {
                            EXPECT_TRUE(std::filesystem::exists(*back.textures[0].file));
                        }
                        break;
                    }
                    case OutputWriter::Stl:
                        // Triangles and their normals: the STL's facets are the shown faces'.
                        EXPECT_TRUE(stlFacetNormals(fileBytes(out)) == faceNormals(shown));
                        break;
                    default:
                        ADD_FAILURE() << "export writes a format this test does not know";
                }
            }
        }
    }
    EXPECT_EQ(formats, 3);
    // Some objects have texture coordinates in F5: the OBJ rows above did test textures.
    EXPECT_TRUE(shownMesh({"5", "F5"}).hasTexcoords());
}

// A model with its own texture, and --texture, reopen textured from the OBJ: the .mtl beside it
// names a copy of the image, byte for byte.
TEST_F(ExportKeeps, ATexturedModelAsObjWritesItsMtlAndImage) {
    struct Case {
        std::vector<std::string> args;
        std::string image;  // the image the copy must equal
    };
    const std::string formats = std::string(IGSTUDIO_DATA_MODELS) + "/formats/";
    const std::string textures = std::string(IGSTUDIO_DATA_MODELS) + "/textures/";
    const std::vector<Case> cases = {
        {{"--model", formats + "chess_cube.obj"}, textures + "chess.jpg"},
        {{"--model", formats + "quarters_quad.gltf"}, formats + "quarters.png"},
        {{"--keys", "5 F7", "--texture", textures + "UV.jpg"}, textures + "UV.jpg"},
        {{"--model", formats + "chess_cube.obj", "--texture", textures + "UV.jpg"},
         textures + "UV.jpg"}};
    for (const Case& c : cases) {
        SCOPED_TRACE(c.args.back());
        std::filesystem::remove_all(dir_ / "out");
        std::filesystem::create_directory(dir_ / "out");
        const std::string out = path("out/model.obj");
        std::vector<std::string> args = {"export", "--size", "64x48", "-o", out};
        args.insert(args.end(), c.args.begin(), c.args.end());
        const ProcessResult run = igstudio(args);
        ASSERT_TRUE(run.exited && run.exitCode == 0) << run.err;
        const std::string obj = fileBytes(out);
        EXPECT_NE(obj.find("\nmtllib model.mtl\n"), std::string::npos);
        EXPECT_NE(obj.find("\nusemtl texture0\n"), std::string::npos);
        const std::string mtl = fileBytes(path("out/model.mtl"));
        const std::string copy =
            "model-texture" + std::filesystem::path(c.image).extension().string();
        EXPECT_NE(mtl.find("map_Kd " + copy + "\n"), std::string::npos) << mtl;
        EXPECT_EQ(fileBytes(path("out/" + copy)), fileBytes(c.image));
        const ModelReadResult back = loadModel(out);
        ASSERT_EQ(back.textures.size(), 1U);
        ASSERT_TRUE(back.textures[0].file.has_value());
        EXPECT_EQ(std::filesystem::canonical(*back.textures[0].file),
                  std::filesystem::canonical(path("out/" + copy)));
        EXPECT_TRUE(back.mesh.hasTexcoords());
    }
}

// The .mtl and the image are written as the OBJ is: when one of them cannot be, none of the
// three replaces its old file and no temporary file is left.
TEST_F(ExportKeeps, AFailedWriteOfAnyOfAnObjsFilesReplacesNone) {
    const std::string out = write("ball.obj", "old obj");
    const std::string mtl = write("ball.mtl", "old mtl");
    const std::string image = write("ball-texture.png", "old image");
    // Each of the three in turn cannot be replaced: a folder where the file would go.
    for (const std::string& blocked : {out, mtl, image}) {
        SCOPED_TRACE(blocked);
        const std::string kept = fileBytes(blocked);
        std::filesystem::remove(blocked);
        std::filesystem::create_directory(blocked);
        const ProcessResult run = igstudio({"export", "--keys", "5 F5", "-o", out});
        EXPECT_TRUE(failedWith(run, 1, {blocked, "cannot write"}));
        for (const std::string& other : {out, mtl, image}) {
            if (other != blocked) {
                EXPECT_EQ(fileBytes(other).substr(0, 4), "old ") << other;
            }
        }
        std::filesystem::remove_all(blocked);
        std::ofstream(blocked) << kept;
        for (const auto& entry : std::filesystem::directory_iterator(dir_)) {
            EXPECT_FALSE(entry.path().filename().string().starts_with(".")) << entry.path();
        }
    }
}

}  // namespace
}  // namespace igstudio::cli
