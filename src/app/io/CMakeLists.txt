# io: files in and out. Model loading is plain C++ (built in core-only builds too, for the
# benchmarks); images and video use Qt's image codecs; the programs igstudio runs (dot, ffmpeg)
# are started by one helper (child_process.hpp).
add_library(igstudio_app_model_loading STATIC model_loading.cpp)
target_link_libraries(igstudio_app_model_loading PUBLIC igstudio_core)

if(NOT IGSTUDIO_CORE_ONLY)
  add_library(igstudio_app_io STATIC child_process.cpp clip_length.cpp exported_images.cpp file_watch.cpp image_io.cpp model_texture_upload.cpp
                                     shader_files.cpp
                                     video_encoder.cpp)
  target_link_libraries(igstudio_app_io PUBLIC igstudio_app_model_loading igstudio_render Qt6::Gui)
  set_target_properties(igstudio_app_io PROPERTIES AUTOMOC ON)  # FileWatch
endif()
