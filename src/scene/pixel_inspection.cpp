#include "scene/pixel_inspection.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>

#include "core/mesh_cache.hpp"
#include "core/normals.hpp"

namespace igstudio {

namespace {

struct Ray {
    glm::dvec3 origin{0.0};
    glm::dvec3 direction{0.0};
};

// The ray through the centre of pixel (x, y), origin top-left, from the near to the far plane:
// the pixel's centre is where the rasterizer (and the pick pass) samples it.
Ray rayThroughPixel(const Frame& frame, double x, double y, int width, int height) {
    const glm::dmat4 toWorld = glm::inverse(glm::dmat4(frame.projection) * glm::dmat4(frame.view));
    const double ndcX = 2.0 * (std::floor(x) + 0.5) / width - 1.0;
    const double ndcY = 1.0 - 2.0 * (std::floor(y) + 0.5) / height;
    auto unproject = [&](double depth) {
        const glm::dvec4 point = toWorld * glm::dvec4(ndcX, ndcY, depth, 1.0);
        return glm::dvec3(point) / point.w;
    };
    const glm::dvec3 near = unproject(-1.0);
    return {near, unproject(1.0) - near};
}

// Möller-Trumbore, without rejecting points just outside the triangle: the pick pass found it
// at this pixel, so only rounding can put the point outside. Barycentric weights of v0, v1, v2.
std::optional<glm::dvec3> intersect(const Ray& ray, const glm::dvec3 (&v)[3]) {
    const glm::dvec3 edge1 = v[1] - v[0];
    const glm::dvec3 edge2 = v[2] - v[0];
    const glm::dvec3 p = glm::cross(ray.direction, edge2);
    const double determinant = glm::dot(edge1, p);
    if (determinant == 0.0 || !std::isfinite(determinant)) {
        return std::nullopt;
    }
    const glm::dvec3 s = ray.origin - v[0];
    const double u = glm::dot(s, p) / determinant;
    const glm::dvec3 q = glm::cross(s, edge1);
    const double w = glm::dot(ray.direction, q) / determinant;
    return glm::dvec3(1.0 - u - w, u, w);
}

// gl_FrontFacing for the triangle: counter-clockwise on screen, except that a closed mesh drawn
// with a mirroring model matrix has its winding turned by the renderer (see renderer.cpp) and
// shows only its front faces.
bool frontFacing(const Mesh& mesh, const glm::mat4& model, const Ray& ray,
                 const glm::dvec3 (&v)[3]) {
    const bool mirrored = glm::determinant(glm::mat3(model)) < 0.0F;
    if (mirrored &&
        mesh.derived().closedAndFacingOutward(mesh, std::stop_token()).value_or(false)) {
        return true;
    }
    return glm::dot(glm::cross(v[1] - v[0], v[2] - v[0]), ray.direction) < 0.0;
}

template <class T>
T interpolate(const glm::dvec3& weights, const T (&values)[3]) {
    T sum = values[0] * static_cast<float>(weights[0]);
    sum += values[1] * static_cast<float>(weights[1]);
    sum += values[2] * static_cast<float>(weights[2]);
    return sum;
}

std::array<LightContribution, 2> interpolateTerms(
    const glm::dvec3& weights, const std::array<LightContribution, 2> (&terms)[3]) {
    std::array<LightContribution, 2> result{};
    for (std::size_t light = 0; light < result.size(); ++light) {
        for (int c = 0; c < 3; ++c) {
            const auto weight = static_cast<float>(weights[c]);
            result[light].ambient += weight * terms[c][light].ambient;
            result[light].diffuse += weight * terms[c][light].diffuse;
            result[light].specular += weight * terms[c][light].specular;
        }
    }
    return result;
}

// What the vertex stage gives the three corners of triangle `t` of `item`.
struct Corners {
    glm::vec3 world[3];
    glm::vec3 normal[3];   // world space, turned towards the viewer on a back face
    glm::vec3 diffuse[3];  // Kd
    glm::vec3 colour[3];   // the unlit solid style's colour
    glm::vec2 texcoord[3];
};

Corners cornersOf(const Frame& frame, const DrawItem& item, std::size_t t, bool back,
                  bool textured) {
    const Mesh& mesh = *item.mesh;
    const glm::mat3 normalMatrix = glm::mat3(glm::transpose(glm::inverse(item.model)));
    // The normals the renderer uploads (gpu_mesh.cpp), from the mesh's cache.
    const std::shared_ptr<const std::vector<glm::vec3>> held = vertexNormalsOf(mesh);
    const std::vector<glm::vec3>& normals = *held;
    // Kd: the vertex colours, else white where a texture modulates, else the item's.
    const glm::vec3 itemDiffuse = textured              ? glm::vec3(1.0F)
                                  : item.litInOwnColour ? item.colour
                                                        : frame.material.diffuse;
    Corners corners{};
    for (int c = 0; c < 3; ++c) {
        const unsigned index = mesh.triangles[t][c];
        corners.world[c] = glm::vec3(item.model * glm::vec4(mesh.positions[index], 1.0F));
        const glm::vec3 normal = normalMatrix * normals[index];
        corners.normal[c] = back ? -normal : normal;
        corners.diffuse[c] = mesh.hasColors() ? glm::vec3(mesh.colors[index]) : itemDiffuse;
        corners.colour[c] = mesh.hasColors() ? glm::vec3(mesh.colors[index]) : item.colour;
        corners.texcoord[c] = mesh.hasTexcoords() ? mesh.texcoords[index] : glm::vec2(0.0F);
    }
    return corners;
}

// The style's colour and terms at the point (everything but the geometry).
void shadeInspection(const Frame& frame, const DrawItem& item, std::size_t t,
                     Inspection& inspection) {
    const Mesh& mesh = *item.mesh;
    const FillStyle style = drawnStyle(frame.style, mesh.hasTexcoords());
    const bool textured = isTextured(style);
    const Corners corners = cornersOf(frame, item, t, inspection.backFace, textured);
    const glm::dvec3& weights = inspection.barycentric;
    if (textured) {
        inspection.texcoord = interpolate(weights, corners.texcoord);
    }
    for (std::size_t light = 0; light < frame.lights.size(); ++light) {
        inspection.lightOn[light] = frame.lights[light].enabled;
    }
    auto termsAt = [&](const glm::vec3& position, const glm::vec3& normal,
                       const glm::vec3& diffuse) {
        return lightContributions(position, normal, diffuse, frame.material, frame.lights,
                                  frame.eye);
    };
    switch (style) {
        case FillStyle::FlatLit:
        case FillStyle::TextureFlatLit: {
            inspection.shading = InspectedShading::Flat;
            const glm::vec3 face =
                glm::mat3(glm::transpose(glm::inverse(item.model))) * faceNormal(mesh, t);
            inspection.normal = glm::normalize(inspection.backFace ? -face : face);
            inspection.litPosition = corners.world[2];
            inspection.kd = corners.diffuse[2];
            inspection.lights = termsAt(corners.world[2], inspection.normal, corners.diffuse[2]);
            inspection.total = sumClamped(inspection.lights);
            return;
        }
        case FillStyle::GouraudLit:
        case FillStyle::TextureGouraudLit: {
            inspection.shading = InspectedShading::Gouraud;
            std::array<LightContribution, 2> terms[3];
            glm::vec3 totals[3];
            for (int c = 0; c < 3; ++c) {
                terms[c] = termsAt(corners.world[c], corners.normal[c], corners.diffuse[c]);
                totals[c] = sumClamped(terms[c]);
            }
            inspection.normal = glm::normalize(interpolate(weights, corners.normal));
            inspection.litPosition = interpolate(weights, corners.world);
            inspection.kd = interpolate(weights, corners.diffuse);
            inspection.lights = interpolateTerms(weights, terms);
            inspection.total = interpolate(weights, totals);
            return;
        }
        case FillStyle::PhongLit: {
            inspection.shading = InspectedShading::Phong;
            const glm::vec3 normal = interpolate(weights, corners.normal);
            inspection.normal = glm::normalize(normal);
            inspection.litPosition = interpolate(weights, corners.world);
            inspection.kd = interpolate(weights, corners.diffuse);
            inspection.lights = termsAt(inspection.litPosition, normal, inspection.kd);
            inspection.total = sumClamped(inspection.lights);
            return;
        }
        case FillStyle::Solid:
            inspection.total = interpolate(weights, corners.colour);
            break;
        case FillStyle::Chess:
            inspection.total = chessColours()[(*mesh.derived().chessColouring(mesh))[t] & 1U];
            break;
        case FillStyle::TextureUnlit:
            // The vertex colours tint the texture (mesh.frag), white without any.
            inspection.total =
                mesh.hasColors() ? interpolate(weights, corners.colour) : glm::vec3(1.0F);
            break;
    }
    inspection.shading = InspectedShading::Unlit;
    inspection.lightOn = {};
    inspection.normal = glm::normalize(interpolate(weights, corners.normal));
}

// The selection's colours, as mesh.frag draws them over the style's.
std::optional<glm::vec3> shownColour(const Frame& frame, const DrawItem& item,
                                     const Inspection& inspection) {
    if (!frame.selection || frame.selection->object != item.pickObject) {
        return std::nullopt;
    }
    if (frame.selection->triangle == inspection.triangle) {
        return glm::vec3(1.0F, 1.0F, 0.0F);
    }
    const bool array =
        frame.items.size() > 1 && frame.items.front().pickObject != frame.items.back().pickObject;
    if (!array) {
        return std::nullopt;
    }
    return glm::mix(inspection.total, glm::vec3(1.0F, 0.55F, 0.1F), 0.35F);
}

std::string number(double value) {
    char text[32];
    // Rounding noise around zero would print as "-0.0000".
    std::snprintf(text, sizeof(text), "%.4f", std::abs(value) < 5e-5 ? 0.0 : value);
    return text;
}

std::string colour(const glm::vec3& value) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.3f,%.3f,%.3f", static_cast<double>(value.x),
                  static_cast<double>(value.y), static_cast<double>(value.z));
    return text;
}

