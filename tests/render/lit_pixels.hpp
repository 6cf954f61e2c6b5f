#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "core/normals.hpp"
#include "render/image.hpp"
#include "scene/frame.hpp"
#include "scene/reflection_model.hpp"

namespace igstudio {

// Frames are anti-aliased (4 samples per pixel, each at most 0.4 pixel from the centre), so a
// pixel has one triangle's colour only where all its samples lie inside that triangle: centres
// closer than this to an edge are not predicted (the margin also covers rounding).
constexpr float kEdgeMarginPixels = 0.5F;
constexpr int kTolerance = 2;  // out of 255

// One triangle of a frame, projected: what the rasterizer interpolates between.
struct ProjectedTriangle {
    glm::vec3 world[3];
    glm::vec3 normal[3];  // world-space vertex normals
    glm::vec3 faceNormal;
    glm::vec3 diffuse[3];  // Kd at each vertex: its colour, or the material's
    glm::vec2 window[3];   // window coordinates, origin bottom-left
    float w[3];            // clip w, for perspective-correct interpolation
};

// Which side of the triangles a predictor predicts: those facing the viewer (counter-clockwise
// on screen), or those turned away, lit with the negated normal.
enum class Faces { Front, Back };

// The colour the seed's model (scene/reflection_model.hpp) gives at a pixel of a frame drawn in a
// lit style (F3, F4, F8, and F6, F7 with a uniform texture), or nothing where the pixel is not
// well inside a triangle showing `faces`. It redoes what the rasterizer does: projects the
// vertices, and interpolates with perspective-correct barycentric weights at pixel centres.
// Kd is the vertex colour where the mesh has colours, else the material's.
class LitPixelPredictor {
  public:
    // `texel`: the colour of a uniform texture in the textured modes (the texture's one colour).
    LitPixelPredictor(const Frame& frame, int width, int height,
                      const glm::vec3& texel = glm::vec3(1.0F), Faces faces = Faces::Front)
        : frame_(frame),
          texel_(isTextured(frame.style) ? texel : glm::vec3(1.0F)),
          width_(width),
          height_(height),
          predicted_(static_cast<std::size_t>(width) * static_cast<std::size_t>(height)) {
        const glm::mat4 viewProjection = frame.projection * frame.view;
        for (const DrawItem& item : frame.items) {
            const Mesh& mesh = *item.mesh;
            const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(item.model)));
            const std::vector<glm::vec3> faceNormals = igstudio::faceNormals(mesh);
            for (std::size_t t = 0; t < mesh.triangleCount(); ++t) {
                ProjectedTriangle triangle;
                for (int c = 0; c < 3; ++c) {
                    const unsigned index = mesh.triangles[t][c];
                    const glm::vec4 world = item.model * glm::vec4(mesh.positions[index], 1.0F);
                    const glm::vec4 clip = viewProjection * world;
                    triangle.world[c] = glm::vec3(world);
                    triangle.normal[c] = normalMatrix * mesh.normals[index];
                    triangle.diffuse[c] = mesh.hasColors()          ? glm::vec3(mesh.colors[index])
                                          : isTextured(frame.style) ? glm::vec3(1.0F)
                                                                    : frame.material.diffuse;
                    triangle.window[c] = glm::vec2((clip.x / clip.w + 1.0F) * 0.5F * width,
                                                   (clip.y / clip.w + 1.0F) * 0.5F * height);
                    triangle.w[c] = clip.w;
                }
                triangle.faceNormal = normalMatrix * faceNormals[t];
                const float area = signedArea(triangle);  // > 0: counter-clockwise, front-facing
                if (faces == Faces::Front && area > 0.0F) {
                    rasterize(triangle);
                } else if (faces == Faces::Back && area < 0.0F) {
                    rasterize(turnedToFront(triangle));
                }
            }
        }
    }

    // Pixel (x, row) of the image read back, rows top-down.
    [[nodiscard]] const std::optional<glm::vec3>& at(int x, int row) const {
        return predicted_[static_cast<std::size_t>(height_ - 1 - row) *
                              static_cast<std::size_t>(width_) +
                          static_cast<std::size_t>(x)];
    }

  private:
    static float edge(const glm::vec2& a, const glm::vec2& b, const glm::vec2& p) {
        return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
    }

    static float signedArea(const ProjectedTriangle& t) {
        return edge(t.window[0], t.window[1], t.window[2]);
    }

    // A back-facing triangle as the front-facing one the viewer sees: vertices 0 and 1 swapped
    // (vertex 2 stays the provoking vertex), normals negated, as the shaders light back faces.
    static ProjectedTriangle turnedToFront(ProjectedTriangle t) {
        std::swap(t.world[0], t.world[1]);
        std::swap(t.normal[0], t.normal[1]);
        std::swap(t.diffuse[0], t.diffuse[1]);
        std::swap(t.window[0], t.window[1]);
        std::swap(t.w[0], t.w[1]);
        for (glm::vec3& normal : t.normal) {
            normal = -normal;
        }
        t.faceNormal = -t.faceNormal;
        return t;
    }

    // Predicts the pixels whose centres lie well inside the triangle. Only the front (or only
    // the back) faces of a convex object are given, so no two triangles claim a pixel.
    void rasterize(const ProjectedTriangle& triangle) {
        const glm::vec2 low =
            glm::min(glm::min(triangle.window[0], triangle.window[1]), triangle.window[2]);
        const glm::vec2 high =
            glm::max(glm::max(triangle.window[0], triangle.window[1]), triangle.window[2]);
        const int x0 = std::max(0, static_cast<int>(std::floor(low.x)));
        const int y0 = std::max(0, static_cast<int>(std::floor(low.y)));
        const int x1 = std::min(width_ - 1, static_cast<int>(std::ceil(high.x)));
        const int y1 = std::min(height_ - 1, static_cast<int>(std::ceil(high.y)));
        for (int y = y0; y <= y1; ++y) {
            for (int x = x0; x <= x1; ++x) {
                float lambda[3];
                const glm::vec2 centre(static_cast<float>(x) + 0.5F, static_cast<float>(y) + 0.5F);
                if (wellInside(triangle, centre, lambda)) {
                    predicted_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                               static_cast<std::size_t>(x)] = colourAt(triangle, lambda);
                }
            }
        }
    }

    static bool wellInside(const ProjectedTriangle& t, const glm::vec2& p, float lambda[3]) {
        const float area = signedArea(t);
        for (int c = 0; c < 3; ++c) {
            const glm::vec2& a = t.window[(c + 1) % 3];
            const glm::vec2& b = t.window[(c + 2) % 3];
            const float e = edge(a, b, p);
            if (e / glm::distance(a, b) < kEdgeMarginPixels) {
                return false;
            }
            lambda[c] = e / area;
        }
        return true;
    }

    [[nodiscard]] glm::vec3 colourAt(const ProjectedTriangle& t, const float lambda[3]) const {
        const Material& material = frame_.material;
        auto shadeAt = [&](const glm::vec3& position, const glm::vec3& normal,
                           const glm::vec3& diffuse) {
            return shade(position, normal, diffuse, material, frame_.lights, frame_.eye);
        };
        const bool flat =
            frame_.style == FillStyle::FlatLit || frame_.style == FillStyle::TextureFlatLit;
        const bool gouraud =
            frame_.style == FillStyle::GouraudLit || frame_.style == FillStyle::TextureGouraudLit;
        if (flat) {
            // The light and eye directions are taken at the provoking (last) vertex.
            return shadeAt(t.world[2], t.faceNormal, t.diffuse[2]) * texel_;
        }
        // Perspective-correct weights, as the rasterizer interpolates outputs.
        float mu[3];
        float sum = 0.0F;
        for (int c = 0; c < 3; ++c) {
            mu[c] = lambda[c] / t.w[c];
            sum += mu[c];
        }
        glm::vec3 position(0.0F);
        glm::vec3 normal(0.0F);
        glm::vec3 diffuse(0.0F);
        glm::vec3 interpolated(0.0F);
        for (int c = 0; c < 3; ++c) {
            mu[c] /= sum;
            position += mu[c] * t.world[c];
            normal += mu[c] * t.normal[c];
            diffuse += mu[c] * t.diffuse[c];
            if (gouraud) {
                interpolated += mu[c] * shadeAt(t.world[c], t.normal[c], t.diffuse[c]);
            }
        }
        return (gouraud ? interpolated : shadeAt(position, normal, diffuse)) * texel_;
    }

    const Frame& frame_;
    glm::vec3 texel_;
    int width_;
    int height_;
    std::vector<std::optional<glm::vec3>> predicted_;  // rows bottom-up, as OpenGL's
};

