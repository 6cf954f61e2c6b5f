# `cmake --install` into a scratch prefix puts the program and its module, the menu entry
# (opening PLY files), the PLY file type and the icon where freedesktop.org desktops look.
set(prefix "${SCRATCH}/prefix")
file(REMOVE_RECURSE "${prefix}")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD}" --prefix "${prefix}"
                RESULT_VARIABLE status OUTPUT_QUIET)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed: ${status}")
endif()
foreach(file bin/igstudio lib/igstudio/igstudio-app.so share/applications/igstudio.desktop
             share/mime/packages/igstudio.xml share/icons/hicolor/scalable/apps/igstudio.svg)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
file(READ "${prefix}/share/applications/igstudio.desktop" entry)
foreach(line "Exec=igstudio %f" "Icon=igstudio" "MimeType=model/x-ply;application/x-ply;model/obj;"
             "model/stl;" "model/x-off;" "model/gltf+json;model/gltf-binary;")
  string(FIND "${entry}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the desktop entry lacks ${line}")
  endif()
endforeach()
execute_process(COMMAND "${prefix}/bin/igstudio" --version OUTPUT_VARIABLE version
                RESULT_VARIABLE status)
if(NOT status EQUAL 0 OR NOT version MATCHES "^igstudio [0-9]+\\.[0-9]+\\.[0-9]+\n$")
  message(FATAL_ERROR "the installed igstudio --version printed '${version}' (${status})")
endif()
# The installed launcher finds its module: export runs in it.
execute_process(COMMAND "${prefix}/bin/igstudio" export -o "${prefix}/default.ply"
                RESULT_VARIABLE status ERROR_VARIABLE errors)
if(NOT status EQUAL 0 OR NOT EXISTS "${prefix}/default.ply")
  message(FATAL_ERROR "the installed igstudio export failed (${status}): ${errors}")
endif()
file(REMOVE_RECURSE "${prefix}")
