# cmake -DSOURCE_DIR=... -DBINARY_DIR=... -DDATA_DIR=... -P check_self_contained.cmake
# Fails, naming each file and what it reaches, when the tree depends on anything beside it.
set(problems "")

cmake_path(IS_PREFIX SOURCE_DIR "${DATA_DIR}" NORMALIZE data_inside)
if(NOT data_inside)
  string(APPEND problems "\n  the test data folder ${DATA_DIR} is outside the source tree")
endif()
if(NOT IS_DIRECTORY "${DATA_DIR}")
  string(APPEND problems "\n  the test data folder ${DATA_DIR} does not exist")
endif()

# Everything that builds, tests, benchmarks or draws the gallery.
file(GLOB_RECURSE checked RELATIVE "${SOURCE_DIR}"
     "${SOURCE_DIR}/tests/*" "${SOURCE_DIR}/bench/*" "${SOURCE_DIR}/fuzz/*"
     "${SOURCE_DIR}/scripts/*" "${SOURCE_DIR}/cmake/*" "${SOURCE_DIR}/src/*CMakeLists.txt"
     "${SOURCE_DIR}/desktop/*")
list(APPEND checked CMakeLists.txt Makefile .ci/run)
list(FILTER checked EXCLUDE REGEX "^tests/corpus/|^tests/repository/check_self_contained.cmake$")

# Written in pieces so that this file does not match itself.
set(dots "\\.\\.")
set(outside_patterns
    "${dots}/shared"
    "shared/models"
    "(PROJECT|CMAKE|CMAKE_CURRENT)_SOURCE_DIR}/${dots}([/\"]|$)"
    "IGSTUDIO_SHARED")
foreach(relative IN LISTS checked)
  set(path "${SOURCE_DIR}/${relative}")
  if(IS_DIRECTORY "${path}" OR NOT EXISTS "${path}")
    continue()
  endif()
  file(READ "${path}" text)
  foreach(pattern IN LISTS outside_patterns)
    if(text MATCHES "${pattern}")
      string(APPEND problems "\n  ${relative}: reaches outside the tree (${CMAKE_MATCH_0})")
    endif()
  endforeach()
  # Every data file a test names must be there: no test may skip for want of data.
  string(REGEX MATCHALL "IGSTUDIO_DATA_MODELS \"/[^\"]+\"" named "${text}")
  foreach(reference IN LISTS named)
    string(REGEX REPLACE "^IGSTUDIO_DATA_MODELS \"/([^\"]+)\"$" "\\1" data_file "${reference}")
    if(NOT EXISTS "${DATA_DIR}/${data_file}")
      string(APPEND problems "\n  ${relative}: names data file ${data_file}, which is not in ${DATA_DIR}")
    endif()
  endforeach()
endforeach()

# The data README lists every file of the folder.
file(READ "${DATA_DIR}/README.md" readme)
file(GLOB_RECURSE data_files RELATIVE "${DATA_DIR}" "${DATA_DIR}/*")
list(REMOVE_ITEM data_files README.md)
foreach(data_file IN LISTS data_files)
  get_filename_component(name "${data_file}" NAME)
  string(FIND "${readme}" "${name}" at)
  if(at EQUAL -1)
    string(APPEND problems "\n  data/models/README.md does not list ${data_file}")
  endif()
endforeach()

if(problems)
  message(FATAL_ERROR "The repository does not stand on its own:${problems}")
endif()
list(LENGTH checked checked_count)
list(LENGTH data_files data_count)
message(STATUS "${checked_count} files checked, ${data_count} data files listed")
