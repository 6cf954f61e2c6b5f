// The model formats as a user meets them: --model with each format, the texture an OBJ names,
// export by suffix, and bad files of each format (exit 1, a located message).
#include <QImage>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "../common/differing_pixels.hpp"
#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

const std::string kFormats = IGSTUDIO_DATA_MODELS "/formats";
const std::string kAnt = IGSTUDIO_DATA_MODELS "/meshes/ant.ply";

class ModelFormatsCli : public CliTest {
  protected:
    // Renders object 6 from `model` after `keys`; the picture, or a null image on failure.
    QImage render(const std::string& model, const std::string& keys,
                  const std::vector<std::string>& extra = {}) {
        const std::string out = path("frame" + std::to_string(++frames_) + ".png");
        std::vector<std::string> args{"render", "--model", model, "--size", "160x120",
                                      "--keys", keys,      "-o",  out};
        args.insert(args.end(), extra.begin(), extra.end());
        const ProcessResult result = igstudio(args);
        EXPECT_EQ(result.exitCode, 0) << result.err;
        return QImage(QString::fromStdString(out));
    }
    int frames_ = 0;
};

TEST_F(ModelFormatsCli, EverySampleDrawsExactlyLikeThePly) {
    const QImage ply = render(kAnt, "6");
    ASSERT_FALSE(ply.isNull());
    // Not an empty frame: another model looks different.
    const QImage other = render(IGSTUDIO_DATA_MODELS "/meshes/icosahedron_ascii.ply", "6");
    EXPECT_GT(test::differingPixels(ply, other), 100);
    for (const char* name : {"ant.obj", "ant.off", "ant.gltf", "ant.glb"}) {
        EXPECT_EQ(test::differingPixels(ply, render(kFormats + "/" + name, "6")), 0) << name;
    }
    // STL's normals crease by default; without, it is the same mesh.
    EXPECT_EQ(test::differingPixels(ply, render(kFormats + "/ant.stl", "6", {"--crease", "0"})), 0);
}

// STL parts are creased at 30 degrees unless told otherwise, and every format takes --crease.
TEST_F(ModelFormatsCli, StlNormalsCreaseAt30DegreesAndEveryFormatTakesCrease) {
    const QImage stl = render(kFormats + "/ant.stl", "6");
    const QImage smooth = render(kAnt, "6");
    EXPECT_GT(test::differingPixels(stl, smooth), 100);
    for (const char* name : {"ant.obj", "ant.off", "ant.gltf", "ant.glb"}) {
        EXPECT_EQ(
            test::differingPixels(stl, render(kFormats + "/" + name, "6", {"--crease", "30"})), 0)
            << name;
    }
    EXPECT_EQ(test::differingPixels(stl, render(kAnt, "6", {"--crease", "30"})), 0);
    EXPECT_GT(test::differingPixels(stl, render(kAnt, "6", {"--crease", "10"})), 100);
    const ProcessResult bad =
        igstudio({"render", "--model", kAnt, "--crease", "200", "-o", path("bad.png")});
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_NE(bad.err.find("--crease takes an angle in degrees from 0 to 180, not '200'"),
              std::string::npos)
        << bad.err;
}

// --crease 0 splits nothing (the plain mean: the cube keeps its 8 vertices), as 180 does and
// as the default for a format other than STL does; any angle above 0 under 90 splits each of
// the cube's corners into its three faces' copies.
TEST_F(ModelFormatsCli, CreaseZeroKeepsThePlainMeanAndAboveZeroSplits) {
    const std::string cube = write("cube.obj",
                                   "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\n"
                                   "v 0 1 1\nf 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\n"
                                   "f 3 4 8 7\nf 4 1 5 8\n");
    struct Case {
        std::vector<std::string> crease;
        const char* vertices;
    };
    for (const Case& c :
         {Case{{}, "element vertex 8\n"}, Case{{"--crease", "0"}, "element vertex 8\n"},
          Case{{"--crease", "180"}, "element vertex 8\n"},
          Case{{"--crease", "1"}, "element vertex 24\n"},
          Case{{"--crease", "89"}, "element vertex 24\n"}}) {
        SCOPED_TRACE(c.crease.empty() ? "default" : c.crease[1]);
        const std::string out = path("cube.ply");
        std::vector<std::string> args = {"export", "--model", cube, "--ascii", "-o", out};
        args.insert(args.end(), c.crease.begin(), c.crease.end());
        const ProcessResult run = igstudio(args);
        ASSERT_EQ(run.exitCode, 0) << run.err;
        std::ifstream in(out);
        const std::string text((std::istreambuf_iterator<char>(in)),
                               std::istreambuf_iterator<char>());
        EXPECT_NE(text.find(c.vertices), std::string::npos) << text.substr(0, 300);
    }
}

TEST_F(ModelFormatsCli, PlyIsAnAliasOfModel) {
    const std::string out = path("alias.png");
    const ProcessResult result = igstudio(
        {"render", "--ply", kFormats + "/ant.stl", "--size", "160x120", "--keys", "6", "-o", out});
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(test::differingPixels(QImage(QString::fromStdString(out)),
                                    render(kFormats + "/ant.stl", "6")),
              0);
}

TEST_F(ModelFormatsCli, AnObjShowsItsMapKdTextureInTheTexturedModes) {
    const std::string cube = kFormats + "/chess_cube.obj";
    const QImage own = render(cube, "6 F5");
    const QImage chess =
        render(cube, "6 F5", {"--texture", IGSTUDIO_DATA_MODELS "/textures/chess.jpg"});
    const QImage uv = render(cube, "6 F5", {"--texture", IGSTUDIO_DATA_MODELS "/textures/UV.jpg"});
    EXPECT_EQ(test::differingPixels(own, chess), 0);
    EXPECT_GT(test::differingPixels(own, uv), 500);  // --texture wins over map_Kd
}

