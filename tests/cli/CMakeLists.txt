# The program as a user runs it: the igstudio binary, started as a process. hostile_* feed it
# hostile files and arguments: exit status and message, never a signal.
file(GLOB IGSTUDIO_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(cli_tests ${IGSTUDIO_CLI_TEST_SOURCES})
target_link_libraries(cli_tests PRIVATE Qt6::Gui igstudio_app_io igstudio_scene GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(cli_tests PRIVATE IGSTUDIO_BINARY="$<TARGET_FILE:igstudio>"
                                             IGSTUDIO_VERSION="${PROJECT_VERSION}"
  IGSTUDIO_DATA_MODELS="${IGSTUDIO_DATA_MODELS_DIR}"
  IGSTUDIO_DATA_SHADERS="${PROJECT_SOURCE_DIR}/data/shaders")
add_dependencies(cli_tests igstudio)
gtest_discover_tests(cli_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES COST ${IGSTUDIO_TEST_COST_COMMAND_LINE})

add_test(NAME install_puts_the_desktop_files_in_place
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DSCRATCH=${CMAKE_CURRENT_BINARY_DIR}/install-check
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_install.cmake)
