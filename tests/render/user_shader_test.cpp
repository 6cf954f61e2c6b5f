// The user's shader (--shader): the examples in data/shaders compile and draw, the seed's
// lighting written as a user shader draws what the built-in lit styles draw on every object in
// every lit style, and a shader that does not build says where, in the user's own lines.
#include "render/user_shader.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "render_fixture.hpp"
#include "scene/key_table.hpp"

namespace igstudio {
namespace user_shader_test {

constexpr int kWidth = 240;
constexpr int kHeight = 180;

std::string readFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

UserShaderSource exampleShader(const std::string& name) {
    const std::filesystem::path file = std::filesystem::path(IGSTUDIO_DATA_SHADERS) / name;
    return {file.filename().string(), readFile(file), std::nullopt, {}};
}

std::vector<std::filesystem::path> exampleShaders() {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(IGSTUDIO_DATA_SHADERS)) {
        if (entry.path().extension() == ".frag") {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

// The keys of the key table that choose a lit fill style.
std::vector<std::string> litStyleKeys() {
    std::vector<std::string> keys;
    for (const KeyBinding& binding : keyTable()) {
        Viewer viewer;
        const FillStyle before = viewer.buildFrame().style;
        viewer.apply(binding.action);
        const FillStyle after = viewer.buildFrame().style;
        if (after != before && isLit(after)) {
            keys.emplace_back(binding.key);
        }
    }
    return keys;
}

// The largest difference of a channel between two pictures, in 1/255 steps.
int largestDifference(const RgbaImage& a, const RgbaImage& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        if (i % 4 != 3) {
            largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
        }
    }
    return largest;
}

class UserShader : public RenderTest {
  protected:
    void TearDown() override {
        renderer_->clearUserShader();
        RenderTest::TearDown();
    }

    static Viewer& prepared(Viewer& viewer) {
        viewer.setViewportSize(kWidth, kHeight);
        viewer.setAxesVisible(false);
        return viewer;
    }

    static RgbaImage drawFrame(Frame frame, bool userShader) {
        frame.userShader = userShader;
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        renderer_->render(frame, kWidth, kHeight, target.id());
        return target.readColour();
    }
};

TEST_F(UserShader, TheLitStylesAreTheKeyTablesFiveLitStyles) {
    EXPECT_EQ(litStyleKeys().size(), 5U);
}

TEST_F(UserShader, EveryExampleCompilesAndDrawsTheObjectInEveryLitStyle) {
    const std::vector<std::filesystem::path> files = exampleShaders();
    ASSERT_GE(files.size(), 5U);
    for (const std::filesystem::path& file : files) {
        SCOPED_TRACE(file.string());
        ASSERT_NO_THROW(renderer_->setUserShader(exampleShader(file.filename().string())));
        for (const std::string& style : litStyleKeys()) {
            Viewer viewer;
            replay(prepared(viewer), "5 " + style);
            const RgbaImage image = drawFrame(viewer.buildFrame(), true);
            // The middle of the sphere is drawn, and not black.
            const std::uint8_t* middle = image.at(kWidth / 2, kHeight / 2);
            EXPECT_FALSE(samePixel(middle, image.at(0, 0))) << style;
            EXPECT_GT(middle[0] + middle[1] + middle[2], 60) << style;
            EXPECT_GT(coverage(image), kWidth * kHeight / 4) << style;
            // The style draws the user's shader: the normals differ from the lighting.
            if (file.filename() == "normals.frag") {
                EXPECT_GT(largestDifference(image, drawFrame(viewer.buildFrame(), false)), 50)
                    << style;
            }
        }
    }
}

// The seed's equation as a user shader draws what the built-in styles draw, within 1/255 (the
// rounding of two computations in different spaces), on every object, in every lit style, in
// every material, with and without light 1.
TEST_F(UserShader, TheSeedsPhongIsTheBuiltInLightingOnEveryObjectAndLitStyle) {
    renderer_->setUserShader(exampleShader("seed_phong.frag"));
    Mesh frog = readPly(std::string(IGSTUDIO_DATA_MODELS) + "/meshes/rana.ply").mesh;
    ensureVertexNormals(frog);
    const auto model = std::make_shared<const Mesh>(std::move(frog));
    int compared = 0;
    for (int object = 1; object <= Viewer::kObjectCount; ++object) {
        for (const std::string& style : litStyleKeys()) {
            for (const char* more : {"", "M K", "M M J"}) {
                Viewer viewer;
                viewer.setLoadedModel(model, "rana");
                const std::string keys = std::to_string(object) + " " + style + " " + more;
                SCOPED_TRACE(keys);
                replay(prepared(viewer), keys);
                const Frame frame = viewer.buildFrame();
                const RgbaImage yours = drawFrame(frame, true);
                const RgbaImage builtIn = drawFrame(frame, false);
                EXPECT_LE(largestDifference(yours, builtIn), 1);
                EXPECT_GT(coverage(builtIn), 500);
                ++compared;
            }
        }
    }
    EXPECT_EQ(compared, Viewer::kObjectCount * 5 * 3);
}

TEST_F(UserShader, TheWrongExampleDiffersFromTheBuiltInLighting) {
    renderer_->setUserShader(exampleShader("wrong_highlight.frag"));
    Viewer viewer;
    replay(prepared(viewer), "5 F8");
    const Frame frame = viewer.buildFrame();
    EXPECT_GT(largestDifference(drawFrame(frame, true), drawFrame(frame, false)), 20);
}

TEST_F(UserShader, OffInTheFrameDrawsTheBuiltInLighting) {
    Viewer viewer;
    replay(prepared(viewer), "5 F8");
    const RgbaImage builtIn = drawFrame(viewer.buildFrame(), true);
    renderer_->setUserShader(exampleShader("normals.frag"));
    EXPECT_GT(largestDifference(drawFrame(viewer.buildFrame(), true), builtIn), 50);
    replay(viewer, "F9");
    EXPECT_FALSE(viewer.buildFrame().userShader);
    EXPECT_EQ(
        largestDifference(drawFrame(viewer.buildFrame(), viewer.buildFrame().userShader), builtIn),
        0);
}

TEST_F(UserShader, AnUndeclaredInputIsAnErrorOnTheUsersLineAndTheLastGoodShaderStays) {
    renderer_->setUserShader(exampleShader("normals.frag"));
    Viewer viewer;
    replay(prepared(viewer), "5 F8");
    const RgbaImage before = drawFrame(viewer.buildFrame(), true);
    const UserShaderSource bad{"mine.frag",
                               "#version 330 core\n// line 2\nvoid main() {\n"
                               "    fragColour = vec4(vNormal, 1.0);\n}\n",
                               std::nullopt,
                               {}};
    try {
        renderer_->setUserShader(bad);
        ADD_FAILURE() << "an undeclared input compiled";
    } catch (const UserShaderError& error) {
        const std::string message = error.what();
        EXPECT_NE(message.find("mine.frag:4:"), std::string::npos) << message;
        EXPECT_NE(message.find("vNormal"), std::string::npos) << message;
    }
    EXPECT_EQ(largestDifference(drawFrame(viewer.buildFrame(), true), before), 0);
}

TEST_F(UserShader, AVertexShaderErrorNamesTheVertexFile) {
    const UserShaderSource bad{"mine.frag", "void main() { fragColour = vec4(1.0); }\n",
                               "mine.vert", "void main() {\n  position += offset;\n}\n"};
    try {
        renderer_->setUserShader(bad);
        ADD_FAILURE() << "an undeclared name compiled";
    } catch (const UserShaderError& error) {
        EXPECT_NE(std::string(error.what()).find("mine.vert:2:"), std::string::npos)
            << error.what();
    }
}

TEST_F(UserShader, AVertexShaderMovesTheSurface) {
    Viewer viewer;
    replay(prepared(viewer), "5 F8");
    renderer_->setUserShader(
        {"a.frag", "void main() { fragColour = vec4(1.0); }\n", std::nullopt, {}});
    const int whole = coverage(drawFrame(viewer.buildFrame(), true));
    renderer_->setUserShader({"a.frag", "void main() { fragColour = vec4(1.0); }\n", "half.vert",
                              "void main() {\n"
                              "    position = (modelView * vec4(0.5 * vertexPosition, 1.0)).xyz;\n"
                              "    gl_Position = projection * vec4(position, 1.0);\n}\n"});
    const int shrunk = coverage(drawFrame(viewer.buildFrame(), true));
    EXPECT_LT(shrunk, whole * 3 / 4);
    EXPECT_GT(shrunk, 0);
}

TEST_F(UserShader, AnOpenBraceIsReportedAfterTheUsersLastLine) {
    try {
        renderer_->setUserShader({"open.frag", "void main() {\n", std::nullopt, {}});
        ADD_FAILURE() << "an open brace compiled";
    } catch (const UserShaderError& error) {
        EXPECT_NE(std::string(error.what()).find("open.frag: after its last line"),
                  std::string::npos)
            << error.what();
    }
}

TEST_F(UserShader, CodeThatNeedsAFragmentShaderIsDrawnPerPixelInTheGouraudStyles) {
    const std::string note = renderer_->setUserShader(
        {"pixel.frag",
         "void main() { fragColour = vec4(gl_FragCoord.xy / frameSize, 0, 1); }\n",
         std::nullopt,
         {}});
    EXPECT_NE(note.find("F4 and F7 draw pixel.frag per pixel"), std::string::npos) << note;
    EXPECT_NE(note.find("pixel.frag:1:"), std::string::npos) << note;
    // The reason alone: no warnings about the header's inputs before it.
    EXPECT_EQ(note.find("warning"), std::string::npos) << note;
    Viewer viewer;
    replay(prepared(viewer), "5 F4");
    const RgbaImage image = drawFrame(viewer.buildFrame(), true);
    // Red grows with x across the frame: the shader ran per pixel.
    EXPECT_LT(image.at(kWidth / 2 - 40, kHeight / 2)[0], image.at(kWidth / 2 + 40, kHeight / 2)[0]);
}

// A shader whose loops take seconds a frame (llvmpipe ends each loop after 65,535 turns) is
// refused after its trial frames, and the last good one stays.
TEST_F(UserShader, AShaderTooSlowToDrawIsRefusedAndTheLastGoodOneStays) {
    renderer_->setUserShader(exampleShader("normals.frag"));
    Viewer viewer;
    replay(prepared(viewer), "5 F8");
    const RgbaImage before = drawFrame(viewer.buildFrame(), true);
    const UserShaderSource slow{
        "slow.frag",
        "void main() {\n    float x = 0.0;\n"
        "    for (int i = 0; i >= 0; ++i) {\n        for (int j = 0; j >= 0; ++j) {\n"
        "            x += sin(x);\n        }\n    }\n"
        "    fragColour = vec4(vec3(x), 1.0);\n}\n",
        std::nullopt,
        {}};
    try {
        renderer_->setUserShader(slow);
        ADD_FAILURE() << "a shader that does not end was taken";
    } catch (const UserShaderError& error) {
        EXPECT_NE(std::string(error.what()).find("slow.frag is too slow to draw"),
                  std::string::npos)
            << error.what();
    }
    EXPECT_EQ(largestDifference(drawFrame(viewer.buildFrame(), true), before), 0);
}

TEST(UserShaderLog, MesasLinesBecomeTheUsersFilesAndLines) {
    const UserShaderSource source{"a.frag", "", "b.vert", ""};
    EXPECT_EQ(userShaderLog("0:12(5): error: `x' undeclared\n", source),
              "a.frag:12:5: error: `x' undeclared\n");
    EXPECT_EQ(userShaderLog("0:10000003(7): error: y\n", source), "b.vert:3:7: error: y\n");
    EXPECT_EQ(userShaderLog("error: linking failed\n", source), "error: linking failed\n");
}

TEST(UserShaderTemplate, HoldsTheHeaderAsCommentsAndAMain) {
    const std::string text = userShaderTemplate();
    EXPECT_NE(text.find("//   uniform Light light[2];"), std::string::npos);
    EXPECT_NE(text.find("//   uniform mat4 modelView;"), std::string::npos);
    EXPECT_NE(text.find("\nvoid main() {"), std::string::npos);
}

}  // namespace user_shader_test
}  // namespace igstudio
