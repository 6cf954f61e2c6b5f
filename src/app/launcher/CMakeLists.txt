# launcher: the igstudio executable. Plain C++ on core, no Qt: `info`, `--help` and `--version`
# run here; every other command loads the igstudio-app module (app_module.hpp).
# `igstudio info` is a library of its own so that the core tests and the benchmarks use it in
# core-only builds too.
add_library(igstudio_info STATIC info_command.cpp)
target_link_libraries(igstudio_info PUBLIC igstudio_core)

if(NOT IGSTUDIO_CORE_ONLY)
  add_executable(igstudio main.cpp app_module.cpp huge_page_malloc.cpp)
  target_compile_definitions(igstudio PRIVATE IGSTUDIO_VERSION="${PROJECT_VERSION}")
  target_link_libraries(igstudio PRIVATE igstudio_info ${CMAKE_DL_LIBS})
  # Beside its module (src/app), so that running it from the build tree always finds it; and
  # built with it.
  set_target_properties(igstudio PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/src/app)
  add_dependencies(igstudio igstudio_app_module)

  include(GNUInstallDirs)
  install(TARGETS igstudio RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
