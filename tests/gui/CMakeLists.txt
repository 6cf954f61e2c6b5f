# Tests of the real window: they need a display (make test runs ctest under xvfb-run). Each
# *_test.cpp is its own QTest executable.
set(CMAKE_AUTOMOC ON)
file(GLOB IGSTUDIO_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(source ${IGSTUDIO_GUI_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(gui_${name} ${source})
  target_link_libraries(gui_${name} PRIVATE igstudio_app Qt6::Test)
  target_compile_definitions(gui_${name} PRIVATE
    IGSTUDIO_SHARED_MODELS="${PROJECT_SOURCE_DIR}/../shared/models")
  add_test(NAME gui_${name} COMMAND gui_${name})
  set_tests_properties(gui_${name} PROPERTIES TIMEOUT 300)
endforeach()
# The mouse tests again on a HiDPI screen: widget coordinates are half the device pixels.
add_test(NAME gui_mouse_camera_test_hidpi COMMAND gui_mouse_camera_test)
set_tests_properties(gui_mouse_camera_test_hidpi PROPERTIES TIMEOUT 300
                     ENVIRONMENT "QT_SCALE_FACTOR=2;IGSTUDIO_EXPECT_PIXEL_RATIO=2")
