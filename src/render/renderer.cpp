#include "render/renderer.hpp"

#include <array>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <utility>
#include <vector>

#include "render/axes_pass.hpp"
#include "render/fill_pass.hpp"
#include "render/framebuffer.hpp"
#include "render/gl.hpp"
#include "render/gl_api.hpp"
#include "render/gl_errors.hpp"
#include "render/id_pass.hpp"
#include "render/lines_pass.hpp"
#include "render/mesh_store.hpp"
#include "render/multisample_target.hpp"
#include "render/node_axes_pass.hpp"
#include "render/normals_pass.hpp"
#include "render/overlay_pass.hpp"
#include "render/points_pass.hpp"
#include "render/render_sync.hpp"
#include "render/shader_program.hpp"
#include "render/user_shader.hpp"
#include "render/user_shader_probe.hpp"

namespace igstudio {

namespace {

double processCpuMilliseconds() {
    timespec now{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
    return static_cast<double>(now.tv_sec) * 1e3 + static_cast<double>(now.tv_nsec) * 1e-6;
}

}  // namespace

// The passes, and the order they draw a frame in (drawFrame, then Renderer::render's panels).
// Each pass is a class of its own (render/*_pass.hpp) with its contract; this only orders them
// and holds what several share: the GPU meshes, the line program, the GL errors.
struct Renderer::State {
    GlApi api = currentGlApi();
    MeshStore meshes;
    GlErrors errors;
    // The line program: the lines and points layers, the file's segments, the axes, the frames.
    ShaderProgram lineProgram{"line.vert", "line.frag", {}};
    FillPass fill;
    PointsPass points;
    NormalsPass normals;
    AxesPass axes;
    NodeAxesPass nodeAxes;
    IdPass ids;
    MultisampleTarget multisampled;
    OverlayPass overlay;
    OverlayPass inspectionBox;
    OverlayPass messagePanel;  // none until setMessagePanel
    // The user's shader for the lit styles (--shader); none until one is given.
    std::unique_ptr<UserPrograms> userPrograms;
    // Where userShaderPixel draws its one pixel: the view's size, single-sampled.
    std::unique_ptr<Framebuffer> userPixelTarget;
    bool antialiasing = true;

    State() { errors.check(RenderPass::Setup); }

    void drawScene(const Frame& frame, int width, int height) {
        std::vector<bool> edgesDrawn;
        if (frame.layers.fill) {
            edgesDrawn = fill.draw(frame, width, height, meshes, userPrograms.get(), errors);
        }
        if (frame.layers.fill || frame.layers.lines) {
            FileLinesPass::draw(frame, meshes, lineProgram, errors);
        }
        if (frame.layers.lines) {
            LinesPass::draw(frame, meshes, lineProgram, edgesDrawn, errors);
        }
        if (frame.layers.points) {
            points.draw(frame, width, height, meshes, lineProgram, errors);
        }
        if (frame.normals != NormalsView::Off) {
            normals.draw(frame, meshes, errors);
        }
        if (frame.axes) {
            axes.draw(frame, lineProgram, errors);
        }
        if (!frame.nodeAxes.empty()) {
            nodeAxes.draw(frame, width, height, lineProgram);
            errors.check(RenderPass::NodeFrames);
        }
    }

    // The frame without the panels drawn over it, into `framebuffer`: through the multisampled
    // target and resolved when `antialiased`; only pixel `onlyPixel` (from the bottom-left
    // corner) where given, as llvmpipe rasterises nothing outside the scissor.
    void drawFrame(const Frame& frame, int width, int height, unsigned framebuffer,
                   bool antialiased, const std::optional<glm::ivec2>& onlyPixel = std::nullopt) {
        meshes.dropDeadMeshes();
        // The pick buffer is read one exact colour per pixel: never anti-aliased.
        const unsigned samplesTarget =
            antialiased && !frame.pickBuffer ? multisampled.forSize(width, height) : 0;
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
            glClearColor(1.0F, 1.0F, 1.0F, 1.0F);
        } else if (frame.transparentBackground) {
            glClearColor(0.0F, 0.0F, 0.0F, 0.0F);
        } else {
            glClearColor(frame.background.x, frame.background.y, frame.background.z, 1.0F);
        }
        glClearDepthf(1.0F);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        if (frame.pickBuffer) {
            ids.drawPickBuffer(frame, width, height, framebuffer, meshes, errors);
        } else {
            drawScene(frame, width, height);
        }
        if (samplesTarget != 0) {
            multisampled.resolveInto(framebuffer);
            errors.check(RenderPass::Resolve);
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
        s.errors.check(RenderPass::HelpOverlay);
    }
    if (frame.inspectionBox) {
        s.inspectionBox.draw(width, height);
        s.errors.check(RenderPass::InspectionBox);
    }
    s.messagePanel.draw(width, height);
    s.errors.check(RenderPass::MessagePanel);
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
    state_->meshes.gpuMesh(mesh);
}

std::optional<GpuMeshUploads> Renderer::uploadsOf(const Mesh& mesh) const {
    return state_->meshes.uploadsOf(mesh);
}

std::optional<PickHit> Renderer::pick(const Frame& frame, int width, int height, int x, int y,
                                      unsigned restoreFramebuffer) {
    State& s = *state_;
    return s.ids.pick(frame, width, height, x, y, restoreFramebuffer, s.meshes, s.errors);
}

std::optional<glm::vec3> Renderer::userShaderPixel(const Frame& frame, int width, int height, int x,
                                                   int y, unsigned restoreFramebuffer) {
    State& s = *state_;
    if (!s.userPrograms || !frame.userShader || !isLit(frame.style) || frame.pickBuffer || x < 0 ||
        y < 0 || x >= width || y >= height) {
        return std::nullopt;
    }
    Framebuffer& target = sizedTarget(s.userPixelTarget, Framebuffer::Kind::Colour, width, height);
    s.drawFrame(frame, width, height, target.id(), false, glm::ivec2(x, height - 1 - y));
    const std::array<std::uint8_t, 4> pixel = target.readColour(x, y);
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, restoreFramebuffer);
    s.errors.check(RenderPass::UserPixel);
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
    state_->fill.setMaterialTextures(textures);
}

void Renderer::setModelTextures(const std::vector<std::optional<SampledImage>>& textures) {
    if (!textures.empty() && textures.front()) {
        setTexture(textures.front()->image, textures.front()->sampler);
    }
    setMaterialTextures(textures);
}

void Renderer::setTexture(const RgbaImage& image, const TextureSampler& sampler) {
    state_->fill.setTexture(image, sampler);
}

std::vector<std::string> Renderer::takeErrors() {
    return state_->errors.take();
}

}  // namespace igstudio
