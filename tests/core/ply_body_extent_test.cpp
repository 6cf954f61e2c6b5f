// PlyBodyExtent finds a body's end however its bytes arrive: byte by byte here, so every
// split point (inside a list count, between an element's instances, inside an ascii line)
// is met once.
#include "core/ply/ply_body_extent.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <span>
#include <string>

#include "core/ply/ply_header.hpp"
#include "ply_test_file.hpp"

namespace igstudio {
namespace {

using test::TestPly;

// A quad, a triangle and a note element with a list and a scalar after the faces.
std::string mixedFile(PlyFormat format) {
    TestPly ply(format);
    ply.line("element vertex 4")
        .line("property float x")
        .line("property float y")
        .line("property float z")
        .line("element face 2")
        .line("property list uchar int vertex_indices")
        .line("element note 2")
        .line("property list ushort short codes")
        .line("property double weight")
        .endHeader();
    for (int v = 0; v < 4; ++v) {
        ply.value(PlyScalarType::Float32, v)
            .value(PlyScalarType::Float32, v * 0.5)
            .value(PlyScalarType::Float32, -v)
            .endLine();
    }
    ply.value(PlyScalarType::UInt8, 4);
    for (int i : {0, 1, 2, 3}) {
        ply.value(PlyScalarType::Int32, i);
    }
    ply.endLine().value(PlyScalarType::UInt8, 3);
    for (int i : {0, 2, 3}) {
        ply.value(PlyScalarType::Int32, i);
    }
    ply.endLine();
    ply.value(PlyScalarType::UInt16, 0).value(PlyScalarType::Float64, 1.5).endLine();
    ply.value(PlyScalarType::UInt16, 2)
        .value(PlyScalarType::Int16, -7)
        .value(PlyScalarType::Int16, 9)
        .value(PlyScalarType::Float64, 2.25)
        .endLine();
    return ply.str();
}

class BodyExtentByteByByte : public ::testing::TestWithParam<PlyFormat> {};

TEST_P(BodyExtentByteByByte, FindsTheExactEndAndNothingBefore) {
    const std::string file = mixedFile(GetParam());
    const PlyHeader header = parsePlyHeader(file, "mixed.ply");
    const std::string withTrailing = file + "trailing bytes that are not the body's";
    const std::span<const char> body =
        std::span<const char>(withTrailing).subspan(header.dataOffset);
    const std::size_t bodyLength = file.size() - header.dataOffset;
    PlyBodyExtent extent(header);
    for (std::size_t received = 0; received < bodyLength; ++received) {
        ASSERT_EQ(extent.scan(body.first(received)), std::nullopt) << received << " bytes";
    }
    EXPECT_EQ(extent.scan(body.first(bodyLength)), bodyLength);
    EXPECT_EQ(extent.scan(body), bodyLength);  // bytes after the end change nothing
}

INSTANTIATE_TEST_SUITE_P(Formats, BodyExtentByteByByte,
                         ::testing::Values(PlyFormat::Ascii, PlyFormat::BinaryLittleEndian,
                                           PlyFormat::BinaryBigEndian));

TEST(BodyExtent, AllowsEveryInstanceAtItsLargestPlusAMargin) {
    const std::string file = mixedFile(PlyFormat::BinaryLittleEndian);
    const PlyHeader header = parsePlyHeader(file, "mixed.ply");
    const PlyBodyExtent extent(header);
    // 4 vertices of 12 bytes, 2 faces of 1 + 255 * 4, 2 notes of 2 + 255 * 2 + 8, 16 MB.
    EXPECT_EQ(extent.allowedBytes(), 4U * 12U + 2U * 1021U + 2U * 520U + (16U << 20));
    EXPECT_EQ(extent.smallestBytes(), 4U * 12U + 2U * 1U + 2U * 10U);
}

TEST(BodyExtent, ANegativeListCountEndsTheScanWhereTheReaderWillFail) {
    TestPly ply(PlyFormat::BinaryLittleEndian);
    ply.line("element face 2").line("property list char int vertex_indices").endHeader();
    ply.value(PlyScalarType::Int8, -1);
    const PlyHeader header = parsePlyHeader(ply.str(), "negative.ply");
    PlyBodyExtent extent(header);
    EXPECT_EQ(extent.scan(std::span<const char>(ply.str()).subspan(header.dataOffset)), 0U);
}

}  // namespace
}  // namespace igstudio
