#include "app/commands/export_command.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

#include "app/commands/command_failure.hpp"
#include "app/commands/export_formats.hpp"
#include "app/commands/state_options.hpp"
#include "app/commands/usage_error.hpp"
#include "app/io/exported_images.hpp"
#include "core/formats/mesh_writers.hpp"
#include "core/ply/ply_writer.hpp"
#include "render/framebuffer.hpp"
#include "render/headless_context.hpp"
#include "render/renderer.hpp"
#include "scene/flatten.hpp"
#include "scene/replay.hpp"

namespace igstudio {

namespace {

constexpr const char* kExportUsage =
    "usage: igstudio export [STATE] -o OUT.ply|OUT.obj|OUT.stl [--ascii]\n"
    "Writes the current object's mesh (world space, turned by --up as shown; the hierarchical\n"
    "model flattened) in the format the suffix names: PLY (binary little endian unless\n"
    "--ascii), OBJ, or binary STL, with what the format holds of what is shown: vertex\n"
    "normals and colours (PLY, OBJ), texture coordinates (PLY, OBJ) and, for an OBJ, its\n"
    ".mtl and texture image beside it (OUT.mtl, OUT-texture.png); STL holds the triangles\n"
    "and their normals.\n";

// Picks need the GPU: an off-screen context is made only when the events contain one.
class LazyPicker {
  public:
    explicit LazyPicker(const StateOptions& options) : options_(options) {}

    std::optional<PickHit> operator()(const Frame& frame, int x, int y) {
        if (!renderer_) {
            context_ = std::make_unique<HeadlessContext>(options_.glApi);
            renderer_ = std::make_unique<Renderer>();
            target_ = std::make_unique<Framebuffer>(Framebuffer::Kind::Colour, options_.width,
                                                    options_.height);
        }
        return renderer_->pick(frame, options_.width, options_.height, x, y, target_->id());
    }

    ~LazyPicker() {
        target_.reset();
        renderer_.reset();
        context_.reset();
    }
    LazyPicker(const LazyPicker&) = delete;
    LazyPicker& operator=(const LazyPicker&) = delete;

  private:
    const StateOptions& options_;
    std::unique_ptr<HeadlessContext> context_;
    std::unique_ptr<Renderer> renderer_;
    std::unique_ptr<Framebuffer> target_;
};

}  // namespace

int runExportCommand(const std::vector<std::string>& args) {
    StateOptions options;
    if (const auto done =
            parseCommandOptions(args, false, true, kExportUsage,
                                "export needs -o OUT.ply, OUT.obj or OUT.stl", options)) {
        return *done;
    }
    if (!exportSuffixOf(*options.output)) {
        std::cerr << "igstudio: " << unknownExportSuffixMessage(*options.output) << "\n"
                  << kExportUsage;
        return 2;
    }
    return exitStatusOf([&] {
        Viewer viewer;
        const ModelTextures textures = applyStateOptions(viewer, options);
        LazyPicker picker(options);
        replayEvents(
            viewer, options.events,
            [&picker](const Frame& frame, int x, int y) { return picker(frame, x, y); }, std::cout);
        Mesh mesh = flattenItems(viewer.currentObjectItems());
        if (options.textureFile) {
            mesh.materialRanges.clear();  // --texture is the image of every triangle
        }
        if (!mesh.lines.empty() && exportSuffixOf(*options.output) != std::string(".obj")) {
            std::cerr << "igstudio: warning: " << *options.output << ": the model's "
                      << mesh.lines.size()
                      << " line segments are not written (of the formats igstudio writes, only "
                         ".obj holds lines)\n";
        }
        const std::vector<ModelTexture> noTextures;
        const std::vector<ExportedImage> images =
            exportSuffixOf(*options.output) == std::string(".obj")
                ? imagesToExport(mesh, options.textureFile,
                                 viewer.showsLoadedModel() ? textures.textures : noTextures)
                : std::vector<ExportedImage>();
        writeMeshFile(mesh, *options.output, options.ascii, images);
        return 0;
    });
}

}  // namespace igstudio
