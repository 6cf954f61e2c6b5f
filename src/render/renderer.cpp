#include "render/renderer.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <glm/ext/matrix_transform.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>
#include <glm/vec2.hpp>
#include <unordered_map>
#include <utility>
#include <vector>

#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/gl_api.hpp"
#include "render/gpu_mesh.hpp"
#include "render/mesh_programs.hpp"
#include "render/node_axes_pass.hpp"
#include "render/overlay_pass.hpp"
#include "render/render_sync.hpp"
#include "render/shader_program.hpp"
#include "render/texture.hpp"
#include "render/user_shader.hpp"
#include "render/user_shader_probe.hpp"
#include "scene/cloud_point_size.hpp"
#include "scene/pick_colour.hpp"

namespace igstudio {

namespace {

// The points layer's largest point size; dense meshes get smaller points (see drawWire).
constexpr float kPointSize = 6.0F;
// Points this small are drawn as the square sprites GL_POINTS makes: a round one would look
// the same and cost llvmpipe a discard test per fragment.
constexpr float kLargestSquarePoint = 3.0F;
// Samples per pixel of the anti-aliased frame (fewer where the driver offers fewer). llvmpipe
// offers 4 at most besides 8 and 16, and 4 is what a QOpenGLWidget asks for by convention.
constexpr int kSamples = 4;
const glm::vec3 kLineColour(0.08F, 0.08F, 0.10F);
const glm::vec3 kPointColour(0.85F, 0.15F, 0.10F);
const glm::vec3 kFaceNormalColour(0.95F, 0.45F, 0.0F);
const glm::vec3 kVertexNormalColour(0.0F, 0.45F, 0.85F);
// The pick buffer view's background: white, the seed's "nothing" (kNothingPickColour).
constexpr float kNothingWhite = 1.0F;

// The axes as one small line mesh: X red, Y green, Z blue, from the origin.
struct AxesVertex {
    glm::vec3 position;
    glm::vec4 colour;
};

// Back faces of a closed mesh facing outward are always hidden behind its front faces, so they
// are not drawn: about half the triangles of such a mesh never reach the rasteriser. A model
// matrix that mirrors turns the triangles' counter-clockwise order into clockwise.
void cullBackFacesIfClosed(bool closed, const glm::mat4& model) {
    if (!closed) {
        glDisable(GL_CULL_FACE);
        return;
    }
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glFrontFace(glm::determinant(glm::mat3(model)) < 0.0F ? GL_CW : GL_CCW);
}

void stopCulling() {
    glDisable(GL_CULL_FACE);
    glFrontFace(GL_CCW);
}

// Maps the pixel (x, yFromBottom) of a width x height view onto the whole clip volume, as
// gluPickMatrix does. Only to choose the runs of triangles a pick draws (those whose box reaches
// the pixel): the pick itself draws them with the frame's own matrices, so that they are
// rasterised exactly as the pick buffer view draws them.
glm::mat4 pixelWindow(int width, int height, int x, int yFromBottom) {
    const auto w = static_cast<float>(width);
    const auto h = static_cast<float>(height);
    const float centreX = 2.0F * (static_cast<float>(x) + 0.5F) / w - 1.0F;
    const float centreY = 2.0F * (static_cast<float>(yFromBottom) + 0.5F) / h - 1.0F;
    glm::mat4 window(1.0F);
    window[0][0] = w;
    window[1][1] = h;
    window[3][0] = -w * centreX;
    window[3][1] = -h * centreY;
    return window;
}

const std::shared_ptr<const Mesh>& drawnMesh(const Frame& frame, const DrawItem& item) {
    return drawnMesh(frame.coarse, item);
}

// What the renderer was doing when GL reported an error.
enum class RenderPass {
    Setup,
    Fill,
    Lines,
    Points,
    Axes,
    Pick,
    HelpOverlay,
    InspectionBox,
    MessagePanel,
    UserPixel,
    Resolve,
    Normals,
    NodeFrames,
    PickBuffer
};

double processCpuMilliseconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

std::string passName(RenderPass pass) {
    switch (pass) {
        case RenderPass::Setup:
            return "setting up";
        case RenderPass::Fill:
            return "the fill pass";
        case RenderPass::Lines:
            return "the lines pass";
        case RenderPass::Points:
            return "the points pass";
        case RenderPass::Axes:
            return "the axes pass";
        case RenderPass::Pick:
            return "the pick pass";
        case RenderPass::HelpOverlay:
            return "the help overlay pass";
        case RenderPass::InspectionBox:
            return "the inspection box pass";
        case RenderPass::MessagePanel:
            return "the message panel pass";
        case RenderPass::UserPixel:
            return "the user's pixel pass";
        case RenderPass::Resolve:
            return "the resolve pass";
        case RenderPass::Normals:
            return "the normals pass";
        case RenderPass::NodeFrames:
            return "the frames pass";
        case RenderPass::PickBuffer:
            return "the pick buffer pass";
    }
    return "an unknown pass";
}

}  // namespace

struct Renderer::State {
    struct CachedMesh {
        std::weak_ptr<const Mesh> owner;
        std::unique_ptr<GpuMesh> gpu;
    };

