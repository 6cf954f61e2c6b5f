#pragma once

#include <QDockWidget>
#include <vector>

#include "scene/actions.hpp"
#include "scene/viewer.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QSlider;
class QSpinBox;

namespace igstudio {

// The dockable side panel: the same controls as the keys (object, layers, style, lights,
// material, projection, array, animation, each DOF's value and speed). A change made here is
// applied to the Viewer and announced with changed(); refresh() shows the Viewer's state, so
// keys, mouse and panel stay in step. Widgets are named (objectName) for tests.
class ControlPanel : public QDockWidget {
    Q_OBJECT

  public:
    explicit ControlPanel(Viewer& viewer, QWidget* parent = nullptr);

  public slots:
    void refresh();

  signals:
    void changed();

  private:
    struct DofControls {
        QLabel* value = nullptr;
        QSlider* slider = nullptr;
        QDoubleSpinBox* speed = nullptr;
    };

    QWidget* buildSceneGroup();
    QWidget* buildLightingGroup();
    QWidget* buildCameraGroup();
    QWidget* buildDofGroup();
    QWidget* buildViewsGroup();
    void apply(Action action);
    // Applies `action` when a toggle's state differs from `wanted`.
    void toggleTo(bool current, bool wanted, Action action);
    void setDofFromSlider(int index, int position);

    Viewer& viewer_;
    QComboBox* object_ = nullptr;
    QCheckBox* points_ = nullptr;
    QCheckBox* lines_ = nullptr;
    QCheckBox* fill_ = nullptr;
    QComboBox* style_ = nullptr;
    QCheckBox* light0_ = nullptr;
    QCheckBox* light1_ = nullptr;
    QComboBox* material_ = nullptr;
    QComboBox* projection_ = nullptr;
    QCheckBox* array_ = nullptr;
    QSpinBox* arraySize_ = nullptr;
    QCheckBox* animation_ = nullptr;
    QCheckBox* normals_ = nullptr;  // three states: off, face (partly checked), vertex normals
    QCheckBox* pickBuffer_ = nullptr;
    QCheckBox* frames_ = nullptr;
    std::vector<DofControls> dofs_;
};

}  // namespace igstudio
