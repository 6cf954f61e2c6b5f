#include "app/window/control_panel.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QScrollArea>
#include <QSignalBlocker>
#include <QSlider>
#include <QSpinBox>
#include <QVBoxLayout>
#include <array>
#include <cmath>
#include <string>

#include "scene/crane/crane.hpp"
#include "scene/key_table.hpp"
#include "scene/lighting.hpp"
#include "scene/status_text.hpp"

namespace igstudio {

namespace {

constexpr int kSliderSteps = 1000;
// The fill styles in FillStyle's order, by their keys.
constexpr std::array<std::string_view, 8> kStyleKeys = {"F1", "F2", "F3", "F4",
                                                        "F5", "F6", "F7", "F8"};

// Keys keep the focus on the 3D view: the panel's buttons never take it.
template <typename Widget>
Widget* unfocused(Widget* widget) {
    widget->setFocusPolicy(Qt::NoFocus);
    return widget;
}

template <typename Widget>
Widget* named(Widget* widget, const char* name) {
    widget->setObjectName(name);
    return widget;
}

Action keyAction(std::string_view key) {
    return findKeyBinding(key)->action;
}

QString objectLabel(int object, const Viewer& viewer) {
    const std::string key = std::to_string(object);
    const QString help = QString::fromUtf8(
        findKeyBinding(key)->help.data(), static_cast<qsizetype>(findKeyBinding(key)->help.size()));
    if (object == 6) {
        return QString("6 %1").arg(QString::fromStdString(viewer.loadedModelName()));
    }
    return QString("%1 %2").arg(object).arg(help);
}

}  // namespace

ControlPanel::ControlPanel(Viewer& viewer, QWidget* parent)
    : QDockWidget("Controls", parent), viewer_(viewer) {
    setObjectName("controlPanel");
    auto* content = new QWidget(this);
    auto* layout = new QVBoxLayout(content);
    layout->addWidget(buildSceneGroup());
    layout->addWidget(buildLightingGroup());
    layout->addWidget(buildCameraGroup());
    layout->addWidget(buildDofGroup());
    layout->addWidget(buildViewsGroup());
    layout->addStretch(1);
    // Scrolls rather than forcing a tall window on a small screen.
    auto* scroll = new QScrollArea(this);
    scroll->setWidget(content);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setWidget(scroll);
    refresh();
}

QWidget* ControlPanel::buildSceneGroup() {
    auto* group = new QGroupBox("Object", this);
    auto* form = new QFormLayout(group);
    object_ = unfocused(named(new QComboBox(group), "object"));
    for (int object = 1; object <= Viewer::kObjectCount; ++object) {
        object_->addItem(objectLabel(object, viewer_));
    }
    connect(object_, &QComboBox::activated, this,
            [this](int index) { apply(keyAction(std::to_string(index + 1))); });
    form->addRow("object", object_);

    auto* layers = new QWidget(group);
    auto* row = new QHBoxLayout(layers);
    row->setContentsMargins(0, 0, 0, 0);
    points_ = unfocused(named(new QCheckBox("points", layers), "points"));
    lines_ = unfocused(named(new QCheckBox("lines", layers), "lines"));
    fill_ = unfocused(named(new QCheckBox("fill", layers), "fill"));
    for (QCheckBox* box : {points_, lines_, fill_}) {
        row->addWidget(box);
    }
    connect(points_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.layers().points, on, Action::TogglePoints); });
    connect(lines_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.layers().lines, on, Action::ToggleLines); });
    connect(fill_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.layers().fill, on, Action::ToggleFill); });
    form->addRow("layers", layers);

    style_ = unfocused(named(new QComboBox(group), "style"));
    for (std::size_t i = 0; i < kStyleKeys.size(); ++i) {
        style_->addItem(QString("%1  %2").arg(
            QString::fromUtf8(kStyleKeys[i].data(), static_cast<qsizetype>(kStyleKeys[i].size())),
            QString::fromStdString(fillStyleName(static_cast<FillStyle>(i)))));
    }
    connect(style_, &QComboBox::activated, this,
            [this](int index) { apply(keyAction(kStyleKeys[static_cast<std::size_t>(index)])); });
    form->addRow("style", style_);

    auto* arrayRow = new QWidget(group);
    auto* arrayLayout = new QHBoxLayout(arrayRow);
    arrayLayout->setContentsMargins(0, 0, 0, 0);
    array_ = unfocused(named(new QCheckBox("n x n array", arrayRow), "array"));
    arraySize_ = named(new QSpinBox(arrayRow), "arraySize");
    arraySize_->setRange(1, Viewer::kMaxArraySize);
    arraySize_->setFocusPolicy(Qt::ClickFocus);
    arrayLayout->addWidget(array_);
    arrayLayout->addWidget(arraySize_);
    connect(array_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.arrayMode(), on, Action::ToggleArray); });
    connect(arraySize_, &QSpinBox::valueChanged, this, [this](int size) {
        // + and - move n one step at a time, within [1, kMaxArraySize].
        while (viewer_.arraySize() != size) {
            const int before = viewer_.arraySize();
            viewer_.apply(size > before ? Action::GrowArray : Action::ShrinkArray);
            if (viewer_.arraySize() == before) {
                break;
            }
        }
        emit changed();
    });
    form->addRow("array", arrayRow);
    return group;
}

