#include "core/cell/cell_types.h"

#include <cmath>

namespace deltapick::cell {

const char *cellStateName(CellState state)
{
    switch (state) {
    case CellState::Stopped: return "stopped";
    case CellState::Starting: return "starting";
    case CellState::Running: return "running";
    case CellState::Pausing: return "pausing";
    case CellState::Paused: return "paused";
    case CellState::Stopping: return "stopping";
    case CellState::Fault: return "fault";
    case CellState::EStop: return "e-stop";
    case CellState::Manual: return "manual";
    }
    return "?";
}

QStringList CellConfig::validate() const
{
    QStringList errors;
    const auto positive = [&](const char *name, double value) {
        if (!(std::isfinite(value) && value > 0.0))
            errors << QStringLiteral("%1 = %2: must be finite and > 0").arg(QLatin1String(name)).arg(value);
    };
    const auto nonNegative = [&](const char *name, double value) {
        if (!(std::isfinite(value) && value >= 0.0))
            errors << QStringLiteral("%1 = %2: must be finite and >= 0").arg(QLatin1String(name)).arg(value);
    };
    const auto finitePose = [&](const char *name, const kinematics::Pose &p) {
        if (!p.vector().allFinite())
            errors << QStringLiteral("%1: must be a finite pose").arg(QLatin1String(name));
    };
    if (!(window.begin < window.end) || !std::isfinite(window.begin) || !std::isfinite(window.end))
        errors << QStringLiteral("window = [%1, %2]: begin must be below end").arg(window.begin).arg(window.end);
    if (bins.empty())
        errors << QStringLiteral("bins: at least one bin is needed");
    for (const Bin &b : bins)
        if (!b.place.vector().allFinite())
            errors << QStringLiteral("bin %1: place pose must be finite").arg(b.name);
    finitePose("homePose", homePose);
    finitePose("waitPose", waitPose);
    positive("beltSpeed", beltSpeed);
    positive("fullScaleBeltSpeed", fullScaleBeltSpeed);
    if (beltSpeed > fullScaleBeltSpeed * 1.0000001)
        errors << QStringLiteral("beltSpeed = %1: above the conveyor's full-scale speed %2 m/s").arg(beltSpeed).arg(fullScaleBeltSpeed);
    positive("speedTolerance", speedTolerance);
    positive("speedTimeout", speedTimeout);
    positive("deviceTimeout", deviceTimeout);
    positive("planLead", planLead);
    positive("maxFrameAge", maxFrameAge);
    nonNegative("valveLead", valveLead);
    nonNegative("releaseLead", releaseLead);
    nonNegative("confirmDelay", confirmDelay);
    nonNegative("safeLift", safeLift);
    positive("conveyorScale", conveyorScale);
    positive("cameraStaleTime", cameraStaleTime);
    nonNegative("cameraGrace", cameraGrace);
    if (maxConsecutivePickFailures < 1)
        errors << QStringLiteral("maxConsecutivePickFailures = %1: must be >= 1").arg(maxConsecutivePickFailures);
    if (!robotFromBelt.matrix().allFinite())
        errors << QStringLiteral("robotFromBelt: must be finite");
    return errors;
}

} // namespace deltapick::cell
