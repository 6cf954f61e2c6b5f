#include "app/commands/compare_command.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/image_difference.hpp"
#include "app/commands/mistake_report.hpp"
#include "app/commands/shader_battery.hpp"
#include "app/commands/state_options.hpp"
#include "app/commands/usage_error.hpp"
#include "app/io/image_io.hpp"

namespace igstudio {

namespace {

constexpr const char* kCompareUsage =
    "usage: igstudio compare --shader F.frag [STATE | --states FILE] [--tolerance N]\n"
    "                        [-o DIFF.png] [--pictures STEM]\n"
    "Draws states with your shader and with igstudio's built-in lighting (the seed's\n"
    "equation) and reports how they differ: the largest and mean difference per channel,\n"
    "the fraction of pixels over the tolerance and the pixel that differs most.\n"
    "Without a STATE (--keys, --model, --profile) it draws a battery of states in which\n"
    "every input of your shader changes some picture: each light alone, both and none,\n"
    "every material, flat, Gouraud and Phong, textured, back faces, a course model.\n"
    "Exit status 0 when every pixel of every state is within the tolerance, 1 otherwise.\n"
    "  --states FILE       your own battery: one line of STATE options and --keys per\n"
    "                      state ('#' starts a comment line)\n"
    "  --tolerance N       the largest difference allowed, in 1/255 steps (default 2)\n"
    "  -o DIFF.png         also write a heat map of the difference (of the first state\n"
    "                      that fails)\n"
    "  --pictures STEM     also write STEM-yours.png, STEM-reference.png and\n"
    "                      STEM-difference.png (the heat map) of that state\n"
    "A STATE starts in F8 (per-pixel lighting); --keys \"F3\" or \"F4\" compare the\n"
    "flat or Gouraud style.\n";

constexpr int kDefaultTolerance = 2;
// More than 1 pixel in this many drawn on in one picture only: the user's vertex shader moved
// the model. Measured at 160x120: 0 pixels in every state of the battery for a vertex shader
// that computes gl_Position again without moving anything, 183 to 4028 of 19200 for one that
// moves each vertex by 0.02 along its normal.
constexpr std::size_t kMovedWhenOneIn = 1000;

struct CompareOptions {
    StateOptions state;
    int tolerance = kDefaultTolerance;
    std::optional<std::string> statesFile;
    std::optional<std::string> picturesStem;  // --pictures STEM
};

int parseTolerance(const std::string& text) {
    int tolerance = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), tolerance);
    if (error != std::errc() || end != text.data() + text.size() || tolerance < 0 ||
        tolerance > 255) {
        throw UsageError(
            "--tolerance takes a whole number of 1/255 steps from 0 to 255, "
            "not '" +
            text + "'");
    }
    return tolerance;
}

// Whether the command line names a state of its own, which is then compared alone.
bool givesAState(const StateOptions& state) {
    return !state.events.empty() || state.modelFile || state.profileFile;
}

// The compare options: --tolerance and --states, then the STATE options (-o among them).
CompareOptions parseCompareOptions(const std::vector<std::string>& args) {
    CompareOptions options;
    std::vector<std::string> stateArgs;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--tolerance") {
            options.tolerance = parseTolerance(optionValue(args, i));
        } else if (args[i] == "--states") {
            options.statesFile = optionValue(args, i);
        } else if (args[i] == "--pictures") {
            options.picturesStem = optionValue(args, i);
        } else {
            stateArgs.push_back(args[i]);
        }
    }
    options.state = parseStateOptions(stateArgs, false, false);
    if (!options.state.help && !options.state.shaderFile) {
        throw UsageError("compare needs --shader F.frag, the shader to compare");
    }
    if (options.statesFile && givesAState(options.state)) {
        throw UsageError(
            "compare takes a STATE (--keys, --model, --profile) or --states FILE, not both");
    }
    return options;
}

std::string rgb(const std::array<std::uint8_t, 3>& colour) {
    return std::to_string(colour[0]) + "," + std::to_string(colour[1]) + "," +
           std::to_string(colour[2]);
}

