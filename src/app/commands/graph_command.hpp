#pragma once

#include <string>
#include <vector>

namespace igstudio {

// `igstudio graph -o OUT.dot|OUT.svg|OUT.pdf`: writes the hierarchical model's graph, made from
// the live model. `args` are the words after "graph". Returns the process exit status: 0 done,
// 1 failure (message on stderr), 2 usage error.
[[nodiscard]] int runGraphCommand(const std::vector<std::string>& args);

}  // namespace igstudio