struct Comparison {
    int predicted = 0;
    int mismatched = 0;
    std::string firstMismatch;
};

inline Comparison compareWithModel(const Frame& frame, const RgbaImage& image,
                                   const glm::vec3& texel = glm::vec3(1.0F),
                                   Faces faces = Faces::Front) {
    const LitPixelPredictor predictor(frame, image.width, image.height, texel, faces);
    Comparison result;
    for (int row = 0; row < image.height; ++row) {
        for (int x = 0; x < image.width; ++x) {
            const std::optional<glm::vec3>& expected = predictor.at(x, row);
            if (!expected) {
                continue;
            }
            ++result.predicted;
            const std::uint8_t* pixel = image.at(x, row);
            for (int c = 0; c < 3; ++c) {
                const float want = (*expected)[c] * 255.0F;
                if (std::abs(static_cast<float>(pixel[c]) - want) > kTolerance) {
                    if (result.mismatched == 0) {
                        std::ostringstream text;
                        text << "pixel (" << x << ", " << row << ") is " << int(pixel[0]) << " "
                             << int(pixel[1]) << " " << int(pixel[2]) << ", the model says "
                             << (*expected)[0] * 255.0F << " " << (*expected)[1] * 255.0F << " "
                             << (*expected)[2] * 255.0F;
                        result.firstMismatch = text.str();
                    }
                    ++result.mismatched;
                    break;
                }
            }
        }
    }
    return result;
}

}  // namespace igstudio
