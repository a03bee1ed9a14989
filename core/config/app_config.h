#pragma once
/// DeltaPick's configuration file: versioned JSON with validated fields.
///
/// A file that is missing, unreadable, not JSON, of an unknown version or with any invalid field is
/// not used: the loader reports every problem (naming the field and the value) and returns the
/// documented defaults, so a broken file can never produce a half-configured robot. Saving is atomic
/// (QSaveFile). The format is described field by field in docs/configuration.md.
///
/// Versions: 1 = geometry, limits, driveTrain; 2 adds driveBuses and the optional sections
/// "controller", "camera" and "vision" (device_sections.h), "devices", "ioBoard" and "cell"
/// (cell_sections.h); a missing section takes its defaults. Older files load through
/// migrateConfig(); the first save over a file of another version first copies it to
/// backupPathFor(path, itsVersion).

#include "core/config/bus_config_json.h"
#include "core/config/cell_sections.h"
#include "core/config/device_sections.h"
#include "core/drivebus/bus_config.h"
#include "core/kinematics/geometry.h"
#include "core/motion/limits.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QVector>

namespace deltapick::config {

inline constexpr int kConfigVersion = 2;

struct AppConfig
{
    int version = kConfigVersion;
    kinematics::DeltaGeometry geometry;
    motion::DriveTrain driveTrain;
    QVector<drivebus::DriveBusConfig> buses = defaultDriveBuses(); ///< the drive buses and their drives
    control::ControllerGains gains;  ///< the joint controller ("controller" section)
    CameraConfig camera;             ///< the camera the vision thread opens ("camera" section)
    /// The detector's colour classes (vision/detector_params_io format), absolute or relative to the
    /// configuration file's folder (resolveDetectorParamsPath()); "vision.detectorParams".
    QString detectorParamsFile = defaultDetectorParamsFile();
    DeviceMode devices = DeviceMode::Virtual; ///< "devices": the virtual rig or the hardware below
    IoBoardConfig ioBoard;           ///< the IO board's serial port ("ioBoard" section)
    CellSiteConfig cell;             ///< belt speed, wait pose, bins, calibration store ("cell" section)
};

struct ConfigLoadResult
{
    AppConfig config;        ///< the loaded configuration, or the defaults when !ok
    bool ok = false;         ///< true when the file was read and every field is valid
    bool usedDefaults = true;
    QStringList errors;      ///< one line per problem: "field = value: reason" (empty when ok)
    int fileVersion = 0;     ///< format version the file declared (0: none readable); < kConfigVersion: migrated
};

[[nodiscard]] AppConfig defaultConfig();

/// Parses and validates a JSON document. Unknown keys are reported as warnings in `errors` but do
/// not make the file invalid (forward compatibility); missing keys take their defaults.
[[nodiscard]] ConfigLoadResult configFromJson(const QByteArray &json);
[[nodiscard]] QByteArray configToJson(const AppConfig &config);

[[nodiscard]] ConfigLoadResult loadConfigFile(const QString &path);
/// Writes atomically in the current version; returns an empty string on success, else the reason.
/// If `path` holds a file of another version, it is first copied to backupPathFor(path, version);
/// when that copy fails nothing is written.
[[nodiscard]] QString saveConfigFile(const QString &path, const AppConfig &config);

/// Updates only driveBuses[b].drives[d].zeroOffset of the existing, valid file at `path` with
/// `offsets[b][d]` [encoder increments] (MotionController::referencedOffsets gives them per bus and
/// drive); every other field and unknown key stays as it is. Atomic; an older file is migrated and
/// backed up as saveConfigFile() does. Returns "" or the reason (shape mismatch, invalid file, I/O).
[[nodiscard]] QString saveReferenceOffsets(const QString &path, const QVector<QVector<qint64>> &offsets);

/// "<path>.v<version>.bak", e.g. deltapick.json.v1.bak.
[[nodiscard]] QString backupPathFor(const QString &path, int version);

/// What a program starts with (the window and the headless run alike). A missing file that was not
/// named explicitly is a first run: the defaults are used and written there atomically, so there is a
/// valid file to edit (`created`; when that write fails `createError` says why and the defaults are
/// used anyway). A missing file named explicitly is refused (result.ok false). Otherwise
/// loadConfigFile().
struct StartupLoad
{
    ConfigLoadResult result;
    bool missing = false;  ///< the file did not exist
    bool created = false;  ///< a first run wrote the defaults to the path
    QString createError;   ///< why writing them failed ("" when it did not fail)
};
[[nodiscard]] StartupLoad loadAtStartup(const QString &path, bool explicitPath);

/// Where the configuration lives by default ($XDG_CONFIG_HOME/deltapick/deltapick.json).
[[nodiscard]] QString defaultConfigPath();

} // namespace deltapick::config