// A difference of colours in 1/255 steps, signed, as `igstudio compare` counts them.
std::string steps(const glm::vec3& difference) {
    char text[64];
    const auto channel = [](float value) {
        const double scaled = static_cast<double>(value) * 255.0;
        // Rounding noise around zero would print as "-0.0".
        return std::abs(scaled) < 0.05 ? 0.0 : scaled;
    };
    std::snprintf(text, sizeof(text), "%+.1f,%+.1f,%+.1f", channel(difference.x),
                  channel(difference.y), channel(difference.z));
    return text;
}

const char* shadingWord(InspectedShading shading) {
    switch (shading) {
        case InspectedShading::Flat:
            return "flat";
        case InspectedShading::Gouraud:
            return "gouraud-interpolated";
        case InspectedShading::Phong:
            return "phong";
        case InspectedShading::Unlit:
            return "unlit";
    }
    return "unlit";
}

// Where the rasteriser samples a pixel, from its bottom-left corner: the four samples of the
// anti-aliased frame (the standard 4x pattern) and the centre, which a frame drawn without
// anti-aliasing samples.
constexpr glm::dvec2 kSamples[] = {
    {0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}, {0.5, 0.5}};

// Window coordinates (x, y from the bottom-left corner in pixels, z the depth in 0..1) of a
// clip-space point in front of the eye.
glm::dvec3 toWindow(const glm::dvec4& clip, int width, int height) {
    const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
    return {(ndc.x + 1.0) * 0.5 * width, (ndc.y + 1.0) * 0.5 * height, (ndc.z + 1.0) * 0.5};
}