    GlApi api = currentGlApi();
    MeshPrograms meshPrograms;
    // The user's shader for the lit styles (--shader); none until one is given.
    std::unique_ptr<UserPrograms> userPrograms;
    ShaderProgram lineProgram{"line.vert", "line.frag", {}};
    ShaderProgram pickProgram{"pick.vert", "pick.frag", {}};
    ShaderProgram cloudProgram{"cloud.vert", "line.frag", {"lighting"}};
    ShaderProgram normalProgram{"normal_line.vert", "line.frag", {}};
    ShaderProgram pickColourProgram{"pick.vert", "pick_colour.frag", {}};
    NodeAxesPass nodeAxes;
    std::unordered_map<const Mesh*, CachedMesh> meshes;
    Texture texture{checkerImage()};
    std::vector<std::optional<Texture>> materialTextures;
    Texture white{RgbaImage{1, 1, {255, 255, 255, 255}}};
    unsigned axesVao = 0;
    unsigned axesBuffer = 0;
    // The ID pass's targets, the view's size, single-sampled, with the same depth buffer: the
    // ids a pick reads, and the colours of the pick buffer view.
    std::unique_ptr<Framebuffer> pickTarget;
    std::unique_ptr<Framebuffer> pickColourTarget;
    // Where userShaderPixel draws its one pixel: the view's size, single-sampled.
    std::unique_ptr<Framebuffer> userPixelTarget;
    // Frames are drawn here and resolved into the caller's framebuffer, so the window and the
    // headless commands anti-alias alike whatever their own framebuffer is.
    std::unique_ptr<Framebuffer> multisampled;
    bool antialiasing = true;
    OverlayPass overlay;
    OverlayPass inspectionBox;
    OverlayPass messagePanel;  // none until setMessagePanel
    std::vector<std::string> errors;

