file(GLOB IGSTUDIO_SCENE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(scene_tests ${IGSTUDIO_SCENE_TEST_SOURCES})
target_link_libraries(scene_tests PRIVATE igstudio_scene GTest::gtest_main)
target_compile_definitions(scene_tests PRIVATE
  IGSTUDIO_DATA_MODELS="${IGSTUDIO_DATA_MODELS_DIR}"
  IGSTUDIO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(scene_tests DISCOVERY_TIMEOUT 60 PROPERTIES COST ${IGSTUDIO_TEST_COST_QUICK})
