#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "process_runner.hpp"

namespace igstudio::cli {

// A scratch folder for hostile files and a way to run the real binary on them.
class CliTest : public ::testing::Test {
  protected:
    void SetUp() override {
        char name[] = "/tmp/igstudio-cli-XXXXXX";
        ASSERT_NE(mkdtemp(name), nullptr);
        dir_ = name;
    }
    void TearDown() override { std::filesystem::remove_all(dir_); }

    // Writes `bytes` to a file in the scratch folder and returns its path.
    [[nodiscard]] std::string write(const std::string& name, const std::string& bytes) const;
    [[nodiscard]] std::string path(const std::string& name) const { return (dir_ / name).string(); }

    [[nodiscard]] static ProcessResult igstudio(const std::vector<std::string>& args,
                                                std::optional<long long> limit = {}) {
        return runProcess(IGSTUDIO_BINARY, args, limit);
    }

    std::filesystem::path dir_;
};

// The process ended by itself (no signal, no core) with `code`, and its first stderr line starts
// with "igstudio:" and contains every one of `needles`.
::testing::AssertionResult failedWith(const ProcessResult& result, int code,
                                      const std::vector<std::string>& needles);

}  // namespace igstudio::cli