    State() {
        glGenVertexArrays(1, &axesVao);
        glBindVertexArray(axesVao);
        const AxesVertex vertices[] = {
            {{0, 0, 0}, {0.85F, 0.1F, 0.1F, 1}}, {{1, 0, 0}, {0.85F, 0.1F, 0.1F, 1}},
            {{0, 0, 0}, {0.1F, 0.6F, 0.1F, 1}},  {{0, 1, 0}, {0.1F, 0.6F, 0.1F, 1}},
            {{0, 0, 0}, {0.1F, 0.2F, 0.9F, 1}},  {{0, 0, 1}, {0.1F, 0.2F, 0.9F, 1}},
        };
        glGenBuffers(1, &axesBuffer);
        glBindBuffer(GL_ARRAY_BUFFER, axesBuffer);
        glBufferData(GL_ARRAY_BUFFER, sizeof(vertices), vertices, GL_STATIC_DRAW);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(AxesVertex), nullptr);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, sizeof(AxesVertex),
                              reinterpret_cast<const void*>(offsetof(AxesVertex, colour)));
        glBindVertexArray(0);
        checkErrors(RenderPass::Setup);
    }

    ~State() {
        glDeleteBuffers(1, &axesBuffer);
        glDeleteVertexArrays(1, &axesVao);
    }

    State(const State&) = delete;
    State& operator=(const State&) = delete;

    void checkErrors(RenderPass pass) {
        for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
            errors.push_back("GL error 0x" +
                             [&] {
                                 char text[16];
                                 std::snprintf(text, sizeof(text), "%04X", error);
                                 return std::string(text);
                             }() +
                             (pass == RenderPass::Setup ? " while " : " after ") + passName(pass));
        }
    }

    GpuMesh& gpuMesh(const std::shared_ptr<const Mesh>& mesh) {
        CachedMesh& entry = meshes[mesh.get()];
        // A pointer can be reused by a new Mesh after the old one died: the owner tells.
        if (!entry.gpu || entry.owner.expired() || entry.owner.lock() != mesh) {
            entry.gpu = std::make_unique<GpuMesh>(mesh);
            entry.owner = mesh;
        }
        return *entry.gpu;
    }

    // The multisampled target for a width x height frame; 0 where the driver has no MSAA.
    unsigned multisampledTarget(int width, int height) {
        if (!multisampled || multisampled->width() != width || multisampled->height() != height) {
            GLint maxSamples = 0;
            glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
            const int samples = std::min(kSamples, static_cast<int>(maxSamples));
            multisampled.reset();
            if (samples < 2) {
                return 0;
            }
            multisampled =
                std::make_unique<Framebuffer>(Framebuffer::Kind::Colour, width, height, samples);
        }
        return multisampled->id();
    }

    void dropDeadMeshes() {
        std::erase_if(meshes, [](const auto& entry) { return entry.second.owner.expired(); });
    }

    // Fills the items; returns, per item, whether its lines layer was drawn in the fill too.
    std::vector<bool> drawFill(const Frame& frame, int width, int height) {
        texture.bind(kTextureUnit);
        glPolygonOffset(1.0F, 1.0F);
        std::vector<bool> edgesDrawn(frame.items.size(), false);
        // Items of one frame can need different programs (a textured style on meshes with and
        // without texture coordinates): each gets the frame's uniforms once.
        std::vector<const ShaderProgram*> prepared;
        for (std::size_t i = 0; i < frame.items.size(); ++i) {
            const DrawItem& item = frame.items[i];
            const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
            GpuMesh& gpu = gpuMesh(mesh);
            const bool culls =
                mesh == item.mesh ? gpu.cullsBackFaces() : item.standInCullsBackFaces;
            // The lines layer drawn in the fill: no second pass over millions of edges (one as
            // long as the fill on llvmpipe), and no depth offset.
            const FillStyle drawn = drawnStyle(frame.style, gpu.hasTexcoords());
            const bool user = userPrograms && frame.userShader && isLit(drawn);
            ShaderProgram* chosen =
                user ? &userPrograms->forStyle(drawn)
                     : &meshPrograms.forStyle(frame.style, gpu.hasTexcoords(), culls);
            if (frame.layers.lines && !user) {
                ShaderProgram* withEdges =
                    meshPrograms.withEdges(frame.style, gpu.hasTexcoords(), culls);
                if (withEdges != nullptr && gpu.triangleCount() != 0) {
                    chosen = withEdges;
                    edgesDrawn[i] = true;
                }
            }
            const PerTriangleData perTriangle{
                .faceNormals = drawn == FillStyle::FlatLit || drawn == FillStyle::TextureFlatLit,
                .chessClasses = drawn == FillStyle::Chess,
                .corners = edgesDrawn[i]};
            gpu.preparePerTriangle(*mesh, perTriangle);
            const TriangleLayout layout =
                perTriangle.any() ? TriangleLayout::PerTriangle : TriangleLayout::Shared;
            ShaderProgram& program = *chosen;
            // Lines and points drawn over the fill must win the depth test. Only then: the
            // offset costs llvmpipe work on every triangle.
            if (frame.layers.points || (frame.layers.lines && !edgesDrawn[i])) {
                glEnable(GL_POLYGON_OFFSET_FILL);
            } else {
                glDisable(GL_POLYGON_OFFSET_FILL);
            }
            if (std::find(prepared.begin(), prepared.end(), &program) == prepared.end()) {
                if (user) {
                    UserPrograms::setFrameUniforms(program, frame, width, height);
                } else {
                    setFrameUniforms(program, frame);
                    program.set("uViewportSize",
                                glm::vec2(static_cast<float>(width), static_cast<float>(height)));
                    program.set("uEdgeColour", kLineColour);
                }
                prepared.push_back(&program);
            }
            program.use();
            program.set("uModel", item.model);
            program.set("uClipFromObject", frame.projection * frame.view * item.model);
            program.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
            program.set("uUseVertexColour", gpu.hasColours());
            program.set("uColour", item.colour);
            program.set("uDiffuse", item.litInOwnColour ? item.colour : frame.material.diffuse);
            const bool selectedObject =
                frame.selection && frame.selection->object == item.pickObject;
            // The stand-in numbers its triangles otherwise: the selected one is shown again when
            // the full mesh is, once the view is still.
            int selectedTriangle = -1;
            if (selectedObject && mesh == item.mesh &&
                frame.selection->triangle >= item.firstTriangle &&
                frame.selection->triangle - item.firstTriangle < gpu.triangleCount()) {
                selectedTriangle = static_cast<int>(frame.selection->triangle - item.firstTriangle);
            }
            const std::string_view selectedName = user ? "igSelectedTriangle" : "uSelectedTriangle";
            program.set(selectedName, false);
            const bool highlighted =
                selectedObject && frame.items.size() > 1 &&
                frame.items.front().pickObject != frame.items.back().pickObject;
            program.set("uHighlighted", highlighted);
            if (user) {
                UserPrograms::setItemUniforms(program, frame, item, isTextured(drawn));
                program.set("igUseVertexColour", gpu.hasColours());
                program.set("igHighlighted", highlighted);
            }
            cullBackFacesIfClosed(culls, item.model);
            if (isTextured(frame.style) && !materialTextures.empty() && mesh == item.mesh &&
                !mesh->materialRanges.empty() && gpu.hasTexcoords()) {
                drawMaterialRanges(*mesh, gpu, layout);
            } else {
                gpu.drawTriangles(layout);
            }
            // The picked triangle again, alone, in the selection's colour: the same program
            // and vertices give the same depths, so it wins the LEQUAL test exactly where it
            // was drawn. (A per-triangle test in the shader would need a triangle id in every
            // style's layout.)
            if (selectedTriangle >= 0) {
                program.set(selectedName, true);
                gpu.bindTriangles(layout);
                gpu.drawTriangleRange({static_cast<std::uint32_t>(selectedTriangle), 1});
                program.set(selectedName, false);
            }
        }
        stopCulling();
        glDisable(GL_POLYGON_OFFSET_FILL);
        checkErrors(RenderPass::Fill);
        return edgesDrawn;
    }

    // Each material range with its own texture.
    void drawMaterialRanges(const Mesh& mesh, const GpuMesh& gpu, TriangleLayout layout) {
        gpu.bindTriangles(layout);
        for (const MaterialRange& range : mesh.materialRanges) {
            const bool known = range.texture >= 0 &&
                               static_cast<std::size_t>(range.texture) < materialTextures.size() &&
                               materialTextures[static_cast<std::size_t>(range.texture)];
            (known ? *materialTextures[static_cast<std::size_t>(range.texture)] : white)
                .bind(kTextureUnit);
            gpu.drawTriangleRange({range.firstTriangle, range.triangleCount});
        }
        texture.bind(kTextureUnit);
    }

    // The points of meshes without triangles, in their own colours, lit where the style is
    // (see cloud.vert), as big as the cloud's spacing on screen makes readable.
    void drawClouds(const Frame& frame, const glm::mat4& viewProjection, int width, int height) {
        bool prepared = false;
        const bool lit = isLit(frame.style);
        for (const DrawItem& item : frame.items) {
            const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
            GpuMesh& gpu = gpuMesh(mesh);
            if (gpu.triangleCount() != 0) {
                continue;
            }
            if (!prepared) {
                setFrameUniforms(cloudProgram, frame);
                cloudProgram.set("uLit", lit);
                cloudProgram.set("uRoundPoints", true);
                prepared = true;
            }
            cloudProgram.set("uModel", item.model);
            cloudProgram.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
            cloudProgram.set("uUseVertexColour", gpu.hasColours());
            cloudProgram.set("uDiffuse",
                             !lit || item.litInOwnColour ? item.colour : frame.material.diffuse);
            cloudProgram.set("uPointSize",
                             cloudPointSize(gpu.bounds(*mesh), viewProjection * item.model, width,
                                            height, gpu.vertexCount()));
            gpu.drawPoints();
        }
        checkErrors(RenderPass::Points);
    }

    // The points or lines layer of the items; `skipped`: items whose layer is already drawn.
    void drawWire(const Frame& frame, const glm::mat4& viewProjection, bool points, int width,
                  int height, const std::vector<bool>& skipped) {
        lineProgram.use();
        lineProgram.set("uViewProjection", viewProjection);
        lineProgram.set("uUseVertexColour", false);
        lineProgram.set("uColour", points ? kPointColour : kLineColour);
        for (std::size_t i = 0; i < frame.items.size(); ++i) {
            if (i < skipped.size() && skipped[i]) {
                continue;
            }
            const DrawItem& item = frame.items[i];
            const std::shared_ptr<const Mesh>& mesh = drawnMesh(frame, item);
            GpuMesh& gpu = gpuMesh(mesh);
            if (points && gpu.triangleCount() == 0) {
                continue;  // a point cloud: drawClouds
            }
            lineProgram.set("uModel", item.model);
            if (points) {
                // A mesh's vertices as big as their spacing on screen, as a cloud's are, but
                // at most kPointSize: the few vertices of a cube stay the round dots they
                // were, and a dense mesh's are small squares, a fraction of the fragments.
                const float size = std::min(
                    kPointSize, cloudPointSize(gpu.bounds(*mesh), viewProjection * item.model,
                                               width, height, gpu.vertexCount()));
                lineProgram.set("uPointSize", size);
                lineProgram.set("uRoundPoints", size > kLargestSquarePoint);
                gpu.drawPoints();
            } else {
                gpu.drawEdges(*mesh);
            }
        }
        checkErrors(points ? RenderPass::Points : RenderPass::Lines);
    }

    void drawNormals(const Frame& frame, const glm::mat4& viewProjection) {
        const bool faces = frame.normals == NormalsView::Face;
        normalProgram.use();
        normalProgram.set("uViewProjection", viewProjection);
        normalProgram.set("uLength", frame.normalLength);
        normalProgram.set("uColour", faces ? kFaceNormalColour : kVertexNormalColour);
        normalProgram.set("uRoundPoints", false);
        for (const DrawItem& item : frame.items) {
            normalProgram.set("uModel", item.model);
            normalProgram.set("uNormalMatrix", glm::mat3(glm::transpose(glm::inverse(item.model))));
            gpuMesh(item.mesh).drawNormalLines(*item.mesh, faces);
        }
        checkErrors(RenderPass::Normals);
    }

    // `target`, made anew when the view's size changes.
    static Framebuffer& sizedTarget(std::unique_ptr<Framebuffer>& target, Framebuffer::Kind kind,
                                    int width, int height) {
        if (!target || target->width() != width || target->height() != height) {
            target.reset();
            target = std::make_unique<Framebuffer>(kind, width, height);
        }
        return *target;
    }

    // The ID pass, the one pass both the pick and the pick buffer view (key b) draw: every
    // item's triangles with the frame's matrices, depth test and culling, nothing else, into a
    // single-sampled target of the view's size. Each fragment shader writes its own form of the
    // id (pick.frag the item and triangle, pick_colour.frag the seed's colour of the frame's
    // running triangle number); the rasterisation is the same, so the two agree on every pixel.
    // With `pixel` (x, yFromBottom) set, only the runs of triangles whose box reaches that pixel
    // are drawn: the others cannot cover it (the caller scissors to it).
    void drawIds(const Frame& frame, ShaderProgram& program, int width, int height,
                 const std::optional<glm::ivec2>& pixel) {
        const glm::mat4 viewProjection = frame.projection * frame.view;
        const glm::mat4 window =
            pixel ? pixelWindow(width, height, pixel->x, pixel->y) : glm::mat4(1.0F);
        program.use();
        program.set("uViewProjection", viewProjection);
        std::uint64_t firstId = 0;
        for (std::size_t i = 0; i < frame.items.size(); ++i) {
            const DrawItem& item = frame.items[i];
            GpuMesh& gpu = gpuMesh(item.mesh);
            const auto triangles = static_cast<std::uint32_t>(gpu.triangleCount());
            // The narrowed projection leaves nearly every triangle outside the clip volume, and
            // llvmpipe would still shade all their vertices.
            const std::vector<TriangleRange> ranges =
                pixel ? rangesInClipVolume(gpu.pickChunks(*item.mesh),
                                           window * viewProjection * item.model)
                      : std::vector<TriangleRange>{TriangleRange{0, triangles}};
            if (triangles != 0 && !ranges.empty()) {
                program.set("uModel", item.model);
                program.set("uItem", static_cast<unsigned>(i));
                program.set("uFirstId", static_cast<unsigned>(firstId % kPickColourIdCount));
                cullBackFacesIfClosed(gpu.cullsBackFaces(), item.model);
                gpu.preparePerTriangle(*item.mesh, PerTriangleData{.ids = true});
                gpu.bindTriangles(TriangleLayout::PerTriangle);
                for (const TriangleRange& range : ranges) {
                    gpu.drawTriangleRange(range);
                }
            }
            firstId += triangles;
        }
        stopCulling();
    }

    // The pick buffer view: the ID pass in the seed's colours, copied into `framebuffer`. Ids run
    // over the frame's items in order, so a single object's are its flattened triangle numbers.
    void drawPickBuffer(const Frame& frame, int width, int height, unsigned framebuffer) {
        Framebuffer& target =
            sizedTarget(pickColourTarget, Framebuffer::Kind::Colour, width, height);
        glBindFramebuffer(GL_FRAMEBUFFER, target.id());
        glClearColor(kNothingWhite, kNothingWhite, kNothingWhite, 1.0F);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        drawIds(frame, pickColourProgram, width, height, std::nullopt);
        target.resolveInto(framebuffer);
        glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
        checkErrors(RenderPass::PickBuffer);
    }

    void drawAxes(const Frame& frame, const glm::mat4& viewProjection) {
        lineProgram.use();
        lineProgram.set("uViewProjection", viewProjection);
        lineProgram.set("uModel", glm::scale(glm::mat4(1.0F), glm::vec3(frame.axesLength)));
        lineProgram.set("uUseVertexColour", true);
        lineProgram.set("uRoundPoints", false);
        glBindVertexArray(axesVao);
        glDrawArrays(GL_LINES, 0, 6);
        checkErrors(RenderPass::Axes);
    }

    // The segments a model file gives (a glTF lines primitive): what the model is, so drawn
    // with the fill or the lines layer, in the model's colours or the item's.
    void drawFileLines(const Frame& frame, const glm::mat4& viewProjection) {
        bool prepared = false;
        for (const DrawItem& item : frame.items) {
            GpuMesh& gpu = gpuMesh(item.mesh);
            if (gpu.fileLineCount() == 0) {
                continue;
            }
            if (!prepared) {
                lineProgram.use();
                lineProgram.set("uViewProjection", viewProjection);
                prepared = true;
            }
            lineProgram.set("uModel", item.model);
            lineProgram.set("uUseVertexColour", gpu.hasColours());
            lineProgram.set("uColour", item.colour);
            lineProgram.set("uRoundPoints", false);
            gpu.drawFileLines();
        }
        checkErrors(RenderPass::Lines);
    }

    void drawScene(const Frame& frame, const glm::mat4& viewProjection, int width, int height) {
        std::vector<bool> edgesDrawn;
        if (frame.layers.fill) {
            edgesDrawn = drawFill(frame, width, height);
        }
        if (frame.layers.fill || frame.layers.lines) {
            drawFileLines(frame, viewProjection);
        }
        if (frame.layers.lines) {
            drawWire(frame, viewProjection, false, width, height, edgesDrawn);
        }
        if (frame.layers.points) {
            drawWire(frame, viewProjection, true, width, height, {});
            drawClouds(frame, viewProjection, width, height);
        }
        if (frame.normals != NormalsView::Off) {
            drawNormals(frame, viewProjection);
        }
        if (frame.axes) {
            drawAxes(frame, viewProjection);
        }
        if (!frame.nodeAxes.empty()) {
            nodeAxes.draw(frame, width, height, lineProgram);
            checkErrors(RenderPass::NodeFrames);
        }
    }

    // The frame without the panels drawn over it, into `framebuffer`: through the multisampled
    // target and resolved when `antialiased`; only pixel `onlyPixel` (from the bottom-left
    // corner) where given, as llvmpipe rasterises nothing outside the scissor.
    void drawFrame(const Frame& frame, int width, int height, unsigned framebuffer,
                   bool antialiased, const std::optional<glm::ivec2>& onlyPixel = std::nullopt) {
        dropDeadMeshes();
        // The pick buffer is read one exact colour per pixel: never anti-aliased.
        const unsigned samplesTarget =
            antialiased && !frame.pickBuffer ? multisampledTarget(width, height) : 0;
        glBindFramebuffer(GL_FRAMEBUFFER, samplesTarget != 0 ? samplesTarget : framebuffer);
        glViewport(0, 0, width, height);
        if (onlyPixel) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(onlyPixel->x, onlyPixel->y, 1, 1);
        } else {
            glDisable(GL_SCISSOR_TEST);
        }
        glDisable(GL_CULL_FACE);
        glDisable(GL_BLEND);
        glEnable(GL_DEPTH_TEST);
        glDepthFunc(GL_LEQUAL);
        glDepthMask(GL_TRUE);
        // ES always takes gl_PointSize; desktop OpenGL only with this on (an error in ES).
        if (api == GlApi::DesktopCore33) {
            glEnable(GL_PROGRAM_POINT_SIZE);
        }
        // A transparent background is cleared to black with alpha 0, so that anti-aliased edges
        // come out premultiplied and can be divided back (image readers expect straight alpha).
        if (frame.pickBuffer) {
            glClearColor(kNothingWhite, kNothingWhite, kNothingWhite, 1.0F);
        } else if (frame.transparentBackground) {
            glClearColor(0.0F, 0.0F, 0.0F, 0.0F);
        } else {
            glClearColor(frame.background.x, frame.background.y, frame.background.z, 1.0F);
        }
        glClearDepthf(1.0F);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

        const glm::mat4 viewProjection = frame.projection * frame.view;
        if (frame.pickBuffer) {
            drawPickBuffer(frame, width, height, framebuffer);
        } else {
            drawScene(frame, viewProjection, width, height);
        }
        if (samplesTarget != 0) {
            multisampled->resolveInto(framebuffer);
            glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
            checkErrors(RenderPass::Resolve);
        }
        glDisable(GL_SCISSOR_TEST);
    }
};

