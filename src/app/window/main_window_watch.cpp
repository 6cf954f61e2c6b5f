// The main window's watched files: the user's shader, and object 6's model with --watch.
#include <QFileDialog>
#include <QFileInfo>
#include <cstdio>

#include "app/io/file_watch.hpp"
#include "app/io/model_loading.hpp"
#include "app/io/shader_files.hpp"
#include "app/window/main_window.hpp"
#include "app/window/viewer_widget.hpp"
#include "core/load_error.hpp"
#include "scene/user_shader_look.hpp"

namespace igstudio {

QString MainWindow::openShader(const QString& fragmentFile, const QString& vertexFile) {
    if (!shaderFile_.isEmpty()) {
        watch_->unwatch(shaderFile_);
    }
    if (!vertexShaderFile_.isEmpty()) {
        watch_->unwatch(vertexShaderFile_);
    }
    shaderFile_ = fragmentFile;
    vertexShaderFile_ = vertexFile;
    watch_->watch(fragmentFile);
    if (!vertexFile.isEmpty()) {
        watch_->watch(vertexFile);
    }
    // The shader is seen at once, by the rule --shader follows on the command line.
    if (turnsToPerPixelForUserShader(viewer_.fillStyle())) {
        view_->apply(Action::FillPhongLit);
    }
    readShaderFiles();
    return shaderStatus_.startsWith("your shader: cannot") ? shaderStatus_ : QString();
}

void MainWindow::chooseShader() {
    const QString file = QFileDialog::getOpenFileName(
        this, "Open a fragment shader for the lit styles", lastDirectory(),
        "GLSL fragment shaders (*.frag *.glsl *.fs);;All files (*)");
    if (!file.isEmpty()) {
        openShader(file);
    }
}

void MainWindow::readShaderFiles() {
    try {
        const std::optional<std::string> vertex =
            vertexShaderFile_.isEmpty()
                ? std::nullopt
                : std::optional<std::string>(vertexShaderFile_.toStdString());
        view_->setUserShader(readUserShader(shaderFile_.toStdString(), vertex));
    } catch (const LoadError& error) {
        shaderStatus_ = "your shader: cannot read it: " + QString::fromStdString(error.what());
        fail(QString::fromStdString(error.what()));
        refreshStatus();
    }
}

void MainWindow::shaderBuilt(const QString& error, const QString& note) {
    const QString name = QFileInfo(shaderFile_).fileName();
    if (error.isEmpty()) {
        shaderStatus_ = "your shader: " + name + " (F9: the built-in lighting)";
        showMessage(note.isEmpty() ? "shader " + shaderFile_ + " built" : note.section('\n', 0, 1));
    } else if (error.startsWith("your shader took")) {
        shaderStatus_ = error;
        std::fprintf(stderr, "igstudio: %s\n", qPrintable(error));
        showMessage(error);
    } else {
        // A build error's first line says which shader, the second is the driver's first
        // message, on the user's line; the trial frames' verdict is one line.
        const QString detail = error.contains('\n') ? error.section('\n', 1, 1) : error;
        shaderStatus_ = "your shader: " + detail +
                        (view_->hasGoodUserShader() ? " (the last good shader is drawn)"
                                                    : " (the built-in lighting is drawn)");
        std::fprintf(stderr, "igstudio: %s\n", qPrintable(error.trimmed()));
        showMessage(error.section('\n', 0, 0));
    }
    refreshStatus();
}

void MainWindow::watchModel(const QString& file) {
    if (watched_) {
        followWithWatch({file, QString(), 0});
        return;
    }
    watched_ = WatchedModel{file, QString(), 0};
    watch_->watch(file);
}

void MainWindow::followWithWatch(WatchedModel model) {
    if (!watched_) {
        return;  // --watch is off
    }
    watch_->unwatch(watched_->file);
    watched_ = std::move(model);
    watch_->watch(watched_->file);
}

void MainWindow::fileSettled(const QString& file) {
    const QString absolute = QFileInfo(file).absoluteFilePath();
    if (absolute == QFileInfo(shaderFile_).absoluteFilePath() ||
        (!vertexShaderFile_.isEmpty() &&
         absolute == QFileInfo(vertexShaderFile_).absoluteFilePath())) {
        readShaderFiles();
    } else if (watched_ && absolute == QFileInfo(watched_->file).absoluteFilePath()) {
        reloadModel();
    }
}

void MainWindow::reloadModel() {
    try {
        const std::string file = watched_->file.toStdString();
        LoadedModel model =
            watched_->profileAxis.isEmpty()
                ? loadViewerModel(file)
                : loadProfile(file, watched_->profileAxis.toStdString(), watched_->profileSides);
        viewer_.reloadLoadedModel(std::move(model.mesh), std::move(model.texturedMesh));
        showMessage("reloaded " + watched_->file);
        view_->sceneChanged();
    } catch (const LoadError& error) {
        fail(QString::fromStdString(error.what()) + " (the model before stays)");
    }
}

}  // namespace igstudio
