#include "app/io/file_watch.hpp"

#include <QFileInfo>

namespace igstudio {

FileWatch::FileWatch(QObject* parent) : QObject(parent) {
    settle_.setSingleShot(true);
    settle_.setInterval(kSettleMilliseconds);
    connect(&settle_, &QTimer::timeout, this, &FileWatch::checkPending);
    connect(&watcher_, &QFileSystemWatcher::fileChanged, this, &FileWatch::noticeChange);
    // A file renamed over the watched one (how many editors save) ends the file's watch: the
    // folder's change tells, and the new file is watched again.
    connect(&watcher_, &QFileSystemWatcher::directoryChanged, this, [this](const QString& folder) {
        for (auto it = files_.constBegin(); it != files_.constEnd(); ++it) {
            if (QFileInfo(it.key()).absolutePath() == folder && stampOf(it.key()) != it.value()) {
                noticeChange(it.key());
            }
        }
    });
}

void FileWatch::watch(const QString& file) {
    const QString absolute = QFileInfo(file).absoluteFilePath();
    files_.insert(absolute, stampOf(absolute));
    watcher_.addPath(QFileInfo(absolute).absolutePath());
    if (QFileInfo::exists(absolute)) {
        watcher_.addPath(absolute);
    }
}

void FileWatch::unwatch(const QString& file) {
    const QString absolute = QFileInfo(file).absoluteFilePath();
    files_.remove(absolute);
    pending_.remove(absolute);
    watcher_.removePath(absolute);
}

bool FileWatch::watches(const QString& file) const {
    return files_.contains(QFileInfo(file).absoluteFilePath());
}

FileWatch::Stamp FileWatch::stampOf(const QString& file) {
    const QFileInfo info(file);
    if (!info.exists()) {
        return {};
    }
    return {true, info.size(), info.lastModified()};
}

void FileWatch::noticeChange(const QString& file) {
    if (!files_.contains(file)) {
        return;
    }
    if (QFileInfo::exists(file) && !watcher_.files().contains(file)) {
        watcher_.addPath(file);
    }
    pending_.insert(file, stampOf(file));
    settle_.start();
}

void FileWatch::checkPending() {
    QStringList settledFiles;
    for (auto it = pending_.begin(); it != pending_.end();) {
        const Stamp now = stampOf(it.key());
        if (now == it.value() && now.exists) {
            files_.insert(it.key(), now);
            settledFiles.append(it.key());
            it = pending_.erase(it);
        } else {
            it.value() = now;
            ++it;
        }
    }
    if (!pending_.isEmpty()) {
        settle_.start();
    }
    // After the loop: a receiver may watch or unwatch files.
    for (const QString& file : settledFiles) {
        emit settled(file);
    }
}

}  // namespace igstudio
