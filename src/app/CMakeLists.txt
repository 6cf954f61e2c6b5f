# app: the Qt window, widgets and the command line. Thin: events go to the scene's Viewer.
set(CMAKE_AUTOMOC ON)
set(IGSTUDIO_LAUNCHER_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/app_module.cpp
                              ${CMAKE_CURRENT_SOURCE_DIR}/huge_page_malloc.cpp)
file(GLOB IGSTUDIO_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM IGSTUDIO_APP_SOURCES ${IGSTUDIO_LAUNCHER_SOURCES}
     ${CMAKE_CURRENT_SOURCE_DIR}/module_entry.cpp)
add_library(igstudio_app STATIC ${IGSTUDIO_APP_SOURCES})
target_compile_definitions(igstudio_app PUBLIC IGSTUDIO_VERSION="${PROJECT_VERSION}")
target_link_libraries(igstudio_app PUBLIC igstudio_render Qt6::Widgets Qt6::OpenGL
                                          Qt6::OpenGLWidgets)

# Everything that needs Qt or OpenGL, loaded by the igstudio program only for the commands
# that use it (app_module.hpp): `igstudio info` never loads Qt.
add_library(igstudio_app_module MODULE module_entry.cpp)
target_link_libraries(igstudio_app_module PRIVATE igstudio_app)
set_target_properties(igstudio_app_module PROPERTIES OUTPUT_NAME igstudio-app PREFIX ""
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Only the entry is exported: the static layers inside stay private to the module.
target_link_options(igstudio_app_module PRIVATE -Wl,--exclude-libs,ALL)

add_executable(igstudio ${IGSTUDIO_LAUNCHER_SOURCES} info_command.cpp)
target_compile_definitions(igstudio PRIVATE IGSTUDIO_VERSION="${PROJECT_VERSION}")
target_link_libraries(igstudio PRIVATE igstudio_core ${CMAKE_DL_LIBS})
# Built with the program, so that running it from the build tree always finds its module.
add_dependencies(igstudio igstudio_app_module)

include(GNUInstallDirs)
install(TARGETS igstudio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS igstudio_app_module LIBRARY DESTINATION lib/igstudio)
