#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

#include "core/load_error.hpp"
#include "core/mesh.hpp"

namespace igstudio::fuzz {

inline void check(bool condition) {
    if (!condition) {
        std::abort();
    }
}

inline bool allFinite(const Mesh& mesh) {
    auto finite = [](const auto& values) {
        for (const auto& v : values) {
            for (int c = 0; c < v.length(); ++c) {
                if (!std::isfinite(v[c])) {
                    return false;
                }
            }
        }
        return true;
    };
    return finite(mesh.positions) && finite(mesh.normals) && finite(mesh.colors) &&
           finite(mesh.texcoords);
}

// Runs `read`; a mesh it returns must be valid and finite, a LoadError must name `source`.
// Anything else aborts. Returns whether it loaded.
template <class Read, class Result>
bool loadsOrFailsCleanly(Read read, const std::string& source, Result& result) {
    try {
        result = read();
    } catch (const LoadError& error) {
        check(std::string(error.what()).rfind(source + ": ", 0) == 0);
        return false;
    }
    check(describeInvalidMesh(result.mesh).empty());
    check(allFinite(result.mesh));
    return true;
}

}  // namespace igstudio::fuzz
