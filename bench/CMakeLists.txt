# Benchmarks: Google Benchmark programs and the tools used to time whole processes.
find_package(benchmark REQUIRED)

add_executable(ply_bench ply_bench.cpp)
target_link_libraries(ply_bench PRIVATE igstudio_core benchmark::benchmark)

# `igstudio info` without Qt, so core-only builds can time loading as a whole process.
add_executable(ply_info ply_info_main.cpp ${PROJECT_SOURCE_DIR}/src/app/info_command.cpp)
target_link_libraries(ply_info PRIVATE igstudio_core)
