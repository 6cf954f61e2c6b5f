#include <gtest/gtest.h>

#include <chrono>
#include <cstring>
#include <string>
#include <vector>

#include "core/load_error.hpp"
#include "core/ply/ply_reader.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace {

// The message readPlyFromMemory fails with, or "loaded" when it does not fail.
std::string errorOf(const std::string& text) {
    try {
        static_cast<void>(readPlyFromMemory({text.data(), text.size()}, "bad.ply"));
    } catch (const LoadError& error) {
        return error.what();
    }
    return "loaded";
}

const std::string kXyz =
    "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";

// The warnings of a file that loads.
std::vector<std::string> warningsOf(const std::string& text) {
    return readPlyFromMemory({text.data(), text.size()}, "bad.ply").warnings;
}

std::string binaryXyz(std::size_t vertices, std::size_t faces) {
    return "ply\nformat binary_little_endian 1.0\nelement vertex " + std::to_string(vertices) +
           "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
           std::to_string(faces) + "\nproperty list uchar int vertex_indices\nend_header\n";
}

std::string floats(std::initializer_list<float> values) {
    std::string bytes;
    for (float v : values) {
        bytes.append(reinterpret_cast<const char*>(&v), sizeof(v));
    }
    return bytes;
}

TEST(PlyErrors, Header) {
    EXPECT_EQ(errorOf(""), "bad.ply: line 1: not a PLY file: it is empty");
    EXPECT_EQ(errorOf("solid cube\nfacet\n"),
              "bad.ply: line 1: not a PLY file: the first line must be 'ply', not 'solid cube'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 0\n"),
              "bad.ply: line 4: the header ends without 'end_header'");
    EXPECT_EQ(errorOf("ply\nformat ascii 2.0\nend_header\n"),
              "bad.ply: line 2: unsupported PLY version '2.0' (expected 1.0)");
    EXPECT_EQ(errorOf("ply\nformat text 1.0\nend_header\n"),
              "bad.ply: line 2: unknown format 'text'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty int64 x\nend_header\n"),
              "bad.ply: line 4: unknown property type 'int64'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
              "bad.ply: line 3: 'property' before any 'element'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex many\nend_header\n"),
              "bad.ply: line 3: element count 'many' is not a non-negative integer");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
              "bad.ply: line 3: element count '-1' is not a non-negative integer");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                      "elemnt face 1\nend_header\n"),
              "bad.ply: line 5: unknown header keyword 'elemnt'");
    // Before the first element such a line is skipped as free text (Blender 2.4x's), and the
    // error that follows names it.
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelemnt vertex 1\nend_header\n"),
              "bad.ply: line 4: the header declares no 'vertex' element (skipped as no PLY "
              "keyword: line 3 'elemnt vertex 1')");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                      "property float x\nend_header\n"),
              "bad.ply: line 5: a second property 'x' in element 'vertex'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\n"
                      "end_header\n"),
              "bad.ply: line 4: list count type 'float' is not an integer type");
}

TEST(PlyErrors, NulBytesAndHugeHeaderLines) {
    EXPECT_EQ(errorOf(std::string("ply\nformat ascii 1.0\ncomment a\0b\nend_header\n", 40)),
              "bad.ply: line 3: NUL byte in the header");
    EXPECT_EQ(errorOf(std::string("ply\0\n", 5)),
              "bad.ply: line 1: not a PLY file: the first line must be 'ply', not binary data "
              "(its first bytes: 70 6c 79 00 0a)");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\ncomment " + std::string(10000, 'x') + "\n"),
              "bad.ply: line 3: header line longer than 8192 bytes");
    std::string body = kXyz + "0 0 0\n1 1 1\n3 0 1 0\n";
    body[body.size() - 4] = '\0';
    EXPECT_EQ(errorOf(body),
              "bad.ply: line 12: face 0: NUL byte where a value was expected "
              "(property vertex_indices)");
}

TEST(PlyErrors, HeaderThatCannotDescribeAMesh) {
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement point 1\nproperty float x\nend_header\n"),
              "bad.ply: line 5: the header declares no 'vertex' element");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                      "property float y\nend_header\n"),
              "bad.ply: line 3: element vertex has no property 'z'");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 5000000000\nproperty float x\n"
                      "property float y\nproperty float z\nend_header\n"),
              "bad.ply: line 3: element vertex declares 5000000000 vertices, more than 32-bit "
              "indices can address");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property list uchar float vertex_indices\nend_header\n"),
              "bad.ply: line 7: face property 'vertex_indices' has non-integer items (float32)");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property uchar flags\nend_header\n0 0 0\n1\n"),
              "bad.ply: line 7: element face has no list property 'vertex_indices' or "
              "'vertex_index'");
}

