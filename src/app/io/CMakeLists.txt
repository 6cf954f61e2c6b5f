# io: files in and out. Model loading is plain C++ (built in core-only builds too, for the
# benchmarks); images and video use Qt's image codecs.
add_library(igstudio_app_model_loading STATIC model_loading.cpp)
target_link_libraries(igstudio_app_model_loading PUBLIC igstudio_core)

if(NOT IGSTUDIO_CORE_ONLY)
  add_library(igstudio_app_io STATIC image_io.cpp video_encoder.cpp)
  target_link_libraries(igstudio_app_io PUBLIC igstudio_app_model_loading Qt6::Gui)
endif()
