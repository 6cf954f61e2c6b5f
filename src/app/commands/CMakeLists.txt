# commands: render, record, export and graph, and the STATE options they share. No window: they
# draw off-screen through render's EGL context.
add_library(igstudio_app_commands STATIC
  compare_command.cpp export_command.cpp export_formats.cpp grade_command.cpp grade_report.cpp grade_submissions.cpp
  graph_command.cpp headless_view.cpp
  image_difference.cpp interruption.cpp mistake_report.cpp record_command.cpp render_command.cpp
  shader_battery.cpp state_options.cpp)
# The course model in compare's default battery of states.
target_compile_definitions(igstudio_app_commands PRIVATE
  IGSTUDIO_COURSE_MODEL="${IGSTUDIO_DATA_MODELS_DIR}/meshes/small_bunny.ply")
target_link_libraries(igstudio_app_commands PUBLIC igstudio_app_overlays igstudio_app_io
                                                   igstudio_render Qt6::Gui)
