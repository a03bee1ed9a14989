#include "ui/main_window/startup_config.h"

#include <QFileInfo>

namespace deltapick::ui {

StartupConfig StartupConfig::load(const QString &path, bool explicitPath)
{
    const config::StartupLoad loaded = config::loadAtStartup(path, explicitPath);
    if (!loaded.missing)
        return fromResult(loaded.result, path);
    StartupConfig s;
    if (explicitPath) {
        s.path = path;
        s.refused = true;
        s.errors << tr("configuration file %1 does not exist").arg(path);
    } else if (loaded.created) {
        s.path = path;
        s.created = true;
    } else {
        s.errors << tr("could not write the default configuration to %1: %2").arg(path, loaded.createError);
    }
    return s;
}

StartupConfig StartupConfig::fromResult(const config::ConfigLoadResult &result, const QString &path)
{
    StartupConfig s;
    s.path = path;
    s.refused = !result.ok;
    s.errors = result.errors;
    s.config = result.ok ? result.config : config::defaultConfig();
    if (s.refused && s.errors.isEmpty())
        s.errors << tr("%1 was not accepted").arg(path);
    return s;
}

QString StartupConfig::summary() const
{
    if (errors.isEmpty())
        return {};
    const QString more = errors.size() > 1 ? tr(" (and %n more problem(s))", nullptr, int(errors.size() - 1)) : QString();
    if (refused)
        return tr("Configuration ignored: %1%2 — using defaults").arg(errors.first(), more);
    return tr("Configuration warning: %1%2").arg(errors.first(), more);
}

QString StartupConfig::sourceText() const
{
    if (path.isEmpty())
        return tr("Configuration: built-in defaults");
    if (refused)
        return tr("Configuration: built-in defaults (%1 refused)").arg(QFileInfo(path).fileName());
    if (created)
        return tr("Configuration: %1 (first run: written with the defaults)").arg(QFileInfo(path).fileName());
    return tr("Configuration: %1").arg(QFileInfo(path).fileName());
}

} // namespace deltapick::ui
