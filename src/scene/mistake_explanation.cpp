#include "scene/mistake_explanation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

namespace igstudio {

namespace {

using Terms = std::array<LightContribution, 2>;

// A one-term change of the seed's equation, as a student's shader might make it.
struct Variation {
    bool ambientFromKd = false;                 // Ia * Kd for Ia * Ka
    bool diffuseFromKa = false;                 // Id * Ka * cos(alpha)
    bool specularFromKd = false;                // Is * Kd * cos^n(beta)
    bool specularIntensityFromDiffuse = false;  // Id * Ks * cos^n(beta)
    std::optional<std::size_t> lightOnIgnored;  // this light lit though it is off
    bool absoluteCosine = false;                // |cos(alpha)|
    bool unclampedCosine = false;               // cos(alpha) below 0 too
    bool reflectL = false;                      // reflect(L, N) for reflect(-L, N)
    bool ambientWhereLit = false;               // the ambient term only where cos(alpha) > 0
    bool constantView = false;                  // O along the view axis everywhere
    bool pointAsDirectional = false;            // L towards the light's position from the eye
    std::optional<float> shininess;             // a fixed n
};

// The terms of the seed's equation with `change` made, where the inspection worked them out
// (reflection_model.cpp is the unchanged equation, followed line by line).
Terms termsWith(const Variation& change, const Frame& frame, const Inspection& at) {
    const glm::vec3 n = glm::normalize(at.normal);
    const glm::vec3 position = at.litPosition;
    const glm::vec3 toEye = change.constantView
                                ? glm::normalize(glm::vec3(glm::inverse(frame.view) *
                                                           glm::vec4(0.0F, 0.0F, 1.0F, 0.0F)))
                                : glm::normalize(frame.eye - position);
    const Material& material = frame.material;
    Terms terms{};
    for (std::size_t i = 0; i < frame.lights.size(); ++i) {
        const Light& light = frame.lights[i];
        if (!light.enabled && change.lightOnIgnored != i) {
            continue;
        }
        const glm::vec3 toLight = change.pointAsDirectional && light.position.w != 0.0F
                                      ? glm::normalize(glm::vec3(light.position) - frame.eye)
                                      : directionToLight(light, position);
        const float cosine = glm::dot(n, toLight);
        const float cosAlpha = change.absoluteCosine    ? std::abs(cosine)
                               : change.unclampedCosine ? cosine
                                                        : std::max(cosine, 0.0F);
        if (!change.ambientWhereLit || cosAlpha > 0.0F) {
            terms[i].ambient = light.ambient * (change.ambientFromKd ? at.kd : material.ambient);
        }
        terms[i].diffuse =
            light.diffuse * (change.diffuseFromKa ? material.ambient : at.kd) * cosAlpha;
        if (cosAlpha > 0.0F) {
            const glm::vec3 reflected = glm::reflect(change.reflectL ? toLight : -toLight, n);
            const float cosBeta = std::max(glm::dot(reflected, toEye), 0.0F);
            terms[i].specular =
                (change.specularIntensityFromDiffuse ? light.diffuse : light.specular) *
                (change.specularFromKd ? at.kd : material.specular) *
                std::pow(cosBeta, change.shininess.value_or(material.shininess));
        }
    }
    return terms;
}

glm::vec3 sumOf(const Terms& terms) {
    glm::vec3 sum(0.0F);
    for (const LightContribution& light : terms) {
        sum += light.ambient + light.diffuse + light.specular;
    }
    return sum;
}

// The texel the reference multiplied its total by at the pixel (1 where nothing is textured);
// none where the total is too dark to tell it.
std::optional<glm::vec3> texelAt(const DifferingPixel& pixel) {
    if (!pixel.inspection.texcoord) {
        return glm::vec3(1.0F);
    }
    constexpr float kDarkest = 0.05F;
    const glm::vec3& total = pixel.inspection.total;
    if (std::min({total.x, total.y, total.z}) < kDarkest) {
        return std::nullopt;
    }
    return glm::min(pixel.reference / total, glm::vec3(1.0F));
}

// A candidate mistake: its name and the colour it gives at a pixel (none where it cannot say).
struct Candidate {
    std::string name;
    std::function<std::optional<glm::vec3>(const DifferingPixel&, const glm::vec3& texel)> colourAt;
};

// A candidate that changes the reference's terms: the colour is their clamped sum times the
// texel, as the seed's.
Candidate changingTerms(std::string name, std::function<Terms(const Inspection&)> change) {
    return {std::move(name),
            [change = std::move(change)](const DifferingPixel& pixel, const glm::vec3& texel) {
                return std::optional<glm::vec3>(
                    glm::min(sumOf(change(pixel.inspection)), glm::vec3(1.0F)) * texel);
            }};
}

// A candidate of a changed equation: the reference's terms plus the change it makes at the
// pixel (the same as the changed terms where the equation is worked out at the pixel).
Candidate changingEquation(std::string name, const Frame& frame, Variation change) {
    return changingTerms(std::move(name), [&frame, change](const Inspection& at) {
        const Terms right = termsWith({}, frame, at);
        const Terms wrong = termsWith(change, frame, at);
        Terms terms = at.lights;
        for (std::size_t i = 0; i < terms.size(); ++i) {
            terms[i].ambient += wrong[i].ambient - right[i].ambient;
            terms[i].diffuse += wrong[i].diffuse - right[i].diffuse;
            terms[i].specular += wrong[i].specular - right[i].specular;
        }
        return terms;
    });
}

using TermOf = glm::vec3 LightContribution::*;

struct TermName {
    TermOf term;
    const char* name;
};

constexpr std::array kTermNames = {TermName{&LightContribution::ambient, "ambient"},
                                   TermName{&LightContribution::diffuse, "diffuse"},
                                   TermName{&LightContribution::specular, "specular"}};

std::vector<Candidate> candidates(const Frame& frame) {
    std::vector<Candidate> list;
    for (const TermName& term : kTermNames) {
        for (std::size_t light = 0; light < 2; ++light) {
            list.push_back(changingTerms("your colour is the reference's without light " +
                                             std::to_string(light) + "'s " + term.name + " term",
                                         [term, light](const Inspection& at) {
                                             Terms terms = at.lights;
                                             terms[light].*term.term = glm::vec3(0.0F);
                                             return terms;
                                         }));
        }
        list.push_back(changingTerms(std::string("your colour is the reference's without the ") +
                                         term.name + " terms (of both lights)",
                                     [term](const Inspection& at) {
                                         Terms terms = at.lights;
                                         for (LightContribution& light : terms) {
                                             light.*term.term = glm::vec3(0.0F);
                                         }
                                         return terms;
                                     }));
    }
    for (std::size_t light = 0; light < 2; ++light) {
        list.push_back(changingTerms("your colour is the reference's without light " +
                                         std::to_string(light) + " (none of its terms)",
                                     [light](const Inspection& at) {
                                         Terms terms = at.lights;
                                         terms[light] = {};
                                         return terms;
                                     }));
        if (!frame.lights[light].enabled) {
            Variation change;
            change.lightOnIgnored = light;
            list.push_back(changingEquation("your colour has light " + std::to_string(light) +
                                                "'s terms though it is off (light[" +
                                                std::to_string(light) + "].on is not tested)",
                                            frame, change));
        }
    }
    const auto variation = [&](std::string name, bool Variation::*flag) {
        Variation change;
        change.*flag = true;
        list.push_back(changingEquation(std::move(name), frame, change));
    };
    variation("your ambient term is Kd times the light's ambient, not Ka times it",
              &Variation::ambientFromKd);
    variation("your diffuse term is Ka times the light's diffuse, not Kd times it",
              &Variation::diffuseFromKa);
    variation("your specular term is Kd times the light's specular, not Ks times it",
              &Variation::specularFromKd);
    variation("your specular term is Ks times the light's diffuse, not its specular",
              &Variation::specularIntensityFromDiffuse);
    variation(
        "your diffuse term lights the side turned away from the light: |cos(alpha)|, not "
        "max(cos(alpha), 0)",
        &Variation::absoluteCosine);
    variation(
        "your diffuse term takes light away where the light is behind the surface: "
        "cos(alpha) is not clamped at 0",
        &Variation::unclampedCosine);
    variation("your highlight is the reflection of L, not of -L: reflect(L, N) for reflect(-L, N)",
              &Variation::reflectL);
    variation(
        "your ambient term is missing where the light is behind the surface: the seed adds "
        "it for every light that is on",
        &Variation::ambientWhereLit);
    variation("your direction to the eye is the same everywhere, not normalize(eye - position)",
              &Variation::constantView);
    variation(
        "your point light (light 1) is taken as directional: L points to its position from "
        "the eye, not from the point",
        &Variation::pointAsDirectional);
    constexpr std::array kShininesses = {1.0F,  2.0F,  4.0F,  5.0F,  8.0F,  10.0F,  16.0F,
                                         20.0F, 25.0F, 32.0F, 50.0F, 64.0F, 100.0F, 128.0F};
    for (const float shininess : kShininesses) {
        if (shininess == frame.material.shininess) {
            continue;
        }
        Variation change;
        change.shininess = shininess;
        char name[160];
        std::snprintf(name, sizeof(name),
                      "your highlight's exponent is %g, not the material's shininess (n = %g)",
                      static_cast<double>(shininess),
                      static_cast<double>(frame.material.shininess));
        list.push_back(changingEquation(name, frame, change));
    }
    list.push_back(
        {"your colour is the reference's without the texture (the texel is not "
         "multiplied in)",
         [](const DifferingPixel& pixel, const glm::vec3&) -> std::optional<glm::vec3> {
             if (!pixel.inspection.texcoord) {
                 return std::nullopt;
             }
             return pixel.inspection.total;
         }});
    list.push_back(
        {"your sum is clamped after the texture multiplies it, or not at all: the seed "
         "clamps it to 1 before",
         [](const DifferingPixel& pixel, const glm::vec3& texel) -> std::optional<glm::vec3> {
             if (!pixel.inspection.texcoord) {
                 return std::nullopt;
             }
             return glm::min(sumOf(pixel.inspection.lights) * texel, glm::vec3(1.0F));
         }});
    return list;
}

bool within(const glm::vec3& a, const glm::vec3& b, int tolerance) {
    // Half a step more than the tolerance: the pictures are rounded to 1/255, the terms not.
    const float steps = static_cast<float>(tolerance) + 1.5F;
    const glm::vec3 difference = glm::abs(a - b) * 255.0F;
    return std::max({difference.x, difference.y, difference.z}) <= steps;
}

}  // namespace

std::optional<std::string> explainDifference(const Frame& frame,
                                             const std::vector<DifferingPixel>& differing,
                                             const std::vector<DifferingPixel>& agreeing,
                                             int tolerance) {
    const std::vector<Candidate> list = candidates(frame);
    // How many pixels of a kind each candidate explains, and how many could be used.
    struct Counts {
        std::vector<std::size_t> explained;
        std::size_t used = 0;
    };
    const auto count = [&](const std::vector<DifferingPixel>& pixels) {
        Counts counts{std::vector<std::size_t>(list.size(), 0), 0};
        for (const DifferingPixel& pixel : pixels) {
            const std::optional<glm::vec3> texel = texelAt(pixel);
            if (!texel) {
                continue;
            }
            ++counts.used;
            for (std::size_t c = 0; c < list.size(); ++c) {
                const std::optional<glm::vec3> colour = list[c].colourAt(pixel, *texel);
                counts.explained[c] += colour && within(*colour, pixel.yours, tolerance) ? 1U : 0U;
            }
        }
        return counts;
    };
    const Counts differ = count(differing);
    const Counts agree = count(agreeing);
    const auto enough = [](std::size_t explained, std::size_t used) {
        return 4 * explained >= 3 * used;
    };
    const Candidate* best = nullptr;
    std::size_t bestCount = 0;
    for (std::size_t c = 0; c < list.size(); ++c) {
        const std::size_t total = differ.explained[c] + agree.explained[c];
        if (differ.explained[c] > 0 && enough(differ.explained[c], differ.used) &&
            enough(agree.explained[c], agree.used) && total > bestCount) {
            bestCount = total;
            best = &list[c];
        }
    }
    if (best == nullptr) {
        return std::nullopt;
    }
    return best->name;
}

}  // namespace igstudio
