# The repository stands on its own: no test, script or build file reaches outside the source
# and build trees, every data file a test names is in data/models, and data/models/README.md
# lists every file there.
add_test(NAME repository_self_contained
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DBINARY_DIR=${PROJECT_BINARY_DIR} -DDATA_DIR=${IGSTUDIO_DATA_MODELS_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_self_contained.cmake)
