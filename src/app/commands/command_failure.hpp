#pragma once

#include <exception>
#include <iostream>
#include <string>

namespace igstudio {

// Runs a command's work and returns its exit status: what it returns, or 1 when it throws,
// after the one line on stderr every failure gets: "igstudio: " and what went wrong (the
// file and where, for a LoadError).
template <typename Work>
int exitStatusOf(Work&& work) {
    try {
        return work();
    } catch (const std::exception& error) {
        const std::string text = error.what();
        std::cerr << (text.starts_with("igstudio:") ? "" : "igstudio: ") << text << "\n";
        return 1;
    }
}

}  // namespace igstudio
