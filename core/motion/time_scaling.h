#pragma once
/// Shortest duration of a fixed-shape motion under joint limits.
///
/// A MotionShape played in T has joint rates q̇ = q'(τ)/T, q̈ = q''(τ)/T², q⃛ = q'''(τ)/T³, where the
/// primes are derivatives with respect to τ and do not depend on T. So the shortest T that keeps
/// every joint within JointLimits is, with peaks taken over τ ∈ [0, 1] and every joint,
///   T = max( max|q'| / v,  √(max|q''| / a),  ∛(max|q'''| / j) )
/// (a limit of 0 is not checked, as in JointLimits). The derivatives are exact at each sample
/// (joint_rates.h), not finite differences. Peaks are found on a uniform grid of `samples` intervals,
/// then refined by a golden-section search in the two intervals around each sampled maximum, so a
/// smooth peak is located to ~1e-9 in τ and its value to ~1e-12 relative; a second, separate peak that
/// the grid undersamples by its curvature can be missed by about (Δτ)² |f''| / 8 (about 1e-4
/// relative at 512 samples for the goal post), which `safetyFactor` covers.
/// The returned duration is the exact bound times `safetyFactor`, so the scaled motion peaks at
/// limit / safetyFactor (velocity), limit / safetyFactor² (acceleration) and limit / safetyFactor³ (jerk).

#include "core/kinematics/delta_kinematics.h"
#include "core/motion/limits.h"
#include "core/motion/result.h"
#include "core/motion/trajectory.h"

namespace deltapick::motion {

struct TimeScalingOptions
{
    int samples = 512;            ///< uniform τ intervals (≥ 8)
    double safetyFactor = 1.001;  ///< ≥ 1: the duration is stretched by this factor
    int refineIterations = 40;    ///< golden-section steps per refined peak (0 = none)
};

enum class RateKind { Velocity, Acceleration, Jerk };

[[nodiscard]] const char *rateKindName(RateKind kind);

struct TimeScaling
{
    double duration = 0.0;     ///< shortest T times safetyFactor [s]; 0 when no joint moves
    double exactDuration = 0.0; ///< shortest T at which the binding joint just reaches its limit [s]
    RateKind limitedBy = RateKind::Velocity; ///< which limit binds
    int joint = -1;            ///< 0-based joint that binds (−1 when no joint moves)
    double tau = 0.0;          ///< τ of the binding peak
    /// Peaks of |q'|, |q''|, |q'''| per joint [rad per τ-unit^k]; divide by T, T², T³ for a duration T.
    kinematics::JointVector peakVelocity = kinematics::JointVector::Zero();
    kinematics::JointVector peakAcceleration = kinematics::JointVector::Zero();
    kinematics::JointVector peakJerk = kinematics::JointVector::Zero();
};

/// Shortest duration of `shape` under `limits` (see the file comment). Errors: invalid options or
/// limits (NaN, negative, all zero), and a shape that leaves the workspace or meets a serial
/// singularity ("tau = 0.42: unreachable: arm 3, out of reach by 12.0 mm").
[[nodiscard]] Result<TimeScaling> minimumDuration(const MotionShape &shape, const kinematics::DeltaKinematics &kin,
                                                  const JointLimits &limits, const TimeScalingOptions &options = {});

} // namespace deltapick::motion
