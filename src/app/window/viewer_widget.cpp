#include "app/window/viewer_widget.hpp"

#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QResizeEvent>
#include <QScreen>
#include <QWheelEvent>
#include <algorithm>
#include <chrono>
#include <iostream>
#include <sstream>
#include <utility>

#include "app/io/image_io.hpp"
#include "app/io/model_texture_upload.hpp"
#include "app/overlays/help_overlay.hpp"
#include "app/overlays/inspection_box.hpp"
#include "app/overlays/message_panel.hpp"
#include "app/window/qt_key_names.hpp"
#include "render/render_sync.hpp"
#include "render/renderer.hpp"
#include "render/texture.hpp"
#include "scene/key_table.hpp"
#include "scene/replay.hpp"

namespace igstudio {

namespace {

constexpr int kAnimationIntervalMs = 16;
constexpr double kWheelNotch = 120.0;  // angleDelta units per notch
// A wheel turned notch after notch: the view is still once no notch came for this long.
constexpr int kWheelSettleMs = 150;
// How often the status line's "building stand-in..." is brought up to date.
constexpr int kStandInPollMs = 250;
// Of the driver's log, the lines the panel over the view shows (the status line shows the first
// one, stderr all of them): the first errors are the ones to fix first.
constexpr int kProblemLogLines = 5;

}  // namespace

ViewerWidget::ViewerWidget(Viewer& viewer, QWidget* parent)
    : QOpenGLWidget(parent), viewer_(viewer) {
    setFocusPolicy(Qt::StrongFocus);
    setMinimumSize(1, 1);
    animationTimer_.setInterval(kAnimationIntervalMs);
    connect(&animationTimer_, &QTimer::timeout, this, [this] {
        advanceClock();
        // A camera glide ends by itself: the timer stops with it unless animation is on.
        updateAnimationTimer();
        update();
        emit stateChanged();
    });
    wheelSettle_.setSingleShot(true);
    wheelSettle_.setInterval(kWheelSettleMs);
    connect(&wheelSettle_, &QTimer::timeout, this, [this] { update(); });
    standInPoll_.setInterval(kStandInPollMs);
    connect(&standInPoll_, &QTimer::timeout, this, [this] {
        if (viewer_.standInBuildSeconds() == 0.0) {
            standInPoll_.stop();
            // A view moving now draws the stand-in from its next frame on.
            update();
        }
        emit stateChanged();
    });
}

bool ViewerWidget::viewStill() const {
    return grabbingStill_ || (!dragFrom_ && !wheelSettle_.isActive() && !viewer_.moving());
}

QImage ViewerWidget::grabStillFrame() {
    grabbingStill_ = true;
    QImage image = grabFramebuffer();
    grabbingStill_ = false;
    return image;
}

ViewerWidget::~ViewerWidget() {
    releaseGl();
    // ~QOpenGLWidget destroys the context after this object is gone: its aboutToBeDestroyed
    // must not call releaseGl on what is by then only a QOpenGLWidget (UBSan: bad downcast).
    if (context() != nullptr) {
        disconnect(context(), nullptr, this, nullptr);
    }
}

void ViewerWidget::setApplicationActionHandler(std::function<void(Action)> handler) {
    applicationActions_ = std::move(handler);
}

void ViewerWidget::setTexture(const RgbaImage& image, const TextureSampler& sampler) {
    pendingTexture_ = image;
    pendingSampler_ = sampler;
    pendingModelTextures_.reset();
    viewer_.textureChanged();
    update();
}

void ViewerWidget::setModelTextures(std::vector<ModelTexture> textures, std::string file) {
    pendingModelTextures_ = ModelTextures{std::move(textures), std::move(file)};
    viewer_.textureChanged();
    update();
}

int ViewerWidget::textureBudget() {
    return textureBudget(maxTextureSize());
}

int ViewerWidget::textureBudget(int maxTextureSide) const {
    const QScreen* shown = screen();
    const QSize pixels =
        shown != nullptr ? shown->size() * shown->devicePixelRatio() : QSize(width(), height());
    return igstudio::textureBudget(pixels.width(), pixels.height(), maxTextureSide);
}

int ViewerWidget::maxTextureSize() {
    if (context() == nullptr) {
        return igstudio::maxTextureSize();  // its fallback: there is no context to ask yet
    }
    makeCurrent();
    const int side = igstudio::maxTextureSize();
    doneCurrent();
    return side;
}

void ViewerWidget::apply(Action action) {
    viewer_.apply(action);
    changed();
}

void ViewerWidget::sceneChanged() {
    changed();
}

void ViewerWidget::releaseGl() {
    if (renderer_ && context() != nullptr) {
        makeCurrent();
        renderer_.reset();
        doneCurrent();
    }
}

void ViewerWidget::initializeGL() {
    // GL objects must go while their context still exists.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &ViewerWidget::releaseGl,
            Qt::UniqueConnection);
    renderer_ = std::make_unique<Renderer>();
    overlaySize_ = QSize();
    boxShown_.reset();
    problemPanelSize_ = QSize();
    if (goodShader_ && !pendingShader_) {
        pendingShader_ = goodShader_;
    }
}

