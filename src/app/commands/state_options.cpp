#include "app/commands/state_options.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <iostream>
#include <stdexcept>

#include "app/commands/usage_error.hpp"
#include "app/io/image_io.hpp"
#include "app/io/model_loading.hpp"
#include "core/load_error.hpp"
#include "core/revolution/profile_as_model.hpp"
#include "render/texture.hpp"
#include "scene/user_shader_look.hpp"

namespace igstudio {

namespace {

constexpr int kMaxSide = 16384;

int parseInteger(const std::string& text, const std::string& option) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size()) {
        throw UsageError(option + " needs a whole number, not '" + text + "'");
    }
    return value;
}

void parseSize(const std::string& text, StateOptions& options) {
    const std::size_t x = text.find('x');
    const auto side = [&](std::size_t from, std::size_t count, int& out) {
        const char* begin = text.data() + from;
        const char* end = begin + std::min(count, text.size() - from);
        const auto [stop, error] = std::from_chars(begin, end, out);
        return error == std::errc() && stop == end && begin != end;
    };
    if (x == std::string::npos || !side(0, x, options.width) ||
        !side(x + 1, std::string::npos, options.height)) {
        throw UsageError("--size needs WIDTHxHEIGHT in whole pixels, e.g. 800x600, not '" + text +
                         "'");
    }
    if (options.width < 1 || options.height < 1 || options.width > kMaxSide ||
        options.height > kMaxSide) {
        throw UsageError("--size " + text + " is out of range: each side from 1 to " +
                         std::to_string(kMaxSide));
    }
}

// f3d's spelling of the size: W,H.
void parseResolution(const std::string& text, StateOptions& options) {
    const std::size_t comma = text.find(',');
    if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
        throw UsageError("--resolution needs WIDTH,HEIGHT in whole pixels, e.g. 800,600, not '" +
                         text + "'");
    }
    std::string asSize = text;
    asSize[comma] = 'x';
    try {
        parseSize(asSize, options);
    } catch (const UsageError&) {
        throw UsageError("--resolution needs WIDTH,HEIGHT in whole pixels from 1 to " +
                         std::to_string(kMaxSide) + ", e.g. 800,600, not '" + text + "'");
    }
}

}  // namespace

glm::vec3 parseColour(const std::string& text, const std::string& option) {
    const std::string expected =
        option + " takes #RRGGBB or R,G,B with each part from 0 to 1, not '" + text + "'";
    glm::vec3 colour(0.0F);
    if (text.size() == 7 && text[0] == '#') {
        for (int c = 0; c < 3; ++c) {
            unsigned value = 0;
            const char* begin = text.data() + 1 + 2 * c;
            const auto [end, error] = std::from_chars(begin, begin + 2, value, 16);
            if (error != std::errc() || end != begin + 2) {
                throw UsageError(expected);
            }
            colour[c] = static_cast<float>(value) / 255.0F;
        }
        return colour;
    }
    std::size_t from = 0;
    for (int c = 0; c < 3; ++c) {
        const std::size_t comma = c < 2 ? text.find(',', from) : text.size();
        if (comma == std::string::npos) {
            throw UsageError(expected);
        }
        float value = -1.0F;
        const char* begin = text.data() + from;
        const char* stop = text.data() + comma;
        const auto [end, error] = std::from_chars(begin, stop, value);
        if (error != std::errc() || end != stop || !(value >= 0.0F && value <= 1.0F)) {
            throw UsageError(expected);
        }
        colour[c] = value;
        from = comma + 1;
    }
    return colour;
}

const std::string& optionValue(const std::vector<std::string>& args, std::size_t& i) {
    if (i + 1 >= args.size()) {
        throw UsageError(args[i] + " needs a value");
    }
    return args[++i];
}

