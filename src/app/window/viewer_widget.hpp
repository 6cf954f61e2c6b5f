#pragma once

#include <QElapsedTimer>
#include <QImage>
#include <QOpenGLWidget>
#include <QTimer>
#include <functional>
#include <memory>
#include <optional>

#include "app/io/model_loading.hpp"
#include "core/texture_sampler.hpp"
#include "render/image.hpp"
#include "render/user_shader.hpp"
#include "scene/actions.hpp"
#include "scene/viewer.hpp"

namespace igstudio {

class Renderer;

// The 3D view. It owns only GL-side state (the Renderer); the scene lives in the Viewer, and
// every key and mouse event is forwarded to it.
class ViewerWidget : public QOpenGLWidget {
    Q_OBJECT

  public:
    explicit ViewerWidget(Viewer& viewer, QWidget* parent = nullptr);
    ~ViewerWidget() override;

    // Application actions (open, screenshot) that the viewer does not carry out itself.
    void setApplicationActionHandler(std::function<void(Action)> handler);
    // The user's shader for the lit styles, built before the next frame (the GL context is
    // current only there): shaderBuilt tells how it went. One that does not build leaves the
    // last good one drawing.
    void setUserShader(const UserShaderSource& source);
    // The texture of the textured styles; it replaces a model's textures.
    void setTexture(const RgbaImage& image, const TextureSampler& sampler = {});
    // A loaded model's textures (`file` the model's), decoded when a frame first shows a
    // textured style; a texture that cannot be read is named in textureWarning.
    void setModelTextures(std::vector<ModelTexture> textures, std::string file);
    // The largest texture side this widget's GL context takes (loadImage's size limit).
    [[nodiscard]] int maxTextureSize();
    // The longest side a texture is decoded at here (textureBudget for the screen's size: the
    // window may be made as large as its screen).
    // Whether a shader of the user's has built since the file was opened: it draws while a
    // later save does not build.
    [[nodiscard]] bool hasGoodUserShader() const { return goodShader_.has_value(); }
    [[nodiscard]] int textureBudget();
    // Applies a scene action as its key would (menus and the panel use it).
    void apply(Action action);
    // The Viewer was changed from outside (the panel, a loaded file): redraw, restart or stop
    // the animation clock, and emit stateChanged.
    void sceneChanged();
    // Right-button release at a widget pixel (logical coordinates): the pick.
    void pickAt(const QPoint& position);
    // Ctrl + right-button release there: inspect the pixel (scene/pixel_inspection.hpp). The
    // line goes to stdout, to inspectReported and into a box over the view.
    void inspectAt(const QPoint& position);
    // Frames drawn so far (for tests and the status line).
    [[nodiscard]] int framesDrawn() const { return framesDrawn_; }
    [[nodiscard]] double lastFrameMilliseconds() const { return lastFrameMilliseconds_; }
    [[nodiscard]] QStringList glErrors() const { return glErrors_; }
    // Whether the clock is running: animation on, or the camera gliding to a picked object.
    [[nodiscard]] bool clockRunning() const { return animationTimer_.isActive(); }
    // Whether the view is still, so frames are drawn anti-aliased: no drag in progress, no wheel
    // turned and no held key repeated in the last 150 ms, no animation or camera glide.
    // Anti-aliasing costs 2-6x a frame on llvmpipe (docs/performance.md), so moving frames are
    // drawn without it and the view is redrawn anti-aliased as soon as it is still.
    [[nodiscard]] bool viewStill() const;
    // The current frame drawn anti-aliased whatever the view does (screenshots).
    [[nodiscard]] QImage grabStillFrame();
    // Whether the last frame was drawn anti-aliased.
    [[nodiscard]] bool lastFrameAntialiased() const { return lastFrameAntialiased_; }
    // Whether the last frame drew a stand-in: frames drawn while the view is not still, after
    // a full-detail frame that took longer than the frame budget, draw each big mesh's
    // simplified stand-in once it is built (Frame::coarse).
    [[nodiscard]] bool lastFrameUsedStandIn() const { return lastFrameUsedStandIn_; }
    // The time of the last frame drawn in full detail, which decides the next moving frame.
    [[nodiscard]] double lastFullFrameMilliseconds() const { return lastFullFrameMilliseconds_; }
    // 30 ms by default; tests set 0 so that any model with a stand-in uses it when moving.
    void setFrameBudgetMilliseconds(double budget) { frameBudgetMilliseconds_ = budget; }
    // A frame drawn with the user's shader that takes longer than `limit` (2 s by default) and
    // `timesBuiltIn` times the last frame drawn with the built-in lighting (3 by default) makes
    // the view draw the built-in lighting instead, until the shader is built again. Tests set 0
    // and 0: every frame is over.
    void setUserShaderFrameLimit(double limit, double timesBuiltIn) {
        userShaderFrameLimitMilliseconds_ = limit;
        userShaderTimesBuiltIn_ = timesBuiltIn;
    }
    // The lines of the panel drawn over the view while the user's shader does not build (or
    // was too slow for a frame): which file and what went wrong, the driver's messages on the
    // user's lines, what is drawn meanwhile. Empty when there is none: a shader that builds
    // clears it.
    [[nodiscard]] const QStringList& shaderProblem() const { return shaderProblem_; }

