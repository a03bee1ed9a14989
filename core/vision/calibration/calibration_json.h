#pragma once
/// Each calibration step's data as JSON, split as the store keeps it: the inputs (what was measured),
/// the result (what the rest of the chain uses) and the residuals (how good it is). Reading validates
/// every field and names the broken one ("result.cameraMatrix[0][0] = -3: must be > 0").

#include "core/vision/calibration/belt_motion.h"
#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/calibration/registration.h"

#include <QJsonObject>
#include <QStringList>

namespace deltapick::vision {

struct StepJson
{
    QJsonObject inputs;
    QJsonObject result;
    QJsonObject residuals;
};

[[nodiscard]] StepJson toJson(const IntrinsicsCalibration &c);
[[nodiscard]] StepJson toJson(const BeltPlaneCalibration &c);
[[nodiscard]] StepJson toJson(const BeltMotionCalibration &c);
[[nodiscard]] StepJson toJson(const RegistrationCalibration &c);

/// Each returns false and appends the problems to `errors` when a field is missing or invalid.
bool fromJson(const StepJson &json, IntrinsicsCalibration &c, QStringList &errors);
bool fromJson(const StepJson &json, BeltPlaneCalibration &c, QStringList &errors);
bool fromJson(const StepJson &json, BeltMotionCalibration &c, QStringList &errors);
bool fromJson(const StepJson &json, RegistrationCalibration &c, QStringList &errors);

} // namespace deltapick::vision
