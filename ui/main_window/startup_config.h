#pragma once
/// The configuration the application starts with, and what went wrong reading it.
///
/// Rules: the default file missing → a first run: the documented defaults, written to that file so
/// there is a valid one to edit (config::loadAtStartup). A file given explicitly
/// (--config) missing, or any file unreadable or invalid → the defaults, with the problems listed
/// (each naming the field and the value) for the status bar and the startup dialog.

#include "core/config/app_config.h"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

namespace deltapick::ui {

struct StartupConfig
{
    Q_DECLARE_TR_FUNCTIONS(StartupConfig)

public:
    config::AppConfig config = config::defaultConfig(); ///< what the application uses
    QString path;            ///< the file read; empty when the defaults were used without a file
    bool refused = false;    ///< true: a file was asked for but not used (see errors)
    bool created = false;    ///< true: a first run wrote the defaults to `path`
    QStringList errors;      ///< refused: why; otherwise warnings (e.g. unknown keys), may be empty

    /// Loads `path`. `explicitPath`: the user named the file, so a missing one is an error.
    [[nodiscard]] static StartupConfig load(const QString &path, bool explicitPath);
    /// Builds the outcome of an already loaded file (defaults substituted when it was refused).
    [[nodiscard]] static StartupConfig fromResult(const config::ConfigLoadResult &result, const QString &path);

    /// One status-bar line, e.g. "Configuration ignored: deltapick.json: geometry.forearm = -1: must be
    /// a positive length in metres — using defaults". Empty when there is nothing to say.
    [[nodiscard]] QString summary() const;
    /// Where the configuration came from, for a permanent status-bar label.
    [[nodiscard]] QString sourceText() const;
};

} // namespace deltapick::ui