TEST_F(ModelFormatsCli, AGltfShowsItsBaseColourTexture) {
    const std::string quad = kFormats + "/quarters_quad.gltf";
    const QImage own = render(quad, "6 F5", {"--no-axes"});
    const QImage given =
        render(quad, "6 F5", {"--no-axes", "--texture", kFormats + "/quarters.png"});
    const QImage plain =
        render(quad, "6 F5", {"--no-axes", "--texture", IGSTUDIO_DATA_MODELS "/textures/UV.jpg"});
    EXPECT_EQ(test::differingPixels(own, given), 0);
    EXPECT_GT(test::differingPixels(own, plain), 500);
}

TEST_F(ModelFormatsCli, KdColoursShowInTheFilledMode) {
    const QImage cube = render(kFormats + "/kd_cube.obj", "F1 drag:40,30", {"--no-axes"});
    bool red = false;
    bool blue = false;
    for (int y = 0; y < cube.height(); ++y) {
        for (int x = 0; x < cube.width(); ++x) {
            const QColor c = cube.pixelColor(x, y);
            red = red || (c.red() > 150 && c.green() < 60 && c.blue() < 60);
            blue = blue || (c.blue() > 150 && c.red() < 60 && c.green() < 90);
        }
    }
    EXPECT_TRUE(red);
    EXPECT_TRUE(blue);
}

TEST_F(ModelFormatsCli, ExportWritesTheFormatItsSuffixNames) {
    for (const char* suffix : {"obj", "stl", "ply"}) {
        const std::string out = path(std::string("ant.") + suffix);
        const ProcessResult exported =
            igstudio({"export", "--model", kAnt, "--keys", "6", "-o", out});
        ASSERT_EQ(exported.exitCode, 0) << exported.err;
        const ProcessResult info = igstudio({"info", out});
        ASSERT_EQ(info.exitCode, 0) << info.err;
        EXPECT_NE(info.out.find("vertices: 486\n"), std::string::npos) << suffix << info.out;
        EXPECT_NE(info.out.find("triangles: 912\n"), std::string::npos) << suffix;
    }
    const ProcessResult info = igstudio({"info", path("ant.stl")});
    EXPECT_NE(info.out.find("type: STL\nformat: binary_little_endian\n"), std::string::npos);
    const ProcessResult bad = igstudio({"export", "--model", kAnt, "-o", path("ant.fbx")});
    EXPECT_TRUE(failedWith(bad, 2, {"ant.fbx", "(known: .ply, .obj, .stl)"}));
}

// A point cloud exports to OBJ as `v` lines that read back as the same cloud; an STL, which
// holds only triangles, is refused and no file is made.
TEST_F(ModelFormatsCli, PointCloudsExportToObjAndAreRefusedByStl) {
    const std::string cloud = write("cloud.ply",
                                    "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\n"
                                    "property float y\nproperty float z\nend_header\n"
                                    "0 0 0\n1 0 0\n0 2 0\n0 0 3\n");
    const std::string obj = path("cloud.obj");
    const ProcessResult exported = igstudio({"export", "--model", cloud, "--keys", "6", "-o", obj});
    ASSERT_EQ(exported.exitCode, 0) << exported.err;
    const ProcessResult info = igstudio({"info", obj});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("vertices: 4\n"), std::string::npos) << info.out;
    EXPECT_NE(info.out.find("triangles: 0\n"), std::string::npos) << info.out;
    const std::string stl = path("cloud.stl");
    EXPECT_TRUE(failedWith(igstudio({"export", "--model", cloud, "--keys", "6", "-o", stl}), 1,
                           {stl, "holds only triangles", "4 vertices", ".ply or .obj"}));
    EXPECT_FALSE(std::filesystem::exists(stl));
}

TEST_F(ModelFormatsCli, BadFilesExitOneNamingTheLineByteOrJsonPosition) {
    struct Bad {
        const char* name;
        std::string bytes;
        std::vector<std::string> needles;
    };
    const std::vector<Bad> files = {
        {"cut.stl",
         std::string(80, 'x') + std::string("\x02\0\0\0", 4) + std::string(60, '\0'),
         {"byte 134", "ends inside triangle 1"}},
        {"ascii.stl", "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0\n", {"line 5"}},
        {"zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 0\n", {"line 4"}},
        {"count.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n", {"line 5", "expected a vertex coordinate"}},
        {"json.gltf", "{\"asset\": {\"version\": \"2.0\"},\n  \"scenes\": [}", {"JSON", "line 2"}},
        {"nothing.xyz", "hello", {"not a model file"}},
    };
    for (const Bad& bad : files) {
        const std::string file = write(bad.name, bad.bytes);
        std::vector<std::string> needles = bad.needles;
        needles.push_back(file);
        EXPECT_TRUE(failedWith(igstudio({"info", file}), 1, needles)) << bad.name;
        EXPECT_TRUE(
            failedWith(igstudio({"render", "--model", file, "-o", path("bad.png")}), 1, needles))
            << bad.name;
    }
}

TEST_F(ModelFormatsCli, OutOfRangeFacesAreDroppedWithOneWarning) {
    const std::string file =
        write("drop.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\nf 1 8 3\n");
    const ProcessResult result =
        igstudio({"render", "--model", file, "--keys", "6", "-o", path("drop.png")});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.err, "igstudio: warning: " + file +
                              ": dropped 2 faces referencing a vertex out of range; the first "
                              "is face 1 with vertex index 8 (counted from 0; the file has 3 "
                              "vertices)\n");
}

}  // namespace
}  // namespace igstudio::cli
