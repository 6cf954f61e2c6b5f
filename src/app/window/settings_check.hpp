#pragma once

#include <QString>

namespace igstudio {

// Run before the window reads its settings. A settings file Qt cannot parse would be silently
// overwritten by the next save; it is renamed to FILE.corrupt instead (byte for byte as it
// was) and the window starts with its defaults. Returns the message for the status line, or
// an empty string when the settings were fine.
[[nodiscard]] QString setAsideUnreadableSettings();

}  // namespace igstudio
