// The configuration file on disk: bounded reading, atomic writing, the backup of a file of another
// format version before it is first overwritten, and the in-place update of the zero offsets.
#include "core/config/app_config.h"

#include "core/config/bus_config_json.h"
#include "core/config/config_migration.h"
#include "core/files/atomic_file.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QStandardPaths>

namespace deltapick::config {

namespace {

/// A configuration is a few kB; refuse anything absurdly large instead of parsing it.
constexpr qint64 kMaxBytes = 4 * 1024 * 1024;

/// Reads the whole file into `data`; "" or the reason.
QString readBounded(const QString &path, QByteArray &data)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
    if (file.size() > kMaxBytes)
        return QStringLiteral("%1 is %2 bytes; a configuration file is at most %3").arg(path).arg(file.size()).arg(kMaxBytes);
    data = file.readAll();
    return {};
}

QString writeAtomically(const QString &path, const QByteArray &data) { return files::writeFileAtomically(path, data, files::Folder::Create); }

/// Before `path` is overwritten in the current version: if it holds a file that declares another
/// version, copy it (atomically) to its backup path. "" or the reason not to go on.
QString backUpOtherVersion(const QString &path)
{
    if (!QFileInfo::exists(path))
        return {};
    QByteArray old;
    if (const QString why = readBounded(path, old); !why.isEmpty())
        return QStringLiteral("not overwritten, no backup possible: %1").arg(why);
    const int version = declaredVersion(old);
    if (version == 0 || version == kConfigVersion)
        return {};
    if (const QString why = writeAtomically(backupPathFor(path, version), old); !why.isEmpty())
        return QStringLiteral("%1 (version %2) not overwritten: its backup failed: %3").arg(path).arg(version).arg(why);
    return {};
}

} // namespace

QString backupPathFor(const QString &path, int version)
{
    return path + QStringLiteral(".v%1.bak").arg(version);
}

ConfigLoadResult loadConfigFile(const QString &path)
{
    QByteArray data;
    if (const QString why = readBounded(path, data); !why.isEmpty()) {
        ConfigLoadResult r;
        r.config = defaultConfig();
        r.errors << why;
        return r;
    }
    ConfigLoadResult r = configFromJson(data);
    for (QString &e : r.errors)
        e = QFileInfo(path).fileName() + QStringLiteral(": ") + e;
    return r;
}

QString saveConfigFile(const QString &path, const AppConfig &config)
{
    if (const QString why = backUpOtherVersion(path); !why.isEmpty())
        return why;
    return writeAtomically(path, configToJson(config));
}

QString saveReferenceOffsets(const QString &path, const QVector<QVector<qint64>> &offsets)
{
    QByteArray data;
    if (const QString why = readBounded(path, data); !why.isEmpty())
        return why;
    const ConfigLoadResult loaded = configFromJson(data);
    if (!loaded.ok)
        return QStringLiteral("%1 is not a valid configuration, offsets not saved: %2").arg(path, loaded.errors.value(0));
    QJsonObject top = migrateConfig(QJsonDocument::fromJson(data).object(), loaded.fileVersion);
    if (!top.contains(QStringLiteral("driveBuses")))
        top.insert(QStringLiteral("driveBuses"), driveBusesToJson(loaded.config.buses));
    QJsonArray buses = top.value(QStringLiteral("driveBuses")).toArray();
    if (offsets.size() != buses.size())
        return QStringLiteral("offsets: %1 buses given, %2 has %3 in driveBuses").arg(offsets.size()).arg(path).arg(buses.size());
    for (qsizetype b = 0; b < buses.size(); ++b) {
        QJsonObject bus = buses.at(b).toObject();
        QJsonArray drives = bus.value(QStringLiteral("drives")).toArray();
        if (offsets[b].size() != drives.size())
            return QStringLiteral("offsets[%1]: %2 drives given, driveBuses[%1].drives has %3")
                .arg(b)
                .arg(offsets[b].size())
                .arg(drives.size());
        for (qsizetype d = 0; d < drives.size(); ++d) {
            const qint64 value = offsets[b][d];
            if (value < -kMaxZeroOffset || value > kMaxZeroOffset)
                return QStringLiteral("offsets[%1][%2] = %3: must be within ±%4 increments").arg(b).arg(d).arg(value).arg(kMaxZeroOffset);
            QJsonObject drive = drives.at(d).toObject();
            drive.insert(QStringLiteral("zeroOffset"), value);
            drives.replace(d, drive);
        }
        bus.insert(QStringLiteral("drives"), drives);
        buses.replace(b, bus);
    }
    top.insert(QStringLiteral("driveBuses"), buses);
    top.insert(QStringLiteral("version"), kConfigVersion);
    if (const QString why = backUpOtherVersion(path); !why.isEmpty())
        return why;
    return writeAtomically(path, QJsonDocument(top).toJson(QJsonDocument::Indented));
}

StartupLoad loadAtStartup(const QString &path, bool explicitPath)
{
    StartupLoad s;
    if (QFileInfo::exists(path)) {
        s.result = loadConfigFile(path);
        return s;
    }
    s.missing = true;
    s.result.config = defaultConfig();
    if (explicitPath) {
        s.result.errors << QStringLiteral("configuration file %1 does not exist").arg(path);
        return s;
    }
    // A first run: the defaults, and a valid file with them to edit.
    s.result.ok = true;
    s.createError = saveConfigFile(path, s.result.config);
    s.created = s.createError.isEmpty();
    return s;
}

QString defaultConfigPath()
{
    return files::userConfigDirectory() + QStringLiteral("/deltapick.json");
}

} // namespace deltapick::config
