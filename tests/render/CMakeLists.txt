file(GLOB IGSTUDIO_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(render_tests ${IGSTUDIO_RENDER_TEST_SOURCES})
target_link_libraries(render_tests PRIVATE igstudio_render GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(render_tests PRIVATE
  IGSTUDIO_DATA_MODELS="${IGSTUDIO_DATA_MODELS_DIR}"
  IGSTUDIO_DATA_SHADERS="${PROJECT_SOURCE_DIR}/data/shaders")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES COST ${IGSTUDIO_TEST_COST_RENDER})
# Every render test again through an OpenGL ES 3.0 context, its shaders built as #version 300 es
# (render_fixture.hpp): a use of what ES 3.0 lacks fails there. ContextsAgree draws in both
# contexts itself, in the sanitizer tree too; the ES runs are the Release tree's (the same code
# but for the shaders' first lines, which the sanitizers do not see).
if(NOT IGSTUDIO_SANITIZE)
  gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60 TEST_SUFFIX _gles
                       TEST_FILTER "-ContextsAgree.*"
                       PROPERTIES COST ${IGSTUDIO_TEST_COST_RENDER}
                                  ENVIRONMENT IGSTUDIO_TEST_GL_API=es)
endif()

# The command line's pick lines (CLI.md), from the built program itself.
add_test(NAME cli_render_pick_cube
         COMMAND igstudio render --keys "2 pick:400,300" -o ${CMAKE_CURRENT_BINARY_DIR}/cli_pick_cube.png)
set_tests_properties(cli_render_pick_cube PROPERTIES
                     PASS_REGULAR_EXPRESSION "^pick: object 0 triangle 2\n$")
add_test(NAME cli_render_pick_array
         COMMAND igstudio render --keys "2 9 pick:400,300 pick:2,2 pick:240,110 pick:560,490"
                 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_pick_array.png)
set_tests_properties(cli_render_pick_array PROPERTIES PASS_REGULAR_EXPRESSION
  "^pick: object 4 triangle [0-9]+\npick: none\npick: object 0 triangle [0-9]+\npick: object 8 triangle [0-9]+\n$")
# Picking in the pick buffer view (key b) reports what it reports without it.
add_test(NAME cli_render_pick_in_pick_buffer_view
         COMMAND igstudio render --keys "2 b pick:400,300 n g pick:2,2"
                 -o ${CMAKE_CURRENT_BINARY_DIR}/cli_pick_buffer_cube.png)
set_tests_properties(cli_render_pick_in_pick_buffer_view PROPERTIES
                     PASS_REGULAR_EXPRESSION "^pick: object 0 triangle 2\npick: none\n$")
# The stand-in shading test draws the benchmarks' generated meshes (plain C++ on core).
target_sources(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench/bench_meshes.cpp)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
