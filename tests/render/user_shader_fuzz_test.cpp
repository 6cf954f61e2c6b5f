// The header + user code path fed random GLSL: snippets made of the header's names, GLSL's
// words, preprocessor lines, unbalanced braces and comments, and stray bytes. Each one either
// builds or is refused with a UserShaderError naming the file; nothing else, never a crash. It
// runs in the sanitizer suite too (make test), where a fault in the text handling or the log
// translation would be reported.
#include <array>
#include <random>
#include <string>

#include "render/user_shader.hpp"
#include "render_fixture.hpp"

namespace igstudio {
namespace {

constexpr std::array kWords = {
    "position",
    "normal",
    "texcoord",
    "Kd",
    "Ka",
    "Ks",
    "shininess",
    "light[0]",
    "light[1]",
    ".on",
    ".position",
    ".diffuse",
    "eye",
    "time",
    "frameSize",
    "hasTexture",
    "textureMap",
    "fragColour",
    "vec3",
    "vec4",
    "float",
    "int",
    "bool",
    "uniform",
    "in",
    "out",
    "void",
    "main",
    "normalize",
    "dot",
    "max",
    "pow",
    "reflect",
    "texture",
    "gl_FragCoord",
    "discard",
    "return",
    "if",
    "else",
    "(",
    ")",
    "{",
    "}",
    "[",
    "]",
    ";",
    ",",
    ".",
    "=",
    "+",
    "-",
    "*",
    "/",
    "<",
    ">",
    "?",
    ":",
    "0.5",
    "1",
    "2.0e10",
    "-3",
    "1e-40",
    "0x7fffffff",
    "/*",
    "*/",
    "//",
    "\\\n",
    "\n",
    "\n#define main other\n",
    "\n#if 1\n",
    "\n#endif\n",
    "\n#line 99999999\n",
    "\n#version 330 core\n",
    "\n#extension GL_ARB_gpu_shader5 : require\n",
    "\n#error no\n",
    "\n#undef main\n",
    "\xff\xfe",
    "\x01",
    "\t",
    "igUserFragmentMain",
    "igColour",
    "uFirstTriangle",
};

// A random snippet: usually inside a main, so that some of them build.
std::string snippet(std::mt19937& random) {
    std::uniform_int_distribution<std::size_t> word(0, kWords.size() - 1);
    std::uniform_int_distribution<int> length(0, 40);
    std::string text;
    const bool inMain = random() % 3 != 0;
    if (inMain) {
        text = "void main() {\n    fragColour = vec4(";
    }
    for (int i = length(random); i > 0; --i) {
        text.append(kWords[word(random)]).push_back(' ');
    }
    if (inMain && random() % 2 == 0) {
        text.append(", 1.0);\n}\n");
    }
    return text;
}

using UserShaderFuzz = RenderTest;

TEST_F(UserShaderFuzz, RandomSnippetsBuildOrAreRefusedWithAMessage) {
    std::mt19937 random(31);
    int built = 0;
    int refused = 0;
    for (int i = 0; i < 150; ++i) {
        const UserShaderSource source{"fuzz.frag", snippet(random), std::nullopt, {}};
        SCOPED_TRACE(source.fragment);
        try {
            renderer_->setUserShader(source);
            ++built;
        } catch (const UserShaderError& error) {
            EXPECT_EQ(std::string(error.what()).rfind("shader fuzz.frag", 0), 0U) << error.what();
            ++refused;
        }
    }
    renderer_->clearUserShader();
    // Both ways were taken.
    EXPECT_GT(built, 0);
    EXPECT_GT(refused, 0);
}

TEST(UserShaderLogFuzz, AnyLogIsTranslatedWithoutFault) {
    std::mt19937 random(7);
    const std::string alphabet = "0123456789:() error\n";
    const UserShaderSource source{"a.frag", "", "b.vert", ""};
    for (int i = 0; i < 20000; ++i) {
        std::string log;
        for (int n = static_cast<int>(random() % 60); n > 0; --n) {
            log.push_back(alphabet[random() % alphabet.size()]);
        }
        const std::string translated = userShaderLog(log, source);
        EXPECT_LE(translated.size(), log.size() * 8 + 64);
    }
}

}  // namespace
}  // namespace igstudio
