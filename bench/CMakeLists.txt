# Benchmarks: Google Benchmark programs and the tools used to time whole processes.
# scripts/run-benchmarks.sh runs them all (`make bench`).
find_package(benchmark REQUIRED)

add_library(igstudio_bench_meshes STATIC bench_meshes.cpp)
target_link_libraries(igstudio_bench_meshes PUBLIC igstudio_core)

add_executable(ply_bench ply_bench.cpp)
target_link_libraries(ply_bench PRIVATE igstudio_bench_meshes benchmark::benchmark)

add_executable(geometry_bench geometry_bench.cpp)
target_link_libraries(geometry_bench PRIVATE igstudio_bench_meshes benchmark::benchmark)

# `igstudio info` without Qt, so core-only builds can time loading as a whole process.
add_executable(ply_info ply_info_main.cpp)
target_link_libraries(ply_info PRIVATE igstudio_info)

# Peak memory of the viewer's load path, in a process of its own.
add_executable(ply_peak_memory ply_peak_memory.cpp)
target_link_libraries(ply_peak_memory PRIVATE igstudio_bench_meshes igstudio_app_model_loading)

if(NOT IGSTUDIO_CORE_ONLY)
  add_executable(render_bench render_bench.cpp)
  target_link_libraries(render_bench PRIVATE igstudio_bench_meshes igstudio_render
                                             benchmark::benchmark)
endif()

if(NOT IGSTUDIO_CORE_ONLY)
  # A fresh process's first frames, with and without igstudio's allocator policy.
  add_executable(first_frames first_frames.cpp)
  target_link_libraries(first_frames PRIVATE igstudio_app)
endif()
if(NOT IGSTUDIO_CORE_ONLY)
  # The window's first frame and the next ones (run under xvfb-run).
  add_executable(window_startup window_startup.cpp)
  target_link_libraries(window_startup PRIVATE igstudio_app)
endif()

# Each model format's load speed against its library used the ordinary way (docs/performance.md).
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
add_executable(model_formats_bench model_formats_bench.cpp)
target_link_libraries(model_formats_bench PRIVATE igstudio_bench_meshes benchmark::benchmark
                                                  tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
if(NOT IGSTUDIO_CORE_ONLY)
  # Where the time to a model's first picture goes, phase by phase.
  add_executable(first_picture first_picture.cpp)
  target_link_libraries(first_picture PRIVATE igstudio_app)
endif()

# The stand-in of a 4M-triangle mesh (issue 17's goal: ready within 2 s).
add_executable(stand_in_bench stand_in_bench.cpp)
target_link_libraries(stand_in_bench PRIVATE igstudio_bench_meshes benchmark::benchmark)

if(NOT IGSTUDIO_CORE_ONLY)
  # Level of detail: the moving frame, the points layer, vertex cache order (issue 17).
  find_package(meshoptimizer REQUIRED)
  add_executable(level_of_detail_bench level_of_detail_bench.cpp)
  target_link_libraries(level_of_detail_bench PRIVATE igstudio_bench_meshes igstudio_render
                                                      meshoptimizer::meshoptimizer
                                                      benchmark::benchmark)
endif()
