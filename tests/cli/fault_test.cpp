// Faults outside the input's content, through the real binary: writes cut short by a file
// size limit or refused by a read-only folder, inputs that never end. Each checks the exit
// status and message, that the old file is byte for byte as it was, and that no temporary
// file is left next to it.
#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace fault_test {

namespace fs = std::filesystem;

constexpr long long kTwoGigabytes = 2LL << 30;

std::string contents(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

class FaultCliTest : public CliTest {
  protected:
    void TearDown() override {
        fs::permissions(dir_, fs::perms::owner_all, fs::perm_options::add);
        CliTest::TearDown();
    }

    [[nodiscard]] std::vector<std::string> entries() const {
        std::vector<std::string> names;
        for (const auto& entry : fs::directory_iterator(dir_)) {
            names.push_back(entry.path().filename().string());
        }
        std::sort(names.begin(), names.end());
        return names;
    }

    static ProcessResult igstudio(const std::vector<std::string>& args,
                                  const ProcessOptions& options = {}) {
        return runProcess(IGSTUDIO_BINARY, args, options);
    }

    // Runs `args` (which write `name`) with a 4 KB file size limit over an existing file.
    void expectSizeLimitKeepsTheOldFile(const std::string& name, std::vector<std::string> args) {
        const std::string old = "the good file, which must survive\n";
        const std::string target = write(name, old);
        args.push_back(target);
        ProcessOptions options;
        options.fileSizeLimitBytes = 4096;
        const ProcessResult result = igstudio(args, options);
        EXPECT_TRUE(failedWith(result, 1, {target + ": cannot write: File too large"}));
        EXPECT_EQ(result.err, "igstudio: " + target + ": cannot write: File too large\n");
        EXPECT_EQ(contents(target), old);
        EXPECT_EQ(entries(), std::vector<std::string>{name});
        fs::remove(target);
    }
};

TEST_F(FaultCliTest, ExportUnderASizeLimitKeepsTheOldModel) {
    expectSizeLimitKeepsTheOldFile("model.ply", {"export", "--keys", "7", "-o"});
    expectSizeLimitKeepsTheOldFile("model.ply", {"export", "--keys", "7", "--ascii", "-o"});
}

TEST_F(FaultCliTest, RenderUnderASizeLimitKeepsTheOldImage) {
    expectSizeLimitKeepsTheOldFile("shot.png", {"render", "--size", "800x600", "-o"});
}

TEST_F(FaultCliTest, GraphUnderASizeLimitKeepsTheOldGraph) {
    expectSizeLimitKeepsTheOldFile("crane.dot", {"graph", "-o"});
    expectSizeLimitKeepsTheOldFile("crane.svg", {"graph", "-o"});
}

TEST_F(FaultCliTest, TheSameWritesSucceedWithoutTheLimit) {
    for (const char* name : {"model.ply", "shot.png", "crane.dot"}) {
        static_cast<void>(write(name, "old"));
    }
    EXPECT_EQ(igstudio({"export", "-o", path("model.ply")}).exitCode, 0);
    EXPECT_EQ(igstudio({"render", "--size", "40x30", "-o", path("shot.png")}).exitCode, 0);
    EXPECT_EQ(igstudio({"graph", "-o", path("crane.dot")}).exitCode, 0);
    EXPECT_TRUE(contents(path("model.ply")).starts_with("ply\n"));
    EXPECT_TRUE(contents(path("shot.png")).starts_with("\x89PNG"));
    EXPECT_TRUE(contents(path("crane.dot")).starts_with("digraph"));
    EXPECT_EQ(entries(), (std::vector<std::string>{"crane.dot", "model.ply", "shot.png"}));
}

TEST_F(FaultCliTest, AReadOnlyFolderRefusesEveryWriteAndKeepsTheOldFiles) {
    // Root may write into a read-only folder, so as root the commands run as the user nobody.
    for (const char* name : {"model.ply", "shot.png", "crane.dot"}) {
        static_cast<void>(write(name, "old"));
    }
    fs::permissions(dir_, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                              fs::perms::group_exec | fs::perms::others_read |
                              fs::perms::others_exec);
    ProcessOptions options;
    options.asNobodyIfRoot = true;
    const std::vector<std::vector<std::string>> commands = {
        {"export", "-o", path("model.ply")},
        {"render", "--size", "40x30", "-o", path("shot.png")},
        {"graph", "-o", path("crane.dot")}};
    for (const auto& args : commands) {
        const ProcessResult result = igstudio(args, options);
        if (result.exited && result.exitCode == kCannotDropRoot) {
            GTEST_SKIP()
                << "running as root, and the program cannot be run as the user nobody (who "
                   "may not reach it); root may write into a read-only folder, so the fault "
                   "cannot be made";
        }
        EXPECT_TRUE(failedWith(result, 1, {args.back() + ": cannot write: Permission denied"}))
            << args.front();
    }
    EXPECT_EQ(entries(), (std::vector<std::string>{"crane.dot", "model.ply", "shot.png"}));
    for (const char* name : {"model.ply", "shot.png", "crane.dot"}) {
        EXPECT_EQ(contents(path(name)), "old");
    }
}

TEST_F(FaultCliTest, InfoOnDevZeroFailsOnTheFirstBytes) {
    ProcessOptions options;
    options.addressSpaceLimitBytes = kTwoGigabytes;
    const ProcessResult result = igstudio({"info", "/dev/zero"}, options);
    EXPECT_TRUE(failedWith(result, 1, {"/dev/zero: line 1: not a PLY file"}));
}

TEST_F(FaultCliTest, EndlessLinesOnStandardInputFailOnTheFirstBytes) {
    ProcessOptions options;
    options.addressSpaceLimitBytes = kTwoGigabytes;
    options.stdinFiller = "y\n";  // yes | igstudio info /dev/stdin
    const ProcessResult result = igstudio({"info", "/dev/stdin"}, options);
    EXPECT_TRUE(failedWith(result, 1, {"/dev/stdin: line 1: not a PLY file"}));
}

TEST_F(FaultCliTest, AValidModelFollowedByEndlessBytesLoadsWithOneWarning) {
    const std::string model = contents(IGSTUDIO_DATA_MODELS "/meshes/icosahedron_ascii.ply");
    ASSERT_FALSE(model.empty());
    ProcessOptions options;
    options.addressSpaceLimitBytes = kTwoGigabytes;
    options.stdinPrefix = model;
    options.stdinFiller = "garbage after the model\n";
    const ProcessResult result = igstudio({"info", "/dev/stdin"}, options);
    EXPECT_EQ(result.exitCode, 0) << result.err;
    EXPECT_EQ(result.err, "igstudio: warning: /dev/stdin: byte " + std::to_string(model.size()) +
                              ": the stream goes on after the last element its header declares; "
                              "the rest was not read\n");
    EXPECT_NE(result.out.find("vertices"), std::string::npos) << result.out;
}

TEST_F(FaultCliTest, ABodyLongerThanItsHeaderAllowsFails) {
    ProcessOptions options;
    options.addressSpaceLimitBytes = kTwoGigabytes;
    options.stdinPrefix =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
        "property float z\nend_header\n";
    options.stdinFiller = std::string(65536, ' ');
    const ProcessResult result = igstudio({"info", "/dev/stdin"}, options);
    EXPECT_TRUE(failedWith(
        result, 1,
        {"/dev/stdin: byte ", "the stream goes on past the", "bytes its header allows"}));
}

}  // namespace fault_test
}  // namespace igstudio::cli
