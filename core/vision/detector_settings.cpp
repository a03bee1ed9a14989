#include "core/vision/detector_settings.h"

#include "core/vision/detector_params_io.h"

namespace deltapick::vision {

DetectorSettings::DetectorSettings(DetectorParams initial)
    : m_params(std::make_shared<const DetectorParams>(std::move(initial)))
{
}

QStringList DetectorSettings::set(const DetectorParams &params)
{
    QStringList errors = validateParams(params);
    if (!errors.isEmpty())
        return errors;
    auto next = std::make_shared<const DetectorParams>(params);
    const std::lock_guard lock(m_mutex);
    m_params = std::move(next);
    ++m_revision;
    return errors;
}

ParamsSnapshot DetectorSettings::snapshot() const
{
    const std::lock_guard lock(m_mutex);
    return {m_params, m_revision};
}

std::uint64_t DetectorSettings::revision() const
{
    const std::lock_guard lock(m_mutex);
    return m_revision;
}

QStringList DetectorSettings::load(const QString &path)
{
    const ParamsLoadResult r = loadParams(path);
    if (!r.ok)
        return r.errors;
    return set(r.params);
}

QString DetectorSettings::save(const QString &path) const { return saveParams(*snapshot().params, path); }

} // namespace deltapick::vision