  signals:
    void stateChanged();
    void pickReported(const QString& line);
    void inspectReported(const QString& line);
    // After setUserShader: `error` the message of a shader that did not build (the last good
    // one still draws), else empty; `note` what UserPrograms::note says.
    void shaderBuilt(const QString& error, const QString& note);
    void textureWarning(const QString& message);

  protected:
    void initializeGL() override;
    void resizeEvent(QResizeEvent* event) override;
    void paintGL() override;
    void keyPressEvent(QKeyEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;

  private:
    // textureBudget() for a known GL limit: asking the context would make it current.
    [[nodiscard]] int textureBudget(int maxTextureSide) const;
    // Replays one pick or inspect event at a widget pixel, as `--keys` would; returns its line.
    QString replayAt(InputEvent::Kind kind, const QPoint& position);
    void releaseGl();
    void updateAnimationTimer();
    void changed();
    void advanceClock();
    void buildPendingShader();
    // Shows `lines` in the panel over the view from the next frame on; no panel when empty.
    void setShaderProblem(QStringList lines);

    Viewer& viewer_;
    std::unique_ptr<Renderer> renderer_;
    std::optional<RgbaImage> pendingTexture_;
    std::optional<UserShaderSource> pendingShader_;
    // The shader that built last, built again if the GL context is made anew.
    std::optional<UserShaderSource> goodShader_;
    TextureSampler pendingSampler_;
    std::optional<ModelTextures> pendingModelTextures_;
    QSize overlaySize_;                       // of the help overlay image the renderer holds
    std::optional<InspectedPixel> boxShown_;  // the inspection the renderer's box shows
    QStringList shaderProblem_;
    QSize problemPanelSize_;  // of the view the renderer's panel was drawn for; none: not drawn
    std::function<void(Action)> applicationActions_;
    QTimer animationTimer_;
    QElapsedTimer clock_;
    // Runs from a wheel notch or a held key's repeat until the view counts as still again.
    QTimer wheelSettle_;
    QTimer standInPoll_;  // runs while a stand-in builds, for the status line's progress
    std::optional<QPointF> dragFrom_;
    bool lastFrameAntialiased_ = false;
    bool grabbingStill_ = false;
    bool resizing_ = false;  // within resizeEvent, which paints at once
    Qt::MouseButton dragButton_ = Qt::NoButton;
    bool panning_ = false;  // the drag under way pans instead of orbiting
    int framesDrawn_ = 0;
    double lastFrameMilliseconds_ = 0.0;
    double lastFullFrameMilliseconds_ = 0.0;
    double frameBudgetMilliseconds_ = 30.0;
    double userShaderFrameLimitMilliseconds_ = 2000.0;
    double userShaderTimesBuiltIn_ = 3.0;
    double lastBuiltInFrameMilliseconds_ = 0.0;
    bool userShaderSuspended_ = false;
    bool lastFrameUsedStandIn_ = false;
    QStringList glErrors_;
};

}  // namespace igstudio
