#pragma once

#include <QLabel>
#include <QMainWindow>

#include "scene/viewer.hpp"

namespace igstudio {

class ViewerWidget;

// The main window: menus, the 3D view and a status line. Owns the Viewer.
class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    MainWindow();
    ~MainWindow() override;

    // Loads a PLY file as object 6 and shows it. On failure the message is shown and returned,
    // and the scene stays as it was. Returns an empty string on success.
    QString openModel(const QString& file);
    // Loads an image as the texture of the textured modes (uploaded once). On failure the message
    // is shown and returned and the current texture (the generated checker unless another image
    // was loaded) stays. Returns an empty string on success.
    QString openTexture(const QString& file);
    // What a dropped file becomes: a .ply file the model, an image file the texture; anything
    // else is refused with a message. Returns the message on failure, an empty string on success.
    QString openDroppedFile(const QString& file);

    [[nodiscard]] Viewer& viewer() { return viewer_; }
    [[nodiscard]] ViewerWidget* view() { return view_; }
    [[nodiscard]] QString statusLine() const;

  protected:
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void buildMenus();
    void refreshStatus();
    void chooseModel();
    void chooseTexture();
    void showMessage(const QString& message);

    Viewer viewer_;
    ViewerWidget* view_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* message_ = nullptr;
};

}  // namespace igstudio
