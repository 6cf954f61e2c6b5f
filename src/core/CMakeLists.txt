# core: meshes, primitives, revolution, normals, model file I/O. Plain C++: no Qt, no GL.
file(GLOB IGSTUDIO_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/ply/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/formats/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/revolution/*.cpp)
add_library(igstudio_core STATIC ${IGSTUDIO_CORE_SOURCES})
target_include_directories(igstudio_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(igstudio_core PUBLIC GLM_FORCE_XYZW_ONLY)
target_link_libraries(igstudio_core PUBLIC glm::glm)
# meshoptimizer makes the stand-ins of big meshes (stand_in.cpp); OBJ and glTF are read through
# the Debian libraries (libtinyobjloader-dev, libtinygltf-dev).
find_package(meshoptimizer REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
target_link_libraries(igstudio_core PRIVATE meshoptimizer::meshoptimizer tinyobjloader::tinyobjloader
                                            TinyGLTF::TinyGLTF)
