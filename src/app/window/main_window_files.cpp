// MainWindow's file operations: open, export, screenshot, drag and drop, remembered folders.
#include <QColorDialog>
#include <QDateTime>
#include <QDir>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageReader>
#include <QMimeData>
#include <QSettings>
#include <QStandardPaths>
#include <QUrl>
#include <cstdio>
#include <optional>

#include "app/io/exported_images.hpp"
#include "app/io/image_io.hpp"
#include "app/io/model_loading.hpp"
#include "app/window/main_window.hpp"
#include "app/window/profile_dialog.hpp"
#include "app/window/settings_keys.hpp"
#include "app/window/viewer_widget.hpp"
#include "app/window/window_recorder.hpp"
#include "core/formats/mesh_writers.hpp"
#include "core/formats/model_reader.hpp"
#include "core/formats/output_formats.hpp"
#include "core/load_error.hpp"
#include "core/ply/ply_writer.hpp"
#include "core/write_error.hpp"
#include "scene/flatten.hpp"

namespace igstudio {

namespace {

constexpr const char* kPlyFilter = "PLY files (*.ply)";
constexpr const char* kExportFilter = "PLY (*.ply);;OBJ (*.obj);;STL, binary (*.stl)";

// "*.ply *.obj ..." for the suffixes of `format`, or of every model format.
QString patternsOf(std::optional<ModelFormat> format) {
    QStringList patterns;
    for (const ModelSuffix& known : kModelSuffixes) {
        if (!format || known.format == *format) {
            patterns << "*" + QString::fromLatin1(known.suffix.data(),
                                                  static_cast<qsizetype>(known.suffix.size()));
        }
    }
    return patterns.join(' ');
}

// "Models (*.ply ...);;PLY (*.ply);;...;;All files (*)", from the one suffix table.
QString modelFilter() {
    QString filter = "Models (" + patternsOf(std::nullopt) + ")";
    for (const ModelFormat format : {ModelFormat::Ply, ModelFormat::Obj, ModelFormat::Stl,
                                     ModelFormat::Off, ModelFormat::Gltf}) {
        filter += QString(";;") + modelFormatName(format) + " (" + patternsOf(format) + ")";
    }
    return filter + ";;All files (*)";
}

// By suffix: a dropped file is not read before the drop is accepted.
bool isModel(const QString& file) {
    const QString suffix = QFileInfo(file).suffix();
    return !suffix.isEmpty() && modelFormatOfSuffix(("." + suffix).toStdString()).has_value();
}

// By content, as the texture reader decides: a WEBP named .jpeg is an image.
bool isImage(const QString& file) {
    return !QImageReader::imageFormat(file).isEmpty();
}

// The local files among a drag's URLs that the window can open.
QStringList openableFiles(const QMimeData* data) {
    QStringList files;
    if (data == nullptr || !data->hasUrls()) {
        return files;
    }
    for (const QUrl& url : data->urls()) {
        const QString file = url.toLocalFile();
        if (!file.isEmpty() && (isModel(file) || isImage(file))) {
            files.append(file);
        }
    }
    return files;
}

QString imageFilter() {
    QStringList patterns;
    for (const QByteArray& format : QImageReader::supportedImageFormats()) {
        patterns.append("*." + QString::fromLatin1(format));
    }
    return "Images (" + patterns.join(' ') + ")";
}

}  // namespace

QString MainWindow::fail(const QString& message) {
    showMessage(message);
    std::fprintf(stderr, "igstudio: %s\n", qPrintable(message));
    return message;
}

QString MainWindow::lastDirectory() const {
    return QSettings().value(settings_keys::kLastDirectory, QDir::homePath()).toString();
}

void MainWindow::rememberDirectory(const QString& file) {
    QSettings().setValue(settings_keys::kLastDirectory, QFileInfo(file).absolutePath());
}

QString MainWindow::openModel(const QString& file, bool show, std::future<LoadedModel> loading) {
    try {
        LoadedModel model = loading.valid() ? loading.get() : loadViewerModel(file.toStdString());
        const bool textured = hasUsableTexture(model.textures);
        modelTextures_ = model.textures;
        view_->setModelTextures(std::move(model.textures), model.file);
        viewer_.setLoadedModel(std::move(model.mesh), std::move(model.name),
                               std::move(model.texturedMesh));
        viewer_.useOpenedModelLook(textured);
        if (show) {
            viewer_.apply(Action::ShowLoadedModel);
        }
        const QString hint = viewer_.loadedModelIsProfile()
                                 ? ": a profile, its points joined in order (o revolves it)"
                                 : QString();
        showMessage(model.warnings.empty()
                        ? (show ? "loaded " : "object 6 (press 6): ") + file + hint
                        : QString::fromStdString(model.warnings.front()));
        rememberDirectory(file);
        QSettings().setValue(settings_keys::kLastModel, QFileInfo(file).absoluteFilePath());
        followWithWatch({file, QString(), 0});
        view_->sceneChanged();
        return {};
    } catch (const LoadError& error) {
        return fail(QString::fromStdString(error.what()));
    }
}

QString MainWindow::reopenLastModel() {
    const QString last = QSettings().value(settings_keys::kLastModel).toString();
    if (last.isEmpty()) {
        return {};
    }
    if (!QFileInfo::exists(last)) {
        return fail(last + ": the model opened last is gone (object 6 stays empty)");
    }
    return openModel(last, false);
}

QString MainWindow::openProfile(const QString& file, const QString& axis, int sides) {
    try {
        LoadedModel model = loadProfile(file.toStdString(), axis.toStdString(), sides);
        modelTextures_.clear();
        viewer_.setLoadedModel(std::move(model.mesh), std::move(model.name),
                               std::move(model.texturedMesh));
        viewer_.useOpenedModelLook(false);
        viewer_.apply(Action::ShowLoadedModel);
        showMessage(model.warnings.empty() ? "revolved " + file
                                           : QString::fromStdString(model.warnings.front()));
        rememberDirectory(file);
        followWithWatch({file, axis, sides});
        view_->sceneChanged();
        return {};
    } catch (const LoadError& error) {
        return fail(QString::fromStdString(error.what()));
    }
}

QString MainWindow::openTexture(const QString& file) {
    try {
        view_->setTexture(
            loadImage(file.toStdString(), view_->maxTextureSize(), view_->textureBudget()));
        textureFile_ = file.toStdString();
        showMessage("texture " + file + " (F5-F7 show it)");
        rememberDirectory(file);
        return {};
    } catch (const LoadError& error) {
        return fail(QString::fromStdString(error.what()) + " (the current texture stays)");
    }
}

QString MainWindow::openDroppedFile(const QString& file) {
    if (isModel(file)) {
        return openModel(file);
    }
    if (isImage(file)) {
        return openTexture(file);
    }
    return fail(file + ": not a model (" + patternsOf(std::nullopt).remove('*') +
                ") or an image igstudio can read");
}

QString MainWindow::exportCurrentObject(const QString& file) {
    try {
        Mesh mesh = flattenItems(viewer_.currentObjectItems());
        if (textureFile_) {
            mesh.materialRanges.clear();  // the texture chosen is the image of every triangle
        }
        const std::optional<OutputFormat> format =
            outputFormatOf(file.toStdString(), OutputCommand::Export);
        const std::vector<ModelTexture> none;
        const std::vector<ExportedImage> images =
            format && format->writer == OutputWriter::Obj
                ? imagesToExport(mesh, textureFile_,
                                 viewer_.showsLoadedModel() ? modelTextures_ : none)
                : std::vector<ExportedImage>();
        writeMeshFile(mesh, file.toStdString(), false, images);
        showMessage("exported " + QString::fromStdString(viewer_.objectName()) + " to " + file);
        rememberDirectory(file);
        return {};
    } catch (const std::exception& error) {
        return fail(QString::fromStdString(error.what()));
    }
}

QString MainWindow::saveScreenshot(const QString& directory) {
    QString folder = directory;
    if (folder.isEmpty()) {
        folder = QFileInfo(QDir::currentPath()).isWritable()
                     ? QDir::currentPath()
                     : QStandardPaths::writableLocation(QStandardPaths::PicturesLocation);
    }
    const QString stamp = QDateTime::currentDateTime().toString("yyyyMMdd-HHmmss");
    QString file = QDir(folder).filePath("igstudio-" + stamp + ".png");
    for (int copy = 2; QFileInfo::exists(file); ++copy) {
        file = QDir(folder).filePath(QString("igstudio-%1-%2.png").arg(stamp).arg(copy));
    }
    try {
        saveImage(view_->grabStillFrame(), file.toStdString());
    } catch (const WriteError& error) {
        fail(QString::fromStdString(error.what()) + " (screenshot not saved; the scene is kept)");
        return {};
    }
    showMessage("screenshot saved to " + file);
    return file;
}

QString MainWindow::startRecording(const QString& file) {
    if (const QString problem = recorder_->start(file); !problem.isEmpty()) {
        return fail(problem);
    }
    recordAction_->setText("Stop &video recording");
    return {};
}

QString MainWindow::stopRecording() {
    if (!recorder_->recording()) {
        return {};
    }
    recordAction_->setText("Record &video...");
    if (const QString problem = recorder_->stop(); !problem.isEmpty()) {
        return fail(problem);
    }
    showMessage(
        QString("recorded %1 s to %2").arg(recorder_->seconds(), 0, 'f', 1).arg(recorder_->file()));
    return {};
}

void MainWindow::chooseRecording() {
    if (recorder_->recording()) {
        stopRecording();
        return;
    }
    const QString file = QFileDialog::getSaveFileName(
        this, "Record the view as a video", QDir(lastDirectory()).filePath("igstudio.mp4"),
        "Videos (*.mp4 *.webm *.gif)");
    if (!file.isEmpty()) {
        rememberDirectory(file);
        startRecording(file);
    }
}

void MainWindow::chooseBackground() {
    const glm::vec3 now = viewer_.background();
    const QColor colour =
        QColorDialog::getColor(QColor::fromRgbF(now.x, now.y, now.z), this, "Background colour");
    if (colour.isValid()) {
        viewer_.setBackground(glm::vec3(colour.redF(), colour.greenF(), colour.blueF()));
        view_->sceneChanged();
    }
}

void MainWindow::chooseModel() {
    const QString file =
        QFileDialog::getOpenFileName(this, "Open a model", lastDirectory(), modelFilter());
    if (!file.isEmpty()) {
        openModel(file);
    }
}

void MainWindow::chooseProfile() {
    const QString file = QFileDialog::getOpenFileName(
        this, "Open a profile to revolve (PLY vertices)", lastDirectory(), kPlyFilter);
    if (file.isEmpty()) {
        return;
    }
    if (const auto choice = askRevolution(this)) {
        openProfile(file, choice->axis, choice->sides);
    }
}

void MainWindow::chooseTexture() {
    const QString file =
        QFileDialog::getOpenFileName(this, "Open a texture image", lastDirectory(), imageFilter());
    if (!file.isEmpty()) {
        openTexture(file);
    }
}

void MainWindow::chooseExport() {
    const QString suggested =
        QDir(lastDirectory()).filePath(QString::fromStdString(viewer_.objectName()) + ".ply");
    const QString file = QFileDialog::getSaveFileName(
        this, "Export the current object (PLY, OBJ or STL by suffix)", suggested, kExportFilter);
    if (!file.isEmpty()) {
        exportCurrentObject(file);
    }
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (!openableFiles(event->mimeData()).isEmpty()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QStringList files = openableFiles(event->mimeData());
    if (files.isEmpty()) {
        return;
    }
    event->acceptProposedAction();
    for (const QString& file : files) {
        openDroppedFile(file);
    }
}

}  // namespace igstudio
