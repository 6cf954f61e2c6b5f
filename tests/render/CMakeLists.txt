file(GLOB IGSTUDIO_RENDER_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(render_tests ${IGSTUDIO_RENDER_TEST_SOURCES})
target_link_libraries(render_tests PRIVATE igstudio_render GTest::gtest_main)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(render_tests PRIVATE
  IGSTUDIO_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60)
