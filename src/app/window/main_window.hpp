#pragma once

#include <QLabel>
#include <QMainWindow>
#include <future>

#include "app/io/model_loading.hpp"
#include "scene/viewer.hpp"

class QAction;
class QDialog;
class QMenu;

namespace igstudio {

class ControlPanel;
class ViewerWidget;
class WindowRecorder;

// The main window: menus, the 3D view, the side panel and a status line. Owns the Viewer.
// Every file operation has a method without a dialog (used by the menus after their dialog,
// by drag and drop, and by tests); each returns an empty string on success, else the message
// it showed, and on failure the scene stays as it was.
class MainWindow : public QMainWindow {
    Q_OBJECT

  public:
    MainWindow();
    ~MainWindow() override;

    // Loads a model file as object 6 and, if `show`, shows it. `loading`, if valid, is the
    // file's loading started earlier (loadViewerModelInBackground), so that it was read while
    // the window started; otherwise the file is loaded here.
    QString openModel(const QString& file, bool show = true, std::future<LoadedModel> loading = {});
    // The model opened last (remembered in the settings) as object 6, not shown. A file that
    // is gone or no longer loads is said in the status line; object 6 then stays empty.
    QString reopenLastModel();
    // Revolves a profile PLY about `axis` ("x", "y" or "z") with `sides` sides into object 6.
    QString openProfile(const QString& file, const QString& axis = "y", int sides = 32);
    // An image for the textured modes; on failure the current texture stays.
    QString openTexture(const QString& file);
    // A dropped file: a model (.ply .obj .stl .off .gltf .glb) becomes object 6, an image the
    // texture; anything else is refused with a message.
    QString openDroppedFile(const QString& file);
    // Writes the current object (world space, the hierarchical model flattened) in the format
    // the suffix names: binary PLY, OBJ or binary STL.
    QString exportPly(const QString& file);
    // Saves the 3D view as a PNG with a timestamped name in `directory` (default: the current
    // directory if writable, else the Pictures folder). Returns the file written, or empty.
    QString saveScreenshot(const QString& directory = QString());
    // Records what the 3D view shows into `file` (.mp4, .webm, .gif or a PNG sequence pattern)
    // until stopRecording(); the message line shows the time recorded.
    QString startRecording(const QString& file);
    QString stopRecording();
    [[nodiscard]] WindowRecorder* recorder() { return recorder_; }

    [[nodiscard]] Viewer& viewer() { return viewer_; }
    [[nodiscard]] ViewerWidget* view() { return view_; }
    [[nodiscard]] ControlPanel* panel() { return panel_; }
    [[nodiscard]] QString statusLine() const;
    [[nodiscard]] QString message() const;
    [[nodiscard]] QString frameTimeText() const;

  protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

  private:
    void buildMenus();
    void buildFileMenu();
    void buildViewMenu();
    // View > Up axis: six checkable items, one per UpAxis.
    void buildUpAxisMenu(QMenu& viewMenu);
    // The views that show how it works: normals (n), pick buffer (b), frames (g).
    void buildHowItWorksItems(QMenu& viewMenu);
    void buildHelpMenu();
    void refreshStatus();
    void chooseModel();
    void chooseProfile();
    void chooseTexture();
    void chooseExport();
    void chooseRecording();
    void chooseBackground();
    void showKeys();
    void showAbout();
    void showMessage(const QString& message);
    QString fail(const QString& message);
    void rememberDirectory(const QString& file);
    [[nodiscard]] QString lastDirectory() const;

    Viewer viewer_;
    ViewerWidget* view_ = nullptr;
    ControlPanel* panel_ = nullptr;
    QAction* helpAction_ = nullptr;
    QAction* normalsAction_ = nullptr;
    QAction* pickBufferAction_ = nullptr;
    QAction* framesAction_ = nullptr;
    QAction* recordAction_ = nullptr;
    WindowRecorder* recorder_ = nullptr;
    QDialog* keysDialog_ = nullptr;
    QLabel* status_ = nullptr;
    QLabel* message_ = nullptr;
    QLabel* frameTime_ = nullptr;
};

}  // namespace igstudio
