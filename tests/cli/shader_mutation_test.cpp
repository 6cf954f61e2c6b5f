// compare's default battery proved by mutation: every one-term mistake of the seed's equation
// (data/shaders/seed_phong.frag with one thing changed) fails it, and every rewrite of the right
// equation in other words passes it.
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
};

const std::string kOnTest = "if (!light[i].on) {\n            continue;\n        }";
const std::string kDirectionToLight =
    "vec3 L = light[i].position.w == 0.0 ? light[i].position.xyz\n"
    "                                            : normalize(light[i].position.xyz - position);";

// One term wrong each. A mistake no picture can show is not a mistake, and one is left out for
// that reason: the clamp missing altogether gives the same pixels as the clamp after the
// texture (the framebuffer clamps what the shader writes), so only the second is listed.
const std::vector<Variant> kMistakes = {
    {"the ambient term dropped", {{"intensity += light[i].ambient * Ka;", ""}}},
    {"the diffuse term dropped", {{"intensity += light[i].diffuse * Kd * cosAlpha;", ""}}},
    {"the specular term dropped",
     {{"intensity += light[i].specular * Ks * pow(cosBeta, shininess);", ""}}},
    {"Kd for Ka", {{"light[i].ambient * Ka", "light[i].ambient * Kd"}}},
    {"Kd for Ks", {{"light[i].specular * Ks", "light[i].specular * Kd"}}},
    {"Ka for Kd", {{"light[i].diffuse * Kd", "light[i].diffuse * Ka"}}},
    {"the light's diffuse intensity for its specular",
     {{"light[i].specular * Ks", "light[i].diffuse * Ks"}}},
    {"light 0 ignored", {{"for (int i = 0; i < 2; ++i)", "for (int i = 1; i < 2; ++i)"}}},
    {"light 1 ignored", {{"for (int i = 0; i < 2; ++i)", "for (int i = 0; i < 1; ++i)"}}},
    {"the lights' `on` ignored", {{kOnTest, ""}}},
    {"the point light taken as directional",
     {{kDirectionToLight, "vec3 L = normalize(light[i].position.xyz);"}}},
    {"the direction to the point light not normalized",
     {{"normalize(light[i].position.xyz - position)", "(light[i].position.xyz - position)"}}},
    {"the normal not normalized", {{"vec3 N = normalize(normal);", "vec3 N = normal;"}}},
    {"a constant view direction",
     {{"vec3 O = normalize(eye - position);", "vec3 O = vec3(0.0, 0.0, 1.0);"}}},
    {"the reflection of L instead of -L", {{"reflect(-L, N)", "reflect(L, N)"}}},
    {"|cos(alpha)|", {{"max(dot(N, L), 0.0)", "abs(dot(N, L))"}}},
    {"an unclamped cos(alpha)", {{"max(dot(N, L), 0.0)", "dot(N, L)"}}},
    {"a fixed shininess", {{"pow(cosBeta, shininess)", "pow(cosBeta, 32.0)"}}},
    {"the ambient term only where the light reaches",
     {{"intensity += light[i].ambient * Ka;",
       "intensity += cosAlpha > 0.0 ? light[i].ambient * Ka : vec3(0.0);"}}},
    {"the clamp after the texture",
     {{"vec3 colour = min(intensity, vec3(1.0));", "vec3 colour = intensity;"},
      {"fragColour = vec4(colour, 1.0);", "fragColour = vec4(min(colour, vec3(1.0)), 1.0);"}}},
    {"the texture ignored", {{"if (hasTexture) {", "if (false) {"}}},
    {"the texel added, not multiplied",
     {{"colour *= texture(textureMap, texcoord).rgb;",
       "colour += texture(textureMap, texcoord).rgb;"}}},
};

// The right equation in other words.
const std::vector<Variant> kRewrites = {
    {"the seed's own", {}},
    {"the eye's direction as -position", {{"normalize(eye - position)", "normalize(-position)"}}},
    {"reflect written out", {{"reflect(-L, N)", "(2.0 * dot(N, L) * N - L)"}}},
    {"clamp() for min()", {{"min(intensity, vec3(1.0))", "clamp(intensity, 0.0, 1.0)"}}},
    {"the ambient and diffuse terms in one sum",
     {{"intensity += light[i].ambient * Ka;\n        intensity += light[i].diffuse * Kd * "
       "cosAlpha;",
       "intensity += light[i].ambient * Ka + light[i].diffuse * Kd * cosAlpha;"}}},
    {"the lights that are on as a condition, not a continue",
     {{kOnTest, "if (light[i].on) {"},
      {"            intensity += light[i].specular * Ks * pow(cosBeta, shininess);\n        }",
       "            intensity += light[i].specular * Ks * pow(cosBeta, shininess);\n        }\n"
       "        }"}}},
    {"the texel as a factor of 1 without a texture",
     {{"vec3 colour = min(intensity, vec3(1.0));\n    if (hasTexture) {\n        colour *= "
       "texture(textureMap, texcoord).rgb;  // GL_MODULATE\n    }",
       "vec3 texel = hasTexture ? texture(textureMap, texcoord).rgb : vec3(1.0);\n"
       "    vec3 colour = min(intensity, vec3(1.0)) * texel;"}}},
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

TEST_F(ShaderMutation, TheListsAreAsLongAsTheIssueAsks) {
    EXPECT_GE(kMistakes.size(), 20U);
    EXPECT_GE(kRewrites.size(), 5U);
}

TEST_F(ShaderMutation, EveryOneTermMistakeFailsTheDefaultBattery) {
    for (std::size_t i = 0; i < kMistakes.size(); ++i) {
        const std::string file =
            write("mistake" + std::to_string(i) + ".frag", sourceOf(kMistakes[i]));
        const ProcessResult result = igstudio({"compare", "--shader", file, "--size", "160x120"});
        EXPECT_TRUE(result.exited) << kMistakes[i].what;
        EXPECT_EQ(result.exitCode, 1) << kMistakes[i].what << "\n" << result.out << result.err;
        EXPECT_NE(result.out.find("\nresult: fail\n"), std::string::npos) << kMistakes[i].what;
    }
}

TEST_F(ShaderMutation, EveryRewriteOfTheRightEquationPassesTheDefaultBattery) {
    for (std::size_t i = 0; i < kRewrites.size(); ++i) {
        const std::string file =
            write("rewrite" + std::to_string(i) + ".frag", sourceOf(kRewrites[i]));
        const ProcessResult result = igstudio({"compare", "--shader", file, "--size", "160x120"});
        EXPECT_TRUE(result.exited) << kRewrites[i].what;
        EXPECT_EQ(result.exitCode, 0) << kRewrites[i].what << "\n" << result.out << result.err;
        EXPECT_NE(result.out.find("\nresult: pass\n"), std::string::npos) << kRewrites[i].what;
    }
}

}  // namespace shader_mutation_test
}  // namespace igstudio::cli
