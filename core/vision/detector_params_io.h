#pragma once
/// Detector parameters as a JSON file (format "deltapick-detector-params", version 1). Loading checks
/// every field and reports each problem with its name and value; saving is atomic (QSaveFile), so a
/// crash mid-write leaves the previous file intact.

#include "core/vision/detection_types.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace deltapick::vision {

struct ParamsLoadResult
{
    bool ok = false;
    DetectorParams params;   ///< the loaded parameters when ok; defaultDetectorParams() otherwise
    QStringList errors;
};

[[nodiscard]] QByteArray paramsToJson(const DetectorParams &params);
[[nodiscard]] ParamsLoadResult paramsFromJson(const QByteArray &json);

[[nodiscard]] ParamsLoadResult loadParams(const QString &path);
/// Returns an empty string on success, else what went wrong. Invalid parameters are not written.
[[nodiscard]] QString saveParams(const DetectorParams &params, const QString &path);

} // namespace deltapick::vision