StateOptions parseStateOptions(const std::vector<std::string>& args, bool allowFrames,
                               bool allowAscii) {
    StateOptions options;
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& arg = args[i];
        const auto value = [&]() -> const std::string& { return optionValue(args, i); };
        if (arg == "--help" || arg == "-h") {
            options.help = true;
        } else if (arg == "--size") {
            parseSize(value(), options);
        } else if (arg == "--resolution") {
            parseResolution(value(), options);
        } else if (arg == "--background-color") {
            options.background = parseColour(value(), arg);
        } else if (arg == "--up") {
            const std::string& text = value();
            const std::optional<UpAxis> up = parseUpAxis(text);
            if (!up) {
                throw UsageError("--up takes +X, -X, +Y, -Y, +Z or -Z, not '" + text + "'");
            }
            options.up = *up;
        } else if (arg == "--no-background") {
            options.transparentBackground = true;
        } else if (arg == "--no-axes") {
            options.axes = false;
        } else if (arg == "--gles") {
            options.glApi = GlApi::Es30;
        } else if (arg == "--model" || arg == "--ply") {
            options.modelFile = value();
        } else if (arg == "--profile") {
            options.profileFile = value();
        } else if (arg == "--axis") {
            options.axis = value();
            if (options.axis != "x" && options.axis != "y" && options.axis != "z" &&
                options.axis != "X" && options.axis != "Y" && options.axis != "Z") {
                throw UsageError("--axis takes x, y or z, not '" + options.axis + "'");
            }
        } else if (arg == "--revolve") {
            options.revolve = true;
        } else if (arg == "--sides") {
            options.sides = parseInteger(value(), "--sides");
            if (options.sides < 3 || options.sides > 100000) {
                throw UsageError("--sides takes a number from 3 to 100000");
            }
        } else if (arg == "--texture") {
            options.textureFile = value();
        } else if (arg == "--shader") {
            options.shaderFile = value();
        } else if (arg == "--vertex-shader") {
            options.vertexShaderFile = value();
        } else if (arg == "--watch") {
            options.watch = true;
        } else if (arg == "--crease") {
            const std::string& text = value();
            float degrees = 0.0F;
            const auto [end, error] =
                std::from_chars(text.data(), text.data() + text.size(), degrees);
            if (error != std::errc() || end != text.data() + text.size() || text.empty() ||
                !(degrees >= 0.0F && degrees <= 180.0F)) {
                throw UsageError("--crease takes an angle in degrees from 0 to 180, not '" + text +
                                 "'");
            }
            options.crease = degrees;
        } else if (arg == "--keys") {
            try {
                const std::vector<InputEvent> events = parseInputEvents(value());
                options.events.insert(options.events.end(), events.begin(), events.end());
            } catch (const std::invalid_argument& error) {
                throw UsageError(error.what());
            }
        } else if (arg == "-o" || arg == "--output") {
            options.output = value();
            if (options.output->empty()) {
                throw UsageError(arg + " needs a file name, not an empty string");
            }
        } else if (allowFrames && arg == "--frames") {
            options.frames = parseInteger(value(), "--frames");
            if (*options.frames < 1 || *options.frames > 100000) {
                throw UsageError("--frames takes a number from 1 to 100000");
            }
        } else if (allowFrames && arg == "--moving") {
            options.moving = true;
        } else if (allowAscii && arg == "--ascii") {
            options.ascii = true;
        } else {
            throw UsageError("unknown option '" + arg + "'");
        }
    }
    if (options.vertexShaderFile && !options.shaderFile) {
        throw UsageError("--vertex-shader needs --shader FILE.frag too (the fragment stage)");
    }
    if (options.modelFile && options.profileFile) {
        throw UsageError("--model (--ply) and --profile both set object 6: give one of them");
    }
    if (options.revolve && !options.modelFile) {
        throw UsageError("--revolve needs --model FILE, a profile opened as a model");
    }
    return options;
}

std::optional<int> parseCommandOptions(const std::vector<std::string>& args, bool allowFrames,
                                       bool allowAscii, const char* usage,
                                       const char* missingOutput, StateOptions& options) {
    try {
        options = parseStateOptions(args, allowFrames, allowAscii);
        if (options.help) {
            std::cout << usage << stateOptionsHelp();
            return 0;
        }
        if (!options.output) {
            throw UsageError(missingOutput);
        }
    } catch (const UsageError& error) {
        std::cerr << "igstudio: " << error.what() << "\n" << usage;
        return 2;
    }
    return std::nullopt;
}