Renderer::Renderer() : state_(std::make_unique<State>()) {}

Renderer::~Renderer() = default;

void Renderer::render(const Frame& frame, int width, int height, unsigned framebuffer) {
    State& s = *state_;
    s.drawFrame(frame, width, height, framebuffer, s.antialiasing);
    // Over the resolved frame: the text stays one texel per pixel.
    if (frame.helpOverlay) {
        s.overlay.draw(width, height);
        s.checkErrors(RenderPass::HelpOverlay);
    }
    if (frame.inspectionBox) {
        s.inspectionBox.draw(width, height);
        s.checkErrors(RenderPass::InspectionBox);
    }
    s.messagePanel.draw(width, height);
    s.checkErrors(RenderPass::MessagePanel);
    glBindVertexArray(0);
}

void Renderer::clear(const glm::vec3& colour, int width, int height, unsigned framebuffer) {
    glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    glViewport(0, 0, width, height);
    glDisable(GL_SCISSOR_TEST);
    glClearColor(colour.x, colour.y, colour.z, 1.0F);
    glClear(GL_COLOR_BUFFER_BIT);
}

void Renderer::upload(const std::shared_ptr<const Mesh>& mesh) {
    state_->gpuMesh(mesh);
}

std::optional<MeshDerivedData> Renderer::derivedDataOf(const Mesh& mesh) const {
    const auto found = state_->meshes.find(&mesh);
    if (found == state_->meshes.end() || found->second.owner.expired()) {
        return std::nullopt;
    }
    return found->second.gpu->derivedData();
}