constexpr double kDepthTie = 1e-5;

// The window depth of the picked triangle at a point of the window (x, y from the bottom-left
// corner): depth is affine in window coordinates over a triangle, as the rasteriser
// interpolates it. 1 (the far plane) where nothing is drawn.
std::function<double(const glm::dvec2&)> surfaceDepthOf(const Frame& frame,
                                                        const std::optional<PickHit>& hit,
                                                        int width, int height) {
    const auto background = [](const glm::dvec2&) { return 1.0; };
    if (!frame.layers.fill || !hit || hit->item >= frame.items.size()) {
        return background;
    }
    const DrawItem& item = frame.items[hit->item];
    if (!item.mesh || hit->triangle >= item.mesh->triangleCount()) {
        return background;
    }
    const glm::dmat4 clipFromObject =
        glm::dmat4(frame.projection) * glm::dmat4(frame.view) * glm::dmat4(item.model);
    glm::dvec3 corners[3];
    for (int c = 0; c < 3; ++c) {
        const glm::dvec4 clip =
            clipFromObject *
            glm::dvec4(glm::dvec3(item.mesh->positions[item.mesh->triangles[hit->triangle][c]]),
                       1.0);
        if (!(clip.w > 0.0)) {
            return background;  // crossing the eye's plane: clipped, no one plane of depth
        }
        corners[c] = toWindow(clip, width, height);
    }
    const glm::dvec3 normal = glm::cross(corners[1] - corners[0], corners[2] - corners[0]);
    if (normal.z == 0.0 || !std::isfinite(normal.z)) {
        return background;
    }
    return [normal, origin = corners[0]](const glm::dvec2& point) {
        return origin.z -
               (normal.x * (point.x - origin.x) + normal.y * (point.y - origin.y)) / normal.z;
    };
}

