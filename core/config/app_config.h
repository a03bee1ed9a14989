#pragma once
/// DeltaPick's configuration file: versioned JSON with validated fields.
///
/// A file that is missing, unreadable, not JSON, of an unknown version or with any invalid field is
/// not used: the loader reports every problem (naming the field and the value) and returns the
/// documented defaults, so a broken file can never produce a half-configured robot. Saving is atomic
/// (QSaveFile). The format is described field by field in docs/configuration.md.

#include "core/kinematics/geometry.h"
#include "core/motion/limits.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace deltapick::config {

inline constexpr int kConfigVersion = 1;

struct AppConfig
{
    int version = kConfigVersion;
    kinematics::DeltaGeometry geometry;
    motion::DriveTrain driveTrain;
};

struct ConfigLoadResult
{
    AppConfig config;        ///< the loaded configuration, or the defaults when !ok
    bool ok = false;         ///< true when the file was read and every field is valid
    bool usedDefaults = true;
    QStringList errors;      ///< one line per problem: "field = value: reason" (empty when ok)
};

[[nodiscard]] AppConfig defaultConfig();

/// Parses and validates a JSON document. Unknown keys are reported as warnings in `errors` but do
/// not make the file invalid (forward compatibility); missing keys take their defaults.
[[nodiscard]] ConfigLoadResult configFromJson(const QByteArray &json);
[[nodiscard]] QByteArray configToJson(const AppConfig &config);

[[nodiscard]] ConfigLoadResult loadConfigFile(const QString &path);
/// Writes atomically; returns an empty string on success, else the reason.
[[nodiscard]] QString saveConfigFile(const QString &path, const AppConfig &config);

/// Where the configuration lives by default ($XDG_CONFIG_HOME/deltapick/deltapick.json).
[[nodiscard]] QString defaultConfigPath();

} // namespace deltapick::config