std::optional<PickHit> Renderer::pick(const Frame& frame, int width, int height, int x, int y,
                                      unsigned restoreFramebuffer) {
    State& s = *state_;
    if (x < 0 || y < 0 || x >= width || y >= height) {
        return std::nullopt;
    }
    Framebuffer& target =
        State::sizedTarget(s.pickTarget, Framebuffer::Kind::PickIds, width, height);
    const int yFromBottom = height - 1 - y;
    glBindFramebuffer(GL_FRAMEBUFFER, target.id());
    glViewport(0, 0, width, height);
    // Only the pixel is cleared and drawn: llvmpipe rasterises nothing outside the scissor.
    glEnable(GL_SCISSOR_TEST);
    glScissor(x, yFromBottom, 1, 1);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    const GLuint nothing[4] = {0, 0, 0, 0};
    glClearBufferuiv(GL_COLOR, 0, nothing);
    glClearDepthf(1.0F);
    glClear(GL_DEPTH_BUFFER_BIT);
    s.drawIds(frame, s.pickProgram, width, height, glm::ivec2(x, yFromBottom));
    glDisable(GL_SCISSOR_TEST);
    unsigned ids[2] = {0, 0};
    target.readIds(x, y, ids);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, restoreFramebuffer);
    s.checkErrors(RenderPass::Pick);
    if (ids[0] == 0 || ids[0] > frame.items.size()) {
        return std::nullopt;
    }
    return PickHit{ids[0] - 1, ids[1]};
}

