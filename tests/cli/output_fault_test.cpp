// Every output format igstudio writes (kOutputFormats, the table the commands pick their
// writer from), through the real binary, over an existing file: under a file size limit, on a
// full filesystem and interrupted by a signal. The old file stays byte for byte and nothing
// else is left in its folder. A format added to the table is tested here the day it is added.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <sstream>
#include <thread>

#include "cli_fixture.hpp"
#include "core/formats/output_formats.hpp"
#include "folder_contents.hpp"
#include "small_filesystem.hpp"

namespace igstudio::cli {
namespace {

namespace fs = std::filesystem;

using test::contents;
using test::entries;

// The files one output makes: one, or two frames of a PNG sequence.
struct Output {
    std::string name;                // what -o is given
    std::vector<std::string> files;  // the files it writes, sorted
};

Output outputFor(const OutputFormat& format) {
    const std::string suffix(format.suffix);
    if (format.writer == OutputWriter::PngSequence) {
        return {"frames-%02d" + suffix, {"frames-00" + suffix, "frames-01" + suffix}};
    }
    return {"out" + suffix, {"out" + suffix}};
}

// A command that writes `format` to `target`, each file over 8 KB (twice what the faults leave).
std::vector<std::string> commandWriting(const OutputFormat& format, const std::string& target) {
    switch (format.command) {
        case OutputCommand::Export:
            return {"export", "--keys", "7", "-o", target};
        case OutputCommand::Render:
            return {"render", "--size", "800x600", "--keys", "7", "-o", target};
        case OutputCommand::Record:
            return {"record",    "--size", "640x480", "--keys", "7 a F4", "--turntable",
                    "--seconds", "2",      "--fps",   "1",      "-o",     target};
        case OutputCommand::Graph:
            return {"graph", "-o", target};
        case OutputCommand::Compare:
            return {"compare", "--shader", IGSTUDIO_DATA_SHADERS "/seed_phong.frag",
                    "--size",  "800x600",  "--keys",
                    "7 F8",    "-o",       target};
    }
    return {};
}

class OutputFaultTest : public CliTest {
  protected:
    static constexpr const char* kOld = "the good file, which must survive\n";

    // Puts the old file(s) of `output` in `folder`.
    static void putOld(const fs::path& folder, const Output& output) {
        for (const std::string& file : output.files) {
            std::ofstream(folder / file, std::ios::binary) << kOld;
        }
    }

    // The old files are as they were and the folder holds nothing else (but `others`).
    static void expectOnlyTheOldFiles(const fs::path& folder, const Output& output,
                                      std::vector<std::string> others = {}) {
        for (const std::string& file : output.files) {
            EXPECT_EQ(contents(folder / file), kOld) << file;
            others.push_back(file);
        }
        std::sort(others.begin(), others.end());
        EXPECT_EQ(entries(folder), others);
    }
};

TEST_F(OutputFaultTest, TheTableNamesEveryCommandThatWrites) {
    for (const OutputCommand command :
         {OutputCommand::Export, OutputCommand::Render, OutputCommand::Record, OutputCommand::Graph,
          OutputCommand::Compare}) {
        EXPECT_TRUE(std::any_of(kOutputFormats.begin(), kOutputFormats.end(),
                                [&](const OutputFormat& f) { return f.command == command; }));
    }
}

TEST_F(OutputFaultTest, EachFormatIsWrittenWithoutTheFault) {
    for (const OutputFormat& format : kOutputFormats) {
        const Output output = outputFor(format);
        SCOPED_TRACE(output.name);
        putOld(dir_, output);
        const ProcessResult result = igstudio(commandWriting(format, path(output.name)));
        ASSERT_TRUE(result.exited && result.exitCode == 0) << result.err;
        for (const std::string& file : output.files) {
            EXPECT_GT(fs::file_size(dir_ / file), 8192U) << file;
        }
        EXPECT_EQ(entries(dir_), output.files);
        for (const std::string& file : output.files) {
            fs::remove(dir_ / file);
        }
    }
}

TEST_F(OutputFaultTest, EachFormatUnderASizeLimitKeepsTheOldFileAndLeavesNothing) {
    for (const OutputFormat& format : kOutputFormats) {
        const Output output = outputFor(format);
        SCOPED_TRACE(output.name);
        putOld(dir_, output);
        ProcessOptions options;
        options.fileSizeLimitBytes = 4096;
        const ProcessResult result =
            runProcess(IGSTUDIO_BINARY, commandWriting(format, path(output.name)), options);
        EXPECT_TRUE(failedWith(result, 1, {"cannot write"})) << result.err;
        expectOnlyTheOldFiles(dir_, output);
        for (const std::string& file : output.files) {
            fs::remove(dir_ / file);
        }
    }
}

TEST_F(OutputFaultTest, EachFormatOnAFullFilesystemKeepsTheOldFileAndLeavesNothing) {
    const fs::path folder = dir_ / "small";
    const test::SmallFilesystem small(folder, 1024 * 1024);
    if (!small.mounted()) {
        GTEST_SKIP() << "no small filesystem to fill: " << small.whyNot();
    }
    // Room for the two old files of a PNG sequence and one more page: a file over 8 KB does not
    // fit beside any old file.
    small.fillLeaving("filler", 3 * 4096);
    for (const OutputFormat& format : kOutputFormats) {
        const Output output = outputFor(format);
        SCOPED_TRACE(output.name);
        putOld(folder, output);
        const ProcessResult result =
            igstudio(commandWriting(format, (folder / output.name).string()));
        EXPECT_TRUE(failedWith(result, 1, {"cannot write"})) << result.err;
        expectOnlyTheOldFiles(folder, output, {"filler"});
        for (const std::string& file : output.files) {
            fs::remove(folder / file);
        }
    }
}

// Ctrl-C while `record` writes: once its unfinished file is there, SIGINT (and SIGTERM) ends
// it by that signal, with the old file as it was and nothing else left, in every format.
TEST_F(OutputFaultTest, ASignalDuringARecordingLeavesOnlyTheOldFile) {
    for (const int signal : {SIGINT, SIGTERM}) {
        for (const OutputFormat& format : kOutputFormats) {
            if (format.command != OutputCommand::Record) {
                continue;
            }
            const Output output = outputFor(format);
            SCOPED_TRACE(output.name + " " + std::to_string(signal));
            putOld(dir_, output);
            ProcessOptions options;
            bool sawTheUnfinishedFile = false;
            options.whileRunning = [&](pid_t child) {
                // The recording has begun when a file beyond the old ones is in the folder.
                const auto giveUp = std::chrono::steady_clock::now() + std::chrono::minutes(2);
                while (!sawTheUnfinishedFile && std::chrono::steady_clock::now() < giveUp) {
                    sawTheUnfinishedFile = entries(dir_).size() > output.files.size();
                    std::this_thread::sleep_for(std::chrono::milliseconds(20));
                }
                kill(child, signal);
            };
            const std::vector<std::string> args = {
                "record", "--size", "160x120", "--seconds", "3600", "-o", path(output.name)};
            const ProcessResult result = runProcess(IGSTUDIO_BINARY, args, options);
            EXPECT_TRUE(sawTheUnfinishedFile);
            EXPECT_FALSE(result.exited) << result.err;
            EXPECT_EQ(result.signal, signal) << result.err;
            expectOnlyTheOldFiles(dir_, output);
            for (const std::string& file : output.files) {
                fs::remove(dir_ / file);
            }
        }
    }
}

}  // namespace
}  // namespace igstudio::cli
