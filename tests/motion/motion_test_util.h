#pragma once
// Shared helpers of the motion tests: platform models and tolerant comparisons with readable output.

#include "core/kinematics/delta_kinematics.h"

#include <QString>

#include <cmath>

namespace motiontest {

using deltapick::kinematics::DeltaGeometry;
using deltapick::kinematics::DeltaKinematics;
using deltapick::kinematics::PlatformKind;

inline PlatformKind platformFromInt(int i) { return static_cast<PlatformKind>(i); }

inline DeltaKinematics kinematicsFor(int platform) { return DeltaKinematics(DeltaGeometry::defaultFor(platformFromInt(platform))); }

/// Default geometry with joint and ball-joint limits opened up, so the reach limit is the first to bind.
inline DeltaKinematics wideLimitKinematics(int platform)
{
    DeltaGeometry g = DeltaGeometry::defaultFor(platformFromInt(platform));
    g.jointMin.fill(-3.0);
    g.jointMax.fill(3.0);
    g.ballJointLimit = 1.5;
    return DeltaKinematics(g);
}

inline bool near(double a, double b, double absTol, double relTol = 0.0)
{
    return std::abs(a - b) <= absTol + relTol * std::max(std::abs(a), std::abs(b));
}

inline QString describe(const char *what, double got, double expected)
{
    return QStringLiteral("%1: got %2, expected %3").arg(QLatin1String(what)).arg(got, 0, 'g', 17).arg(expected, 0, 'g', 17);
}

} // namespace motiontest
