#pragma once

#include <cstddef>
#include <future>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <vector>

#include "app/io/model_loading.hpp"
#include "render/gl_api.hpp"
#include "render/image.hpp"
#include "scene/input_event.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

// The STATE options shared by `render` and `export` (see docs of the command line).
struct StateOptions {
    int width = 800;
    int height = 600;
    bool axes = true;
    std::optional<std::string> modelFile;  // --model, or its alias --ply
    std::optional<std::string> profileFile;
    std::string axis = "y";
    bool revolve = false;  // --revolve: the --model file is a profile, shown revolved
    int sides = 32;
    std::optional<std::string> textureFile;
    std::optional<std::string> shaderFile;        // --shader: the user's fragment shader
    std::optional<std::string> vertexShaderFile;  // --vertex-shader
    bool watch = false;           // --watch: redraw when the shader or model files change
    std::optional<float> crease;  // --crease DEG; none: the format's default
    std::optional<glm::vec3> background;
    UpAxis up = UpAxis::PlusY;
    bool transparentBackground = false;
    std::optional<int> frames;
    bool moving = false;                 // render: the frame the window draws while the view moves
    GlApi glApi = GlApi::DesktopCore33;  // --gles: draw through OpenGL ES 3.0
    std::vector<InputEvent> events;
    std::optional<std::string> output;
    bool ascii = false;
    bool help = false;
};

// Parses the words after the command name. `allowFrames` (--frames and --moving, render's)
// and `allowAscii` say which of the command-specific options are accepted. Throws UsageError.
[[nodiscard]] StateOptions parseStateOptions(const std::vector<std::string>& args, bool allowFrames,
                                             bool allowAscii);

// Parses a command's words into `options`. Returns the exit status when the command is already
// done: 0 after printing --help (`usage` then the STATE options), 2 after a usage error (the
// message, then `usage`, on stderr); a missing -o is the usage error `missingOutput`.
[[nodiscard]] std::optional<int> parseCommandOptions(const std::vector<std::string>& args,
                                                     bool allowFrames, bool allowAscii,
                                                     const char* usage, const char* missingOutput,
                                                     StateOptions& options);

// The word after the option args[i] (its value), moving i onto it. Throws UsageError
// "OPTION needs a value" when the option is the last word.
[[nodiscard]] const std::string& optionValue(const std::vector<std::string>& args, std::size_t& i);

// A colour as f3d writes it, `R,G,B` in 0..1, or as `#RRGGBB`. Throws UsageError.
[[nodiscard]] glm::vec3 parseColour(const std::string& text, const std::string& option);

// The usage text of the STATE options, for --help.
[[nodiscard]] std::string stateOptionsHelp();

// Puts the viewer in the state the options describe, before any --keys are replayed: object 6's
// model or profile, axes. Returns the textures the model file brings (an OBJ's map_Kd, a glTF's
// base colours), if any, not decoded. Throws LoadError for files that cannot be used.
// `loadedModel`, if given, is options.modelFile already loaded (see loadModelOfOptions).
ModelTextures applyStateOptions(Viewer& viewer, const StateOptions& options,
                                std::optional<LoadedModel> loadedModel = std::nullopt);

// Starts loading options.modelFile (read and vertex normals) on a worker thread, so that it
// runs while the caller starts its GL context; none without a model file. The future throws
// the load's LoadError.
[[nodiscard]] std::future<LoadedModel> loadModelOfOptions(const StateOptions& options);

}  // namespace igstudio
