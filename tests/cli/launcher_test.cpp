// The igstudio program is a launcher: `info`, `--help` and `--version` run without loading Qt
// or OpenGL; every other command loads the igstudio-app module (src/app/app_module.hpp).
#include <filesystem>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

const char* const kTriangle =
    "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

// The libraries the dynamic loader opened while running igstudio with `args`.
std::string loadedLibraries(const std::vector<std::string>& args) {
    std::vector<std::string> command = {"LD_DEBUG=libs", IGSTUDIO_BINARY};
    command.insert(command.end(), args.begin(), args.end());
    return runProcess("/usr/bin/env", command).err;
}

TEST_F(CliTest, InfoHelpAndVersionNeverLoadQt) {
    const std::string file = write("triangle.ply", kTriangle);
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"info", file}, {"--help"}, {"--version"}}) {
        const std::string libraries = loadedLibraries(args);
        EXPECT_NE(libraries.find("libc.so"), std::string::npos) << libraries;
        EXPECT_EQ(libraries.find("libQt6"), std::string::npos) << args.front();
    }
    EXPECT_NE(loadedLibraries({"export", "--help"}).find("libQt6Core"), std::string::npos);
}

TEST_F(CliTest, WithoutItsModuleInfoStillWorksAndOtherCommandsSaySo) {
    const std::string program = path("igstudio");
    std::filesystem::copy_file(IGSTUDIO_BINARY, program);
    const std::string file = write("triangle.ply", kTriangle);
    const ProcessResult info = runProcess(program, {"info", file});
    EXPECT_EQ(info.exitCode, 0) << info.err;
    EXPECT_NE(info.out.find("triangles: 1\n"), std::string::npos) << info.out;
    for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
             {"render", "-o", path("out.png")}, {"export", "-o", path("out.ply")}, {}}) {
        EXPECT_TRUE(failedWith(runProcess(program, args), 2,
                               {"cannot load its viewer and rendering module", "igstudio-app.so"}));
    }
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
}

}  // namespace
}  // namespace igstudio::cli
