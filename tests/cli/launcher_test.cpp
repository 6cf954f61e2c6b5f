// The igstudio program is a launcher: `info`, `--help` and `--version` run without loading Qt
// or OpenGL; every other command loads the igstudio-app module (src/app/launcher/app_module.hpp).
#include <filesystem>

#include "app/launcher/huge_page_malloc.hpp"
#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace launcher_test {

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

// How many times the program was started in one process: the dynamic loader says so each time.
int programStarts(const std::vector<std::string>& environment,
                  const std::vector<std::string>& args) {
    std::vector<std::string> command = environment;
    command.emplace_back("LD_DEBUG=libs");
    command.emplace_back(IGSTUDIO_BINARY);
    command.insert(command.end(), args.begin(), args.end());
    const std::string log = runProcess("/usr/bin/env", command).err;
    int starts = 0;
    for (std::size_t at = log.find("transferring control:"); at != std::string::npos;
         at = log.find("transferring control:", at + 1)) {
        ++starts;
    }
    return starts;
}

TEST_F(CliTest, TheDrawingCommandsRestartOnceWithHugePageMalloc) {
    const std::vector<std::string> render = {"render", "-o", path("out.png")};
    EXPECT_EQ(programStarts({}, render), 2);
    EXPECT_TRUE(std::filesystem::exists(path("out.png")));
    // Other tunables are kept, and the restarted process does not restart again.
    EXPECT_EQ(programStarts({"GLIBC_TUNABLES=glibc.malloc.trim_threshold=1073741824"}, render), 2);
    // The user's own choice stands.
    EXPECT_EQ(programStarts({"GLIBC_TUNABLES=glibc.malloc.hugetlb=0"}, render), 1);
    const std::string file = write("triangle.ply", kTriangle);
    EXPECT_EQ(programStarts({}, {"info", file}), 1);
    EXPECT_EQ(programStarts({}, {"--version"}), 1);
}

TEST(HugePageMalloc, TheTunableIsAddedToWhatIsThere) {
    EXPECT_EQ(tunablesWithHugePageMalloc(nullptr),
              std::optional<std::string>("glibc.malloc.hugetlb=1"));
    EXPECT_EQ(tunablesWithHugePageMalloc(""), std::optional<std::string>("glibc.malloc.hugetlb=1"));
    EXPECT_EQ(tunablesWithHugePageMalloc("glibc.malloc.trim_threshold=5"),
              std::optional<std::string>("glibc.malloc.trim_threshold=5:glibc.malloc.hugetlb=1"));
    EXPECT_EQ(tunablesWithHugePageMalloc("glibc.malloc.hugetlb=0"), std::nullopt);
    EXPECT_EQ(tunablesWithHugePageMalloc("a=1:glibc.malloc.hugetlb=2"), std::nullopt);
}

}  // namespace launcher_test
}  // namespace igstudio::cli
