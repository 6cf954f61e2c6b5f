#include "app/window/settings_check.hpp"

#include <QFile>
#include <QFileInfo>
#include <QSettings>

namespace igstudio {

QString setAsideUnreadableSettings() {
    QString file;
    QSettings::Status status = QSettings::NoError;
    {
        const QSettings settings;
        // The file is only read on the first access; status() alone reports NoError.
        static_cast<void>(settings.allKeys());
        status = settings.status();
        file = settings.fileName();
    }
    // QSettings also says AccessError about files that do not exist yet (with no organisation
    // name), so only a file that is there and cannot be read is worth a message.
    if (status == QSettings::AccessError && QFileInfo::exists(file) &&
        !QFileInfo(file).isReadable()) {
        return file + ": cannot read the settings; the window starts with its defaults";
    }
    if (status != QSettings::FormatError) {
        return {};
    }
    const QString kept = file + ".corrupt";
    QFile::remove(kept);
    if (!QFile::rename(file, kept)) {
        return file +
               ": not a settings file igstudio can read, and it cannot be set aside; the "
               "window starts with its defaults";
    }
    // Qt keeps what it parsed of the file; without this the garbage would be saved again.
    QSettings().clear();
    return file + ": not a settings file igstudio can read; kept as " + kept +
           ", the window starts with its defaults";
}

}  // namespace igstudio
