// compare's default battery proved by mutation: every one-term mistake of the seed's equation
// (data/shaders/seed_phong.frag with one thing changed) fails it, and every rewrite of the right
// equation in other words passes it.
#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace shader_mutation_test {

const std::string kShaders = IGSTUDIO_DATA_SHADERS;

// One change of the seed's source: `from`, which must occur in it, becomes `to`.
struct Edit {
    std::string from;
    std::string to;
};

// A shader made from the seed's by some edits, and what it does.
struct Variant {
    std::string what;
    std::vector<Edit> edits;
    // The start of the mistake compare names, after "mistake: "; empty where no one term
    // explains it (compare then says so and shows the worst pixel's terms).
    std::string named;
};

const std::string kOnTest = "if (!light[i].on) {\n            continue;\n        }";
const std::string kDirectionToLight =
    "vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz\n"
    "                                            : normalize(light[i].position.xyz - position);";

// One term wrong each. A mistake no picture can show is not a mistake, and one is left out for
// that reason: the clamp missing altogether gives the same pixels as the clamp after the
// texture (the framebuffer clamps what the shader writes), so only the second is listed.
const std::vector<Variant> kMistakes = {
    // Light 1 has no ambient intensity, so the colour without the ambient terms is the colour
    // without light 0's: compare names that.
    {"the ambient term dropped",
     {{"intensity += light[i].ambient * Ka;", ""}},
     "your colour is the reference's without light 0's ambient term"},
    {"the diffuse term dropped",
     {{"intensity += light[i].diffuse * Kd * cosAlpha;", ""}},
     "your colour is the reference's without the diffuse terms (of both lights)"},
    {"the specular term dropped",
     {{"intensity += light[i].specular * Ks * pow(cosBeta, shininess);", ""}},
     "your colour is the reference's without the specular terms (of both lights)"},
    {"Kd for Ka",
     {{"light[i].ambient * Ka", "light[i].ambient * Kd"}},
     "your ambient term is Kd times the light's ambient, not Ka times it"},
    {"Kd for Ks",
     {{"light[i].specular * Ks", "light[i].specular * Kd"}},
     "your specular term is Kd times the light's specular, not Ks times it"},
    {"Ka for Kd",
     {{"light[i].diffuse * Kd", "light[i].diffuse * Ka"}},
     "your diffuse term is Ka times the light's diffuse, not Kd times it"},
    {"the light's diffuse intensity for its specular",
     {{"light[i].specular * Ks", "light[i].diffuse * Ks"}},
     "your specular term is Ks times the light's diffuse, not its specular"},
    {"light 0 ignored",
     {{"for (int i = 0; i < 2; ++i)", "for (int i = 1; i < 2; ++i)"}},
     "your colour is the reference's without light 0 (none of its terms)"},
    {"light 1 ignored",
     {{"for (int i = 0; i < 2; ++i)", "for (int i = 0; i < 1; ++i)"}},
     "your colour is the reference's without light 1 (none of its terms)"},
    {"the lights' `on` ignored",
     {{kOnTest, ""}},
     "your colour has light 1's terms though it is off (light[1].on is not tested)"},
    {"the point light taken as directional",
     {{kDirectionToLight, "vec3 L = normalize(light[i].position.xyz);"}},
     "your point light (light 1) is taken as directional"},
    {"the direction to the point light not normalized",
     {{"normalize(light[i].position.xyz - position)", "(light[i].position.xyz - position)"}},
     ""},
    {"the normal not normalized", {{"vec3 N = normalize(normal);", "vec3 N = normal;"}}, ""},
    {"a constant view direction",
     {{"vec3 O = normalize(eye - position);", "vec3 O = vec3(0.0, 0.0, 1.0);"}},
     "your direction to the eye is the same everywhere, not normalize(eye - position)"},
    {"the reflection of L instead of -L",
     {{"reflect(-L, N)", "reflect(L, N)"}},
     "your highlight is the reflection of L, not of -L"},
    {"|cos(alpha)|",
     {{"max(dot(N, L), 0.0)", "abs(dot(N, L))"}},
     "your diffuse term lights the side turned away from the light"},
    {"an unclamped cos(alpha)",
     {{"max(dot(N, L), 0.0)", "dot(N, L)"}},
     "your diffuse term takes light away where the light is behind the surface"},
    {"a fixed shininess",
     {{"pow(cosBeta, shininess)", "pow(cosBeta, 32.0)"}},
     "your highlight's exponent is 32, not the material's shininess"},
    {"the ambient term only where the light reaches",
     {{"intensity += light[i].ambient * Ka;",
       "intensity += cosAlpha > 0.0 ? light[i].ambient * Ka : vec3(0.0);"}},
     "your ambient term is missing where the light is behind the surface"},
    {"the clamp after the texture",
     {{"vec3 colour = min(intensity, vec3(1.0));", "vec3 colour = intensity;"},
      {"fragColour = vec4(colour, 1.0);", "fragColour = vec4(min(colour, vec3(1.0)), 1.0);"}},
     "your sum is clamped after the texture multiplies it, or not at all"},
    {"the texture ignored",
     {{"if (hasTexture) {", "if (false) {"}},
     "your colour is the reference's without the texture"},
    {"the texel added, not multiplied",
     {{"colour *= texture(textureMap, texcoord).rgb;",
       "colour += texture(textureMap, texcoord).rgb;"}},
     ""},
};

