#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "scene/actions.hpp"

namespace igstudio {

// The one key table: the window, `--keys` replay and the help overlay all read it.
struct KeyBinding {
    std::string_view key;  // canonical name as on the keyboard: "p", "F2", "Left", "PgUp", "+"
    Action action;
    std::string_view help;   // one line for the help overlay and the README
    std::string_view group;  // the practical it belongs to, for grouping the help
};

[[nodiscard]] std::span<const KeyBinding> keyTable();

// The binding for a key name; letters are case-insensitive. Names not in the table give none.
[[nodiscard]] const KeyBinding* findKeyBinding(std::string_view keyName);

// The canonical spelling of a key name (e.g. "pgup" -> "PgUp", "Q" -> "q"), if it is a key of
// the table.
[[nodiscard]] std::optional<std::string> canonicalKeyName(std::string_view keyName);

}  // namespace igstudio
