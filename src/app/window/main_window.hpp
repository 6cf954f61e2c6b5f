#pragma once

#include <QLabel>
#include <QMainWindow>
#include <filesystem>
#include <future>
#include <optional>
#include <vector>

#include "app/io/model_loading.hpp"
#include "scene/viewer.hpp"

class QAction;
class QDialog;
class QMenu;

namespace igstudio {

class ControlPanel;
class FileWatch;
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
    // Draws the lit styles with the user's shader (--shader, File > Open shader...), and watches
    // its files: saving one builds it again and redraws. A shader that does not build leaves
    // the last good one drawing, and the status line says why, in the user's lines, until the
    // file is fixed. Returns the message of a file that cannot be read.
    QString openShader(const QString& fragmentFile, const QString& vertexFile = QString());
    // Watches object 6's file (--watch): rewritten on disk and settled, it is loaded again,
    // keeping the camera; a file that does not load then keeps the model before, with the
    // message. From then on what is watched is what object 6 shows: a model or profile opened
    // later (File > Open, a drop) moves the watch to its file.
    void watchModel(const QString& file);
    // The file watched as object 6's (empty when --watch is off).
    [[nodiscard]] QString watchedModel() const { return watched_ ? watched_->file : QString(); }
    // The user shader's part of the status line: which shader, or why it does not build.
    [[nodiscard]] QString shaderStatus() const { return shaderStatus_; }
    // Writes the current object (world space, the hierarchical model flattened) in the format
    // the suffix names: binary PLY, OBJ or binary STL.
    QString exportCurrentObject(const QString& file);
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
    void resizeEvent(QResizeEvent* event) override;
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
    void chooseShader();
    void readShaderFiles();
    void shaderBuilt(const QString& error, const QString& note);
    void fileSettled(const QString& file);
    void reloadModel();
    void chooseExport();
    void chooseRecording();
    void chooseBackground();
    void showKeys();
    void showAbout();
    void showMessage(const QString& message);
    // The message as far as the room the state leaves it shows it (all of it in the tooltip).
    void fitMessage();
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
    QString fullMessage_;  // message_ shows it cut to its room
    QLabel* frameTime_ = nullptr;
    FileWatch* watch_ = nullptr;
    QString shaderFile_;        // the user's fragment shader; empty without one
    QString vertexShaderFile_;  // and vertex shader, if any
    QString shaderStatus_;
    // Object 6's file while --watch is on: a model, or a profile revolved as it was opened.
    struct WatchedModel {
        QString file;
        QString profileAxis;  // empty for a model
        int profileSides = 0;
    };
    // The watch moves to `model`, object 6's new file, when --watch is on.
    void followWithWatch(WatchedModel model);
    std::optional<WatchedModel> watched_;
    // What an OBJ export copies beside it: the opened model's textures (undecoded) and the
    // image File > Open texture chose, which wins over them.
    std::vector<ModelTexture> modelTextures_;
    std::optional<std::filesystem::path> textureFile_;
};

}  // namespace igstudio
