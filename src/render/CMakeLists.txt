# render: GPU buffers, shaders, draw modes, the pick pass, textures. The only layer that calls GL.
# GL is called through glvnd's libOpenGL entry points, so the same code runs in a Qt-made context
# (the window) and in a plain EGL one (`igstudio render`, the render tests).
file(GLOB IGSTUDIO_RENDER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB IGSTUDIO_SHADERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shaders/*.glsl)
set(embedded_shaders ${CMAKE_CURRENT_BINARY_DIR}/shader_sources.cpp)
add_custom_command(
  OUTPUT ${embedded_shaders}
  COMMAND ${CMAKE_COMMAND} -DSHADER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/shaders
          -DOUTPUT=${embedded_shaders} -P ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  DEPENDS ${IGSTUDIO_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedShaders.cmake
  COMMENT "Embedding GLSL shaders")
add_library(igstudio_render STATIC ${IGSTUDIO_RENDER_SOURCES} ${embedded_shaders})
target_link_libraries(igstudio_render PUBLIC igstudio_scene PRIVATE OpenGL::OpenGL OpenGL::EGL)
