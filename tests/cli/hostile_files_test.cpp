// Every class of malformed PLY file, through each command that reads one: exit status 1 and a
// message that names the file and where in it the problem is.
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace hostile_files_test {

struct HostileFile {
    const char* name;
    std::string bytes;
    std::vector<std::string> needles;  // besides the file's path
};

std::string header(const std::string& format, const std::string& vertexCount,
                   const std::string& faceCount, const std::string& vertexType = "float") {
    return "ply\nformat " + format + " 1.0\nelement vertex " + vertexCount + "\nproperty " +
           vertexType + " x\nproperty " + vertexType + " y\nproperty " + vertexType +
           " z\nelement face " + faceCount +
           "\nproperty list uchar int vertex_indices\nend_header\n";
}

template <class T>
std::string bytesOf(std::initializer_list<T> values) {
    std::string bytes;
    for (T v : values) {
        bytes.append(reinterpret_cast<const char*>(&v), sizeof(v));
    }
    return bytes;
}

std::string fileContents(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

const std::string kTriangle = "0 0 0\n1 0 0\n0 1 0\n";
const std::string kBinaryTriangle = bytesOf<float>({0, 0, 0, 1, 0, 0, 0, 1, 0});

std::vector<HostileFile> hostileFiles() {
    const std::string le = "binary_little_endian";
    std::string nulHeader = "ply\nformat ascii 1.0\ncomment a";
    nulHeader += '\0';
    nulHeader += "b\n" + header("ascii", "3", "1").substr(20);
    return {
        {"Empty", "", {"line 1", "it is empty"}},
        {"NotPly", "hello cube\n  facet normal 0 0 1\n", {"line 1", "not a PLY file"}},
        {"PngRenamed", "\x89PNG\r\n\x1a\n" + std::string(64, '\x01'), {"line 1", "not a PLY file"}},
        {"JpegRenamed",
         fileContents(IGSTUDIO_DATA_MODELS "/textures/UV.jpg"),
         {"line 1", "not a PLY file"}},
        {"NulInHeader", nulHeader, {"line 3", "NUL byte"}},
        {"HugeHeaderLine",
         "ply\nformat ascii 1.0\ncomment " + std::string(10000, 'x') + "\n",
         {"line 3", "longer than"}},
        {"NoEndHeader", "ply\nformat ascii 1.0\nelement vertex 0\n", {"end_header"}},
        {"UnknownFormat", "ply\nformat text 1.0\nend_header\n", {"line 2", "unknown format"}},
        {"UnknownType", header("ascii", "3", "0", "int64"), {"line 4", "int64"}},
        {"NoVertexElement",
         "ply\nformat ascii 1.0\nelement point 1\nproperty float x\nend_header\n",
         {"line 5", "'vertex'"}},
        {"NegativeCount", header("ascii", "-3", "0"), {"line 3", "'-3'"}},
        {"AsciiListCount255AndNothing",
         header("ascii", "3", "1") + kTriangle + "255\n",
         {"line 13", "face 0"}},
        {"BinaryListCount255AndNothing",
         header(le, "3", "1") + kBinaryTriangle + "\xff",
         {"byte", "face 0"}},
        {"AsciiTruncated", header("ascii", "3", "1") + "0 0 0\n1 0", {"line 11", "vertex 1"}},
        {"BinaryTruncated",
         header(le, "3", "1") + kBinaryTriangle.substr(0, 20),
         {"byte", "vertex 1"}},
        {"AsciiGarbageNumber",
         header("ascii", "3", "0") + "0 0 0\n1 0x 0\n0 1 0\n",
         {"line 11", "vertex 1"}},
        {"Ascii1e400",
         header("ascii", "3", "0") + "0 0 0\n1e400 0 0\n0 1 0\n",
         {"line 11", "vertex 1", "out of the float range"}},
        {"AsciiNan",
         header("ascii", "3", "0") + "0 0 0\n1 nan 0\n0 1 0\n",
         {"line 11", "vertex 1"}},
        {"AsciiInf",
         header("ascii", "3", "0") + "0 0 0\n1 0 -inf\n0 1 0\n",
         {"line 11", "vertex 1"}},
        {"BinaryNan",
         header(le, "3", "0") +
             bytesOf<float>({0, 0, 0, 1, std::numeric_limits<float>::quiet_NaN(), 0, 0, 1, 0}),
         {"byte", "vertex 1", "finite"}},
        {"BinaryDoubleTooBigForFloat",
         header(le, "3", "0", "double") + bytesOf<double>({0, 0, 0, 1e300, 0, 0, 0, 1, 0}),
         {"byte", "vertex 1", "finite"}},
    };
}

// A 200-byte file that declares four billion vertices must fail at once: the reader sizes its
// arrays from what the file can hold, so even under a 2 GB address-space cap it reports the end
// of the data instead of running out of memory.
std::vector<HostileFile> hugeDeclarations() {
    std::vector<HostileFile> files;
    for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        std::string bytes = header(format, "4000000000", "4000000000");
        bytes.resize(200, '1');
        files.push_back({format, bytes, {"4000000000"}});
    }
    return files;
}

constexpr long long kTwoGigabytes = 2LL << 30;

enum class Command { Info, Render, Export };

std::vector<std::string> commandLine(Command command, const std::string& file,
                                     const std::string& output) {
    switch (command) {
        case Command::Info:
            return {"info", file};
        case Command::Render:
            return {"render", "--ply", file, "--keys", "6", "-o", output + ".png"};
        case Command::Export:
            return {"export", "--ply", file, "--keys", "6", "-o", output + ".ply"};
    }
    return {};
}

class HostileFileTest : public CliTest,
                        public ::testing::WithParamInterface<std::tuple<Command, int>> {};

TEST_P(HostileFileTest, ExitsOneWithALocatedMessage) {
    const auto [command, index] = GetParam();
    const HostileFile hostile = hostileFiles().at(static_cast<std::size_t>(index));
    const std::string file = write("bad.ply", hostile.bytes);
    std::vector<std::string> needles = hostile.needles;
    needles.push_back(file);
    const ProcessResult result = igstudio(commandLine(command, file, path("out")));
    EXPECT_TRUE(failedWith(result, 1, needles)) << hostile.name;
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
    EXPECT_FALSE(std::filesystem::exists(path("out.ply")));
}

class HugeDeclarationTest : public CliTest,
                            public ::testing::WithParamInterface<std::tuple<Command, int>> {};

TEST_P(HugeDeclarationTest, FailsAtOnceUnderATwoGigabyteCap) {
    const auto [command, index] = GetParam();
    const HostileFile hostile = hugeDeclarations().at(static_cast<std::size_t>(index));
    ASSERT_EQ(hostile.bytes.size(), 200U);
    const std::string file = write("huge.ply", hostile.bytes);
    const ProcessResult result = igstudio(commandLine(command, file, path("out")), kTwoGigabytes);
    EXPECT_TRUE(failedWith(result, 1, {file, "4000000000", "more than the file can hold"}))
        << hostile.name;
}

std::string commandName(Command command) {
    switch (command) {
        case Command::Info:
            return "Info";
        case Command::Render:
            return "Render";
        case Command::Export:
            return "Export";
    }
    return "";
}

const auto kCommands = ::testing::Values(Command::Info, Command::Render, Command::Export);

INSTANTIATE_TEST_SUITE_P(
    AllClasses, HostileFileTest,
    ::testing::Combine(kCommands, ::testing::Range(0, static_cast<int>(hostileFiles().size()))),
    [](const auto& info) {
        return commandName(std::get<0>(info.param)) +
               hostileFiles().at(static_cast<std::size_t>(std::get<1>(info.param))).name;
    });

INSTANTIATE_TEST_SUITE_P(
    AllFormats, HugeDeclarationTest,
    ::testing::Combine(kCommands, ::testing::Range(0, static_cast<int>(hugeDeclarations().size()))),
    [](const auto& info) {
        return commandName(std::get<0>(info.param)) + std::to_string(std::get<1>(info.param));
    });

// A face that names a vertex the file does not have is dropped, not fatal: the rest of the model
// is still usable. The warning says which face and which index.
TEST_F(CliTest, FacesPastTheVerticesAreDroppedWithALocatedWarning) {
    const std::vector<std::pair<std::string, std::string>> files = {
        {header("ascii", "3", "2") + kTriangle + "3 0 1 2\n3 0 1 7\n", "vertex index 7"},
        {header("binary_little_endian", "3", "2") + kBinaryTriangle + "\x03" +
             bytesOf<int>({0, 1, 2}) + "\x03" + bytesOf<int>({0, 1, -1}),
         "vertex index -1"},
    };
    for (const auto& [bytes, index] : files) {
        const std::string file = write("dropped.ply", bytes);
        const ProcessResult result = igstudio({"info", file});
        EXPECT_TRUE(result.exited && result.exitCode == 0) << result.err;
        EXPECT_NE(result.out.find("triangles: 1\n"), std::string::npos) << result.out;
        EXPECT_TRUE(result.err.starts_with("igstudio: warning: " + file + ": dropped 1 face"))
            << result.err;
        EXPECT_NE(result.err.find("face 1 with " + index), std::string::npos) << result.err;
    }
}

// Issue 18: bytes after the last element (here a face the header does not count, then
// binary garbage) are not read; the model loads as declared, with one located warning.
TEST_F(CliTest, BytesAfterTheLastElementAreOneWarning) {
    struct Case {
        std::string model;
        std::string after;
        std::string line;  // where the bytes after start, for ascii
    };
    const std::vector<Case> cases = {
        {header("ascii", "3", "1") + kTriangle + "3 0 1 2\n", "3 2 1 0\n", " (line 14)"},
        {header("binary_little_endian", "3", "1") + kBinaryTriangle + "\x03" +
             bytesOf<int>({0, 1, 2}),
         std::string("\0\xff\n\x03", 4), ""},
    };
    for (const Case& c : cases) {
        const std::string file = write("trailing.ply", c.model + c.after);
        const ProcessResult result = igstudio({"info", file});
        EXPECT_TRUE(result.exited && result.exitCode == 0) << result.err;
        EXPECT_NE(result.out.find("triangles: 1\n"), std::string::npos) << result.out;
        EXPECT_EQ(result.err, "igstudio: warning: " + file + ": byte " +
                                  std::to_string(c.model.size()) + c.line + ": " +
                                  std::to_string(c.after.size()) +
                                  " bytes after the last element the header declares were not "
                                  "read\n");
    }
}

// Files that are not files: each command names the path and says why.
TEST_F(CliTest, MissingFileAndDirectory) {
    const std::string missing = path("missing.ply");
    for (Command command : {Command::Info, Command::Render, Command::Export}) {
        EXPECT_TRUE(failedWith(igstudio(commandLine(command, missing, path("out"))), 1,
                               {missing, "cannot open"}));
        EXPECT_TRUE(failedWith(igstudio(commandLine(command, dir_.string(), path("out"))), 1,
                               {dir_.string(), "directory"}));
    }
}

}  // namespace hostile_files_test
}  // namespace igstudio::cli
