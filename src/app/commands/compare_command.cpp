#include "app/commands/compare_command.hpp"

#include <charconv>
#include <cstdio>
#include <iostream>

#include "app/commands/command_failure.hpp"
#include "app/commands/headless_view.hpp"
#include "app/commands/image_difference.hpp"
#include "app/commands/state_options.hpp"
#include "app/commands/usage_error.hpp"
#include "app/io/image_io.hpp"

namespace igstudio {

namespace {

constexpr const char* kCompareUsage =
    "usage: igstudio compare --shader F.frag [STATE] [--tolerance N] [-o DIFF.png]\n"
    "Draws the state with your shader and with igstudio's built-in lighting (the seed's\n"
    "equation) and reports how they differ: the largest and mean difference per channel,\n"
    "the fraction of pixels over the tolerance and the pixel that differs most.\n"
    "Exit status 0 when every pixel is within the tolerance, 1 otherwise.\n"
    "  --tolerance N       the largest difference allowed, in 1/255 steps (default 2)\n"
    "  -o DIFF.png         also write a heat map of the difference\n"
    "The state starts in F8 (per-pixel lighting); --keys \"F3\" or \"F4\" compare the\n"
    "flat or Gouraud style.\n";

constexpr int kDefaultTolerance = 2;

struct CompareOptions {
    StateOptions state;
    int tolerance = kDefaultTolerance;
};

// The compare options: --tolerance, then the STATE options (-o among them).
CompareOptions parseCompareOptions(const std::vector<std::string>& args) {
    CompareOptions options;
    std::vector<std::string> stateArgs;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] != "--tolerance") {
            stateArgs.push_back(args[i]);
            continue;
        }
        if (i + 1 >= args.size()) {
            throw UsageError("--tolerance needs a value");
        }
        const std::string& text = args[++i];
        const auto [end, error] =
            std::from_chars(text.data(), text.data() + text.size(), options.tolerance);
        if (error != std::errc() || end != text.data() + text.size() || options.tolerance < 0 ||
            options.tolerance > 255) {
            throw UsageError(
                "--tolerance takes a whole number of 1/255 steps from 0 to 255, "
                "not '" +
                text + "'");
        }
    }
    options.state = parseStateOptions(stateArgs, false, false);
    if (!options.state.help && !options.state.shaderFile) {
        throw UsageError("compare needs --shader F.frag, the shader to compare");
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

}  // namespace

int runCompareCommand(const std::vector<std::string>& args) {
    CompareOptions options;
    try {
        options = parseCompareOptions(args);
        if (options.state.help) {
            std::cout << kCompareUsage << stateOptionsHelp();
            return 0;
        }
    } catch (const UsageError& error) {
        std::cerr << "igstudio: " << error.what() << "\n" << kCompareUsage;
        return 2;
    }
    return exitStatusOf([&] {
        HeadlessView view(options.state);
        Frame frame = view.viewer().buildFrame();
        if (!isLit(frame.style)) {
            std::cerr << "igstudio: compare: the state's fill style is not lit, so it does not "
                         "draw your shader (the lit styles are F3, F4, F6, F7 and F8)\n";
            return 2;
        }
        frame.userShader = true;
        view.draw(frame);
        const RgbaImage yours = view.read();
        frame.userShader = false;
        view.draw(frame);
        const RgbaImage reference = view.read();
        view.reportGlErrors();
        const ImageDifference difference = differenceOf(yours, reference, options.tolerance);
        std::printf("compare: %s against the built-in lighting, %dx%d\n",
                    options.state.shaderFile->c_str(), yours.width, yours.height);
        printDifference(difference, options.tolerance);
        if (options.state.output) {
            saveImage(differenceHeatMap(yours, reference, options.tolerance),
                      *options.state.output);
        }
        const bool pass = difference.worst() <= options.tolerance;
        std::printf("result: %s\n", pass ? "pass" : "fail");
        std::fflush(stdout);
        return pass ? 0 : 1;
    });
}

}  // namespace igstudio
