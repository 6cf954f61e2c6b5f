#pragma once

#include <QString>
#include <optional>

class QWidget;

namespace igstudio {

struct RevolutionChoice {
    QString axis = "y";
    int sides = 32;
};

// Asks for the axis and the number of sides a profile is revolved with; none if cancelled.
[[nodiscard]] std::optional<RevolutionChoice> askRevolution(QWidget* parent);

}  // namespace igstudio
