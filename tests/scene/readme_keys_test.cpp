#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "scene/key_table.hpp"

namespace igstudio {
namespace {

// The README's key table is written by hand for people; this keeps it true to the real one.
TEST(ReadmeKeys, EveryKeyOfTheTableIsInTheReadme) {
    std::ifstream file(IGSTUDIO_SOURCE_DIR "/README.md");
    ASSERT_TRUE(file.good());
    std::stringstream text;
    text << file.rdbuf();
    const std::string readme = text.str();
    for (const KeyBinding& binding : keyTable()) {
        EXPECT_NE(readme.find("`" + std::string(binding.key) + "`"), std::string::npos)
            << "README.md does not list the key " << binding.key;
    }
}

}  // namespace
}  // namespace igstudio