void ViewerWidget::setUserShader(const UserShaderSource& source) {
    pendingShader_ = source;
    update();
}

void ViewerWidget::buildPendingShader() {
    QString error;
    QString note;
    try {
        note = QString::fromStdString(renderer_->setUserShader(*pendingShader_));
        goodShader_ = pendingShader_;
        userShaderSuspended_ = false;
        setShaderProblem({});
        // An inspection box describes the picture before: its "yours" is the shader before's.
        viewer_.apply(Action::HideInspection);
    } catch (const UserShaderError& failure) {
        error = QString::fromUtf8(failure.what());
        // Its first line names the file and what failed, the rest is the driver's log (on the
        // user's lines); the trial frames' verdict is one line.
        QStringList log = error.split('\n', Qt::SkipEmptyParts);
        const QString heading = log.takeFirst();
        QStringList lines = cutLines(log, kProblemLogLines);
        lines.prepend(heading);
        lines.append(goodShader_ ? "the last good shader is drawn until a save builds"
                                 : "the built-in lighting is drawn until a save builds");
        setShaderProblem(lines);
    }
    pendingShader_.reset();
    emit shaderBuilt(error, note);
}

void ViewerWidget::setShaderProblem(QStringList lines) {
    shaderProblem_ = std::move(lines);
    problemPanelSize_ = QSize();
}

void ViewerWidget::resizeEvent(QResizeEvent* event) {
    resizing_ = true;
    QOpenGLWidget::resizeEvent(event);
    resizing_ = false;
}

