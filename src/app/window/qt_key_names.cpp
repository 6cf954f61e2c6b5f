#include "app/window/qt_key_names.hpp"

namespace igstudio {

std::string keyNameOf(const QKeyEvent& event) {
    const int key = event.key();
    if ((event.modifiers() & Qt::ControlModifier) != 0) {
        if (key >= Qt::Key_A && key <= Qt::Key_Z) {
            std::string name = "Ctrl+";
            name += static_cast<char>('A' + (key - Qt::Key_A));
            return name;
        }
        return {};
    }
    if (key >= Qt::Key_F1 && key <= Qt::Key_F35) {
        std::string name = "F";
        name += std::to_string(key - Qt::Key_F1 + 1);
        return name;
    }
    if (key >= Qt::Key_A && key <= Qt::Key_Z) {
        return std::string(1, static_cast<char>('a' + (key - Qt::Key_A)));
    }
    if (key >= Qt::Key_0 && key <= Qt::Key_9) {
        return std::string(1, static_cast<char>('0' + (key - Qt::Key_0)));
    }
    switch (key) {
        case Qt::Key_Left:
            return "Left";
        case Qt::Key_Right:
            return "Right";
        case Qt::Key_Up:
            return "Up";
        case Qt::Key_Down:
            return "Down";
        case Qt::Key_PageUp:
            return "PgUp";
        case Qt::Key_PageDown:
            return "PgDown";
        case Qt::Key_Home:
            return "Home";
        case Qt::Key_Escape:
            return "Escape";
        case Qt::Key_Plus:
        case Qt::Key_Equal:  // the unshifted '+' key on most layouts
            return "+";
        case Qt::Key_Minus:
            return "-";
        default:
            return {};
    }
}

}  // namespace igstudio
