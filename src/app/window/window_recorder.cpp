#include "app/window/window_recorder.hpp"

#include <QImage>
#include <QOpenGLWidget>

#include "app/io/image_io.hpp"
#include "core/load_error.hpp"

namespace igstudio {

WindowRecorder::WindowRecorder(QOpenGLWidget* view, QObject* parent)
    : QObject(parent), view_(view) {
    timer_.setInterval(static_cast<int>(1000.0 / kFramesPerSecond));
    connect(&timer_, &QTimer::timeout, this, &WindowRecorder::captureFrame);
}

WindowRecorder::~WindowRecorder() = default;

QString WindowRecorder::start(const QString& file) {
    if (recording()) {
        return "already recording to " + file_;
    }
    const QImage first = view_->grabFramebuffer();
    width_ = first.width();
    height_ = first.height();
    try {
        encoder_ =
            std::make_unique<VideoEncoder>(file.toStdString(), width_, height_, kFramesPerSecond);
    } catch (const LoadError& error) {
        return QString::fromStdString(error.what());
    }
    file_ = file;
    frames_ = 0;
    timer_.start();
    captureFrame();
    return {};
}

QString WindowRecorder::stop() {
    if (!recording()) {
        return {};
    }
    timer_.stop();
    frames_ = encoder_->framesWritten();
    QString problem;
    try {
        encoder_->finish();
    } catch (const LoadError& error) {
        problem = QString::fromStdString(error.what());
    }
    encoder_.reset();
    return problem;
}

void WindowRecorder::captureFrame() {
    if (!encoder_) {
        return;
    }
    QImage image = view_->grabFramebuffer();
    if (image.width() != width_ || image.height() != height_) {
        image = image.scaled(width_, height_, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    }
    const RgbaImage frame = toRgbaImage(image);
    try {
        encoder_->addFrame(frame);
    } catch (const LoadError& error) {
        timer_.stop();
        frames_ = encoder_->framesWritten();
        encoder_.reset();
        emit failed(QString::fromStdString(error.what()));
        return;
    }
    emit frameRecorded();
}

}  // namespace igstudio