void ViewerWidget::paintGL() {
    if (!renderer_) {
        return;
    }
    // QOpenGLWidget paints at once on every resize, and sizes come in runs: the window's first
    // layout settles in two (the status line wraps once its width is known), a dragged window
    // edge sends many. A big model's frame takes a second, so the resize only clears the new
    // framebuffer, and one frame is drawn when the event loop has done resizing, before the
    // window is next shown on screen.
    const qreal ratio = devicePixelRatioF();
    const int width = static_cast<int>(this->width() * ratio);
    const int height = static_cast<int>(this->height() * ratio);
    if (resizing_) {
        Renderer::clear(viewer_.background(), width, height, defaultFramebufferObject());
        update();
        return;
    }
    const auto start = std::chrono::steady_clock::now();
    if (pendingTexture_) {
        renderer_->setTexture(*pendingTexture_, pendingSampler_);
        renderer_->setMaterialTextures({});
        pendingTexture_.reset();
    }
    if (pendingShader_) {
        buildPendingShader();
    }
    uploadModelTexturesWhenShown(
        pendingModelTextures_, viewer_.fillStyle(), *renderer_, igstudio::maxTextureSize(),
        textureBudget(igstudio::maxTextureSize()), [this](const std::string& warning) {
            emit textureWarning(QString::fromStdString(warning));
        });
    viewer_.setViewportSize(width, height);
    if (viewer_.helpVisible() && overlaySize_ != QSize(width, height)) {
        renderer_->setOverlay(drawHelpOverlay(width, height, ratio));
        overlaySize_ = QSize(width, height);
    }
    if (problemPanelSize_ != QSize(width, height)) {
        if (shaderProblem_.isEmpty()) {
            renderer_->clearMessagePanel();
        } else {
            const MessagePanel panel = drawMessagePanel(shaderProblem_, width, height, ratio);
            renderer_->setMessagePanel(panel.image, panel.left, panel.top);
        }
        problemPanelSize_ = QSize(width, height);
    }
    const std::optional<InspectedPixel>& inspected = viewer_.inspectedPixel();
    if (inspected && inspected != boxShown_) {
        const InspectionBox box =
            drawInspectionBox(inspected->line, inspected->x, inspected->y, width, height, ratio);
        renderer_->setInspectionBox(box.image, box.left, box.top);
        boxShown_ = inspected;
    }
    lastFrameAntialiased_ = viewStill();
    renderer_->setAntialiasing(lastFrameAntialiased_);
    Frame frame = viewer_.buildFrame();
    // Judged on the last full-detail frame: a stand-in frame is fast whatever the model costs.
    frame.coarse = !lastFrameAntialiased_ && lastFullFrameMilliseconds_ > frameBudgetMilliseconds_;
    lastFrameUsedStandIn_ =
        frame.coarse && std::any_of(frame.items.begin(), frame.items.end(),
                                    [](const DrawItem& item) { return item.standIn != nullptr; });
    const bool userFrame = renderer_->hasUserShader() && frame.userShader &&
                           !userShaderSuspended_ && isLit(frame.style);
    frame.userShader = userFrame;
    renderer_->render(frame, width, height, defaultFramebufferObject());
    // The frame is timed to its end on the GPU: llvmpipe draws when the commands are flushed.
    waitForGpu();
    // After the frame: a model's stand-in is built once its first picture is on screen, not
    // on the cores that picture needs.
    viewer_.requestStandIns();
    if (viewer_.standInBuildSeconds() > 0.0 && !standInPoll_.isActive()) {
        standInPoll_.start();
    }
    for (const std::string& error : renderer_->takeErrors()) {
        glErrors_.append(QString::fromStdString(error));
    }
    ++framesDrawn_;
    lastFrameMilliseconds_ =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (!lastFrameUsedStandIn_) {
        lastFullFrameMilliseconds_ = lastFrameMilliseconds_;
    }
    if (!userFrame && !lastFrameUsedStandIn_) {
        lastBuiltInFrameMilliseconds_ = lastFrameMilliseconds_;
    }
    // The trial frames passed, but this view (a big window) makes the shader too slow to use:
    // the built-in lighting is drawn until the shader is built again. A model whose frames are
    // slow whatever the shader (a big one on llvmpipe) keeps it, unless it is far slower still.
    if (userFrame && lastFrameMilliseconds_ > userShaderFrameLimitMilliseconds_ &&
        lastFrameMilliseconds_ > userShaderTimesBuiltIn_ * lastBuiltInFrameMilliseconds_) {
        userShaderSuspended_ = true;
        viewer_.apply(Action::HideInspection);
        const QString took =
            QString("your shader took %1 ms for a frame, over the %2 ms a frame may take")
                .arg(lastFrameMilliseconds_, 0, 'f', 0)
                .arg(userShaderFrameLimitMilliseconds_, 0, 'f', 0);
        const QString drawn = "the built-in lighting is drawn until it is saved again";
        const QString file =
            goodShader_ ? QString::fromStdString(goodShader_->fragmentFile) : QString();
        setShaderProblem({"shader " + file + " is too slow to draw in this view:", took, drawn});
        emit shaderBuilt(took + ": " + drawn, {});
        update();
    }
}

void ViewerWidget::changed() {
    updateAnimationTimer();
    update();
    emit stateChanged();
}

void ViewerWidget::advanceClock() {
    const double seconds = static_cast<double>(clock_.restart()) / 1000.0;
    viewer_.advanceTime(seconds);
}

void ViewerWidget::updateAnimationTimer() {
    if (viewer_.moving() && !animationTimer_.isActive()) {
        clock_.start();
        animationTimer_.start();
    } else if (!viewer_.moving() && animationTimer_.isActive()) {
        animationTimer_.stop();
    }
}