void printDifference(const ImageDifference& d, int tolerance) {
    std::printf("largest difference: R %d G %d B %d (/255)\n", d.largest[0], d.largest[1],
                d.largest[2]);
    std::printf("mean difference: R %.4f G %.4f B %.4f (/255)\n", d.mean[0], d.mean[1], d.mean[2]);
    std::printf("pixels over %d/255: %zu of %zu (%.4f%%)\n", tolerance, d.pixelsOver, d.pixels,
                100.0 * d.fractionOver());
    std::printf("worst pixel: %d,%d yours %s built-in %s\n", d.worstX, d.worstY,
                rgb(d.worstFirst).c_str(), rgb(d.worstSecond).c_str());
}

// One state drawn both ways.
struct StateComparison {
    RgbaImage yours;
    RgbaImage reference;
    ImageDifference difference;
};

// Why the view's state would compare unlike with unlike; empty when it compares like with like.
std::string whyNotComparable(const HeadlessView& view, const Frame& frame) {
    const bool gouraud =
        frame.style == FillStyle::GouraudLit || frame.style == FillStyle::TextureGouraudLit;
    if (gouraud && !view.userShaderNote().empty()) {
        return "your shader runs per pixel in Gouraud shading (F4, F7), as the warning says, "
               "and the reference per vertex: their pictures differ where neither is wrong";
    }
    return "";
}

// Whether the user's vertex shader moved the model: the two pictures cover different pixels
// (an unmoved model covers the same pixels in both). Says so on stderr.
bool movesTheModel(const StateComparison& comparison, const Frame& frame) {
    if (frame.transparentBackground) {
        return false;  // the background is not a colour to tell the model from
    }
    std::array<std::uint8_t, 3> background{};
    for (std::size_t c = 0; c < background.size(); ++c) {
        background[c] =
            static_cast<std::uint8_t>(std::lround(frame.background[static_cast<int>(c)] * 255.0F));
    }
    const std::size_t coveredInOne =
        pixelsCoveredInOne(comparison.yours, comparison.reference, background);
    const std::size_t pixels = comparison.yours.pixels.size() / 4;
    if (coveredInOne * kMovedWhenOneIn <= pixels) {
        return false;
    }
    std::cerr << "igstudio: compare: your vertex shader moves the model (" << coveredInOne
              << " pixels are drawn on in one picture only), and the reference is drawn with the "
                 "model unmoved: the two cannot be compared\n";
    return true;
}

// The view's current state drawn with the user's shader and with the built-in lighting; none
// (after saying so on stderr) when its style is not lit, so that the user's shader is not drawn,
// or when the user's vertex shader moves the model, which the reference draws unmoved.
std::optional<StateComparison> compareShownState(HeadlessView& view,
                                                 const CompareOptions& options) {
    const int tolerance = options.tolerance;
    Frame frame = view.viewer().buildFrame();
    if (!isLit(frame.style)) {
        std::cerr << "igstudio: compare: the state's fill style is not lit, so it does not "
                     "draw your shader (the lit styles are F3, F4, F6, F7 and F8)\n";
        return std::nullopt;
    }
    frame.userShader = true;
    view.draw(frame);
    StateComparison comparison;
    comparison.yours = view.read();
    frame.userShader = false;
    view.draw(frame);
    comparison.reference = view.read();
    view.reportGlErrors();
    comparison.difference = differenceOf(comparison.yours, comparison.reference, tolerance);
    if (options.state.vertexShaderFile && movesTheModel(comparison, frame)) {
        return std::nullopt;
    }
    return comparison;
}

// -o's heat map and --pictures' three pictures of a state.
void writePictures(const StateComparison& comparison, const CompareOptions& options) {
    const RgbaImage heatMap =
        differenceHeatMap(comparison.yours, comparison.reference, options.tolerance);
    if (options.state.output) {
        saveImage(heatMap, *options.state.output);
    }
    if (options.picturesStem) {
        saveImage(comparison.yours, *options.picturesStem + "-yours.png");
        saveImage(comparison.reference, *options.picturesStem + "-reference.png");
        saveImage(heatMap, *options.picturesStem + "-difference.png");
    }
}

