#include "core/motion/trajectory_check.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace deltapick::motion {

using kinematics::IkStatus;
using kinematics::JointVector;
using kinematics::Vec3;

const char *checkFailureName(CheckFailure failure)
{
    switch (failure) {
    case CheckFailure::None: return "none";
    case CheckFailure::InvalidArgument: return "invalid argument";
    case CheckFailure::NonFinite: return "non-finite";
    case CheckFailure::Unreachable: return "unreachable";
    case CheckFailure::JointLimit: return "joint limit";
    case CheckFailure::ToolRotationLimit: return "tool rotation limit";
    case CheckFailure::BallJointLimit: return "ball-joint limit";
    case CheckFailure::BranchJump: return "branch jump";
    case CheckFailure::JointVelocity: return "joint velocity";
    case CheckFailure::JointAcceleration: return "joint acceleration";
    case CheckFailure::JointJerk: return "joint jerk";
    }
    return "unknown";
}

std::string TrajectoryCheck::message() const
{
    char prefix[96];
    std::snprintf(prefix, sizeof prefix, "t = %.3f s, sample %d: ", time, sample);
    char buf[160];
    auto ik = [&](IkStatus status) {
        kinematics::IkResult r;
        r.status = status;
        r.arm = arm;
        r.margin = margin;
        return prefix + r.message();
    };
    switch (failure) {
    case CheckFailure::None:
        std::snprintf(buf, sizeof buf, "ok: %d samples, every %.4f s", samples, step);
        return buf;
    case CheckFailure::InvalidArgument: return "invalid argument: " + detail;
    case CheckFailure::NonFinite: return ik(IkStatus::NonFinitePose);
    case CheckFailure::Unreachable: return ik(IkStatus::Unreachable);
    case CheckFailure::JointLimit: return ik(IkStatus::JointLimit);
    case CheckFailure::ToolRotationLimit: return ik(IkStatus::ToolRotationLimit);
    case CheckFailure::BallJointLimit: return ik(IkStatus::BallJointLimit);
    case CheckFailure::BranchJump:
        std::snprintf(buf, sizeof buf, "arm %d changed elbow branch (went through its serial singularity)", arm + 1);
        return prefix + std::string(buf);
    case CheckFailure::JointVelocity:
        std::snprintf(buf, sizeof buf, "joint %d speed %.2f rad/s exceeds the limit %.2f rad/s", arm + 1, value, limit);
        return prefix + std::string(buf);
    case CheckFailure::JointAcceleration:
        std::snprintf(buf, sizeof buf, "joint %d acceleration %.1f rad/s² exceeds the limit %.1f rad/s²", arm + 1,
                      value, limit);
        return prefix + std::string(buf);
    case CheckFailure::JointJerk:
        std::snprintf(buf, sizeof buf, "joint %d jerk %.0f rad/s³ exceeds the limit %.0f rad/s³", arm + 1, value,
                      limit);
        return prefix + std::string(buf);
    }
    return prefix + std::string("unknown failure");
}

namespace {

CheckFailure failureFrom(IkStatus status)
{
    switch (status) {
    case IkStatus::Ok: return CheckFailure::None;
    case IkStatus::NonFinitePose: return CheckFailure::NonFinite;
    case IkStatus::Unreachable: return CheckFailure::Unreachable;
    case IkStatus::JointLimit: return CheckFailure::JointLimit;
    case IkStatus::ToolRotationLimit: return CheckFailure::ToolRotationLimit;
    case IkStatus::BallJointLimit: return CheckFailure::BallJointLimit;
    }
    return CheckFailure::NonFinite;
}

/// Bit i set when arm i is on the elbow-out branch: B_ii = e·∂E/∂θ > 0 with e = B − E,
/// E = A + L1 c(θ), ∂E/∂θ = L1 c'(θ) (one cos/sin pair per arm; the sign is all that matters).
unsigned branchBits(const kinematics::DeltaKinematics &kin, const kinematics::Pose &pose, const JointVector &q)
{
    std::array<Vec3, 4> B, dB;
    kin.attachmentPoints(pose, B, dB);
    const double L1 = kin.geometry().upperArm;
    unsigned bits = 0;
    for (int i = 0; i < kin.motorArms(); ++i) {
        const kinematics::ArmFrame &f = kin.arm(i);
        const double c = std::cos(q[i]), s = std::sin(q[i]);
        const Vec3 radial = c * f.radial - s * Vec3::UnitZ();
        const Vec3 tangent = -s * f.radial - c * Vec3::UnitZ();
        const Vec3 e = B[static_cast<std::size_t>(i)] - f.axisPoint - L1 * radial;
        if (e.dot(tangent) > 0.0)
            bits |= 1u << static_cast<unsigned>(i);
    }
    return bits;
}

/// Checks |rate| against limit (0 = unchecked), tracks the peak, and records the worst offender.
bool checkRate(const JointVector &rate, double limit, double tolerance, JointVector &peak, int &joint,
               double &value)
{
    const JointVector a = rate.cwiseAbs();
    peak = peak.cwiseMax(a);
    if (!(limit > 0.0))
        return true;
    // NaN rates cannot happen (IK never returns NaN joints) but must not pass either.
    double worst = 0.0;
    joint = -1;
    for (Eigen::Index i = 0; i < 4; ++i) {
        if (!(a[i] <= limit * (1.0 + tolerance)) && !(a[i] <= worst)) {
            worst = a[i];
            joint = static_cast<int>(i);
        }
    }
    value = worst;
    return joint < 0;
}

} // namespace