std::optional<glm::vec3> Renderer::userShaderPixel(const Frame& frame, int width, int height, int x,
                                                   int y, unsigned restoreFramebuffer) {
    State& s = *state_;
    if (!s.userPrograms || !frame.userShader || !isLit(frame.style) || frame.pickBuffer || x < 0 ||
        y < 0 || x >= width || y >= height) {
        return std::nullopt;
    }
    Framebuffer& target =
        State::sizedTarget(s.userPixelTarget, Framebuffer::Kind::Colour, width, height);
    s.drawFrame(frame, width, height, target.id(), false, glm::ivec2(x, height - 1 - y));
    const std::array<std::uint8_t, 4> pixel = target.readColour(x, y);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, restoreFramebuffer);
    s.checkErrors(RenderPass::UserPixel);
    return glm::vec3(pixel[0], pixel[1], pixel[2]) / 255.0F;
}

std::string Renderer::setUserShader(const UserShaderSource& source) {
    State& s = *state_;
    std::unique_ptr<UserPrograms> before =
        std::exchange(s.userPrograms, std::make_unique<UserPrograms>(source));
    // The trial frames (user_shader_probe.hpp): once to let llvmpipe compile its variants,
    // then timed. Without anti-aliasing, which would remake the multisampled target, and
    // without the panels drawn over the view.
    Framebuffer target(Framebuffer::Kind::Colour, kProbeWidth, kProbeHeight);
    const auto drawTrial = [&] {
        for (const FillStyle style :
             {FillStyle::FlatLit, FillStyle::GouraudLit, FillStyle::PhongLit}) {
            s.drawFrame(userShaderProbeFrame(style), kProbeWidth, kProbeHeight, target.id(), false);
        }
        glBindVertexArray(0);
        waitForGpu();
    };
    drawTrial();
    // The CPU time of the whole process, llvmpipe's threads included: what the shader costs,
    // however busy the machine is with other work.
    const double start = processCpuMilliseconds();
    drawTrial();
    const double milliseconds = processCpuMilliseconds() - start;
    if (milliseconds > kProbeLimitMilliseconds) {
        s.userPrograms = std::move(before);
        char text[160];
        std::snprintf(text, sizeof(text),
                      " is too slow to draw: %.0f ms for three %dx%d frames of a sphere, where "
                      "%.0f ms is allowed (a loop that does not end?)",
                      milliseconds, kProbeWidth, kProbeHeight, kProbeLimitMilliseconds);
        throw UserShaderError("shader " + source.fragmentFile + text);
    }
    return s.userPrograms->note();
}

