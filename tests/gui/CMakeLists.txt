# Tests of the real window: they need a display (make test runs ctest under xvfb-run).
set(CMAKE_AUTOMOC ON)
file(GLOB IGSTUDIO_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(gui_tests ${IGSTUDIO_GUI_TEST_SOURCES})
target_link_libraries(gui_tests PRIVATE igstudio_app Qt6::Test)
target_compile_definitions(gui_tests PRIVATE
  IGSTUDIO_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
add_test(NAME gui_tests COMMAND gui_tests)
set_tests_properties(gui_tests PROPERTIES TIMEOUT 300)
