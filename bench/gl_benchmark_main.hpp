#pragma once

#include <benchmark/benchmark.h>

#include <string>

namespace igstudio {

// main() of a Google Benchmark program that draws: the renderer that made the figures (the GL
// version and Mesa's, `glDescription`) goes into the report's context.
inline int runGlBenchmarks(int argc, char** argv, const std::string& glDescription) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::AddCustomContext("gl", glDescription);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}

}  // namespace igstudio
