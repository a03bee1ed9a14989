#pragma once
/// Writing a file so that a crash, a kill or a full disk never leaves it half written: the data goes
/// to a temporary file in the same folder (QSaveFile), is flushed and its size checked, and only then
/// renamed over the old file. Qt 6.4's QSaveFile::commit() alone does not notice a failed flush of its
/// write buffer (a full disk after a partial write) and would rename a truncated file over a good one.

#include <QByteArray>
#include <QString>

namespace deltapick::files {

enum class Folder { MustExist, Create };

/// Writes `data` to `path` atomically (creating its folder first with Folder::Create; an export to a
/// folder the user chose uses MustExist). Returns "" on success, else the reason ("cannot write
/// /x/y.json: No space left on device"); the old file is then untouched and no temporary file is left.
/// DeltaPick's folders in the user's XDG locations (documented in docs/install.md):
/// $XDG_CONFIG_HOME/deltapick (~/.config/deltapick) and $XDG_DATA_HOME/deltapick (~/.local/share/deltapick).
/// Qt's AppConfigLocation would add the organisation ("DeltaPick/deltapick").
[[nodiscard]] QString userConfigDirectory();
[[nodiscard]] QString userDataDirectory();

[[nodiscard]] QString writeFileAtomically(const QString &path, const QByteArray &data, Folder folder = Folder::MustExist);

} // namespace deltapick::files
