#include "core/motion/joint_rates.h"

#include <array>
#include <cmath>

namespace deltapick::motion {

using kinematics::Vec3;

bool jointRates(const kinematics::DeltaKinematics &kin, const kinematics::Pose &pose,
                const kinematics::JointVector &joints, const Eigen::Vector4d &d1, const Eigen::Vector4d &d2,
                const Eigen::Vector4d &d3, JointRates &out)
{
    out = JointRates{};
    // 1e-3 rad balances truncation (h² b'''''/6 ~ 1e-7 relative) against round-off (ε/h² ~ 1e-10).
    constexpr double h = 1e-3;
    std::array<Vec3, 4> B, b1, Bp, b1p, Bm, b1m;
    kin.attachmentPoints(pose, B, b1);
    kinematics::Pose p = pose;
    p.phi = pose.phi + h;
    kin.attachmentPoints(p, Bp, b1p);
    p.phi = pose.phi - h;
    kin.attachmentPoints(p, Bm, b1m);

    const double L1 = kin.geometry().upperArm;
    const Vec3 v = d1.head<3>(), a = d2.head<3>(), j = d3.head<3>();
    const double w = d1[3], dw = d2[3], ddw = d3[3];
    const int arms = kin.motorArms();
    for (int i = 0; i < arms; ++i) {
        const auto ui = static_cast<std::size_t>(i);
        const kinematics::ArmFrame &f = kin.arm(i);
        const double th = joints[i];
        const double ct = std::cos(th), st = std::sin(th);
        const Vec3 c = ct * f.radial - st * Vec3::UnitZ();
        const Vec3 cd = -st * f.radial - ct * Vec3::UnitZ();
        const Vec3 e = B[ui] - (f.axisPoint + L1 * c);
        const double D = L1 * e.dot(cd);
        if (!(std::abs(D) > 1e-12))
            return false;
        const Vec3 b2 = (b1p[ui] - b1m[ui]) / (2.0 * h);
        const Vec3 b3 = (b1p[ui] - 2.0 * b1[ui] + b1m[ui]) / (h * h);
        const Vec3 Bd = v + b1[ui] * w;
        const Vec3 Bdd = a + b2 * (w * w) + b1[ui] * dw;
        const Vec3 Bddd = j + b3 * (w * w * w) + b2 * (3.0 * w * dw) + b1[ui] * ddw;
        const double ec = L1 * e.dot(c);

        const double qd = e.dot(Bd) / D;
        const Vec3 ed = Bd - L1 * qd * cd;
        const double qdd = (ed.squaredNorm() + e.dot(Bdd) + ec * qd * qd) / D;
        const Vec3 edd = Bdd - L1 * (qdd * cd - (qd * qd) * c);
        const double qddd = qd * qd * qd + (3.0 * ed.dot(edd) + e.dot(Bddd) + 3.0 * ec * qd * qdd) / D;
        out.velocity[i] = qd;
        out.acceleration[i] = qdd;
        out.jerk[i] = qddd;
    }
    if (arms == 3) {
        out.velocity[3] = w;
        out.acceleration[3] = dw;
        out.jerk[3] = ddw;
    }
    return true;
}

} // namespace deltapick::motion
