#pragma once

#include <functional>

namespace igstudio {

// Runs `paint` (QPainter text needs fonts, which need a QGuiApplication) inside the running
// Q*Application, or else inside a short-lived QGuiApplication on Qt's "offscreen" platform
// (fonts work there; it needs no display), for `igstudio render`.
void withGuiApplication(const std::function<void()>& paint);

}  // namespace igstudio
