# Tests of the real window: they need a display (make test runs ctest under xvfb-run).
set(CMAKE_AUTOMOC ON)

function(igstudio_gui_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE igstudio_app Qt6::Test)
  target_compile_definitions(${name} PRIVATE
    IGSTUDIO_DATA_MODELS="${IGSTUDIO_DATA_MODELS_DIR}"
    IGSTUDIO_DATA_SHADERS="${PROJECT_SOURCE_DIR}/data/shaders")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 300 COST ${IGSTUDIO_TEST_COST_WINDOW})
  # The same window through OpenGL ES 3.0 (window_test_main.hpp): compared with the same
  # headless frames, picks and states as through OpenGL 3.3 core. In the Release tree only,
  # as the render tests' ES runs.
  if(NOT IGSTUDIO_SANITIZE)
    add_test(NAME ${name}_gles COMMAND ${name})
    set_tests_properties(${name}_gles PROPERTIES TIMEOUT 300 COST ${IGSTUDIO_TEST_COST_WINDOW}
                         ENVIRONMENT "IGSTUDIO_TEST_GL_API=es")
  endif()
endfunction()

# window_features_test.cpp, mouse_camera_test.cpp, lighting_window_test.cpp,
# viewer_robustness_test.cpp, fault_window_test.cpp, inspect_window_test.cpp,
# first_contact_window_test.cpp and user_shader_window_test.cpp have their own main(); every
# other file is part of gui_tests.
file(GLOB IGSTUDIO_GUI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM IGSTUDIO_GUI_TEST_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/window_features_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mouse_camera_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/lighting_window_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/viewer_robustness_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/fault_window_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/inspect_window_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/first_contact_window_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/user_shader_window_test.cpp)
igstudio_gui_test(gui_tests ${IGSTUDIO_GUI_TEST_SOURCES})
# A model opened from a file: the window, `render` and the seed's keys agree on what it shows.
igstudio_gui_test(first_contact_window_tests first_contact_window_test.cpp)
igstudio_gui_test(window_features_tests window_features_test.cpp)
igstudio_gui_test(lighting_window_tests lighting_window_test.cpp)
# The user's shader (--shader) and model (--watch) files watched by the window.
igstudio_gui_test(user_shader_window_tests user_shader_window_test.cpp)
# Survival and the monkey test; slow under the sanitizers.
igstudio_gui_test(viewer_robustness_tests viewer_robustness_test.cpp)
set_tests_properties(viewer_robustness_tests PROPERTIES TIMEOUT 900)
if(NOT IGSTUDIO_SANITIZE)
  set_tests_properties(viewer_robustness_tests_gles PROPERTIES TIMEOUT 900)
endif()
# Faults: corrupt settings (under a private XDG_CONFIG_HOME), a lost last model, full and
# read-only folders.
igstudio_gui_test(fault_window_tests fault_window_test.cpp)
# Inspect a pixel: Ctrl + right click, its line, the box and Escape; again at a pixel ratio of 2.
igstudio_gui_test(inspect_window_tests inspect_window_test.cpp)
add_test(NAME inspect_window_tests_hidpi COMMAND inspect_window_tests)
set_tests_properties(inspect_window_tests_hidpi PROPERTIES TIMEOUT 300 COST ${IGSTUDIO_TEST_COST_WINDOW}
                     ENVIRONMENT "QT_SCALE_FACTOR=2")

# HiDPI: the same window at a device pixel ratio of 2 (pixels, picking and the overlay).
add_test(NAME window_features_tests_hidpi
         COMMAND window_features_tests pickingUsesDevicePixels helpOverlayAppearsWithHAndGoesWithASecondH
                 helpOverlayInTheWindowEqualsTheHeadlessOne)
set_tests_properties(window_features_tests_hidpi PROPERTIES TIMEOUT 300 COST ${IGSTUDIO_TEST_COST_WINDOW}
                     ENVIRONMENT "QT_SCALE_FACTOR=2")

# Mouse camera and picking, at the screen's pixel ratio and again at 2 (HiDPI).
igstudio_gui_test(mouse_camera_tests mouse_camera_test.cpp)
add_test(NAME mouse_camera_tests_hidpi COMMAND mouse_camera_tests)
set_tests_properties(mouse_camera_tests_hidpi PROPERTIES TIMEOUT 300 COST ${IGSTUDIO_TEST_COST_WINDOW}
                     ENVIRONMENT "QT_SCALE_FACTOR=2;IGSTUDIO_EXPECT_PIXEL_RATIO=2")
