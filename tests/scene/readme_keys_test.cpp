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
        std::string quoted(1, '`');
        quoted.append(binding.key).push_back('`');
        EXPECT_NE(readme.find(quoted), std::string::npos)
            << "README.md does not list the key " << binding.key;
    }
}

}  // namespace
}  // namespace igstudio
