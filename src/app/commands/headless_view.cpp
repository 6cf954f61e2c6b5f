#include "app/commands/headless_view.hpp"

#include <algorithm>
#include <iostream>

#include "app/io/image_io.hpp"
#include "app/io/model_texture_upload.hpp"
#include "app/io/shader_files.hpp"
#include "app/overlays/help_overlay.hpp"
#include "app/overlays/inspection_box.hpp"
#include "render/texture.hpp"
#include "scene/replay.hpp"

namespace igstudio {

HeadlessView::HeadlessView(const StateOptions& options)
    : options_(options),
      model_(loadModelOfOptions(options)),
      context_(options.glApi),
      target_(Framebuffer::Kind::Colour, options.width, options.height) {
    applyState(options, model_.valid() ? std::optional<LoadedModel>(model_.get()) : std::nullopt);
    if (options.textureFile) {
        renderer_.setTexture(
            loadImage(*options.textureFile, maxTextureSize(),
                      textureBudget(options.width, options.height, maxTextureSize())));
    }
    if (options.shaderFile) {
        const std::string note = reloadShader();
        if (!note.empty()) {
            std::cerr << "igstudio: warning: " << note;
        }
    }
    replay(options.events);
}

void HeadlessView::showState(const StateOptions& state) {
    viewer_ = std::make_unique<Viewer>();
    boxShown_.reset();
    overlayShown_ = false;
    applyState(state, state.modelFile ? std::optional<LoadedModel>(
                                            loadViewerModel(*state.modelFile, state.crease))
                                      : std::nullopt);
    replay(state.events);
}

void HeadlessView::applyState(const StateOptions& state, std::optional<LoadedModel> model) {
    if (model && model->mesh) {
        renderer_.upload(model->mesh);
    }
    ModelTextures textures = applyStateOptions(*viewer_, state, std::move(model));
    // --texture wins over the textures the model file names, which are decoded only if a frame
    // shows them.
    pendingTextures_.reset();
    if (!options_.textureFile && !textures.textures.empty()) {
        pendingTextures_ = std::move(textures);
    }
}

void HeadlessView::replay(const std::vector<InputEvent>& events) {
    const PickFunction pick = [&](const Frame& frame, int x, int y) {
        return renderer_.pick(frame, target_.width(), target_.height(), x, y, target_.id());
    };
    const UserPixelFunction userPixel = [&](const Frame& frame, int x, int y) {
        return this->userPixel(frame, x, y);
    };
    replayEvents(*viewer_, events, pick, std::cout, userPixel);
}

void HeadlessView::draw(const Frame& frame) {
    if (frame.helpOverlay && !overlayShown_) {
        renderer_.setOverlay(drawHelpOverlayHeadless(target_.width(), target_.height()));
        overlayShown_ = true;
    }
    const std::optional<InspectedPixel>& inspected = viewer_->inspectedPixel();
    if (frame.inspectionBox && inspected && inspected != boxShown_) {
        const InspectionBox box = drawInspectionBoxHeadless(
            inspected->line, inspected->x, inspected->y, target_.width(), target_.height());
        renderer_.setInspectionBox(box.image, box.left, box.top);
        boxShown_ = inspected;
    }
    uploadModelTexturesWhenShown(
        pendingTextures_, frame.style, renderer_, maxTextureSize(),
        textureBudget(target_.width(), target_.height(), maxTextureSize()),
        [](const std::string& warning) { std::cerr << "igstudio: warning: " << warning << "\n"; });
    // As the window draws: a coarse frame without anti-aliasing, a full one with it.
    renderer_.setAntialiasing(!frame.coarse);
    renderer_.render(frame, target_.width(), target_.height(), target_.id());
}

std::string HeadlessView::reloadShader() {
    shaderNote_ = renderer_.setUserShader(
        readUserShader(options_.shaderFile.value_or(""), options_.vertexShaderFile));
    return shaderNote_;
}

void HeadlessView::reloadModel() {
    if (options_.modelFile) {
        LoadedModel model = loadViewerModel(*options_.modelFile, options_.crease);
        renderer_.upload(model.mesh);
        viewer_->reloadLoadedModel(std::move(model.mesh), std::move(model.texturedMesh));
    }
}

std::optional<Inspection> HeadlessView::inspect(const Frame& frame, int x, int y) {
    const std::optional<PickHit> hit =
        renderer_.pick(frame, target_.width(), target_.height(), x, y, target_.id());
    return inspectPixel(frame, hit, x, y, target_.width(), target_.height());
}

std::optional<glm::vec3> HeadlessView::userPixel(const Frame& frame, int x, int y) {
    return renderer_.userShaderPixel(frame, target_.width(), target_.height(), x, y, target_.id());
}

void HeadlessView::reportGlErrors() {
    for (const std::string& error : renderer_.takeErrors()) {
        std::cerr << "igstudio: " << error << "\n";
    }
}

RgbaImage HeadlessView::read() const {
    RgbaImage image = target_.readColour();
    if (viewer_->transparentBackground()) {
        unpremultiplyAlpha(image);
    }
    return image;
}

void unpremultiplyAlpha(RgbaImage& image) {
    for (std::size_t i = 0; i + 3 < image.pixels.size(); i += 4) {
        const unsigned alpha = image.pixels[i + 3];
        if (alpha == 0 || alpha == 255) {
            continue;
        }
        for (std::size_t c = 0; c < 3; ++c) {
            const unsigned straight = (image.pixels[i + c] * 255U + alpha / 2) / alpha;
            image.pixels[i + c] = static_cast<std::uint8_t>(std::min(straight, 255U));
        }
    }
}

}  // namespace igstudio
