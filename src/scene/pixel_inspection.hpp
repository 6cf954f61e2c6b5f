#pragma once

#include <array>
#include <cstdint>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>

#include "scene/frame.hpp"
#include "scene/reflection_model.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// How the style drawing the inspected triangle forms its colour.
enum class InspectedShading {
    Flat,     // F3, F6: the face normal, lit once at the triangle's provoking (last) vertex
    Gouraud,  // F4, F7: lit at each vertex, the three results interpolated at the point
    Phong,    // F8: the interpolated normal, lit at the point
    Unlit,    // F1, F2, F5: the colour drawn, no equation
};

// Inspect a pixel: the seed's lighting equation (section 4.2.2) at one pixel of a frame, with
// the values the shaders use there (src/render/shaders/), so `total` is the pixel's colour.
struct Inspection {
    std::uint32_t object = 0;    // as a pick reports it: the object's index in the array
    std::uint32_t triangle = 0;  // in the object's flattened triangle numbering
    // Where the view ray through the pixel's centre meets the triangle (world space), and its
    // barycentric coordinates there (vertices 0, 1, 2): the perspective-correct weights the
    // rasterizer interpolates with.
    glm::dvec3 point{0.0};
    glm::dvec3 barycentric{0.0};
    // Unit, world space, as lit: on a back face the shaders light the flipped normal.
    glm::vec3 normal{0.0F};
    bool backFace = false;
    InspectedShading shading = InspectedShading::Unlit;
    std::array<bool, 2> lightOn{};
    // Where the lit styles work the equation out (world space), with which Kd: the provoking
    // vertex's in flat shading, the point's (interpolated) in Phong and Gouraud shading.
    glm::vec3 litPosition{0.0F};
    glm::vec3 kd{0.0F};
    // The lit styles' terms per light; in Gouraud shading each is the interpolation of the
    // three vertices' terms.
    std::array<LightContribution, 2> lights{};
    // The style's colour: the clamped sum of the terms (Gouraud: the interpolation of the
    // vertices' clamped sums), or the unlit colour. Where `texcoord` is set the pixel is this
    // times the texel there (as GL_MODULATE did); the texel is not sampled here.
    glm::vec3 total{0.0F};
    std::optional<glm::vec2> texcoord;
    // The pixel's colour where it is not `total`: the selected triangle is drawn yellow, the
    // selected object of an array tinted orange.
    std::optional<glm::vec3> shown;
    // Whether the fill layer is drawn: with it off the pick still finds the triangle (as a
    // click inside a wireframe triangle picks it) but the pixel shows the background or lines.
    bool filled = true;
    // The axis line (0 X, 1 Y, 2 Z) drawn over the pixel, in front of the surface the pick found
    // (or over the background): the pixel shows the line, not the equation's colour, and the
    // rest of the inspection is not made.
    std::optional<int> axis;
    // With the user's shader drawing the frame (--shader): the colour it drew at the pixel, read
    // back from its frame, beside the reference's colour worked out here. None without one.
    std::optional<glm::vec3> yours;
};

// The inspection of pixel (x, y) (origin top-left; the pixel's centre is used) of a width x
// height view of `frame`, where the pick pass found `hit`; none for a miss (or a triangle the
// ray runs along) unless an axis is drawn over the pixel.
[[nodiscard]] std::optional<Inspection> inspectPixel(const Frame& frame,
                                                     const std::optional<PickHit>& hit, double x,
                                                     double y, int width, int height);

// Its one line: "inspect: object I triangle T point X Y Z normal NX NY NZ phong light0 ambient
// R,G,B diffuse R,G,B specular R,G,B light1 off total R,G,B", "inspect: axis X" (Y, Z) where an
// axis line is drawn over the pixel, or "inspect: none". Colours in 0..1, as the equation has
// them. With `yours`, the line ends "yours R,G,B difference R,G,B (/255)": the user's colour and
// how far it is from the reference's (yours minus the reference's pixel, `shown` or `total`,
// in 1/255 steps; no difference in a textured style, whose texel is not worked out here).
[[nodiscard]] std::string describeInspection(const std::optional<Inspection>& inspection);

}  // namespace igstudio
