# The real igstudio binary fed hostile files and arguments: exit status and message, never a signal.
file(GLOB IGSTUDIO_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cli_tests ${IGSTUDIO_CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE GTest::gtest_main)
add_dependencies(cli_tests igstudio)
target_compile_definitions(cli_tests PRIVATE
  IGSTUDIO_BINARY="$<TARGET_FILE:igstudio>"
  IGSTUDIO_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60)
