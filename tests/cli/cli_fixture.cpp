#include "cli_fixture.hpp"

#include <fstream>

namespace igstudio::cli {

std::string CliTest::write(const std::string& name, const std::string& bytes) const {
    const std::string file = path(name);
    std::ofstream(file, std::ios::binary) << bytes;
    return file;
}

::testing::AssertionResult failedWith(const ProcessResult& result, int code,
                                      const std::vector<std::string>& needles) {
    if (!result.exited) {
        return ::testing::AssertionFailure()
               << "killed by signal " << result.signal << (result.coreDumped ? " (core)" : "")
               << "; stderr: " << result.err;
    }
    if (result.exitCode != code) {
        return ::testing::AssertionFailure()
               << "exit " << result.exitCode << ", expected " << code << "; stderr: " << result.err;
    }
    const std::string firstLine = result.err.substr(0, result.err.find('\n'));
    if (!firstLine.starts_with("igstudio: ")) {
        return ::testing::AssertionFailure()
               << "stderr does not start with 'igstudio: ': " << result.err;
    }
    for (const std::string& needle : needles) {
        if (firstLine.find(needle) == std::string::npos) {
            return ::testing::AssertionFailure()
                   << "message lacks '" << needle << "': " << firstLine;
        }
    }
    return ::testing::AssertionSuccess();
}

}  // namespace igstudio::cli