TEST(PlyErrors, DeclaredCountsTheFileCannotHoldFailAtOnce) {
    const std::string note = " (line 3 declares 4000000000 vertex, more than the file can hold)";
    const std::string expected[] = {
        "bad.ply: line 9: vertex 1: unexpected end of file: 3999999999 more lines of element "
        "vertex expected" +
            note,
        "bad.ply: byte 124: vertex 0: unexpected end of file in element vertex (12 bytes "
        "needed, 6 left)" +
            note,
        "bad.ply: byte 121: vertex 0: unexpected end of file in element vertex (12 bytes "
        "needed, 6 left)" +
            note,
    };
    int i = 0;
    for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
        const std::string text = std::string("ply\nformat ") + format +
                                 " 1.0\nelement vertex 4000000000\nproperty float x\n"
                                 "property float y\nproperty float z\nend_header\n0 0 0\n";
        const auto start = std::chrono::steady_clock::now();
        EXPECT_EQ(errorOf(text), expected[i++]);
        EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(50));
    }
    EXPECT_EQ(errorOf(kXyz.substr(0, kXyz.find("element face")) +
                      "element face 100\nproperty list uchar int vertex_indices\nend_header\n"
                      "0 0 0\n1 1 1\n"),
              "bad.ply: line 12: face 0: unexpected end of file: 100 more lines of element face "
              "expected (line 7 declares 100 face, more than the file can hold)");
    EXPECT_EQ(errorOf("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
                      "property float y\nproperty float z\nelement empty 5\nend_header\n"),
              "bad.ply: line 7: element empty declares 5 instances but no properties");
}

TEST(PlyErrors, AsciiValuesPerLine) {
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1\n3 0 1 0\n"),
              "bad.ply: line 11: vertex 1: too few values on the line: expected 3, found 2");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1 1\n3 0 1 0\n"),
              "bad.ply: line 11: vertex 1: too many values on the line: expected 3, found 4 "
              "(first extra value '1')");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n4 0 1 0\n"),
              "bad.ply: line 12: face 0: too few values on the line: expected 5, found 4");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n\n1 1 1\n3 0 1 0\n"),
              "bad.ply: line 11: vertex 1: too few values on the line: expected 3, found 0");
}

TEST(PlyErrors, AsciiTokensThatAreNotNumbers) {
    EXPECT_EQ(errorOf(kXyz + "0 abc 0\n1 1 1\n3 0 1 0\n"),
              "bad.ply: line 10: vertex 0: 'abc' is not a number (property y)");
    EXPECT_EQ(errorOf(kXyz + "0 1.5.2 0\n1 1 1\n3 0 1 0\n"),
              "bad.ply: line 10: vertex 0: '1.5.2' is not a number (property y)");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n3 0 1.0 0\n"),
              "bad.ply: line 12: face 0: '1.0' is not an integer (property vertex_indices)");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n300 0 1 0\n"),
              "bad.ply: line 12: face 0: value '300' is out of range for uint8 "
              "(property vertex_indices)");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n3 0 1 99999999999\n"),
              "bad.ply: line 12: face 0: value '99999999999' is out of range for int32 "
              "(property vertex_indices)");
}

TEST(PlyErrors, NonFiniteCoordinatesNeverReachTheMesh) {
    for (const char* token : {"nan", "inf", "-inf", "+inf"}) {
        EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 " + token + " 1\n3 0 1 0\n"),
                  std::string("bad.ply: line 11: vertex 1: property y is not a finite number: '") +
                      token + "'");
    }
    // Issue 23: a number too large for a float is not "not a finite number".
    for (const char* token : {"1e39", "-1e39", "+1e39", "1e400", "3.5e38"}) {
        EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 " + token + " 1\n3 0 1 0\n"),
                  std::string("bad.ply: line 11: vertex 1: property y is out of the float range "
                              "(at most about 3.4e38 either way): '") +
                      token + "'");
    }
    const std::string doubles =
        "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\n"
        "property double z\nend_header\n0 1e300 0\n";
    EXPECT_EQ(errorOf(doubles),
              "bad.ply: line 8: vertex 0: property y is out of the float range (at most about "
              "3.4e38 either way): '1e300'");
    const float nan = std::numeric_limits<float>::quiet_NaN();
    const std::string header = binaryXyz(2, 0);
    EXPECT_EQ(errorOf(header + floats({0, 0, 0, 1, 1, nan})),
              "bad.ply: byte " + std::to_string(header.size() + 20) +
                  ": vertex 1: property z is not a finite number");
}

TEST(PlyErrors, AsciiTruncatedAndTrailingData) {
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n"),
              "bad.ply: line 12: face 0: unexpected end of file: 1 more line of element face "
              "expected (line 7 declares 1 face, more than the file can hold)");
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n"),
              "bad.ply: line 11: vertex 1: unexpected end of file: 1 more line of element "
              "vertex expected (line 3 declares 2 vertex, more than the file can hold)");
    // Issue 18: lines after the last element are not read; they start on line 13.
    const std::string body = kXyz + "0 0 0\n1 1 1\n3 0 1 0\n";
    EXPECT_EQ(warningsOf(body + "\n  \n3 0 1 0\n"),
              std::vector<std::string>{"bad.ply: byte " + std::to_string(body.size()) +
                                       " (line 13): 12 bytes after the last element the header "
                                       "declares were not read"});
    EXPECT_EQ(warningsOf(body + std::string(1, '\0')),
              std::vector<std::string>{"bad.ply: byte " + std::to_string(body.size()) +
                                       " (line 13): 1 byte after the last element the header "
                                       "declares was not read"});
    EXPECT_TRUE(warningsOf(body + "\n\r\n  \n").empty());  // blank lines are no data
    EXPECT_EQ(errorOf(kXyz + "0 0 0\n1 1 1\n-1 0 1 0\n"),
              "bad.ply: line 12: face 0: value '-1' is out of range for uint8 "
              "(property vertex_indices)");
}

