#pragma once

namespace igstudio::settings_keys {

// What the window remembers between runs (QSettings, organisation and application "igstudio").
inline constexpr const char* kGeometry = "window/geometry";
inline constexpr const char* kWindowState = "window/state";
inline constexpr const char* kLastDirectory = "files/lastDirectory";
inline constexpr const char* kLastModel = "files/lastModel";

}  // namespace igstudio::settings_keys