TrajectoryCheck checkTrajectory(const Trajectory &trajectory, const kinematics::DeltaKinematics &kin,
                                const JointLimits &limits, double sampleDt, const CheckOptions &options)
{
    TrajectoryCheck r;
    char buf[128];
    const double T = trajectory.duration();
    if (!(std::isfinite(sampleDt) && sampleDt > 0.0)) {
        std::snprintf(buf, sizeof buf, "sampleDt = %g s (must be finite and > 0)", sampleDt);
        r.failure = CheckFailure::InvalidArgument;
        r.detail = buf;
        return r;
    }
    if (!(std::isfinite(T) && T >= 0.0)) {
        std::snprintf(buf, sizeof buf, "trajectory duration = %g s (must be finite and >= 0)", T);
        r.failure = CheckFailure::InvalidArgument;
        r.detail = buf;
        return r;
    }
    // 1e-12 keeps T/dt = 250.00000000000003 from adding a needless 251st interval.
    const double intervals = std::ceil(T / sampleDt * (1.0 - 1e-12));
    if (!(intervals <= static_cast<double>(options.maxSamples))) {
        std::snprintf(buf, sizeof buf, "%.0f samples for T = %g s at dt = %g s (more than %d)", intervals, T,
                      sampleDt, options.maxSamples);
        r.failure = CheckFailure::InvalidArgument;
        r.detail = buf;
        return r;
    }
    const int n = static_cast<int>(intervals);
    const double h = n > 0 ? T / n : 0.0;
    r.step = h;
    const double invH = n > 0 ? 1.0 / h : 0.0;

    // q[0] is the newest solution, q[3] the oldest: a fixed ring, no allocation in the loop.
    std::array<JointVector, 4> q;
    q.fill(JointVector::Zero());
    const JointVector *previous = options.initialJoints ? &*options.initialJoints : nullptr;
    JointVector prevStore = JointVector::Zero();
    unsigned prevBranch = 0;
    int joint = -1;
    double value = 0.0;
    for (int k = 0; k <= n; ++k) {
        const double t = k == n ? T : k * h;
        const TrajectorySample s = trajectory.sample(t);
        const kinematics::IkResult ik = kin.inverseChecked(s.pose, previous);
        r.samples = k + 1;
        auto fail = [&](CheckFailure f) {
            r.failure = f;
            r.sample = k;
            r.time = t;
            r.pose = s.pose;
            return r;
        };
        if (!ik.ok()) {
            r.arm = ik.arm;
            r.margin = ik.margin;
            return fail(failureFrom(ik.status));
        }
        const unsigned branch = branchBits(kin, s.pose, ik.joints);
        if (k > 0 && branch != prevBranch) {
            const unsigned changed = branch ^ prevBranch;
            int arm = 0;
            while (!(changed & (1u << static_cast<unsigned>(arm))))
                ++arm;
            r.arm = arm;
            return fail(CheckFailure::BranchJump);
        }
        prevBranch = branch;
        q[3] = q[2];
        q[2] = q[1];
        q[1] = q[0];
        q[0] = ik.joints;
        prevStore = ik.joints;
        previous = &prevStore;
        r.finalJoints = ik.joints;

        if (!options.checkRates)
            continue;
        auto rateFail = [&](CheckFailure f, double limit) {
            r.arm = joint;
            r.value = value;
            r.limit = limit;
            return fail(f);
        };
        if (k >= 1 && !checkRate((q[0] - q[1]) * invH, limits.maxVelocity, options.tolerance, r.peakVelocity, joint,
                                 value))
            return rateFail(CheckFailure::JointVelocity, limits.maxVelocity);
        if (k >= 2 && !checkRate((q[0] - 2.0 * q[1] + q[2]) * (invH * invH), limits.maxAcceleration, options.tolerance,
                                 r.peakAcceleration, joint, value))
            return rateFail(CheckFailure::JointAcceleration, limits.maxAcceleration);
        if (k >= 3 && !checkRate((q[0] - 3.0 * q[1] + 3.0 * q[2] - q[3]) * (invH * invH * invH), limits.maxJerk,
                                 options.tolerance, r.peakJerk, joint, value))
            return rateFail(CheckFailure::JointJerk, limits.maxJerk);
    }
    return r;
}

TrajectoryCheck checkReachability(const Trajectory &trajectory, const kinematics::DeltaKinematics &kin, double sampleDt)
{
    CheckOptions o;
    o.checkRates = false;
    return checkTrajectory(trajectory, kin, JointLimits{}, sampleDt, o);
}

} // namespace deltapick::motion