// The axis line drawn over pixel (x, y) (origin top-left), if any, in front of the surface
// (`surfaceDepth` at a window point; 1 over the background): a line covers the pixel when it
// covers one of its samples, and the depth test keeps those not behind the surface (the axes
// are drawn after the fill, with LEQUAL). The last axis drawn wins.
std::optional<int> axisOverPixel(const Frame& frame, double x, double y, int width, int height,
                                 const std::function<double(const glm::dvec2&)>& surfaceDepth) {
    if (!frame.axes || frame.pickBuffer) {
        return std::nullopt;
    }
    const glm::dmat4 clipFromWorld = glm::dmat4(frame.projection) * glm::dmat4(frame.view);
    const glm::dvec2 corner(std::floor(x), height - 1.0 - std::floor(y));
    std::optional<int> covering;
    for (int axis = 0; axis < 3; ++axis) {
        glm::dvec4 end(0.0, 0.0, 0.0, 1.0);
        end[axis] = frame.axesLength;
        glm::dvec4 a = clipFromWorld * glm::dvec4(0.0, 0.0, 0.0, 1.0);
        glm::dvec4 b = clipFromWorld * end;
        // Clipped to the near plane (z >= -w), as the rasteriser clips it.
        const double da = a.z + a.w;
        const double db = b.z + b.w;
        if (da < 0.0 && db < 0.0) {
            continue;
        }
        if (da < 0.0) {
            a += (b - a) * (da / (da - db));
        } else if (db < 0.0) {
            b += (a - b) * (db / (db - da));
        }
        if (!(a.w > 0.0) || !(b.w > 0.0)) {
            continue;
        }
        const glm::dvec3 from = toWindow(a, width, height);
        const glm::dvec3 to = toWindow(b, width, height);
        const glm::dvec2 along = glm::dvec2(to) - glm::dvec2(from);
        if (!(std::max(std::abs(along.x), std::abs(along.y)) > 0.0) ||
            !std::isfinite(along.x + along.y)) {
            continue;
        }
        for (const glm::dvec2& sample : kSamples) {
            // A one-pixel line covers the samples within half a pixel of the segment, between
            // its ends.
            const glm::dvec2 offset = corner + sample - glm::dvec2(from);
            const double t = glm::dot(offset, along) / glm::dot(along, along);
            const double across =
                std::abs(offset.x * along.y - offset.y * along.x) / glm::length(along);
            const double depth = from.z + t * (to.z - from.z);
            // The depth buffer holds 24 bits: an axis lying in the surface ties with it, and
            // LEQUAL lets it through.
            if (t >= 0.0 && t <= 1.0 && across <= 0.5 &&
                depth <= surfaceDepth(corner + sample) + kDepthTie) {
                covering = axis;
                break;
            }
        }
    }
    return covering;
}

}  // namespace

