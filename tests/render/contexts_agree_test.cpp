// The one renderer in its two contexts: every state drawn through OpenGL 3.3 core and through
// OpenGL ES 3.0 (shaders built as #version 300 es) gives the same picture within 1/255 and the
// same pick at every pixel tested. The list walks every object, fill style, layer, light,
// material, the textured styles, the crane animated, the array, both projections, the pick
// buffer, normal and frame views, and the user's shader.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "render/framebuffer.hpp"
#include "render/gl_api.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "render/shader_program.hpp"
#include "render/user_shader.hpp"
#include "render_fixture.hpp"
#include "scene/replay.hpp"
#include "scene/viewer.hpp"

namespace igstudio {
namespace contexts_agree_test {

constexpr int kWidth = 240;
constexpr int kHeight = 180;
// Pixels where picks are compared: a grid over the whole view.
constexpr int kPickStep = 12;

struct DrawnState {
    std::string keys;
    bool userShader = false;
};

std::vector<DrawnState> states() {
    std::vector<DrawnState> list;
    for (const char* object : {"1", "2", "3", "4", "5", "6", "7", "8"}) {
        for (const char* style : {"F1", "F2", "F3", "F4", "F5", "F6", "F7", "F8"}) {
            list.push_back({std::string(object) + " " + style});
        }
    }
    for (const char* keys : {"2 p",
                             "2 l",
                             "2 f l",
                             "2 p l F3",
                             "5 l F4",
                             "6 l F2",
                             "8 p l",
                             "5 j F4",
                             "5 k F8",
                             "5 j k F3",
                             "5 m F4",
                             "5 m m F8",
                             "2 m m m F3",
                             "7 a wait:1.5 F4",
                             "7 a wait:3.25 q q F3",
                             "2 9",
                             "5 9 + F3",
                             "7 9 F4",
                             "2 b",
                             "7 b",
                             "5 9 b",
                             "5 n",
                             "5 n n",
                             "7 g",
                             "2 v F3",
                             "7 v F4",
                             "5 Left Left Up PgUp F8",
                             "2 9 pick:120,90 F4",
                             "7 pick:120,80 F3 l"}) {
        list.push_back({keys});
    }
    for (const char* style : {"F3", "F4", "F6", "F7", "F8"}) {
        list.push_back({std::string("5 ") + style, true});
        list.push_back({std::string("7 ") + style, true});
    }
    return list;
}

std::string readFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

struct Drawn {
    RgbaImage image;
    std::vector<std::optional<PickHit>> picks;
};

// Every state drawn, and picked over the grid, in a fresh context of `api`.
std::vector<Drawn> drawAll(GlApi api, std::vector<std::string>& errors) {
    HeadlessContext context(api);
    EXPECT_EQ(currentGlApi(), api);
    Renderer renderer;
    const std::filesystem::path shader = std::filesystem::path(IGSTUDIO_DATA_SHADERS) / "toon.frag";
    renderer.setUserShader({shader.filename().string(), readFile(shader), std::nullopt, {}});
    std::vector<Drawn> drawn;
    for (const DrawnState& state : states()) {
        Viewer viewer;
        viewer.setViewportSize(kWidth, kHeight);
        Framebuffer target(Framebuffer::Kind::Colour, kWidth, kHeight);
        std::ostringstream log;
        const auto pick = [&](const Frame& frame, int x, int y) {
            return renderer.pick(frame, kWidth, kHeight, x, y, target.id());
        };
        replayEvents(viewer, parseInputEvents(state.keys), pick, log);
        Frame frame = viewer.buildFrame();
        frame.userShader = state.userShader;
        renderer.render(frame, kWidth, kHeight, target.id());
        Drawn result{target.readColour(), {}};
        for (int y = kPickStep / 2; y < kHeight; y += kPickStep) {
            for (int x = kPickStep / 2; x < kWidth; x += kPickStep) {
                result.picks.push_back(renderer.pick(frame, kWidth, kHeight, x, y, target.id()));
            }
        }
        drawn.push_back(std::move(result));
        for (std::string& error : renderer.takeErrors()) {
            errors.push_back(std::string(glApiName(api)) + ", " + state.keys + ": " + error);
        }
    }
    return drawn;
}

int largestDifference(const RgbaImage& a, const RgbaImage& b) {
    int largest = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        largest = std::max(largest, std::abs(int(a.pixels[i]) - int(b.pixels[i])));
    }
    return largest;
}

TEST(ContextsAgree, EveryStateIsTheSamePictureAndTheSamePicksInBothContexts) {
    std::vector<std::string> errors;
    const std::vector<Drawn> desktop = drawAll(GlApi::DesktopCore33, errors);
    const std::vector<Drawn> es = drawAll(GlApi::Es30, errors);
    for (const std::string& error : errors) {
        ADD_FAILURE() << error;
    }
    const std::vector<DrawnState> list = states();
    ASSERT_EQ(desktop.size(), list.size());
    ASSERT_EQ(es.size(), list.size());
    for (std::size_t i = 0; i < list.size(); ++i) {
        SCOPED_TRACE(list[i].keys + (list[i].userShader ? " (the user's shader)" : ""));
        // A state that draws nothing would agree trivially.
        EXPECT_GT(coverage(desktop[i].image), kWidth * kHeight / 50);
        EXPECT_LE(largestDifference(desktop[i].image, es[i].image), 1);
        ASSERT_EQ(desktop[i].picks.size(), es[i].picks.size());
        int hits = 0;
        for (std::size_t p = 0; p < desktop[i].picks.size(); ++p) {
            const std::optional<PickHit>& a = desktop[i].picks[p];
            const std::optional<PickHit>& b = es[i].picks[p];
            ASSERT_EQ(a.has_value(), b.has_value()) << "pick " << p;
            if (a) {
                EXPECT_EQ(a->item, b->item) << "pick " << p;
                EXPECT_EQ(a->triangle, b->triangle) << "pick " << p;
                ++hits;
            }
        }
        EXPECT_GT(hits, 0);
    }
}

// What the ES path proves: a stage that uses what OpenGL ES 3.0 lacks does not build there,
// while it builds on the desktop, so every shader the other tests build in ES is an ES 3.0 one.
TEST(ContextsAgree, AShaderUsingWhatEs30LacksBuildsOnlyOnTheDesktop) {
    const auto build = [](GlApi api, std::string_view fragmentBody) {
        HeadlessContext context(api);
        const std::string preamble(glslPreamble(api));
        const std::string vertex = preamble + "void main() { gl_Position = vec4(0.0); }\n";
        const std::string fragment = preamble + std::string(fragmentBody);
        try {
            ShaderProgram program({vertex}, {fragment});
            return true;
        } catch (const ShaderBuildError&) {
            return false;
        }
    };
    const std::string_view primitiveId =
        "out vec4 colour;\nvoid main() { colour = vec4(float(gl_PrimitiveID)); }\n";
    const std::string_view bufferTexture =
        "uniform samplerBuffer data;\nout vec4 colour;\n"
        "void main() { colour = texelFetch(data, 0); }\n";
    const std::string_view plain = "out vec4 colour;\nvoid main() { colour = vec4(1.0); }\n";
    EXPECT_TRUE(build(GlApi::DesktopCore33, primitiveId));
    EXPECT_TRUE(build(GlApi::DesktopCore33, bufferTexture));
    EXPECT_FALSE(build(GlApi::Es30, primitiveId));
    EXPECT_FALSE(build(GlApi::Es30, bufferTexture));
    EXPECT_TRUE(build(GlApi::Es30, plain));
}

}  // namespace contexts_agree_test
}  // namespace igstudio
