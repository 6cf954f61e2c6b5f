#include "app/window/settings_format.hpp"

#include <unistd.h>

#include <QDataStream>
#include <QFileDevice>
#include <QSettings>
#include <cerrno>

namespace igstudio {
namespace {

constexpr quint32 kMagic = 0x49475354;  // "IGST"
constexpr QDataStream::Version kStreamVersion = QDataStream::Qt_6_0;

bool readSettings(QIODevice& device, QSettings::SettingsMap& values) {
    QDataStream in(&device);
    in.setVersion(kStreamVersion);
    quint32 magic = 0;
    in >> magic;
    if (magic != kMagic) {
        return false;  // QSettings reports FormatError
    }
    in >> values;
    return in.status() == QDataStream::Ok;
}

bool writeAll(int fd, const QByteArray& bytes) {
    const char* data = bytes.constData();
    auto left = static_cast<std::size_t>(bytes.size());
    while (left > 0) {
        const ssize_t wrote = ::write(fd, data, left);
        if (wrote < 0 && errno == EINTR) {
            continue;
        }
        if (wrote <= 0) {
            return false;
        }
        data += wrote;
        left -= static_cast<std::size_t>(wrote);
    }
    return true;
}

// Returning false makes QSettings cancel the save (AccessError): the old file stays.
bool writeSettings(QIODevice& device, const QSettings::SettingsMap& values) {
    QByteArray bytes;
    {
        QDataStream out(&bytes, QIODevice::WriteOnly);
        out.setVersion(kStreamVersion);
        out << kMagic << values;
    }
    auto* file = qobject_cast<QFileDevice*>(&device);
    if (file == nullptr || file->handle() < 0) {
        return device.write(bytes) == bytes.size();
    }
    return writeAll(file->handle(), bytes);
}

}  // namespace

void useSafeSettingsFormat() {
    static const QSettings::Format format =
        QSettings::registerFormat("settings", readSettings, writeSettings);
    QSettings::setDefaultFormat(format);
}

}  // namespace igstudio