int compareOneState(const CompareOptions& options) {
    HeadlessView view(options.state);
    const std::string unlike = whyNotComparable(view, view.viewer().buildFrame());
    if (!unlike.empty()) {
        std::cerr << "igstudio: compare: the state is not compared: " << unlike << "\n";
        return 2;
    }
    const std::optional<StateComparison> comparison = compareShownState(view, options);
    if (!comparison) {
        return 2;
    }
    std::printf("compare: %s against the built-in lighting, %dx%d\n",
                options.state.shaderFile->c_str(), comparison->yours.width,
                comparison->yours.height);
    printDifference(comparison->difference, options.tolerance);
    writePictures(*comparison, options);
    const bool pass = comparison->difference.worst() <= options.tolerance;
    if (!pass) {
        std::printf("%s", mistakeReport(view, comparison->yours, comparison->reference,
                                        comparison->difference, options.tolerance)
                              .c_str());
    }
    std::printf("result: %s\n", pass ? "pass" : "fail");
    std::fflush(stdout);
    return pass ? 0 : 1;
}

// Every state of the battery on one view (one context, the shader built once): a line each,
// then the first failing one's difference.
int compareBattery(const CompareOptions& options, const std::vector<BatteryState>& battery) {
    HeadlessView view(options.state);
    std::printf("compare: %s against the built-in lighting, %dx%d, %zu states\n",
                options.state.shaderFile->c_str(), options.state.width, options.state.height,
                battery.size());
    std::optional<StateComparison> firstFailure;
    std::size_t firstFailing = 0;
    std::string mistake;
    std::size_t compared = 0;
    for (std::size_t i = 0; i < battery.size(); ++i) {
        view.showState(battery[i].options);
        const std::string unlike = whyNotComparable(view, view.viewer().buildFrame());
        if (!unlike.empty()) {
            std::printf("state %zu (%s): skipped: %s\n", i + 1, battery[i].line.c_str(),
                        unlike.c_str());
            continue;
        }
        std::optional<StateComparison> comparison = compareShownState(view, options);
        if (!comparison) {
            std::cerr << "igstudio: compare: in state " << i + 1 << " (" << battery[i].line
                      << ")\n";
            return 2;
        }
        ++compared;
        const ImageDifference& d = comparison->difference;
        const bool pass = d.worst() <= options.tolerance;
        std::printf("state %zu (%s): %s, largest difference %d/255", i + 1, battery[i].line.c_str(),
                    pass ? "pass" : "fail", d.worst());
        if (!pass) {
            std::printf(", %.4f%% of pixels over %d/255", 100.0 * d.fractionOver(),
                        options.tolerance);
        }
        std::printf("\n");
        if (!pass && !firstFailure) {
            // Named now, while the view still shows the state.
            mistake =
                mistakeReport(view, comparison->yours, comparison->reference, d, options.tolerance);
            firstFailure = std::move(comparison);
            firstFailing = i;
        }
    }
    if (compared == 0) {
        std::fflush(stdout);
        std::cerr << "igstudio: compare: no state of the battery could be compared, so there is "
                     "nothing to pass\n";
        return 2;
    }
    if (firstFailure) {
        std::printf("first failing state: %zu (%s)\n", firstFailing + 1,
                    battery[firstFailing].line.c_str());
        printDifference(firstFailure->difference, options.tolerance);
        std::printf("%s", mistake.c_str());
        writePictures(*firstFailure, options);
    }
    std::printf("result: %s\n", firstFailure ? "fail" : "pass");
    std::fflush(stdout);
    return firstFailure ? 1 : 0;
}

}  // namespace

int runCompareCommand(const std::vector<std::string>& args) {
    CompareOptions options;
    std::vector<BatteryState> battery;
    try {
        options = parseCompareOptions(args);
        if (options.state.help) {
            std::cout << kCompareUsage << stateOptionsHelp();
            return 0;
        }
        if (options.statesFile) {
            battery = readBattery(*options.statesFile, options.state);
        }
    } catch (const UsageError& error) {
        std::cerr << "igstudio: " << error.what() << "\n" << kCompareUsage;
        return 2;
    }
    return exitStatusOf([&] {
        if (givesAState(options.state)) {
            return compareOneState(options);
        }
        return compareBattery(options, battery.empty() ? defaultBattery(options.state) : battery);
    });
}

}  // namespace igstudio