void Renderer::clearUserShader() {
    state_->userPrograms.reset();
}

bool Renderer::hasUserShader() const {
    return state_->userPrograms != nullptr;
}

void Renderer::setAntialiasing(bool on) {
    state_->antialiasing = on;
}

bool Renderer::antialiasing() const {
    return state_->antialiasing;
}

void Renderer::setOverlay(const RgbaImage& image) {
    state_->overlay.setImage(image);
}

void Renderer::setInspectionBox(const RgbaImage& image, int left, int top) {
    state_->inspectionBox.setImage(image);
    state_->inspectionBox.setPosition(left, top);
}

void Renderer::setMessagePanel(const RgbaImage& image, int left, int top) {
    state_->messagePanel.setImage(image);
    state_->messagePanel.setPosition(left, top);
}

void Renderer::clearMessagePanel() {
    state_->messagePanel.clearImage();
}

bool Renderer::hasOverlay() const {
    return state_->overlay.hasImage();
}

void Renderer::setMaterialTextures(const std::vector<std::optional<SampledImage>>& textures) {
    state_->materialTextures.clear();
    for (const std::optional<SampledImage>& texture : textures) {
        state_->materialTextures.push_back(
            texture ? std::optional<Texture>(std::in_place, texture->image, texture->sampler)
                    : std::nullopt);
    }
}

void Renderer::setModelTextures(const std::vector<std::optional<SampledImage>>& textures) {
    if (!textures.empty() && textures.front()) {
        setTexture(textures.front()->image, textures.front()->sampler);
    }
    setMaterialTextures(textures);
}

void Renderer::setTexture(const RgbaImage& image, const TextureSampler& sampler) {
    state_->texture = Texture(image, sampler);
}

std::vector<std::string> Renderer::takeErrors() {
    std::vector<std::string> errors;
    errors.swap(state_->errors);
    return errors;
}

}  // namespace igstudio
