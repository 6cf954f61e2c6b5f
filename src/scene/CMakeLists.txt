# scene: scene graph, hierarchical model, camera, lights, materials, viewer state and the key
# table. Knows core only: no Qt, no GL.
file(GLOB IGSTUDIO_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/crane/*.cpp)
add_library(igstudio_scene STATIC ${IGSTUDIO_SCENE_SOURCES})
target_link_libraries(igstudio_scene PUBLIC igstudio_core)