std::string stateOptionsHelp() {
    return "STATE options:\n"
           "  --size WxH          frame size (default 800x600); also --resolution W,H\n"
           "  -o FILE             the output; also --output FILE\n"
           "  --background-color C  #RRGGBB or R,G,B in 0..1 (default #EDEDE8)\n"
           "  --no-background     a transparent background (PNG output)\n"
           "  --no-axes           draw without the axes\n"
           "  --gles              draw through OpenGL ES 3.0 (the browser's WebGL2), shaders\n"
           "                      built as #version 300 es; the same picture as without it\n"
           "  --up +X|-X|+Y|-Y|+Z|-Z  the models' up axis, turned to point up (default +Y)\n"
           "  --model FILE        mesh for object 6: PLY, OBJ (+ .mtl), STL, OFF, glTF\n"
           "                      (.gltf/.glb); --ply FILE is the same\n"
           "  --profile FILE      a profile PLY revolved into object 6\n"
           "                      A file named so is what is shown: object 6, Gouraud lit\n"
           "                      (F4, F7 with its own texture), light 0 on, light 1 off\n"
           "  --revolve           the --model file is a profile (a few points in a plane\n"
           "                      through an axis): revolve it about that axis, as `o` does\n"
           "  --axis x|y|z        axis of revolution (default y)\n"
           "  --sides N           sides of solids of revolution (default 32)\n"
           "  --texture IMAGE     image for the textured modes\n"
           "  --shader F.frag     your GLSL 330 fragment code for the lit styles (F3, F4, F6,\n"
           "                      F7, F8) after igstudio's header (igstudio shader-template)\n"
           "  --vertex-shader F.vert  your vertex code for them too (needs --shader)\n"
           "  --crease DEG        when the model's file has no normals: above 0, split them\n"
           "                      where faces meet at more than DEG degrees; 0 splits none\n"
           "                      (the plain mean; default 30 for STL, 0 for the others)\n"
           "  --keys \"T1 T2 ..\"   events replayed from the state the options set up (the\n"
           "                      default state, or the model's above; \"F1 k\" gives the\n"
           "                      seed's look): key names (p 1 F2 Left PgUp Home + -),\n"
           "                      drag:DX,DY, pan:DX,DY, wheel:N, pick:X,Y, inspect:X,Y,\n"
           "                      wait:S (inspect prints 'inspect: object I triangle T ...',\n"
           "                      'inspect: axis X|Y|Z' over an axis line, or\n"
           "                      'inspect: none')\n";
}

std::future<LoadedModel> loadModelOfOptions(const StateOptions& options) {
    if (!options.modelFile) {
        return {};
    }
    return loadViewerModelInBackground(*options.modelFile, options.crease);
}

ModelTextures applyStateOptions(Viewer& viewer, const StateOptions& options,
                                std::optional<LoadedModel> loadedModel) {
    viewer.setAxesVisible(options.axes);
    viewer.setViewportSize(options.width, options.height);
    if (options.background) {
        viewer.setBackground(*options.background);
    }
    viewer.setTransparentBackground(options.transparentBackground);
    viewer.setSolidSides(options.sides);
    viewer.setUpAxis(options.up);
    ModelTextures textures;
    if (options.modelFile) {
        LoadedModel model = loadedModel ? std::move(*loadedModel)
                                        : loadViewerModel(*options.modelFile, options.crease);
        textures = {std::move(model.textures), model.file};
        for (const std::string& warning : model.warnings) {
            std::fprintf(stderr, "igstudio: warning: %s\n", warning.c_str());
        }
        viewer.setLoadedModel(std::move(model.mesh), std::move(model.name));
    }
    if (options.profileFile) {
        LoadedModel model = loadProfile(*options.profileFile, options.axis, options.sides);
        viewer.setLoadedModel(std::move(model.mesh), std::move(model.name),
                              std::move(model.texturedMesh));
    }
    // A file named on the command line is what is shown, in the look a file opens in; --keys
    // start from there.
    if (options.modelFile || options.profileFile) {
        viewer.useOpenedModelLook(hasUsableTexture(textures.textures) ||
                                  options.textureFile.has_value());
        viewer.apply(Action::ShowLoadedModel);
    }
    if (options.revolve) {
        if (!viewer.loadedModelIsProfile()) {
            throw LoadError(*options.modelFile + ": --revolve needs a profile: at most " +
                            std::to_string(kMostProfilePoints) +
                            " points in a plane through an axis, on one side of it, and no faces");
        }
        viewer.apply(Action::RevolveProfile);
    }
    // The user's shader is seen at once: per pixel (F8), or in the textured style a model
    // with its own texture opens in.
    if (options.shaderFile && turnsToPerPixelForUserShader(viewer.fillStyle())) {
        viewer.apply(Action::FillPhongLit);
    }
    return textures;
}

}  // namespace igstudio
