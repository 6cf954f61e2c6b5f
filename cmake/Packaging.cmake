# `cpack -G DEB` in the build folder makes a Debian package of what `cmake --install` puts in
# place. Library dependencies are found by dpkg-shlibdeps from the binary itself.
set(CPACK_PACKAGE_NAME "igstudio")
set(CPACK_PACKAGE_VENDOR "igstudio")
set(CPACK_PACKAGE_CONTACT "igstudio maintainers <igstudio@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Computer-graphics teaching viewer for PLY models")
string(CONCAT CPACK_PACKAGE_DESCRIPTION
       "igstudio shows simple objects, PLY models, solids of revolution and an articulated\n"
       "crane in points, lines, chess and lit fill modes, with textures, two lights, three\n"
       "materials, perspective and parallel cameras and colour-ID picking; it also renders any\n"
       "state to PNG and exports meshes as PLY, OBJ or STL from the command line. It reads\n"
       "PLY, OBJ (with its .mtl texture), STL, OFF and glTF.")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR "DEB")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION "graphics")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# OpenGL comes from Mesa's drivers, loaded at run time by glvnd (not a link dependency); the
# help overlay draws with DejaVu Sans Mono; textures in WEBP and other formats beyond PNG and JPEG
# are read by the Qt image plugins. OBJ and glTF are read by tinyobjloader and tinygltf (shared
# libraries; shlibdeps finds them too).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
    "libgl1-mesa-dri, libegl-mesa0, libglx-mesa0, fonts-dejavu-core, qt6-image-formats-plugins, libtinyobjloader2rc10, libtinygltf2d")
# `igstudio graph` draws SVG and PDF with Graphviz; `igstudio record` and File > Record video encode
# videos with the ffmpeg program. Everything else works without them.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "graphviz, ffmpeg")
set(CPACK_STRIP_FILES ON)
include(CPack)