// Issue 23: what text tools add to a file is a warning, not a lost model.
TEST(PlyErrors, AByteOrderMarkAndOneNewlineAfterABinaryBodyAreWarnings) {
    const std::string ascii = "\xEF\xBB\xBF" + kXyz + "0 0 0\n1 1 1\n3 0 1 0\n";
    const PlyReadResult bom = readPlyFromMemory({ascii.data(), ascii.size()}, "bom.ply");
    EXPECT_EQ(bom.mesh.vertexCount(), 2U);
    EXPECT_EQ(bom.mesh.triangleCount(), 1U);
    ASSERT_FALSE(bom.warnings.empty());
    EXPECT_EQ(bom.warnings.front(),
              "bom.ply: skipped a UTF-8 byte order mark before 'ply' (bytes 0-2)");
    // Only a whole mark: two of its bytes are not one.
    EXPECT_EQ(errorOf("\xEF\xBB" + kXyz),
              "bad.ply: line 1: not a PLY file: the first line must be 'ply', not '\\xef\\xbbply'");

    const std::string header = binaryXyz(3, 1);
    std::string binary = header + floats({0, 0, 0, 1, 0, 0, 0, 1, 0}) + "\x03";
    for (int index : {0, 1, 2}) {
        binary.append(reinterpret_cast<const char*>(&index), sizeof(index));
    }
    binary += "\n";
    const PlyReadResult newline = readPlyFromMemory({binary.data(), binary.size()}, "nl.ply");
    EXPECT_EQ(newline.mesh.triangleCount(), 1U);
    ASSERT_EQ(newline.warnings.size(), 1U);
    EXPECT_EQ(newline.warnings[0], "nl.ply: ignored one newline after the binary body (byte " +
                                       std::to_string(binary.size() - 1) +
                                       "); a binary PLY file ends with its last element");
}

TEST(PlyErrors, BinaryTruncatedListsAndTrailingData) {
    const std::string header = binaryXyz(2, 1);
    const std::size_t body = header.size();
    const std::string vertices = floats({0, 0, 0, 1, 1, 1});
    EXPECT_EQ(errorOf(header + vertices.substr(0, 20)),
              "bad.ply: byte " + std::to_string(body + 12) +
                  ": vertex 1: unexpected end of file in element vertex (12 bytes needed, 8 "
                  "left) (line 3 declares 2 vertex, more than the file can hold)");
    EXPECT_EQ(errorOf(header + vertices),
              "bad.ply: byte " + std::to_string(body + 24) +
                  ": face 0: unexpected end of file in the count of list vertex_indices (1 "
                  "bytes needed, 0 left) (line 7 declares 1 face, more than the file can hold)");
    std::string face = "\xc8";  // 200 indices
    face += std::string(12, '\0');
    EXPECT_EQ(errorOf(header + vertices + face),
              "bad.ply: byte " + std::to_string(body + 25) +
                  ": face 0: list count 200 runs past the end of the file (property "
                  "vertex_indices: 800 bytes needed, 12 left)");
    std::string triangle = "\x03";
    triangle += std::string(12, '\0');
    EXPECT_EQ(errorOf(header + vertices + triangle), "loaded");
    // Issue 18: bytes after the last element are not read, and said so once.
    const std::string model = header + vertices + triangle;
    const std::string notRead = " after the last element the header declares ";
    EXPECT_EQ(warningsOf(model + "abc"),
              std::vector<std::string>{"bad.ply: byte " + std::to_string(body + 37) + ": 3 bytes" +
                                       notRead + "were not read"});
    EXPECT_EQ(warningsOf(model + "\n\n"),
              std::vector<std::string>{"bad.ply: byte " + std::to_string(body + 37) + ": 2 bytes" +
                                       notRead + "were not read"});
    EXPECT_EQ(warningsOf(model + " "),
              std::vector<std::string>{"bad.ply: byte " + std::to_string(body + 37) + ": 1 byte" +
                                       notRead + "was not read"});
    std::string negative =
        "ply\nformat binary_little_endian 1.0\nelement vertex 1\n"
        "property float x\nproperty float y\nproperty float z\n"
        "element face 1\nproperty list char int vertex_indices\nend_header\n";
    const std::size_t faceAt = negative.size() + 12;
    negative += floats({0, 0, 0}) + "\xff" + std::string(12, '\0');
    EXPECT_EQ(errorOf(negative), "bad.ply: byte " + std::to_string(faceAt) +
                                     ": face 0: negative list count -1 (property vertex_indices)");
}

}  // namespace
}  // namespace igstudio
