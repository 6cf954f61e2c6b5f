file(GLOB IGSTUDIO_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(core_tests ${IGSTUDIO_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE igstudio_core GTest::gtest_main)
# Tests read the real models of data/models through this path.
target_compile_definitions(core_tests PRIVATE
  IGSTUDIO_DATA_MODELS="${IGSTUDIO_DATA_MODELS_DIR}"
  IGSTUDIO_CORPUS="${PROJECT_SOURCE_DIR}/tests/corpus")
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60)
# `igstudio info` is plain C++ on core: tested here so that core-only builds cover it too.
target_link_libraries(core_tests PRIVATE igstudio_info)
# Tests of big files use the benchmarks' generated meshes (plain C++ on core).
target_sources(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/bench_meshes.cpp)
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench ${PROJECT_SOURCE_DIR}/tests)
