#include "app/commands/shader_battery.hpp"

#include <array>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "app/commands/usage_error.hpp"

namespace igstudio {

namespace {

// Each line changes what the one before does not: a mistake in one input of the header shows
// in the state that uses it. From the default state with --shader: the tetrahedron, F8, both
// lights on, the first material.
constexpr std::array kDefaultLines = {
    "--keys \"5\"",      // the sphere, both lights: every term, per pixel
    "--keys \"5 k\"",    // light 0 alone (white, at infinity)
    "--keys \"5 j\"",    // light 1 alone (magenta, a point light)
    "--keys \"5 j k\"",  // no light: a shader that ignores `on` lights it
    "--keys \"5 m\"",    // brass: Ka, Kd, Ks and n differ
    "--keys \"5 m m\"",  // matte clay
    // The camera turned: the highlights off-centre, where the direction to the eye is not the
    // view axis.
    "--keys \"5 Left Left Left Left Up Up\"",
    // The board from behind, its back face lit by light 1 moved behind it.
    "--keys \"8 drag:300,0 a wait:4 a\"",
    "--keys \"7\"",     // the crane: its parts' own colours as Kd
    "--keys \"5 F3\"",  // flat: the triangle's inputs
    "--keys \"5 F4\"",  // Gouraud: per vertex
    "--keys \"5 F6\"",  // textured, per pixel: the texture and where the clamp is
    "--keys \"5 F7\"",  // textured, per vertex
};

// A course model (data/models), lit by both lights.
constexpr const char* kCourseModelLine = "--keys \"k\"";

std::string courseModelFile() {
    return std::string(IGSTUDIO_COURSE_MODEL);
}

// What the command line gives every state, so a state line may not set it.
constexpr std::array kCommandLineOnly = {"--size",   "--resolution",    "--gles", "--texture",
                                         "--shader", "--vertex-shader", "-o",     "--output",
                                         "--watch",  "--no-background"};

BatteryState stateOfLine(const std::string& line, const StateOptions& commandLine) {
    const std::vector<std::string> words = stateLineWords(line);
    for (const std::string& word : words) {
        for (const char* option : kCommandLineOnly) {
            if (word == option) {
                throw UsageError(word + " is the command line's, for every state, not a state's");
            }
        }
    }
    StateOptions options = parseStateOptions(words, false, false);
    options.width = commandLine.width;
    options.height = commandLine.height;
    options.glApi = commandLine.glApi;
    options.textureFile = commandLine.textureFile;
    options.shaderFile = commandLine.shaderFile;
    options.vertexShaderFile = commandLine.vertexShaderFile;
    // The command line's look, where the line keeps the default.
    options.axes = options.axes && commandLine.axes;
    if (!options.background) {
        options.background = commandLine.background;
    }
    if (options.up == UpAxis::PlusY) {
        options.up = commandLine.up;
    }
    if (!options.crease) {
        options.crease = commandLine.crease;
    }
    return {line, std::move(options)};
}

}  // namespace

std::vector<std::string> stateLineWords(const std::string& line) {
    std::vector<std::string> words;
    std::string word;
    bool inWord = false;
    bool quoted = false;
    for (const char c : line) {
        if (c == '"') {
            quoted = !quoted;
            inWord = true;
        } else if ((c == ' ' || c == '\t') && !quoted) {
            if (inWord) {
                words.push_back(word);
            }
            word.clear();
            inWord = false;
        } else {
            word += c;
            inWord = true;
        }
    }
    if (quoted) {
        throw UsageError("a quote is not closed in '" + line + "'");
    }
    if (inWord) {
        words.push_back(word);
    }
    return words;
}

std::vector<BatteryState> defaultBattery(const StateOptions& commandLine) {
    std::vector<BatteryState> states;
    for (const char* line : kDefaultLines) {
        states.push_back(stateOfLine(line, commandLine));
    }
    const std::string model = courseModelFile();
    if (std::filesystem::exists(model)) {
        BatteryState state = stateOfLine(kCourseModelLine, commandLine);
        state.options.modelFile = model;
        state.line = "--model " + model + " " + state.line;
        states.push_back(std::move(state));
    } else {
        std::cerr << "igstudio: warning: compare leaves out the course model's state: " << model
                  << " is not there\n";
    }
    return states;
}

std::vector<BatteryState> readBattery(const std::string& file, const StateOptions& commandLine) {
    std::ifstream in(file);
    if (!in) {
        throw UsageError("--states: cannot read '" + file + "'");
    }
    std::vector<BatteryState> states;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        const std::size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') {
            continue;
        }
        try {
            states.push_back(stateOfLine(line.substr(first), commandLine));
        } catch (const UsageError& error) {
            throw UsageError(file + ":" + std::to_string(number) + ": " + error.what());
        }
    }
    if (states.empty()) {
        throw UsageError("--states: '" + file +
                         "' holds no state (one line of STATE options each)");
    }
    return states;
}

}  // namespace igstudio
