# libFuzzer targets: each fuzz/NAME_fuzz.cpp becomes NAME_fuzz, seeded from tests/corpus/NAME.
# Built by scripts/fuzz.sh with clang and IGSTUDIO_FUZZ=ON, which instruments the whole build.
file(GLOB IGSTUDIO_FUZZ_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_fuzz.cpp)
foreach(source ${IGSTUDIO_FUZZ_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE igstudio_core)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endforeach()
