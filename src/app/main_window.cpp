#include "app/main_window.hpp"

#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QMenuBar>
#include <QStatusBar>

#include "app/model_loading.hpp"
#include "app/viewer_widget.hpp"
#include "core/load_error.hpp"
#include "scene/status_text.hpp"

namespace igstudio {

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

}  // namespace igstudio
