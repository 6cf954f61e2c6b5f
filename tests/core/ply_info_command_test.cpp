#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "app/launcher/info_command.hpp"

namespace igstudio {
namespace ply_info_command_test {

const std::string kModels = IGSTUDIO_DATA_MODELS;

struct CommandRun {
    int status;
    std::string out;
    std::string err;
};

CommandRun runInfo(const std::vector<std::string>& args) {
    ::testing::internal::CaptureStdout();
    ::testing::internal::CaptureStderr();
    const int status = runInfoCommand(args);
    std::string out = ::testing::internal::GetCapturedStdout();
    std::string err = ::testing::internal::GetCapturedStderr();
    return {status, out, err};
}

TEST(InfoCommand, DescribesAModel) {
    const CommandRun run = runInfo({kModels + "/meshes/icosahedron_ascii.ply"});
    EXPECT_EQ(run.status, 0);
    EXPECT_EQ(run.err, "");
    for (const char* line : {"\nformat: ascii\n", "\nvertices: 12\n", "\nfaces: 20\n",
                             "\ntriangles: 20\n", "\nnormals: yes\n", "\nelement face 20\n",
                             "\n  property list uint8 int32 vertex_indices\n",
                             "\ncomment VCGLIB generated\n", "\nload: "}) {
        EXPECT_NE(run.out.find(line), std::string::npos) << line << "\n" << run.out;
    }
    EXPECT_NE(run.out.find("\nbbox: -0.894425 -0.85064 -1 0.894425 0.85064 1\n"), std::string::npos)
        << run.out;
}

TEST(InfoCommand, DroppedFacesAreCountedApartFromTheFacesKept) {
    // The fuzz finding: a GLB 7 of whose 12 triangles point past its vertices.
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "igstudio_info_dropped.glb";
    {
        std::ifstream in(IGSTUDIO_CORPUS "/model/glb_singular_node_matrix_indices_past_vertices",
                         std::ios::binary);
        in.ignore(1);  // the fuzz input's first byte picks the suffix
        std::ofstream(file, std::ios::binary) << in.rdbuf();
    }
    const CommandRun run = runInfo({file.string()});
    std::filesystem::remove(file);
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("\nfaces: 12 (7 dropped)\ntriangles: 5\n"), std::string::npos)
        << run.out;
    EXPECT_NE(run.err.find("dropped 7 triangles"), std::string::npos) << run.err;
}

TEST(InfoCommand, AGltfNamesItsTexturesAndCountsItsOtherFilesInTheRate) {
    const CommandRun run = runInfo({kModels + "/formats/quarters_quad.gltf"});
    EXPECT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("\ntexture: images[0] (quarters.png)\n"), std::string::npos) << run.out;
    EXPECT_EQ(run.out.find(" (0 MB/s)"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find(" MB/s)\n"), std::string::npos) << run.out;
}

TEST(InfoCommand, MaterialColoursAreNotTheFilesVertexColours) {
    const CommandRun run = runInfo({kModels + "/formats/kd_cube.obj"});
    EXPECT_NE(run.out.find("\ncolors: no (the materials' colours, per vertex)\n"),
              std::string::npos)
        << run.out;
}

TEST(InfoCommand, BadInputIsStatusOneWithTheLocatedMessage) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "igstudio_info_bad.ply";
    std::ofstream(file) << "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                           "property float y\nproperty float z\nend_header\n1 nope 3\n";
    const CommandRun run = runInfo({file.string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(run.err, "igstudio: " + file.string() +
                           ": line 8: vertex 0: 'nope' is not a number (property y)\n");
    std::filesystem::remove(file);
    EXPECT_EQ(runInfo({"/nonexistent/x.ply"}).status, 1);
}

TEST(InfoCommand, UsageErrorsAndHelp) {
    EXPECT_EQ(runInfo({}).status, 2);
    EXPECT_EQ(runInfo({"a.ply", "b.ply"}).status, 2);
    EXPECT_EQ(runInfo({"--frobnicate"}).status, 2);
    const CommandRun help = runInfo({"--help"});
    EXPECT_EQ(help.status, 0);
    EXPECT_EQ(help.out.rfind("usage: igstudio info FILE\n", 0), 0U);
}

TEST(InfoCommand, WarningsGoToStandardError) {
    const std::filesystem::path file =
        std::filesystem::temp_directory_path() / "igstudio_info_warn.ply";
    std::ofstream(file) << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                           "property float y\nproperty float z\nelement face 2\n"
                           "property list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n"
                           "0 1 0\n3 0 1 2\n3 0 1 3\n";
    const CommandRun run = runInfo({file.string()});
    EXPECT_EQ(run.status, 0);
    EXPECT_NE(run.out.find("\ntriangles: 1\n"), std::string::npos);
    EXPECT_EQ(run.err.rfind("igstudio: warning: " + file.string() + ": dropped 1 face", 0), 0U)
        << run.err;
    std::filesystem::remove(file);
}

}  // namespace ply_info_command_test
}  // namespace igstudio
