#include "app/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QImageReader>
#include <QMenuBar>
#include <QMimeData>
#include <QStatusBar>
#include <QUrl>

#include "app/image_io.hpp"
#include "app/model_loading.hpp"
#include "app/viewer_widget.hpp"
#include "core/load_error.hpp"
#include "scene/status_text.hpp"

namespace igstudio {

namespace {

enum class DroppedKind { Model, Image, Unknown };

DroppedKind kindOf(const QString& file) {
    const QByteArray suffix = QFileInfo(file).suffix().toLower().toLatin1();
    if (suffix == "ply") {
        return DroppedKind::Model;
    }
    return QImageReader::supportedImageFormats().contains(suffix) ? DroppedKind::Image
                                                                  : DroppedKind::Unknown;
}

// The first local file of a drag, if any.
QString droppedFile(const QMimeData* mime) {
    if (mime == nullptr) {
        return {};
    }
    for (const QUrl& url : mime->urls()) {
        if (url.isLocalFile()) {
            return url.toLocalFile();
        }
    }
    return {};
}

QString imageFilter() {
    QStringList patterns;
    for (const QByteArray& format : QImageReader::supportedImageFormats()) {
        patterns << "*." + QString::fromLatin1(format);
    }
    return "Images (" + patterns.join(' ') + ")";
}

}  // namespace

MainWindow::MainWindow() {
    setWindowTitle("igstudio");
    view_ = new ViewerWidget(viewer_, this);
    setCentralWidget(view_);
    status_ = new QLabel(this);
    message_ = new QLabel(this);
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(message_);
    buildMenus();
    connect(view_, &ViewerWidget::stateChanged, this, &MainWindow::refreshStatus);
    connect(view_, &ViewerWidget::pickReported, this, &MainWindow::showMessage);
    view_->setApplicationActionHandler([this](Action action) {
        if (action == Action::OpenModel) {
            chooseModel();
        }
    });
    setAcceptDrops(true);
    resize(1024, 768);
    refreshStatus();
    view_->setFocus();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu("&File");
    QAction* open = file->addAction("&Open model...");
    open->setShortcut(QKeySequence::Open);
    connect(open, &QAction::triggered, this, &MainWindow::chooseModel);
    QAction* openTextureAction = file->addAction("Open &texture...");
    connect(openTextureAction, &QAction::triggered, this, &MainWindow::chooseTexture);
    file->addSeparator();
    QAction* quit = file->addAction("&Quit");
    quit->setShortcut(QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &QWidget::close);

    QMenu* viewMenu = menuBar()->addMenu("&View");
    QAction* axes = viewMenu->addAction("&Axes");
    axes->setCheckable(true);
    axes->setChecked(viewer_.axesVisible());
    connect(axes, &QAction::toggled, this, [this](bool on) {
        viewer_.setAxesVisible(on);
        view_->update();
    });
}

QString MainWindow::statusLine() const {
    return status_->text();
}

void MainWindow::refreshStatus() {
    status_->setText(QString::fromStdString(statusText(viewer_)));
}

void MainWindow::showMessage(const QString& message) {
    message_->setText(message);
}

void MainWindow::chooseModel() {
    const QString file =
        QFileDialog::getOpenFileName(this, "Open a PLY model", QString(), "PLY models (*.ply)");
    if (!file.isEmpty()) {
        openModel(file);
    }
}

QString MainWindow::openModel(const QString& file) {
    try {
        LoadedModel model = loadModel(file.toStdString());
        viewer_.setLoadedModel(std::move(model.mesh), std::move(model.name));
        viewer_.apply(Action::ShowLoadedModel);
        showMessage(model.warnings.empty() ? "loaded " + file
                                           : QString::fromStdString(model.warnings.front()));
        view_->update();
        refreshStatus();
        return {};
    } catch (const LoadError& error) {
        const QString message = QString::fromStdString(error.what());
        showMessage(message);
        fprintf(stderr, "igstudio: %s\n", error.what());
        return message;
    }
}

void MainWindow::chooseTexture() {
    const QString file =
        QFileDialog::getOpenFileName(this, "Open a texture image", QString(), imageFilter());
    if (!file.isEmpty()) {
        openTexture(file);
    }
}

QString MainWindow::openTexture(const QString& file) {
    try {
        view_->setTexture(loadImage(file.toStdString()));
        showMessage("texture " + file);
        return {};
    } catch (const LoadError& error) {
        const QString message =
            QString::fromStdString(error.what()) + " (the current texture stays)";
        showMessage(message);
        fprintf(stderr, "igstudio: %s\n", qPrintable(message));
        return message;
    }
}

QString MainWindow::openDroppedFile(const QString& file) {
    switch (kindOf(file)) {
        case DroppedKind::Model:
            return openModel(file);
        case DroppedKind::Image:
            return openTexture(file);
        case DroppedKind::Unknown:
            break;
    }
    const QString message = file + ": not a PLY model (.ply) or an image igstudio can read";
    showMessage(message);
    return message;
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    if (!droppedFile(event->mimeData()).isEmpty()) {
        event->acceptProposedAction();
    }
}

void MainWindow::dropEvent(QDropEvent* event) {
    const QString file = droppedFile(event->mimeData());
    if (file.isEmpty()) {
        return;
    }
    event->acceptProposedAction();
    openDroppedFile(file);
}

}  // namespace igstudio