// The right equation in other words (no mistake to name).
const std::vector<Variant> kRewrites = {
    {"the seed's own", {}, ""},
    {"the eye's direction as -position",
     {{"normalize(eye - position)", "normalize(-position)"}},
     ""},
    {"reflect written out", {{"reflect(-L, N)", "(2.0 * dot(N, L) * N - L)"}}, ""},
    {"clamp() for min()", {{"min(intensity, vec3(1.0))", "clamp(intensity, 0.0, 1.0)"}}, ""},
    {"the ambient and diffuse terms in one sum",
     {{"intensity += light[i].ambient * Ka;\n        intensity += light[i].diffuse * Kd * "
       "cosAlpha;",
       "intensity += light[i].ambient * Ka + light[i].diffuse * Kd * cosAlpha;"}},
     ""},
    {"the lights that are on as a condition, not a continue",
     {{kOnTest, "if (light[i].on) {"},
      {"            intensity += light[i].specular * Ks * pow(cosBeta, shininess);\n        }",
       "            intensity += light[i].specular * Ks * pow(cosBeta, shininess);\n        }\n"
       "        }"}},
     ""},
    {"the texel as a factor of 1 without a texture",
     {{"vec3 colour = min(intensity, vec3(1.0));\n    if (hasTexture) {\n        colour *= "
       "texture(textureMap, texcoord).rgb;  // GL_MODULATE\n    }",
       "vec3 texel = hasTexture ? texture(textureMap, texcoord).rgb : vec3(1.0);\n"
       "    vec3 colour = min(intensity, vec3(1.0)) * texel;"}},
     ""},
};

std::string seedSource() {
    std::ifstream in(kShaders + "/seed_phong.frag");
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The seed's source with `variant`'s edits; fails the test when an edit's text is not there.
std::string sourceOf(const Variant& variant) {
    std::string source = seedSource();
    for (const Edit& edit : variant.edits) {
        const std::size_t at = source.find(edit.from);
        EXPECT_NE(at, std::string::npos) << variant.what << ": no '" << edit.from << "'";
        if (at != std::string::npos) {
            source.replace(at, edit.from.size(), edit.to);
        }
    }
    return source;
}

using ShaderMutation = CliTest;

// compare's default battery of a shader file, at a small size.
ProcessResult compareOf(const std::string& shader) {
    return runProcess(IGSTUDIO_BINARY, {"compare", "--shader", shader, "--size", "160x120"});
}

TEST_F(ShaderMutation, TheListsAreAsLongAsTheIssueAsks) {
    EXPECT_GE(kMistakes.size(), 20U);
    EXPECT_GE(kRewrites.size(), 5U);
    // The mistake is named for at least 80% of them.
    const auto named = std::count_if(kMistakes.begin(), kMistakes.end(),
                                     [](const Variant& v) { return !v.named.empty(); });
    EXPECT_GE(5 * named, 4 * static_cast<long>(kMistakes.size()));
}

// Each mistake fails, and compare names it: the term it changed, or where no term alone
// explains it, says so with the worst pixel's terms.
TEST_F(ShaderMutation, EveryOneTermMistakeFailsTheDefaultBatteryWithItsMistakeNamed) {
    for (std::size_t i = 0; i < kMistakes.size(); ++i) {
        const Variant& mistake = kMistakes[i];
        const ProcessResult result =
            compareOf(write("mistake" + std::to_string(i) + ".frag", sourceOf(mistake)));
        EXPECT_TRUE(result.exited) << mistake.what;
        EXPECT_EQ(result.exitCode, 1) << mistake.what << "\n" << result.out << result.err;
        EXPECT_NE(result.out.find("\nresult: fail\n"), std::string::npos) << mistake.what;
        const std::string expected =
            mistake.named.empty()
                ? "\nmistake: none of the equation's terms alone explains the difference; at "
                  "the worst pixel "
                : "\nmistake: " + mistake.named;
        EXPECT_NE(result.out.find(expected), std::string::npos) << mistake.what << "\n"
                                                                << result.out;
        if (mistake.named.empty()) {
            EXPECT_NE(result.out.find(":\ninspect: object "), std::string::npos) << result.out;
        }
    }
}

TEST_F(ShaderMutation, EveryRewriteOfTheRightEquationPassesTheDefaultBattery) {
    for (std::size_t i = 0; i < kRewrites.size(); ++i) {
        const Variant& rewrite = kRewrites[i];
        const ProcessResult result =
            compareOf(write("rewrite" + std::to_string(i) + ".frag", sourceOf(rewrite)));
        EXPECT_TRUE(result.exited) << rewrite.what;
        EXPECT_EQ(result.exitCode, 0) << rewrite.what << "\n" << result.out << result.err;
        EXPECT_NE(result.out.find("\nresult: pass\n"), std::string::npos) << rewrite.what;
        EXPECT_EQ(result.out.find("mistake: "), std::string::npos) << rewrite.what;
    }
}

}  // namespace shader_mutation_test
}  // namespace igstudio::cli
