#pragma once

#include <string>
#include <string_view>

namespace igstudio {

// `text` with &, <, >, " and ' as character references: safe as text and as a quoted attribute
// value in HTML and XML, and in Graphviz's HTML-like labels (the grade report, the model graph).
[[nodiscard]] std::string escapeMarkup(std::string_view text);

}  // namespace igstudio
