// `igstudio grade DIR`: a class of submissions, the right, the wrong and the hostile, graded
// through the real binary: the lines on stdout, the HTML report and the CSV.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace grade_cli_test {

const std::string kShaders = IGSTUDIO_DATA_SHADERS;

std::string contentsOf(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

class GradeCli : public CliTest {
  protected:
    // A class: one right, two wrong (one in a folder with its own name), and the hostile.
    void makeClass() {
        std::filesystem::create_directories(path("class/folder-of-toon"));
        std::filesystem::create_directories(path("class/empty-folder"));
        std::filesystem::copy_file(kShaders + "/seed_phong.frag", path("class/right.frag"));
        std::filesystem::copy_file(kShaders + "/wrong_highlight.frag",
                                   path("class/<img src=x onerror=alert(1)>.frag"));
        std::filesystem::copy_file(kShaders + "/toon.frag", path("class/folder-of-toon/mine.frag"));
        (void)write("class/broken.frag", "void main() { fragColour = vec4(normall, 1.0); }\n");
        (void)write("class/binary.frag", std::string("\x7f"
                                                     "ELF\x02\x01\x01\0\0\0",
                                                     10));
        (void)write("class/redeclares.frag",
                    "vec3 normal;\nvoid main() { fragColour = vec4(1.0); }\n");
        (void)write("class/extension.frag",
                    "#extension GL_ARB_foo : require\nvoid main() { fragColour = vec4(1.0); }\n");
        (void)write("class/include.frag",
                    "#include \"other.glsl\"\nvoid main() { fragColour = vec4(1.0); }\n");
        (void)write("class/readme.txt", "not a submission\n");
    }
};

TEST_F(GradeCli, AClassIsGradedALineEachAndABadSubmissionNeverStopsIt) {
    makeClass();
    const ProcessResult result =
        igstudio({"grade", path("class"), "-o", path("report.html"), "--csv", path("grades.csv")});
    ASSERT_TRUE(result.exited) << result.err;
    // Six submissions could not be graded: exit status 1, and every row is there.
    EXPECT_EQ(result.exitCode, 1) << result.out << result.err;
    std::istringstream lines(result.out);
    std::vector<std::string> got;
    for (std::string line; std::getline(lines, line);) {
        got.push_back(line);
    }
    ASSERT_EQ(got.size(), 10U) << result.out;
    EXPECT_EQ(got[0],
              "<img src=x onerror=alert(1)>.frag: fail in state 1 (--keys \"5\"): your highlight "
              "is the reflection of L, not of -L: reflect(L, N) for reflect(-L, N)");
    EXPECT_TRUE(got[1].starts_with("binary.frag: not graded: shader ")) << got[1];
    EXPECT_NE(got[1].find("is not text"), std::string::npos) << got[1];
    EXPECT_TRUE(got[2].starts_with("broken.frag: not graded: shader ")) << got[2];
    EXPECT_NE(got[2].find("does not compile (Phong style, F8): "), std::string::npos) << got[2];
    EXPECT_NE(got[2].find("broken.frag:1:"), std::string::npos) << got[2];
    EXPECT_EQ(got[3], "empty-folder: not graded: the folder holds no .frag");
    EXPECT_NE(got[4].find("extension.frag:1:12: error: extension `GL_ARB_foo' unsupported"),
              std::string::npos)
        << got[4];
    EXPECT_TRUE(got[5].starts_with("folder-of-toon: fail in state 1 (--keys \"5\"): ")) << got[5];
    EXPECT_NE(got[6].find("include.frag:1:1: preprocessor error: include \"other.glsl\" not found"),
              std::string::npos)
        << got[6];
    EXPECT_TRUE(got[7].starts_with("redeclares.frag: not graded: ")) << got[7];
    EXPECT_EQ(got[8], "right.frag: pass");
    EXPECT_EQ(got[9], "grade: 9 submissions, 1 pass, 2 fail, 6 not graded");

    const std::string html = contentsOf(path("report.html"));
    EXPECT_NE(html.find("<td>&lt;img src=x onerror=alert(1)&gt;.frag</td>"), std::string::npos);
    EXPECT_EQ(html.find("<img src=x"), std::string::npos);
    EXPECT_EQ(html.find("<script"), std::string::npos);
    EXPECT_EQ(html.find("http"), html.find("http-equiv"));  // nothing fetched from a network
    // The two failing submissions show their three pictures, inside the file.
    std::size_t pictures = 0;
    for (std::size_t at = html.find("src=\"data:image/png;base64,iVBORw0KGgo");
         at != std::string::npos;
         at = html.find("src=\"data:image/png;base64,iVBORw0KGgo", at + 1)) {
        ++pictures;
    }
    EXPECT_EQ(pictures, 6U);
    EXPECT_NE(html.find("`normall&#39; undeclared"), std::string::npos);

    const std::string csv = contentsOf(path("grades.csv"));
    EXPECT_TRUE(
        csv.starts_with("submission,result,state,mistake\r\n"
                        "\"<img src=x onerror=alert(1)>.frag\",\"fail\",\"1 (--keys "
                        "\"\"5\"\")\",\"your highlight is the reflection of L"))
        << csv;
    EXPECT_NE(csv.find("\r\n\"right.frag\",\"pass\",\"\",\"\"\r\n"), std::string::npos) << csv;
}

TEST_F(GradeCli, AClassThatAllCompilesExitsZero) {
    std::filesystem::create_directories(path("class"));
    std::filesystem::copy_file(kShaders + "/seed_phong.frag", path("class/a.frag"));
    std::filesystem::copy_file(kShaders + "/wrong_highlight.frag", path("class/b.frag"));
    // A folder with a vertex shader too: one that leaves the vertex as it is.
    std::filesystem::create_directories(path("class/c"));
    std::filesystem::copy_file(kShaders + "/seed_phong.frag", path("class/c/mine.frag"));
    (void)write("class/c/mine.vert", "void main() {}\n");
    const ProcessResult result = igstudio({"grade", path("class")});
    EXPECT_EQ(result.exitCode, 0) << result.out << result.err;
    EXPECT_NE(result.out.find("a.frag: pass\nb.frag: fail in state 1 "), std::string::npos)
        << result.out;
    EXPECT_NE(result.out.find("\nc: pass\ngrade: 3 submissions, 2 pass, 1 fail, 0 not graded\n"),
              std::string::npos)
        << result.out;
}

TEST_F(GradeCli, BadArgumentsAreUsageErrors) {
    EXPECT_TRUE(failedWith(igstudio({"grade"}), 2, {"grade needs DIR"}));
    EXPECT_TRUE(failedWith(igstudio({"grade", path("x"), "--csv"}), 2, {"--csv needs a value"}));
    EXPECT_TRUE(failedWith(igstudio({"grade", path("x"), "--bogus"}), 2, {"unknown option"}));
    EXPECT_TRUE(failedWith(igstudio({"grade", path("none")}), 1, {"cannot read the folder"}));
    EXPECT_EQ(igstudio({"grade", "--help"}).exitCode, 0);
}

}  // namespace grade_cli_test
}  // namespace igstudio::cli
