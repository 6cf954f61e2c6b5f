#pragma once

#include <QObject>
#include <QString>
#include <QTimer>
#include <functional>
#include <memory>

#include "app/io/video_encoder.hpp"

class QOpenGLWidget;

namespace igstudio {

// Records what a view shows, at a fixed rate, into a video through the same encoder as
// `igstudio record`. Frames keep the size the view had when recording started (later ones
// are scaled to it). Errors end the recording and are reported through `failed`.
class WindowRecorder : public QObject {
    Q_OBJECT

  public:
    static constexpr double kFramesPerSecond = 25.0;

    explicit WindowRecorder(QOpenGLWidget* view, QObject* parent = nullptr);
    ~WindowRecorder() override;

    // Starts recording into `file` (.mp4, .webm, .gif or a PNG sequence pattern). Returns an
    // empty string, or why it could not start.
    QString start(const QString& file);
    // Finishes the file. Returns an empty string, or why the file could not be written.
    QString stop();

    [[nodiscard]] bool recording() const { return encoder_ != nullptr; }
    [[nodiscard]] int frames() const { return encoder_ ? encoder_->framesWritten() : frames_; }
    [[nodiscard]] double seconds() const { return frames() / kFramesPerSecond; }
    [[nodiscard]] const QString& file() const { return file_; }

  signals:
    void frameRecorded();
    void failed(const QString& message);

  private:
    void captureFrame();

    QOpenGLWidget* view_;
    QTimer timer_;
    std::unique_ptr<VideoEncoder> encoder_;
    QString file_;
    int width_ = 0;
    int height_ = 0;
    int frames_ = 0;
};

}  // namespace igstudio
