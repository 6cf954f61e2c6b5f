#pragma once

#include <QKeyEvent>
#include <string>

namespace igstudio {

// The key table's name for a Qt key press ("p", "F2", "Left", "PgUp", "+", "Ctrl+O"); empty for
// keys that have no name there.
[[nodiscard]] std::string keyNameOf(const QKeyEvent& event);

}  // namespace igstudio
