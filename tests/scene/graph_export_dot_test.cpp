// Feeds the crane's DOT text to Graphviz itself: the syntax and the HTML-like labels must be
// accepted, and the rendered SVG must still name every node and DOF.
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "scene/crane/crane.hpp"
#include "scene/primitive_meshes.hpp"

extern char** environ;

namespace igstudio {
namespace {

namespace fs = std::filesystem;

// Exit status of `dot -Tsvg -o output input`, or -1 when dot cannot be started.
// The SVG text element Graphviz writes for a label line; it writes a hyphen as a character
// reference.
std::string svgText(const std::string& text) {
    std::string element(">");
    for (const char c : text) {
        if (c == '-') {
            element += "&#45;";
        } else {
            element += c;
        }
    }
    element += "</text>";
    return element;
}

int runDot(const std::string& input, const std::string& output) {
    std::string program = "dot";
    std::string type = "-Tsvg";
    std::string outputOption = "-o" + output;
    std::string inputCopy = input;
    char* argv[] = {program.data(), type.data(), outputOption.data(), inputCopy.data(), nullptr};
    pid_t pid = 0;
    if (::posix_spawnp(&pid, "dot", nullptr, nullptr, argv, environ) != 0) {
        return -1;
    }
    int status = 0;
    if (::waitpid(pid, &status, 0) < 0 || !WIFEXITED(status)) {
        return -1;
    }
    return WEXITSTATUS(status) == 127 ? -1 : WEXITSTATUS(status);
}

TEST(GraphExportDot, GraphvizRendersTheCraneGraph) {
    const Crane crane(makePrimitiveMeshes(8));
    const fs::path directory =
        fs::temp_directory_path() / ("igstudio-dot-" + std::to_string(::getpid()));
    fs::create_directories(directory);
    const fs::path input = directory / "crane.dot";
    const fs::path output = directory / "crane.svg";
    {
        std::ofstream file(input);
        file << crane.toDot();
    }
    const int status = runDot(input.string(), output.string());
    if (status < 0) {
        fs::remove_all(directory);
        GTEST_SKIP() << "Graphviz 'dot' is not installed";
    }
    EXPECT_EQ(status, 0);
    std::ifstream file(output);
    std::ostringstream svg;
    svg << file.rdbuf();
    fs::remove_all(directory);
    for (const SceneNode* node : distinctNodes(crane.root())) {
        EXPECT_NE(svg.str().find(svgText(node->name)), std::string::npos) << node->name;
    }
    for (const char* dof : {"DOF 1 rotation", "DOF 2 translation", "DOF 3 translation"}) {
        EXPECT_NE(svg.str().find(dof), std::string::npos) << dof;
    }
}

}  // namespace
}  // namespace igstudio
