#include "app/window/main_window.hpp"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QDialog>
#include <QFontDatabase>
#include <QMenuBar>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QResizeEvent>
#include <QSettings>
#include <QSignalBlocker>
#include <QStatusBar>
#include <QVBoxLayout>
#include <algorithm>

#include "app/io/file_watch.hpp"
#include "app/window/control_panel.hpp"
#include "app/window/settings_check.hpp"
#include "app/window/settings_keys.hpp"
#include "app/window/viewer_widget.hpp"
#include "app/window/window_recorder.hpp"
#include "scene/status_text.hpp"

namespace igstudio {

MainWindow::MainWindow() {
    const QString settingsProblem = setAsideUnreadableSettings();
    setWindowTitle("igstudio");
    setAcceptDrops(true);
    view_ = new ViewerWidget(viewer_, this);
    setCentralWidget(view_);
    panel_ = new ControlPanel(viewer_, this);
    addDockWidget(Qt::RightDockWidgetArea, panel_);
    recorder_ = new WindowRecorder(view_, this);
    status_ = new QLabel(this);
    // The whole state is one long line: on a narrow window it wraps rather than being cut.
    status_->setWordWrap(true);
    frameTime_ = new QLabel(this);
    message_ = new QLabel(this);
    message_->setObjectName("message");
    statusBar()->addWidget(status_, 1);
    statusBar()->addPermanentWidget(message_);
    statusBar()->addPermanentWidget(frameTime_);
    // The view is resized, and so drawn again at once, whenever the status bar changes size: a
    // second full frame of a big model. The frame time keeps one width, and the bar the height
    // of two lines, so that a new frame time or a wrap does not move the view.
    frameTime_->setMinimumWidth(
        frameTime_->fontMetrics().horizontalAdvance("frame 00000.0 ms, stand-in"));
    // The bar keeps that height: a long message (an inspect line is hundreds of characters) is
    // cut to the room the state's line leaves (fitMessage), and on a window too narrow for the
    // state in two lines the rest of it is in the tooltip.
    statusBar()->setFixedHeight(2 * status_->fontMetrics().lineSpacing() +
                                statusBar()->sizeHint().height() -
                                status_->fontMetrics().lineSpacing());
    buildMenus();
    connect(view_, &ViewerWidget::stateChanged, this, &MainWindow::refreshStatus);
    connect(view_, &ViewerWidget::stateChanged, panel_, &ControlPanel::refresh);
    connect(view_, &QOpenGLWidget::frameSwapped, this, &MainWindow::refreshStatus);
    connect(view_, &ViewerWidget::pickReported, this, &MainWindow::showMessage);
    connect(view_, &ViewerWidget::inspectReported, this, &MainWindow::showMessage);
    connect(view_, &ViewerWidget::textureWarning, this, &MainWindow::showMessage);
    connect(panel_, &ControlPanel::changed, view_, &ViewerWidget::sceneChanged);
    watch_ = new FileWatch(this);
    connect(watch_, &FileWatch::settled, this, &MainWindow::fileSettled);
    connect(view_, &ViewerWidget::shaderBuilt, this, &MainWindow::shaderBuilt);
    connect(recorder_, &WindowRecorder::frameRecorded, this, [this] {
        showMessage(QString("recording %1 s to %2")
                        .arg(recorder_->seconds(), 0, 'f', 1)
                        .arg(recorder_->file()));
    });
    connect(recorder_, &WindowRecorder::failed, this, [this](const QString& message) {
        recordAction_->setText("Record &video...");
        fail(message);
    });
    view_->setApplicationActionHandler([this](Action action) {
        if (action == Action::OpenModel) {
            chooseModel();
        } else if (action == Action::SaveScreenshot) {
            saveScreenshot();
        }
    });
    resize(1180, 800);
    const QSettings settings;
    restoreGeometry(settings.value(settings_keys::kGeometry).toByteArray());
    restoreState(settings.value(settings_keys::kWindowState).toByteArray());
    refreshStatus();
    if (!settingsProblem.isEmpty()) {
        fail(settingsProblem);
    }
    view_->setFocus();
}

MainWindow::~MainWindow() = default;

void MainWindow::closeEvent(QCloseEvent* event) {
    stopRecording();  // a recording in progress is kept, finished, not lost
    QSettings settings;
    settings.setValue(settings_keys::kGeometry, saveGeometry());
    settings.setValue(settings_keys::kWindowState, saveState());
    QMainWindow::closeEvent(event);
}

void MainWindow::buildMenus() {
    buildFileMenu();
    buildViewMenu();
    buildHelpMenu();
}

void MainWindow::buildFileMenu() {
    QMenu* file = menuBar()->addMenu("&File");
    file->setObjectName("fileMenu");
    const auto add = [&](const char* name, const QString& text, auto slot) {
        QAction* action = file->addAction(text);
        action->setObjectName(name);
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    add("openModel", "&Open model...", &MainWindow::chooseModel)->setShortcut(QKeySequence::Open);
    add("openProfile", "Open &profile...", &MainWindow::chooseProfile);
    add("openTexture", "Open &texture...", &MainWindow::chooseTexture);
    add("openShader", "Open s&hader...", &MainWindow::chooseShader);
    file->addSeparator();
    add("exportCurrentObject", "&Export (PLY, OBJ, STL)...", &MainWindow::chooseExport);
    add("saveScreenshot", "Save &screenshot", [this] {
        saveScreenshot();
    })->setShortcut(QKeySequence(Qt::Key_F12));
    recordAction_ = add("recordVideo", "Record &video...", &MainWindow::chooseRecording);
    file->addSeparator();
    add("quit", "&Quit", &QWidget::close)->setShortcut(QKeySequence::Quit);
}

void MainWindow::buildViewMenu() {
    QMenu* viewMenu = menuBar()->addMenu("&View");
    viewMenu->setObjectName("viewMenu");
    QAction* axes = viewMenu->addAction("&Axes");
    axes->setObjectName("axes");
    axes->setCheckable(true);
    axes->setChecked(viewer_.axesVisible());
    connect(axes, &QAction::toggled, this, [this](bool on) {
        viewer_.setAxesVisible(on);
        view_->sceneChanged();
    });
    QAction* background = viewMenu->addAction("&Background colour...");
    background->setObjectName("backgroundColour");
    connect(background, &QAction::triggered, this, &MainWindow::chooseBackground);
    buildUpAxisMenu(*viewMenu);
    QAction* reset = viewMenu->addAction("&Reset view\tHome");
    reset->setObjectName("resetView");
    reset->setToolTip("The camera as showing the object left it (Home)");
    connect(reset, &QAction::triggered, this, [this] { view_->apply(Action::ResetView); });
    buildHowItWorksItems(*viewMenu);
    QAction* panel = panel_->toggleViewAction();
    panel->setText("&Panel");
    panel->setObjectName("panel");
    viewMenu->addAction(panel);
    helpAction_ = viewMenu->addAction("&Help overlay");
    helpAction_->setObjectName("helpOverlay");
    helpAction_->setCheckable(true);
    connect(helpAction_, &QAction::toggled, this, [this](bool on) {
        if (viewer_.helpVisible() != on) {
            view_->apply(Action::ToggleHelp);
        }
    });
}

void MainWindow::buildHowItWorksItems(QMenu& viewMenu) {
    viewMenu.addSeparator();
    // Not checkable: one item steps through the three states as the key does; its text says
    // which is shown.
    normalsAction_ = viewMenu.addAction("&Normals");
    normalsAction_->setObjectName("normalsView");
    connect(normalsAction_, &QAction::triggered, this,
            [this] { view_->apply(Action::CycleNormals); });
    const auto toggle = [&](const char* name, const QString& text, Action action,
                            bool (Viewer::*visible)() const) {
        QAction* item = viewMenu.addAction(text);
        item->setObjectName(name);
        item->setCheckable(true);
        connect(item, &QAction::toggled, this, [this, action, visible](bool on) {
            if ((viewer_.*visible)() != on) {
                view_->apply(action);
            }
        });
        return item;
    };
    pickBufferAction_ = toggle("pickBufferView", "&Pick buffer\tB", Action::TogglePickBuffer,
                               &Viewer::pickBufferVisible);
    framesAction_ =
        toggle("framesView", "&Frames\tG", Action::ToggleFrames, &Viewer::framesVisible);
    viewMenu.addSeparator();
}

void MainWindow::buildUpAxisMenu(QMenu& viewMenu) {
    // The choice lives in the viewer, so it holds for every model opened while the program runs;
    // it is not a setting: the next model of another session may come from another modeller.
    QMenu* upMenu = viewMenu.addMenu("&Up axis");
    upMenu->setObjectName("upAxisMenu");
    auto* group = new QActionGroup(upMenu);
    group->setExclusive(true);
    for (const UpAxis axis : kUpAxes) {
        const QString name = QString::fromUtf8(upAxisName(axis).data(),
                                               static_cast<qsizetype>(upAxisName(axis).size()));
        QAction* item = upMenu->addAction(name);
        item->setObjectName("up" + name);
        item->setCheckable(true);
        item->setChecked(viewer_.upAxis() == axis);
        group->addAction(item);
        connect(item, &QAction::triggered, this, [this, axis] {
            viewer_.setUpAxis(axis);
            view_->sceneChanged();
        });
    }
}

void MainWindow::buildHelpMenu() {
    QMenu* help = menuBar()->addMenu("&Help");
    help->setObjectName("helpMenu");
    QAction* keys = help->addAction("&Keys");
    keys->setObjectName("keys");
    connect(keys, &QAction::triggered, this, &MainWindow::showKeys);
    QAction* about = help->addAction("&About igstudio");
    about->setObjectName("about");
    connect(about, &QAction::triggered, this, &MainWindow::showAbout);
}

void MainWindow::showKeys() {
    if (keysDialog_ == nullptr) {
        keysDialog_ = new QDialog(this);
        keysDialog_->setObjectName("keysDialog");
        keysDialog_->setWindowTitle("igstudio keys");
        auto* text = new QPlainTextEdit(QString::fromStdString(helpText()), keysDialog_);
        text->setReadOnly(true);
        text->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
        auto* layout = new QVBoxLayout(keysDialog_);
        layout->addWidget(text);
        keysDialog_->resize(560, 640);
    }
    keysDialog_->show();
    keysDialog_->raise();
}

void MainWindow::showAbout() {
    auto* box = new QMessageBox(QMessageBox::Information, "About igstudio",
                                QString("igstudio %1\n\nA computer-graphics teaching viewer: "
                                        "simple objects, PLY models, solids of revolution, a "
                                        "hierarchical model, lighting, textures and picking.")
                                    .arg(IGSTUDIO_VERSION),
                                QMessageBox::Ok, this);
    box->setObjectName("aboutBox");
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
}

QString MainWindow::statusLine() const {
    return status_->text();
}

QString MainWindow::frameTimeText() const {
    return frameTime_->text();
}

QString MainWindow::message() const {
    return fullMessage_;
}

void MainWindow::refreshStatus() {
    QString status = QString::fromStdString(statusText(viewer_));
    if (!shaderStatus_.isEmpty()) {
        status += " | " + (viewer_.userShaderShown() ? shaderStatus_
                                                     : "the built-in lighting (F9: your shader)");
    }
    status_->setText(status);
    status_->setToolTip(status);
    fitMessage();
    frameTime_->setText(QString("frame %1 ms%2")
                            .arg(view_->lastFrameMilliseconds(), 0, 'f', 1)
                            .arg(view_->lastFrameUsedStandIn() ? ", stand-in" : ""));
    const QSignalBlocker block(helpAction_);
    helpAction_->setChecked(viewer_.helpVisible());
    static constexpr const char* kNormalsNames[] = {"off", "face", "vertex"};
    normalsAction_->setText(
        QString("&Normals: %1\tN").arg(kNormalsNames[static_cast<int>(viewer_.normalsView())]));
    const QSignalBlocker blockPickBuffer(pickBufferAction_);
    pickBufferAction_->setChecked(viewer_.pickBufferVisible());
    const QSignalBlocker blockFrames(framesAction_);
    framesAction_->setChecked(viewer_.framesVisible());
}

void MainWindow::showMessage(const QString& message) {
    fullMessage_ = message;
    message_->setToolTip(message);
    fitMessage();
}

void MainWindow::fitMessage() {
    // The state's line keeps the room it needs to wrap into the bar's two lines (half its
    // length, and some slack for the words that do not fill a line); the message has the rest.
    const QFontMetrics metrics = status_->fontMetrics();
    const int statusRoom =
        metrics.horizontalAdvance(status_->text()) / 2 + 16 * metrics.averageCharWidth();
    const int room = std::max(12 * metrics.averageCharWidth(),
                              statusBar()->width() - frameTime_->width() - statusRoom);
    message_->setText(message_->fontMetrics().elidedText(fullMessage_, Qt::ElideRight, room));
}

void MainWindow::resizeEvent(QResizeEvent* event) {
    QMainWindow::resizeEvent(event);
    fitMessage();
}

}  // namespace igstudio
