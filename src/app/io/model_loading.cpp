#include "app/io/model_loading.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

#include "core/crease_normals.hpp"
#include "core/formats/model_reader.hpp"
#include "core/load_error.hpp"
#include "core/normals.hpp"
#include "core/ply/ply_reader.hpp"
#include "core/revolution/profile_as_model.hpp"
#include "core/revolution/revolution.hpp"

namespace igstudio {

namespace {

std::string displayName(const std::string& file) {
    return std::filesystem::path(file).filename().string();
}

}  // namespace

bool hasUsableTexture(const std::vector<ModelTexture>& textures) {
    return std::any_of(textures.begin(), textures.end(), [](const ModelTexture& texture) {
        std::error_code error;
        return !texture.encoded.empty() ||
               (texture.file && std::filesystem::is_regular_file(*texture.file, error));
    });
}

LoadedModel loadViewerModel(const std::string& file, std::optional<float> creaseDegrees) {
    ModelReadResult result = loadModel(file);
    if (profileAxisOf(result.mesh)) {
        // A profile (what --profile revolves) opened as a model: its points joined in order,
        // which `o` or --revolve revolve.
        joinProfilePoints(result.mesh);
        result.mesh.normals.clear();
    }
    if (result.mesh.triangles.empty() && !result.mesh.hasNormals()) {
        // A cloud's normals can only come from its file. Without them it gets zero ones, which
        // the cloud shader draws unlit in every style, in the file's colours, instead of the
        // fallback normal lighting every point as if it faced the same way.
        result.mesh.normals.assign(result.mesh.positions.size(), glm::vec3(0.0F));
    } else {
        const float crease =
            creaseDegrees.value_or(result.format == ModelFormat::Stl ? kStlCreaseDegrees : 0.0F);
        if (!result.mesh.hasNormals() && crease > 0.0F) {
            splitAtCreases(result.mesh, crease);
        }
        ensureVertexNormals(result.mesh);
    }
    LoadedModel model;
    model.name = displayName(file);
    model.warnings = std::move(result.warnings);
    model.mesh = std::make_shared<const Mesh>(std::move(result.mesh));
    model.textures = std::move(result.textures);
    model.file = file;
    return model;
}

std::future<LoadedModel> loadViewerModelInBackground(const std::string& file,
                                                     std::optional<float> creaseDegrees) {
    try {
        return std::async(std::launch::async,
                          [file, creaseDegrees] { return loadViewerModel(file, creaseDegrees); });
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