namespace {

std::optional<Inspection> inspectSurface(const Frame& frame, const std::optional<PickHit>& hit,
                                         double x, double y, int width, int height) {
    if (!hit || hit->item >= frame.items.size()) {
        return std::nullopt;
    }
    const DrawItem& item = frame.items[hit->item];
    if (!item.mesh || hit->triangle >= item.mesh->triangleCount()) {
        return std::nullopt;
    }
    const Mesh& mesh = *item.mesh;
    const std::size_t t = hit->triangle;
    const glm::dmat4 model(item.model);
    glm::dvec3 corners[3];
    for (int c = 0; c < 3; ++c) {
        corners[c] =
            glm::dvec3(model * glm::dvec4(glm::dvec3(mesh.positions[mesh.triangles[t][c]]), 1.0));
    }
    const Ray ray = rayThroughPixel(frame, x, y, width, height);
    const std::optional<glm::dvec3> weights = intersect(ray, corners);
    if (!weights) {
        return std::nullopt;
    }
    Inspection inspection;
    inspection.object = item.pickObject;
    inspection.triangle = item.firstTriangle + hit->triangle;
    inspection.barycentric = *weights;
    inspection.point =
        (*weights)[0] * corners[0] + (*weights)[1] * corners[1] + (*weights)[2] * corners[2];
    inspection.backFace = !frontFacing(mesh, item.model, ray, corners);
    shadeInspection(frame, item, t, inspection);
    inspection.shown = shownColour(frame, item, inspection);
    inspection.filled = frame.layers.fill;
    return inspection;
}

}  // namespace

std::optional<Inspection> inspectPixel(const Frame& frame, const std::optional<PickHit>& hit,
                                       double x, double y, int width, int height) {
    if (width <= 0 || height <= 0) {
        return std::nullopt;
    }
    if (const std::optional<int> axis =
            axisOverPixel(frame, x, y, width, height, surfaceDepthOf(frame, hit, width, height))) {
        Inspection line;
        line.axis = axis;
        return line;
    }
    return inspectSurface(frame, hit, x, y, width, height);
}

std::string describeInspection(const std::optional<Inspection>& inspection) {
    if (!inspection) {
        return "inspect: none";
    }
    const Inspection& i = *inspection;
    if (i.axis) {
        return std::string("inspect: axis ") + "XYZ"[*i.axis];
    }
    std::string line = "inspect: object " + std::to_string(i.object) + " triangle " +
                       std::to_string(i.triangle) + " point " + number(i.point.x) + " " +
                       number(i.point.y) + " " + number(i.point.z) + " normal " +
                       number(i.normal.x) + " " + number(i.normal.y) + " " + number(i.normal.z);
    if (i.backFace) {
        line += " back-face";
    }
    line += std::string(" ") + shadingWord(i.shading);
    if (i.shading != InspectedShading::Unlit) {
        for (std::size_t light = 0; light < i.lights.size(); ++light) {
            line += " light" + std::to_string(light);
            if (!i.lightOn[light]) {
                line += " off";
                continue;
            }
            line += " ambient " + colour(i.lights[light].ambient) + " diffuse " +
                    colour(i.lights[light].diffuse) + " specular " +
                    colour(i.lights[light].specular);
        }
    }
    line += " total " + colour(i.total);
    if (i.texcoord) {
        line += " times-texel-at " + number(i.texcoord->x) + "," + number(i.texcoord->y);
    }
    if (i.shown) {
        line += " shown " + colour(*i.shown) + " (selection)";
    }
    if (i.yours) {
        line += " yours " + colour(*i.yours);
        if (!i.texcoord) {
            line += " difference " + steps(*i.yours - i.shown.value_or(i.total)) + " (/255)";
        }
    }
    if (!i.filled) {
        line += " (fill layer off: not drawn)";
    }
    return line;
}

}  // namespace igstudio
