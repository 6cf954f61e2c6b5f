#pragma once

#include "render/image.hpp"

namespace igstudio {

// A picture drawn over part of the view (Renderer::setInspectionBox, setMessagePanel), and where.
struct PlacedImage {
    RgbaImage image;
    int left = 0;  // of its top-left corner, pixels from the view's top-left corner
    int top = 0;
};

}  // namespace igstudio
