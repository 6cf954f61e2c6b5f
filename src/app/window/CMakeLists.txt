# window: the Qt window, its widgets, dialogs and settings. Thin: events go to the scene's Viewer.
add_library(igstudio_app_window STATIC
  control_panel.cpp main_window.cpp main_window_files.cpp main_window_watch.cpp profile_dialog.cpp
  qt_key_names.cpp
  settings_check.cpp settings_format.cpp viewer_app.cpp viewer_widget.cpp window_recorder.cpp)
# The version shown in the About box (and checked by the window tests).
target_compile_definitions(igstudio_app_window PUBLIC IGSTUDIO_VERSION="${PROJECT_VERSION}")
target_link_libraries(igstudio_app_window PUBLIC igstudio_app_overlays igstudio_app_io
                                                 igstudio_render Qt6::Widgets Qt6::OpenGL
                                                 Qt6::OpenGLWidgets)
