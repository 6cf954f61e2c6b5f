# app: the Qt window, widgets and the command line. Thin: events go to the scene's Viewer.
set(CMAKE_AUTOMOC ON)
file(GLOB IGSTUDIO_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM IGSTUDIO_APP_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(igstudio_app STATIC ${IGSTUDIO_APP_SOURCES})
target_compile_definitions(igstudio_app PUBLIC IGSTUDIO_VERSION="${PROJECT_VERSION}")
target_link_libraries(igstudio_app PUBLIC igstudio_render Qt6::Widgets Qt6::OpenGL
                                          Qt6::OpenGLWidgets)
add_executable(igstudio main.cpp)
target_link_libraries(igstudio PRIVATE igstudio_app)
install(TARGETS igstudio RUNTIME DESTINATION bin)
