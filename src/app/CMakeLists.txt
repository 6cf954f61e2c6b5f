# app: two programs. launcher/ is the igstudio executable (Qt-free: `info`, `--help`,
# `--version`); everything else is the igstudio-app module it loads for the commands that draw
# (launcher/app_module.hpp). Each folder is one library; nothing is compiled twice:
#   io/        files in and out: images, video, model loading
#   overlays/  the pictures painted over a frame: help, the inspect-a-pixel box
#   window/    the Qt window, its widgets and settings
#   commands/  render, record, export, graph and their STATE options (no window)
#   module/    the module's entry: a command, or else the window
add_subdirectory(launcher)
add_subdirectory(io)
if(IGSTUDIO_CORE_ONLY)
  return()
endif()

set(CMAKE_AUTOMOC ON)
add_subdirectory(overlays)
add_subdirectory(window)
add_subdirectory(commands)

# Everything inside the module, for the window tests and benchmarks that link it directly.
add_library(igstudio_app STATIC module/commands.cpp)
target_link_libraries(igstudio_app PUBLIC igstudio_app_commands igstudio_app_window)

# Everything that needs Qt or OpenGL, loaded by the igstudio program only for the commands
# that use it (launcher/app_module.hpp): `igstudio info` never loads Qt.
add_library(igstudio_app_module MODULE module/module_entry.cpp)
target_link_libraries(igstudio_app_module PRIVATE igstudio_app)
set_target_properties(igstudio_app_module PROPERTIES OUTPUT_NAME igstudio-app PREFIX ""
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Only the entry is exported: the static layers inside stay private to the module.
target_link_options(igstudio_app_module PRIVATE -Wl,--exclude-libs,ALL)
install(TARGETS igstudio_app_module LIBRARY DESTINATION lib/igstudio)
