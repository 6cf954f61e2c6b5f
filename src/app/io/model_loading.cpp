#include "app/io/model_loading.hpp"

#include <filesystem>
#include <system_error>

#include "core/formats/model_reader.hpp"
#include "core/load_error.hpp"
#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {

namespace {

std::string displayName(const std::string& file) {
    return std::filesystem::path(file).filename().string();
}

}  // namespace

LoadedModel loadViewerModel(const std::string& file) {
    ModelReadResult result = loadModel(file);
    ensureVertexNormals(result.mesh);
    LoadedModel model;
    model.name = displayName(file);
    model.warnings = std::move(result.warnings);
    model.mesh = std::make_shared<const Mesh>(std::move(result.mesh));
    model.textures = std::move(result.textures);
    model.file = file;
    return model;
}

std::future<LoadedModel> loadViewerModelInBackground(const std::string& file) {
    try {
        return std::async(std::launch::async, [file] { return loadViewerModel(file); });
    } catch (const std::system_error&) {
        return {};
    }
}

LoadedModel loadProfile(const std::string& file, const std::string& axis, int sides) {
    const std::optional<Axis> parsed = parseAxis(axis);
    if (!parsed) {
        throw LoadError("'" + axis + "' is not an axis: use x, y or z");
    }
    const std::vector<glm::vec3> profile = readPlyPoints(file);
    const RevolutionOptions options{*parsed, sides};
    Mesh solid;
    Mesh textured;
    try {
        solid = revolve(profile, options);
        textured = revolveTextured(profile, options);
    } catch (const LoadError& error) {
        throw LoadError(file + ": " + error.what());
    }
    ensureVertexNormals(solid);
    ensureVertexNormals(textured);
    LoadedModel model;
    model.name = displayName(file) + " revolved about " + std::string(1, axisName(*parsed));
    model.mesh = std::make_shared<const Mesh>(std::move(solid));
    model.texturedMesh = std::make_shared<const Mesh>(std::move(textured));
    return model;
}

}  // namespace igstudio
