// Bad command lines and bad auxiliary files (textures, profiles): exit 2 for what cannot be
// understood, 1 for what cannot be used, a message naming the culprit, never a signal.
#include <cstdint>
#include <filesystem>
#include <string>

#include "cli_fixture.hpp"

namespace igstudio::cli {
namespace {

using Args = std::vector<std::string>;

Args render(const std::string& output, const Args& state) {
    Args args = {"render", "-o", output};
    args.insert(args.end(), state.begin(), state.end());
    return args;
}

TEST_F(CliTest, BadKeysNameTheToken) {
    for (const std::string command : {"render", "export"}) {
        const std::string out = path(command == "render" ? "out.png" : "out.ply");
        for (const std::string token :
             {"bogus", "drag:1", "drag:a,b", "wheel:nan", "wheel:", "pick:a,3", "inspect:3",
              "inspect:a,3", "wait:-2", "wait:inf", "F99"}) {
            const ProcessResult result = igstudio({command, "--keys", "p " + token, "-o", out});
            EXPECT_TRUE(failedWith(result, 2, {"'" + token + "'"})) << command << " " << token;
        }
        EXPECT_FALSE(std::filesystem::exists(out));
    }
}

TEST_F(CliTest, BadSizesAreUsageErrors) {
    for (const std::string size :
         {"0x0", "100000x100000", "-5x10", "10x", "x10", "800", "1e3x2", "99999999999x1"}) {
        EXPECT_TRUE(
            failedWith(igstudio(render(path("out.png"), {"--size", size})), 2, {"--size", size}))
            << size;
    }
}

TEST_F(CliTest, BadOptionsAreUsageErrors) {
    EXPECT_TRUE(
        failedWith(igstudio(render(path("out.png"), {"--frobnicate"})), 2, {"'--frobnicate'"}));
    EXPECT_TRUE(failedWith(igstudio({"render", "--keys"}), 2, {"--keys"}));
    EXPECT_TRUE(failedWith(igstudio({"render"}), 2, {"-o"}));
    EXPECT_TRUE(failedWith(igstudio(render(path("out.png"), {"--sides", "2"})), 2, {"--sides"}));
    EXPECT_TRUE(failedWith(igstudio(render(path("out.png"), {"--axis", "w"})), 2, {"'w'"}));
    EXPECT_TRUE(failedWith(igstudio(render(path("out.png"), {"--frames", "0"})), 2, {"--frames"}));
    EXPECT_TRUE(failedWith(igstudio({"info"}), 2, {"info"}));
    EXPECT_TRUE(failedWith(igstudio({"info", "a.ply", "b.ply"}), 2, {"info"}));
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
}

TEST_F(CliTest, UnusableTexturesNameTheFile) {
    const std::string notAnImage = write("texture.png", "ply\nformat ascii 1.0\n");
    for (const std::string& texture : {path("missing.png"), dir_.string(), notAnImage}) {
        EXPECT_TRUE(
            failedWith(igstudio(render(path("out.png"), {"--texture", texture, "--keys", "4 F5"})),
                       1, {texture}))
            << texture;
    }
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
}

std::string bigEndian(std::uint32_t value) {
    std::string bytes(4, '\0');
    for (int i = 0; i < 4; ++i) {
        bytes[static_cast<std::size_t>(i)] = static_cast<char>((value >> (24 - 8 * i)) & 0xFFU);
    }
    return bytes;
}

std::uint32_t crc32(const std::string& bytes) {
    std::uint32_t crc = 0xFFFFFFFFU;
    for (const char c : bytes) {
        crc ^= static_cast<unsigned char>(c);
        for (int k = 0; k < 8; ++k) {
            crc = (crc >> 1U) ^ ((crc & 1U) != 0 ? 0xEDB88320U : 0U);
        }
    }
    return ~crc;
}

// A PNG that only says how large it is (an empty IDAT, where the pixels would start): a reader
// learns its size without decoding anything.
std::string pngHeaderOnly(std::uint32_t width, std::uint32_t height) {
    std::string ihdr = "IHDR";
    ihdr.append(bigEndian(width)).append(bigEndian(height)).append("\x08\x06\0\0\0", 5);
    std::string png = "\x89PNG\r\n\x1a\n";
    png.append(bigEndian(13)).append(ihdr).append(bigEndian(crc32(ihdr)));
    for (const std::string chunk : {"IDAT", "IEND"}) {
        png.append(bigEndian(0)).append(chunk).append(bigEndian(crc32(chunk)));
    }
    return png;
}

// Issue 23, item 17: "Unable to read image data" hid Qt's 256 MB allocation limit.
TEST_F(CliTest, ATextureLargerThanTheGpuTakesIsRefusedNamingTheLimit) {
    const std::string huge = write("huge.png", pngHeaderOnly(20000, 20000));
    const ProcessResult result =
        igstudio(render(path("out.png"), {"--texture", huge, "--keys", "4 F5"}));
    EXPECT_TRUE(failedWith(
        result, 1,
        {huge, "20000 x 20000 pixels", "decoding it needs 1526 MB", "maximum texture size of"}))
        << result.err;
    EXPECT_FALSE(std::filesystem::exists(path("out.png")));
}

TEST_F(CliTest, UnwritableOutputIsBadInput) {
    EXPECT_TRUE(failedWith(igstudio(render(path("no/such/folder/out.png"), {})), 1,
                           {"no/such/folder/out.png"}));
    EXPECT_TRUE(failedWith(igstudio({"export", "-o", path("no/such/folder/out.ply")}), 1,
                           {"no/such/folder/out.ply"}));
}

std::string profile(const std::string& points, int count) {
    return "ply\nformat ascii 1.0\nelement vertex " + std::to_string(count) +
           "\nproperty float x\nproperty float y\nproperty float z\nend_header\n" + points;
}

TEST_F(CliTest, BadProfilesNameTheFile) {
    const std::vector<std::pair<std::string, std::string>> profiles = {
        {"empty.ply", ""},
        {"none.ply", profile("", 0)},
        {"one.ply", profile("1 0 0\n", 1)},
        {"on_axis.ply", profile("0 0 0\n0 1 0\n0 2 0\n", 3)},
        {"same_point.ply", profile("1 1 0\n1 1 0\n", 2)},
        {"nan.ply", profile("1 0 0\nnan 1 0\n", 2)},
        {"huge.ply", profile("1 0 0\n", 2000000000)},
        {"mesh_as_text.ply", "0 0 0\n1 1 1\n"},
    };
    for (const auto& [name, bytes] : profiles) {
        const std::string file = write(name, bytes);
        for (const std::string command : {"render", "export"}) {
            const std::string out = path(command == "render" ? "out.png" : "out.ply");
            EXPECT_TRUE(failedWith(igstudio({command, "--profile", file, "-o", out}), 1, {file}))
                << command << " " << name;
            EXPECT_FALSE(std::filesystem::exists(out));
        }
    }
    EXPECT_TRUE(failedWith(igstudio(render(path("out.png"), {"--profile", dir_.string()})), 1,
                           {dir_.string(), "directory"}));
    EXPECT_TRUE(failedWith(igstudio(render(path("out.png"), {"--profile", path("missing.ply")})), 1,
                           {path("missing.ply"), "cannot open"}));
}

// Extreme but well-formed events are not errors: the frame is drawn and the state stays sane.
TEST_F(CliTest, ExtremeEventsStillRender) {
    for (const std::string keys :
         {"wheel:1e308", "wheel:-1e308", "drag:1e308,-1e308", "7 A wait:1e308 wait:1e308",
          "pick:1000000000,1000000000", "C wheel:400 V wheel:-400 pick:5,5",
          "inspect:-1e308,1e308 inspect:32,24 5 F8 wheel:1e308 inspect:32,24",
          "5 F4 V wheel:-1e308 inspect:32,24"}) {
        const std::string out = path("out.png");
        const ProcessResult result = igstudio(render(out, {"--size", "64x48", "--keys", keys}));
        EXPECT_TRUE(result.exited && result.exitCode == 0) << keys << ": " << result.err;
        EXPECT_TRUE(std::filesystem::exists(out)) << keys;
        std::filesystem::remove(out);
    }
}

// Issue 23, items 10, 11 and 13.
TEST_F(CliTest, EmptyOutputsUnknownSuffixesAndMisspeltOptionsAreUsageErrors) {
    for (const std::string command : {"render", "export"}) {
        EXPECT_TRUE(failedWith(igstudio({command, "-o", ""}), 2, {"-o needs a file name"}))
            << command;
        EXPECT_TRUE(failedWith(igstudio({command, "--output", ""}), 2, {"--output needs"}));
    }
    for (const std::string name : {"out.png", "out", "out.ply.txt"}) {
        EXPECT_TRUE(failedWith(igstudio({"export", "-o", path(name)}), 2,
                               {path(name), "(known: .ply, .obj, .stl)"}))
            << name;
        EXPECT_FALSE(std::filesystem::exists(path(name))) << name;
    }
    // render names the file and the image formats it writes, with or without a suffix.
    for (const std::string name : {"out", "out.xyz"}) {
        EXPECT_TRUE(failedWith(igstudio({"render", "--size", "8x8", "-o", path(name)}), 1,
                               {path(name), "it writes ", ".png", ".jpg", ".bmp"}))
            << name;
        EXPECT_FALSE(std::filesystem::exists(path(name))) << name;
    }
    EXPECT_TRUE(failedWith(igstudio({"render", "--size", "8x8", "-o", path("out")}), 1,
                           {"the name has no suffix"}));
    const ProcessResult upper = igstudio({"export", "-o", path("OUT.PLY")});
    EXPECT_TRUE(upper.exited && upper.exitCode == 0) << upper.err;
    for (const std::string option : {"--versio", "-v", "--frobnicate"}) {
        const ProcessResult result = igstudio({option});
        EXPECT_TRUE(failedWith(result, 2, {"unknown option '" + option + "'"})) << option;
        EXPECT_NE(result.err.find("usage:"), std::string::npos);
    }
}

// Issue 23, item 12: any position is a pick; one outside the image picks nothing.
TEST_F(CliTest, PicksOutsideTheImagePickNothing) {
    const ProcessResult result =
        igstudio({"export", "--size", "64x48", "-o", path("out.ply"), "--keys",
                  "pick:-1,-1 pick:32,24 pick:1000000000,1000000000 pick:-5,20 pick:64,10"});
    EXPECT_TRUE(result.exited && result.exitCode == 0) << result.err;
    EXPECT_TRUE(result.out.starts_with("pick: none\npick: object 0 triangle ")) << result.out;
    EXPECT_TRUE(result.out.ends_with("\npick: none\npick: none\npick: none\n")) << result.out;
}

TEST_F(CliTest, SmallestAndLargestSizesRender) {
    for (const std::string size : {"1x1", "1x4000", "4000x1"}) {
        const std::string out = path("out.png");
        const ProcessResult result = igstudio(render(out, {"--size", size, "--keys", "2 l p"}));
        EXPECT_TRUE(result.exited && result.exitCode == 0) << size << ": " << result.err;
        EXPECT_TRUE(std::filesystem::exists(out)) << size;
        std::filesystem::remove(out);
    }
}

}  // namespace
}  // namespace igstudio::cli