void ViewerWidget::keyPressEvent(QKeyEvent* event) {
    const std::string name = keyNameOf(*event);
    const KeyBinding* binding = name.empty() ? nullptr : findKeyBinding(name);
    if (binding == nullptr) {
        QOpenGLWidget::keyPressEvent(event);
        return;
    }
    if (binding->action == Action::SaveScreenshot || binding->action == Action::OpenModel) {
        if (applicationActions_) {
            applicationActions_(binding->action);
        }
        return;
    }
    viewer_.apply(binding->action);
    // A key held down (orbiting with an arrow key, say) moves the view as a turning wheel does.
    if (event->isAutoRepeat()) {
        wheelSettle_.start();
    }
    changed();
}

void ViewerWidget::mousePressEvent(QMouseEvent* event) {
    // Left drag orbits; Shift + left drag and middle drag pan (as in most 3D viewers).
    if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
        dragFrom_ = event->position();
        dragButton_ = event->button();
        panning_ =
            event->button() == Qt::MiddleButton || (event->modifiers() & Qt::ShiftModifier) != 0;
    }
}

void ViewerWidget::mouseMoveEvent(QMouseEvent* event) {
    if (!dragFrom_ || (event->buttons() & dragButton_) == 0) {
        return;
    }
    const QPointF delta = (event->position() - *dragFrom_) * devicePixelRatioF();
    dragFrom_ = event->position();
    if (panning_) {
        viewer_.pan(delta.x(), delta.y());
    } else {
        viewer_.drag(delta.x(), delta.y());
    }
    changed();
}

void ViewerWidget::mouseReleaseEvent(QMouseEvent* event) {
    if (dragFrom_ && event->button() == dragButton_) {
        dragFrom_.reset();
        update();  // still now: the anti-aliased frame
    } else if (event->button() == Qt::RightButton) {
        if ((event->modifiers() & Qt::ControlModifier) != 0) {
            inspectAt(event->position().toPoint());
        } else {
            pickAt(event->position().toPoint());
        }
    }
}

void ViewerWidget::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / kWheelNotch;
    if (notches != 0.0) {
        viewer_.wheel(notches);
        wheelSettle_.start();
        changed();
    }
    event->accept();
}

void ViewerWidget::pickAt(const QPoint& position) {
    if (renderer_) {
        emit pickReported(replayAt(InputEvent::Kind::Pick, position));
        changed();
    }
}

void ViewerWidget::inspectAt(const QPoint& position) {
    if (renderer_) {
        const QString line = replayAt(InputEvent::Kind::Inspect, position);
        // The seed's equation is printed for the student, as `render --keys inspect:X,Y` does.
        std::cout << line.toStdString() << std::endl;
        emit inspectReported(line);
        changed();
    }
}

QString ViewerWidget::replayAt(InputEvent::Kind kind, const QPoint& position) {
    const qreal ratio = devicePixelRatioF();
    const int width = static_cast<int>(this->width() * ratio);
    const int height = static_cast<int>(this->height() * ratio);
    viewer_.setViewportSize(width, height);
    InputEvent event;
    event.kind = kind;
    event.x = position.x() * ratio;
    event.y = position.y() * ratio;
    makeCurrent();
    std::ostringstream line;
    handleEvent(
        viewer_, event,
        [&](const Frame& frame, int x, int y) {
            return renderer_->pick(frame, width, height, x, y, defaultFramebufferObject());
        },
        line,
        [&](const Frame& frame, int x, int y) -> std::optional<glm::vec3> {
            // A shader over the frame limit is not drawn: the view shows the built-in lighting.
            if (userShaderSuspended_) {
                return std::nullopt;
            }
            return renderer_->userShaderPixel(frame, width, height, x, y,
                                              defaultFramebufferObject());
        });
    doneCurrent();
    std::string text = line.str();
    if (!text.empty() && text.back() == '\n') {
        text.pop_back();
    }
    return QString::fromStdString(text);
}

}  // namespace igstudio
