#include "app/io/shader_files.hpp"

#include <fstream>
#include <sstream>

#include "core/load_error.hpp"

namespace igstudio {

namespace {

// Far more than any shader a person writes; a bigger file is some other file named by mistake.
constexpr std::size_t kLargestShader = 1U << 20U;

std::string readShaderText(const std::string& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        throw LoadError("igstudio: cannot open shader " + file);
    }
    std::string text;
    char block[65536];
    while (in.read(block, sizeof(block)) || in.gcount() > 0) {
        text.append(block, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kLargestShader) {
            throw LoadError("igstudio: shader " + file + " is larger than 1 MiB: not a shader");
        }
    }
    if (in.bad()) {
        throw LoadError("igstudio: cannot read shader " + file);
    }
    // The driver would stop at a NUL byte and report nonsense further on.
    const std::size_t nul = text.find('\0');
    if (nul != std::string::npos) {
        throw LoadError("igstudio: shader " + file + " is not text: a NUL byte at byte " +
                        std::to_string(nul));
    }
    return text;
}

}  // namespace

UserShaderSource readUserShader(const std::string& fragmentFile,
                                const std::optional<std::string>& vertexFile) {
    UserShaderSource source;
    source.fragmentFile = fragmentFile;
    source.fragment = readShaderText(fragmentFile);
    if (vertexFile) {
        source.vertexFile = vertexFile;
        source.vertex = readShaderText(*vertexFile);
    }
    return source;
}

}  // namespace igstudio
