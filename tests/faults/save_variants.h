#pragma once
/// The two versions (variant 0 and 1) of each file that fault_save_writer saves in turn, and the
/// check that a file on disk is exactly one of them. Shared by the writer and test_fault_matrix_files.

#include "core/config/app_config.h"
#include "core/vision/calibration/calibration_store.h"
#ifdef DELTAPICK_FAULTS_HAVE_TEACH
#include "core/teach/teach_file.h"
#endif

#include <QFile>
#include <QString>

#include <cmath>

namespace faultmatrix {

inline const QString kCameraHash = QStringLiteral("fault-matrix-camera");

/// The configuration: the defaults with the first drive bus at 115200 (variant 0) or 57600 Bd (1).
inline deltapick::config::AppConfig configVariant(int variant)
{
    deltapick::config::AppConfig c = deltapick::config::defaultConfig();
    c.buses[0].baud = variant == 0 ? 115200 : 57600;
    return c;
}

/// The camera intrinsics: RMS 0.11 px (variant 0) or 0.22 px (1).
inline deltapick::vision::IntrinsicsCalibration intrinsicsVariant(int variant)
{
    deltapick::vision::IntrinsicsCalibration c;
    c.imageSize = cv::Size(640, 480);
    c.cameraMatrix = cv::Matx33d(627.0, 0.0, 322.5, 0.0, 627.6, 237.5, 0.0, 0.0, 1.0);
    c.rms = variant == 0 ? 0.11 : 0.22;
    c.perViewRms = {c.rms, c.rms};
    c.coverage = 0.8;
    return c;
}

inline QString configPath(const QString &dir) { return dir + QStringLiteral("/deltapick.json"); }
inline QString calibrationDir(const QString &dir) { return dir + QStringLiteral("/calibration"); }

#ifdef DELTAPICK_FAULTS_HAVE_TEACH
inline QString teachPath(const QString &dir) { return dir + QStringLiteral("/points.teach.json"); }

/// Two taught points; point A at z = -0.70 m (variant 0) or -0.71 m (1).
inline deltapick::teach::TeachDocument teachVariant(int variant)
{
    deltapick::teach::TeachDocument d;
    d.points.push_back({QStringLiteral("A"), {0.0, 0.05, variant == 0 ? -0.70 : -0.71, 0.0}, QStringLiteral("fault matrix")});
    d.points.push_back({QStringLiteral("B"), {0.1, -0.05, -0.72, 0.3}, QString()});
    return d;
}
#endif

/// Saves every file in `variant`: "" or the first error.
inline QString saveAll(const QString &dir, int variant)
{
    if (QString why = deltapick::config::saveConfigFile(configPath(dir), configVariant(variant)); !why.isEmpty())
        return QStringLiteral("configuration: %1").arg(why);
    deltapick::vision::CalibrationStore store(calibrationDir(dir));
    if (QString why = store.save(intrinsicsVariant(variant), kCameraHash); !why.isEmpty())
        return QStringLiteral("calibration: %1").arg(why);
#ifdef DELTAPICK_FAULTS_HAVE_TEACH
    if (QString why = deltapick::teach::saveTeachFile(teachPath(dir), teachVariant(variant)); !why.isEmpty())
        return QStringLiteral("teach points: %1").arg(why);
#endif
    return {};
}

/// Which variant each file on disk is: "" when each one parses and is exactly variant 0 or 1, else
/// what is wrong. `seen` counts the variants found (index 0 and 1) over the files.
inline QString checkAll(const QString &dir, int *seen)
{
    QFile cf(configPath(dir));
    if (!cf.open(QIODevice::ReadOnly))
        return QStringLiteral("configuration %1: missing").arg(cf.fileName());
    const QByteArray bytes = cf.readAll();
    const auto loaded = deltapick::config::configFromJson(bytes);
    if (!loaded.ok)
        return QStringLiteral("configuration: does not parse: %1").arg(loaded.errors.value(0));
    int cv = -1;
    for (int v = 0; v < 2; ++v)
        if (bytes == deltapick::config::configToJson(configVariant(v)))
            cv = v;
    if (cv < 0)
        return QStringLiteral("configuration: neither version (driveBuses[0].baud = %1)").arg(loaded.config.buses.value(0).baud);
    ++seen[cv];

    const deltapick::vision::CalibrationStore store(calibrationDir(dir));
    const auto intr = store.loadIntrinsics();
    if (!intr.ok)
        return QStringLiteral("calibration: %1").arg(intr.error);
    const int iv = std::abs(intr.data.rms - 0.11) < 1e-12 ? 0 : std::abs(intr.data.rms - 0.22) < 1e-12 ? 1 : -1;
    if (iv < 0)
        return QStringLiteral("calibration: neither version (rms = %1)").arg(intr.data.rms);
    ++seen[iv];

#ifdef DELTAPICK_FAULTS_HAVE_TEACH
    const auto teach = deltapick::teach::loadTeachFile(teachPath(dir));
    if (!teach.ok)
        return QStringLiteral("teach points: %1").arg(teach.errors.value(0));
    const double z = teach.document.points.empty() ? std::nan("") : teach.document.points.front().pose.z;
    const int tv = std::abs(z + 0.70) < 1e-12 ? 0 : std::abs(z + 0.71) < 1e-12 ? 1 : -1;
    if (tv < 0 || teach.document.points.size() != 2)
        return QStringLiteral("teach points: neither version (A.z = %1, %2 points)").arg(z).arg(teach.document.points.size());
    ++seen[tv];
#endif
    return {};
}

} // namespace faultmatrix
