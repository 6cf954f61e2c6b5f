# overlays: RGBA pictures painted with QPainter and drawn over a frame by the renderer, the same
# in the window and in `igstudio render`.
add_library(igstudio_app_overlays STATIC help_overlay.cpp inspection_box.cpp message_panel.cpp
                                        offscreen_gui.cpp)
target_link_libraries(igstudio_app_overlays PUBLIC igstudio_app_io igstudio_scene Qt6::Gui)
