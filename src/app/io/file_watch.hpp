#pragma once

#include <QDateTime>
#include <QFileSystemWatcher>
#include <QHash>
#include <QObject>
#include <QString>
#include <QTimer>

namespace igstudio {

// Files named by the user (a shader, a model) watched for changes on disk: `settled` tells that
// one changed and has since stayed as it is for a moment (its size and time unchanged over
// kSettleMilliseconds), so that a file still being written is not read half-way. Editors that
// save by writing a new file and renaming it over the old one are followed too (the folder is
// watched as well as the file).
class FileWatch : public QObject {
    Q_OBJECT

  public:
    static constexpr int kSettleMilliseconds = 150;

    explicit FileWatch(QObject* parent = nullptr);
    void watch(const QString& file);
    void unwatch(const QString& file);
    [[nodiscard]] bool watches(const QString& file) const;

  signals:
    void settled(const QString& file);

  private:
    struct Stamp {
        bool exists = false;
        qint64 size = -1;
        QDateTime modified;
        bool operator==(const Stamp&) const = default;
    };
    static Stamp stampOf(const QString& file);
    void noticeChange(const QString& file);
    void checkPending();

    QFileSystemWatcher watcher_;
    QTimer settle_;
    QHash<QString, Stamp> files_;    // every watched file (absolute) and its last stamp seen
    QHash<QString, Stamp> pending_;  // changed files, by the stamp they had when last looked at
};

}  // namespace igstudio
