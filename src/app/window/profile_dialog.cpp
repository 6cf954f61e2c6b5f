#include "app/window/profile_dialog.hpp"

#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QSpinBox>

namespace igstudio {

namespace {

constexpr int kMinSides = 3;
constexpr int kMaxSides = 1024;

}  // namespace

std::optional<RevolutionChoice> askRevolution(QWidget* parent) {
    const RevolutionChoice defaults;
    QDialog dialog(parent);
    dialog.setWindowTitle("Revolve the profile");
    auto* form = new QFormLayout(&dialog);
    auto* axis = new QComboBox(&dialog);
    axis->addItems({"x", "y", "z"});
    axis->setCurrentText(defaults.axis);
    auto* sides = new QSpinBox(&dialog);
    sides->setRange(kMinSides, kMaxSides);
    sides->setValue(defaults.sides);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow("axis", axis);
    form->addRow("sides", sides);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted) {
        return std::nullopt;
    }
    return RevolutionChoice{axis->currentText(), sides->value()};
}

}  // namespace igstudio
