#include "scene/up_axis.hpp"

#include <cctype>

namespace igstudio {

std::string_view upAxisName(UpAxis axis) {
    switch (axis) {
        case UpAxis::PlusX:
            return "+X";
        case UpAxis::MinusX:
            return "-X";
        case UpAxis::PlusY:
            return "+Y";
        case UpAxis::MinusY:
            return "-Y";
        case UpAxis::PlusZ:
            return "+Z";
        case UpAxis::MinusZ:
            return "-Z";
    }
    return "+Y";
}

std::optional<UpAxis> parseUpAxis(std::string_view text) {
    if (text.size() != 2 || (text[0] != '+' && text[0] != '-')) {
        return std::nullopt;
    }
    const bool plus = text[0] == '+';
    switch (std::toupper(static_cast<unsigned char>(text[1]))) {
        case 'X':
            return plus ? UpAxis::PlusX : UpAxis::MinusX;
        case 'Y':
            return plus ? UpAxis::PlusY : UpAxis::MinusY;
        case 'Z':
            return plus ? UpAxis::PlusZ : UpAxis::MinusZ;
        default:
            return std::nullopt;
    }
}

glm::mat4 upAxisRotation(UpAxis axis) {
    // Columns are the images of the model's X, Y and Z axes. Each is a quarter or half turn, so
    // the right-handed frame stays right-handed and the faces keep their winding.
    glm::mat4 turn(1.0F);
    switch (axis) {
        case UpAxis::PlusY:
            break;
        case UpAxis::MinusY:  // half a turn about X: Y down, Z towards the back
            turn[1] = {0.0F, -1.0F, 0.0F, 0.0F};
            turn[2] = {0.0F, 0.0F, -1.0F, 0.0F};
            break;
        case UpAxis::PlusZ:  // a quarter turn about X: Z up, Y towards the back
            turn[1] = {0.0F, 0.0F, -1.0F, 0.0F};
            turn[2] = {0.0F, 1.0F, 0.0F, 0.0F};
            break;
        case UpAxis::MinusZ:
            turn[1] = {0.0F, 0.0F, 1.0F, 0.0F};
            turn[2] = {0.0F, -1.0F, 0.0F, 0.0F};
            break;
        case UpAxis::PlusX:  // a quarter turn about Z: X up, Y towards -X
            turn[0] = {0.0F, 1.0F, 0.0F, 0.0F};
            turn[1] = {-1.0F, 0.0F, 0.0F, 0.0F};
            break;
        case UpAxis::MinusX:
            turn[0] = {0.0F, -1.0F, 0.0F, 0.0F};
            turn[1] = {1.0F, 0.0F, 0.0F, 0.0F};
            break;
    }
    return turn;
}

}  // namespace igstudio