QWidget* ControlPanel::buildLightingGroup() {
    auto* group = new QGroupBox("Lighting", this);
    auto* form = new QFormLayout(group);
    auto* lights = new QWidget(group);
    auto* row = new QHBoxLayout(lights);
    row->setContentsMargins(0, 0, 0, 0);
    light0_ = unfocused(named(new QCheckBox("0 white", lights), "light0"));
    light1_ = unfocused(named(new QCheckBox("1 magenta", lights), "light1"));
    row->addWidget(light0_);
    row->addWidget(light1_);
    connect(light0_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.lightEnabled(0), on, Action::ToggleLight0); });
    connect(light1_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.lightEnabled(1), on, Action::ToggleLight1); });
    form->addRow("lights", lights);

    material_ = unfocused(named(new QComboBox(group), "material"));
    for (const Material& material : materials()) {
        material_->addItem(
            QString::fromUtf8(material.name.data(), static_cast<qsizetype>(material.name.size())));
    }
    connect(material_, &QComboBox::activated, this, [this](int index) {
        // M is the only way through the materials: cycle to the chosen one.
        for (int i = 0; i < kMaterialCount && viewer_.materialIndex() != index; ++i) {
            viewer_.apply(Action::NextMaterial);
        }
        emit changed();
    });
    form->addRow("material", material_);
    return group;
}

QWidget* ControlPanel::buildCameraGroup() {
    auto* group = new QGroupBox("Camera and animation", this);
    auto* form = new QFormLayout(group);
    projection_ = unfocused(named(new QComboBox(group), "projection"));
    projection_->addItem("C  perspective");
    projection_->addItem("V  parallel");
    connect(projection_, &QComboBox::activated, this, [this](int index) {
        apply(index == 0 ? Action::PerspectiveProjection : Action::ParallelProjection);
    });
    form->addRow("projection", projection_);
    animation_ = unfocused(named(new QCheckBox("animate (A)", group), "animation"));
    connect(animation_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.animating(), on, Action::ToggleAnimation); });
    form->addRow("animation", animation_);
    return group;
}

QWidget* ControlPanel::buildDofGroup() {
    auto* group = new QGroupBox("Hierarchical model (7)", this);
    auto* form = new QFormLayout(group);
    const auto dofs = viewer_.crane().dofs();
    for (int i = 0; i < static_cast<int>(dofs.size()); ++i) {
        const Dof& dof = dofs[static_cast<std::size_t>(i)];
        DofControls controls;
        controls.value = new QLabel(group);
        controls.slider = unfocused(new QSlider(Qt::Horizontal, group));
        controls.slider->setObjectName(QString("dof%1").arg(i + 1));
        controls.slider->setRange(0, kSliderSteps);
        controls.speed = new QDoubleSpinBox(group);
        controls.speed->setObjectName(QString("dofSpeed%1").arg(i + 1));
        controls.speed->setFocusPolicy(Qt::ClickFocus);
        controls.speed->setRange(0.0, dof.maxSpeed());
        controls.speed->setSingleStep(dof.speedStep());
        controls.speed->setDecimals(dof.kind() == DofKind::rotation ? 0 : 2);
        controls.speed->setSuffix(dof.kind() == DofKind::rotation ? "\u00b0/s" : "/s");
        connect(controls.slider, &QSlider::valueChanged, this,
                [this, i](int position) { setDofFromSlider(i, position); });
        connect(controls.speed, &QDoubleSpinBox::valueChanged, this, [this, i](double speed) {
            viewer_.setDofSpeed(i, speed);
            emit changed();
        });
        form->addRow(controls.value);
        form->addRow("value", controls.slider);
        form->addRow("speed", controls.speed);
        dofs_.push_back(controls);
    }
    return group;
}

