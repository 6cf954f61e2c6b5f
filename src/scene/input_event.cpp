#include "scene/input_event.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "scene/key_table.hpp"

namespace igstudio {

namespace {

// Keys on a keyboard that the viewer receives but does not bind: replay ignores them just as the
// window does. Anything else that is not an event is a typo and is reported.
constexpr std::array<std::string_view, 10> kKnownUnboundKeys = {
    "End", "Space", "Tab", "Return", "Enter", "Backspace", "Delete", "F9", "F10", "F11"};

bool parseNumber(std::string_view text, double& value) {
    if (text.empty()) {
        return false;
    }
    if (text.front() == '+') {
        text.remove_prefix(1);
    }
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    return error == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

bool parsePair(std::string_view text, double& first, double& second) {
    const std::size_t comma = text.find(',');
    return comma != std::string_view::npos && parseNumber(text.substr(0, comma), first) &&
           parseNumber(text.substr(comma + 1), second);
}

bool isUnboundKeyboardKey(std::string_view token) {
    if (token.size() == 1) {
        const auto c = static_cast<unsigned char>(token.front());
        return std::isalnum(c) != 0;
    }
    for (std::string_view known : kKnownUnboundKeys) {
        if (known == token) {
            return true;
        }
    }
    return false;
}

InputEvent parseToken(std::string_view token) {
    InputEvent event;
    const std::size_t colon = token.find(':');
    if (colon != std::string_view::npos && colon > 0) {
        const std::string_view name = token.substr(0, colon);
        const std::string_view value = token.substr(colon + 1);
        bool ok = false;
        if (name == "drag") {
            event.kind = InputEvent::Kind::Drag;
            ok = parsePair(value, event.x, event.y);
        } else if (name == "pan") {
            event.kind = InputEvent::Kind::Pan;
            ok = parsePair(value, event.x, event.y);
        } else if (name == "pick") {
            event.kind = InputEvent::Kind::Pick;
            // Any position: one outside the image picks nothing, as a click outside would.
            ok = parsePair(value, event.x, event.y);
        } else if (name == "inspect") {
            event.kind = InputEvent::Kind::Inspect;
            ok = parsePair(value, event.x, event.y);
        } else if (name == "wheel") {
            event.kind = InputEvent::Kind::Wheel;
            ok = parseNumber(value, event.amount);
        } else if (name == "wait") {
            event.kind = InputEvent::Kind::Wait;
            ok = parseNumber(value, event.amount) && event.amount >= 0.0;
        }
        if (ok) {
            return event;
        }
        throw std::invalid_argument("cannot read the --keys token '" + std::string(token) + "'");
    }
    if (auto key = canonicalKeyName(token)) {
        event.key = *key;
        return event;
    }
    if (isUnboundKeyboardKey(token)) {
        event.key = std::string(token);
        return event;
    }
    throw std::invalid_argument("unknown --keys token '" + std::string(token) + "'");
}

}  // namespace

std::vector<InputEvent> parseInputEvents(std::string_view tokens) {
    std::vector<InputEvent> events;
    std::size_t position = 0;
    while (position < tokens.size()) {
        const std::size_t begin = tokens.find_first_not_of(" \t\r\n", position);
        if (begin == std::string_view::npos) {
            break;
        }
        const std::size_t end = std::min(tokens.find_first_of(" \t\r\n", begin), tokens.size());
        events.push_back(parseToken(tokens.substr(begin, end - begin)));
        position = end;
    }
    return events;
}

}  // namespace igstudio
