#pragma once

namespace igstudio {

// Makes every QSettings() of the process store its values in igstudio's own file format
// (~/.config/igstudio/igstudio.settings, a QDataStream of the values), written so that
// nothing is lost: Qt's INI writer goes through QSaveFile, which was seen committing a
// truncated file under a size limit (a short write is not an error there), so the values
// are written straight to the temporary file's descriptor and any failure cancels the
// save, leaving the old file byte for byte. Call once after the Q*Application exists.
void useSafeSettingsFormat();

}  // namespace igstudio