QWidget* ControlPanel::buildViewsGroup() {
    auto* group = new QGroupBox("How it works", this);
    auto* form = new QFormLayout(group);
    // A tri-state box steps unchecked -> partly checked -> checked -> unchecked on each click,
    // as n steps off -> face -> vertex normals -> off.
    normals_ = unfocused(named(new QCheckBox("normals (N)", group), "normals"));
    normals_->setTristate(true);
    normals_->setToolTip("off, face normals (partly checked), vertex normals (checked)");
    connect(normals_, &QCheckBox::stateChanged, this, [this](int state) {
        const auto wanted = state == Qt::Unchecked          ? NormalsView::Off
                            : state == Qt::PartiallyChecked ? NormalsView::Face
                                                            : NormalsView::Vertex;
        for (int i = 0; i < 3 && viewer_.normalsView() != wanted; ++i) {
            viewer_.apply(Action::CycleNormals);
        }
        emit changed();
    });
    form->addRow(normals_);
    pickBuffer_ = unfocused(named(new QCheckBox("pick buffer (B)", group), "pickBuffer"));
    connect(pickBuffer_, &QCheckBox::toggled, this, [this](bool on) {
        toggleTo(viewer_.pickBufferVisible(), on, Action::TogglePickBuffer);
    });
    form->addRow(pickBuffer_);
    frames_ = unfocused(named(new QCheckBox("frames (G)", group), "frames"));
    connect(frames_, &QCheckBox::toggled, this,
            [this](bool on) { toggleTo(viewer_.framesVisible(), on, Action::ToggleFrames); });
    form->addRow(frames_);
    return group;
}

void ControlPanel::apply(Action action) {
    viewer_.apply(action);
    emit changed();
}

void ControlPanel::toggleTo(bool current, bool wanted, Action action) {
    if (current != wanted) {
        apply(action);
    }
}

void ControlPanel::setDofFromSlider(int index, int position) {
    const Dof& dof = viewer_.crane().dof(index);
    viewer_.setDofValue(index, dof.min() + (dof.max() - dof.min()) * position / kSliderSteps);
    emit changed();
}

void ControlPanel::refresh() {
    const QSignalBlocker blockObject(object_);
    object_->setItemText(5, objectLabel(6, viewer_));
    object_->setCurrentIndex(viewer_.object() - 1);
    for (const auto& [box, on] :
         {std::pair{points_, viewer_.layers().points}, std::pair{lines_, viewer_.layers().lines},
          std::pair{fill_, viewer_.layers().fill}, std::pair{light0_, viewer_.lightEnabled(0)},
          std::pair{light1_, viewer_.lightEnabled(1)}, std::pair{array_, viewer_.arrayMode()},
          std::pair{animation_, viewer_.animating()},
          std::pair{pickBuffer_, viewer_.pickBufferVisible()},
          std::pair{frames_, viewer_.framesVisible()}}) {
        const QSignalBlocker block(box);
        box->setChecked(on);
    }
    {
        const QSignalBlocker block(normals_);
        normals_->setCheckState(viewer_.normalsView() == NormalsView::Off    ? Qt::Unchecked
                                : viewer_.normalsView() == NormalsView::Face ? Qt::PartiallyChecked
                                                                             : Qt::Checked);
    }
    {
        const QSignalBlocker block(style_);
        style_->setCurrentIndex(static_cast<int>(viewer_.fillStyle()));
    }
    {
        const QSignalBlocker block(material_);
        material_->setCurrentIndex(viewer_.materialIndex());
    }
    {
        const QSignalBlocker block(projection_);
        projection_->setCurrentIndex(viewer_.camera().projection() == Projection::Perspective ? 0
                                                                                              : 1);
    }
    {
        const QSignalBlocker block(arraySize_);
        arraySize_->setValue(viewer_.arraySize());
        // n only matters while the array is shown, as with + and -.
        arraySize_->setEnabled(viewer_.arrayMode());
    }
    const auto dofs = viewer_.crane().dofs();
    for (std::size_t i = 0; i < dofs_.size(); ++i) {
        const Dof& dof = dofs[i];
        DofControls& controls = dofs_[i];
        controls.value->setText(QString::fromStdString(dofText(dof)));
        const double range = dof.max() - dof.min();
        const int position =
            range > 0.0
                ? static_cast<int>(std::lround((dof.value() - dof.min()) / range * kSliderSteps))
                : 0;
        const QSignalBlocker blockSlider(controls.slider);
        // Dragging the slider sets the value: do not fight the hand that holds it.
        if (!controls.slider->isSliderDown()) {
            controls.slider->setValue(position);
        }
        const QSignalBlocker blockSpeed(controls.speed);
        if (!controls.speed->hasFocus()) {
            controls.speed->setValue(dof.speed());
        }
    }
}

}  // namespace igstudio
