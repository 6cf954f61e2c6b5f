# Every fuzz/NAME_fuzz.cpp replayed over tests/corpus/NAME/ as an ordinary test (no libFuzzer).
file(GLOB IGSTUDIO_FUZZ_TARGETS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/fuzz/*_fuzz.cpp)
# The replaying main(), compiled once for all of them.
add_library(igstudio_corpus_replay STATIC corpus_replay_main.cpp)
foreach(source ${IGSTUDIO_FUZZ_TARGETS})
  get_filename_component(target ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" corpus ${target})
  add_executable(${target}_corpus ${source})
  target_link_libraries(${target}_corpus PRIVATE igstudio_corpus_replay)
  target_link_libraries(${target}_corpus PRIVATE igstudio_core)
  add_test(NAME ${target}_corpus
           COMMAND ${target}_corpus ${PROJECT_SOURCE_DIR}/tests/corpus/${corpus})
endforeach()
