#pragma once
/// The teach file: points and programs as JSON, written atomically.
///
///   {"format": "deltapick-teach", "version": 1,
///    "points":   [{"name": "A", "x": 0.0, "y": 0.0, "z": -0.7, "phi": 0.0, "note": ""}, ...],
///    "programs": [{"name": "P", "steps": [{"kind": "move", "point": "A", "speed": 0.5},
///                                         {"kind": "vacuum", "on": true},
///                                         {"kind": "wait", "seconds": 0.2},
///                                         {"kind": "conveyor", "conveyorSpeed": 0.1}]}, ...]}
///
/// x, y, z in metres, phi in radians, conveyorSpeed in m/s, speed a fraction in (0, 1].

#include "core/teach/teach_types.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace deltapick::teach {

/// The format version this build writes and the newest it reads.
inline constexpr int kTeachVersion = 1;

struct TeachLoadResult
{
    TeachDocument document; ///< the loaded document; empty unless ok
    bool ok = false;        ///< every field read and valid
    QStringList errors;     ///< one line per problem, "field = value: reason"; warnings (unknown keys) when ok
};

/// Parses and validates a teach document (never crashes on any input).
[[nodiscard]] TeachLoadResult teachFromJson(const QByteArray &json);
/// The document as indented JSON.
[[nodiscard]] QByteArray teachToJson(const TeachDocument &document);

/// Reads and parses `path` (at most 4 MB); errors are prefixed with the file name.
[[nodiscard]] TeachLoadResult loadTeachFile(const QString &path);
/// Validates the document and writes it atomically (QSaveFile): "" or the reason. On failure the
/// file at `path` is left as it was.
[[nodiscard]] QString saveTeachFile(const QString &path, const TeachDocument &document);

} // namespace deltapick::teach
