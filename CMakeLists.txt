cmake_minimum_required(VERSION 3.25)
project(igstudio VERSION 0.1.0 LANGUAGES CXX)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The layers are linked into the igstudio-app module as well as into executables.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(IGSTUDIO_CORE_ONLY "Build only the core and scene layers and their tests (no Qt, no GL)" OFF)
option(IGSTUDIO_BUILD_BENCH "Build the benchmarks in bench/" OFF)
option(IGSTUDIO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(IGSTUDIO_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; implies the sanitizers)" OFF)

add_compile_options(-Wall -Wextra -Wpedantic)
# The sanitizer and fuzz trees keep line tables only (-g1 after the build type's -g): the reports'
# stacks still name each function, file and line, and the trees build faster.
if(IGSTUDIO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
if(IGSTUDIO_FUZZ)
  # Coverage instrumentation everywhere; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -g1)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(glm REQUIRED)
find_package(GTest REQUIRED)
include(CTest)
include(GoogleTest)
# `ctest -j` starts the tests of higher COST first. A fresh build has no timings of its own, so
# each test folder says how heavy its tests are: the window's few long processes first, then
# the command line's (each test starts igstudio), the renders, and the quick core and scene
# tests last, to fill the gaps; no long test is left to start at the end alone.
set(IGSTUDIO_TEST_COST_WINDOW 1000)
set(IGSTUDIO_TEST_COST_COMMAND_LINE 100)
set(IGSTUDIO_TEST_COST_RENDER 10)
set(IGSTUDIO_TEST_COST_QUICK 1)
# The real models and textures the tests read, inside the source tree (data/models/README.md).
set(IGSTUDIO_DATA_MODELS_DIR ${PROJECT_SOURCE_DIR}/data/models)

# Unity batches: the files of one library or test program are compiled a batch at a time, as
# one translation unit, so that the headers they share (the standard library, glm, Qt,
# GoogleTest) are parsed once a batch: the 8 files of one cli_tests batch take 61 CPU s alone
# and 24 s together. So the names at a file's scope must differ between the files of one
# target: a test file keeps its own in a namespace named after it, and a library's constants
# shared by two files are one declaration in a header. A build with -DIGSTUDIO_UNITY_BATCH=0
# (each target in one batch) shows any clash; =1 builds each file alone. Core is not batched:
# its files are few headers and much code of their own (the readers), which a batch does not
# save, and it is what the fuzz targets are built from.
set(IGSTUDIO_UNITY_BATCH 8 CACHE STRING
    "Files compiled together (0: all of a target's at once; 1: each alone)")
add_subdirectory(src/core)
if(NOT IGSTUDIO_UNITY_BATCH EQUAL 1)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE ${IGSTUDIO_UNITY_BATCH})
endif()
add_subdirectory(src/scene)
if(NOT IGSTUDIO_CORE_ONLY)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  find_package(Qt6 REQUIRED COMPONENTS Core Gui Widgets OpenGL OpenGLWidgets Test)
  add_subdirectory(src/render)
endif()
# In core-only builds only the app's plain C++ parts: the launcher's `igstudio info` and model
# loading, which the core tests and the benchmarks use.
add_subdirectory(src/app)
add_subdirectory(tests/core)
add_subdirectory(tests/scene)
add_subdirectory(tests/fuzz)
add_subdirectory(tests/repository)
if(IGSTUDIO_SANITIZE)
  add_subdirectory(tests/sanitizers)
endif()
if(NOT IGSTUDIO_CORE_ONLY)
  add_subdirectory(tests/render)
  add_subdirectory(tests/gui)
  add_subdirectory(tests/cli)
endif()
set(CMAKE_UNITY_BUILD OFF)
if(NOT IGSTUDIO_CORE_ONLY)
  add_subdirectory(desktop)
  include(Packaging)
endif()
if(IGSTUDIO_FUZZ)
  add_subdirectory(fuzz)
endif()
if(IGSTUDIO_BUILD_BENCH)
  add_subdirectory(bench)
endif()
