#pragma once
/// The live-tunable, persisted detector parameters shared between the operator's tuning panel and the
/// vision thread. set() validates and publishes a new immutable snapshot with a higher revision; the
/// vision thread takes a snapshot per frame and re-configures its detector when the revision changed,
/// so tuning never races with a frame being processed.

#include "core/vision/detection_types.h"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <mutex>

namespace deltapick::vision {

struct ParamsSnapshot
{
    std::shared_ptr<const DetectorParams> params;
    std::uint64_t revision = 0;
};

class DetectorSettings
{
public:
    explicit DetectorSettings(DetectorParams initial = defaultDetectorParams());

    /// Validates and, when valid, publishes `params`. Returns the problems (empty = accepted).
    QStringList set(const DetectorParams &params);
    [[nodiscard]] ParamsSnapshot snapshot() const;
    [[nodiscard]] std::uint64_t revision() const;

    /// Loads and publishes a parameter file; on any error the current parameters stay in force.
    QStringList load(const QString &path);
    /// Saves the current parameters atomically; returns an empty string on success.
    [[nodiscard]] QString save(const QString &path) const;

private:
    mutable std::mutex m_mutex;
    std::shared_ptr<const DetectorParams> m_params;
    std::uint64_t m_revision = 1;
};

} // namespace deltapick::vision
