#include "core/kinematics/delta_kinematics.h"

#include <Eigen/LU>

#include <cmath>
#include <cstdio>
#include <limits>

namespace deltapick::kinematics {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string formatArm(const char *what, int arm, double value, const char *unit)
{
    char buf[128];
    std::snprintf(buf, sizeof buf, "%s: arm %d, %s %.1f %s", what, arm + 1,
                  std::string_view(unit) == "mm" ? "out of reach by" : "over the limit by", value, unit);
    return buf;
}

} // namespace

std::string IkResult::message() const
{
    switch (status) {
    case IkStatus::Ok: return "reachable";
    case IkStatus::NonFinitePose: return "invalid target: the pose contains NaN or infinity";
    case IkStatus::Unreachable: return formatArm("unreachable", arm, -margin * 1000.0, "mm");
    case IkStatus::JointLimit: return formatArm("joint limit", arm, margin * 180.0 / std::numbers::pi, "deg");
    case IkStatus::BallJointLimit: return formatArm("ball-joint limit", arm, margin * 180.0 / std::numbers::pi, "deg");
    case IkStatus::ToolRotationLimit: {
        char buf[96];
        std::snprintf(buf, sizeof buf, "tool rotation limit: over by %.1f deg", margin * 180.0 / std::numbers::pi);
        return buf;
    }
    }
    return "unknown";
}

std::string FkResult::message() const
{
    switch (status) {
    case FkStatus::Ok: return "ok";
    case FkStatus::NonFiniteJoints: return "invalid joints: NaN or infinity";
    case FkStatus::NoConvergence: return "forward kinematics did not converge (singular pose or bad guess)";
    case FkStatus::NoSolution: return "no pose satisfies these joint angles";
    }
    return "unknown";
}

DeltaKinematics::DeltaKinematics(const DeltaGeometry &geometry)
    : m_geometry(geometry)
{
    if (validate(m_geometry)) {
        m_valid = false;
        m_geometry = DeltaGeometry::defaultFor(geometry.platform);
    }
    m_arms = m_geometry.motorArmCount();
    buildFrames();
    buildPlate();

    // Home: the middle of the reachable stretch of the z axis.
    double zFirst = kNaN, zLast = kNaN;
    const double reach = m_geometry.upperArm + m_geometry.forearm;
    for (double z = -0.01; z > -reach; z -= 0.002) {
        if (inverseChecked(Pose{0, 0, z, 0}).ok()) {
            if (std::isnan(zFirst))
                zFirst = z;
            zLast = z;
        }
    }
    m_home = Pose{0, 0, std::isnan(zFirst) ? -0.5 * reach : 0.5 * (zFirst + zLast), 0};
}

void DeltaKinematics::buildFrames()
{
    for (int i = 0; i < 4; ++i) {
        const double a = m_geometry.armAzimuth[std::size_t(i)];
        ArmFrame &f = m_frames[std::size_t(i)];
        f.radial = Vec3(std::cos(a), std::sin(a), 0.0);
        f.tangential = Vec3::UnitZ().cross(f.radial);
        f.axisPoint = m_geometry.baseRadius * f.radial;
    }
}

void DeltaKinematics::buildPlate()
{
    const auto &g = m_geometry;
    for (int i = 0; i < 4; ++i) {
        const double a = g.armAzimuth[std::size_t(i)];
        const double off = g.platform == PlatformKind::PaperRigid ? g.paperAttachmentOffset : 0.0;
        m_plateOffset[std::size_t(i)] = g.platformRadius * Vec3(std::cos(a + off), std::sin(a + off), 0.0);
    }
    if (g.platform != PlatformKind::ArticulatedPlate)
        return;
    // Bar A carries arms 1-2, bar B arms 3-4. The parallelogram link joins the bar centres.
    const Vec3 cA = 0.5 * (m_plateOffset[0] + m_plateOffset[1]);
    const Vec3 cB = 0.5 * (m_plateOffset[2] + m_plateOffset[3]);
    const Vec3 link = cB - cA;
    m_barHalfLength = 0.5 * link.norm();
    m_psi0 = std::atan2(link.y(), link.x());
    const Vec3 u0(std::cos(m_psi0), std::sin(m_psi0), 0.0);
    m_barSign = {-1.0, -1.0, 1.0, 1.0};
    for (std::size_t i = 0; i < 4; ++i)
        m_plateOffset[i] -= m_barSign[i] * m_barHalfLength * u0; // c_i
}

void DeltaKinematics::attachmentPoints(const Pose &pose, std::array<Vec3, 4> &B, std::array<Vec3, 4> &dBdPhi) const
{
    const Vec3 P = pose.position();
    switch (m_geometry.platform) {
    case PlatformKind::PaperRigid: {
        const double c = std::cos(pose.phi), s = std::sin(pose.phi);
        for (std::size_t i = 0; i < 4; ++i) {
            const Vec3 &p = m_plateOffset[i];
            const Vec3 rp(c * p.x() - s * p.y(), s * p.x() + c * p.y(), 0.0);
            B[i] = P + rp;
            dBdPhi[i] = Vec3(-rp.y(), rp.x(), 0.0);
        }
        break;
    }
    case PlatformKind::ArticulatedPlate: {
        const double k = m_geometry.plateGearRatio;
        const double psi = m_psi0 + pose.phi / k;
        const double c = std::cos(psi), s = std::sin(psi);
        for (std::size_t i = 0; i < 4; ++i) {
            const double h = m_barSign[i] * m_barHalfLength;
            B[i] = P + m_plateOffset[i] + h * Vec3(c, s, 0.0);
            dBdPhi[i] = (h / k) * Vec3(-s, c, 0.0);
        }
        break;
    }
    case PlatformKind::ThreeArmsRotary:
        for (std::size_t i = 0; i < 4; ++i) {
            B[i] = P + m_plateOffset[i];
            dBdPhi[i] = Vec3::Zero();
        }
        break;
    }
}

IkResult DeltaKinematics::inverse(const Pose &pose, const JointVector *previous) const
{
    IkResult r;
    if (!pose.isFinite()) {
        r.status = IkStatus::NonFinitePose;
        return r;
    }
    const auto &g = m_geometry;
    if (std::abs(pose.phi) > g.toolRotationLimit) {
        r.status = IkStatus::ToolRotationLimit;
        r.margin = std::abs(pose.phi) - g.toolRotationLimit;
        return r;
    }
    std::array<Vec3, 4> B, dB;
    attachmentPoints(pose, B, dB);
    const bool out = g.branch == ElbowBranch::Out;
    for (int i = 0; i < m_arms; ++i) {
        const auto ui = std::size_t(i);
        const double prev = previous ? (*previous)[i] : kNaN;
        const ArmSolution s = solveArm(m_frames[ui], g.upperArm, g.forearm, B[ui], prev, out);
        if (!s.reachable) {
            r.status = IkStatus::Unreachable;
            r.arm = i;
            r.margin = s.margin;
            r.joints.setZero();
            return r;
        }
        r.joints[i] = s.theta;
        if (s.theta < g.jointMin[ui] || s.theta > g.jointMax[ui]) {
            r.status = IkStatus::JointLimit;
            r.arm = i;
            r.margin = s.theta < g.jointMin[ui] ? g.jointMin[ui] - s.theta : s.theta - g.jointMax[ui];
            r.joints.setZero();
            return r;
        }
    }
    if (m_arms == 3) {
        const double q4 = pose.phi + g.rotaryOffset;
        if (std::abs(q4) > g.rotaryJointLimit) {
            r.status = IkStatus::JointLimit;
            r.arm = 3;
            r.margin = std::abs(q4) - g.rotaryJointLimit;
            r.joints.setZero();
            return r;
        }
        r.joints[3] = q4;
    }
    return r;
}

IkResult DeltaKinematics::inverseChecked(const Pose &pose, const JointVector *previous) const
{
    IkResult r = inverse(pose, previous);
    if (!r.ok())
        return r;
    std::array<Vec3, 4> B, dB;
    attachmentPoints(pose, B, dB);
    for (int i = 0; i < m_arms; ++i) {
        const auto ui = std::size_t(i);
        const Vec3 e = B[ui] - elbowPosition(m_frames[ui], m_geometry.upperArm, r.joints[i]);
        const double swing = std::asin(std::min(1.0, std::abs(e.dot(m_frames[ui].tangential)) / m_geometry.forearm));
        if (swing > m_geometry.ballJointLimit) {
            r.status = IkStatus::BallJointLimit;
            r.arm = i;
            r.margin = swing - m_geometry.ballJointLimit;
            r.joints.setZero();
            return r;
        }
    }
    return r;
}

JacobianResult DeltaKinematics::jacobian(const Pose &pose, const JointVector &joints) const
{
    JacobianResult j;
    std::array<Vec3, 4> B, dB;
    attachmentPoints(pose, B, dB);
    const auto &g = m_geometry;
    double serial = 1.0;
    Eigen::Matrix4d An = Eigen::Matrix4d::Zero();
    for (int i = 0; i < m_arms; ++i) {
        const auto ui = std::size_t(i);
        const Vec3 e = B[ui] - elbowPosition(m_frames[ui], g.upperArm, joints[i]);
        const double bii = e.dot(elbowDerivative(m_frames[ui], g.upperArm, joints[i]));
        j.A.row(i) << e.x(), e.y(), e.z(), e.dot(dB[ui]);
        j.B[i] = bii;
        const double en = e.norm();
        serial = std::min(serial, std::abs(bii) / (g.upperArm * en));
        An.row(i) = j.A.row(i) / en;
        An(i, 3) /= g.platformRadius;
    }
    if (m_arms == 3) {
        j.A.row(3) << 0, 0, 0, 1;
        j.B[3] = 1.0;
        An.row(3) << 0, 0, 0, 1;
    }
    j.serialMeasure = serial;
    j.parallelMeasure = std::abs(An.determinant());
    j.ok = serial > 1e-12;
    if (j.ok)
        j.J = j.B.cwiseInverse().asDiagonal() * j.A;
    return j;
}

FkResult DeltaKinematics::forward(const JointVector &joints, const Pose &guess) const
{
    if (!joints.allFinite())
        return FkResult{FkStatus::NonFiniteJoints, {}, 0, 0.0};
    if (m_arms == 3)
        return forwardThreeArms(joints);
    return forwardNewton(joints, guess.isFinite() ? guess : m_home);
}

FkResult DeltaKinematics::forwardNewton(const JointVector &joints, const Pose &guess) const
{
    const auto &g = m_geometry;
    std::array<Vec3, 4> E;
    for (std::size_t i = 0; i < 4; ++i)
        E[i] = elbowPosition(m_frames[i], g.upperArm, joints[Eigen::Index(i)]);

    const double L2sq = g.forearm * g.forearm;
    Eigen::Vector4d x = guess.vector();
    std::array<Vec3, 4> B, dB;
    auto residuals = [&](const Eigen::Vector4d &p, Eigen::Vector4d &f, Eigen::Matrix4d *Jf) {
        attachmentPoints(Pose::fromVector(p), B, dB);
        for (int i = 0; i < 4; ++i) {
            const auto ui = std::size_t(i);
            const Vec3 e = B[ui] - E[ui];
            f[i] = e.squaredNorm() - L2sq;
            if (Jf)
                Jf->row(i) << 2 * e.x(), 2 * e.y(), 2 * e.z(), 2 * e.dot(dB[ui]);
        }
    };

    FkResult r;
    Eigen::Vector4d f;
    Eigen::Matrix4d Jf;
    residuals(x, f, &Jf);
    double fNorm = f.norm();
    constexpr int kMaxIterations = 30;
    int it = 0;
    for (; it < kMaxIterations && fNorm > 1e-15; ++it) {
        const Eigen::PartialPivLU<Eigen::Matrix4d> lu(Jf);
        Eigen::Vector4d step = lu.solve(-f);
        if (!step.allFinite())
            break;
        // Damping: halve the step until the residual decreases (keeps Newton in the basin of the
        // assembly mode of the guess).
        double lambda = 1.0;
        Eigen::Vector4d trial, fTrial;
        bool improved = false;
        for (int h = 0; h < 12; ++h) {
            trial = x + lambda * step;
            residuals(trial, fTrial, nullptr);
            if (fTrial.norm() < fNorm) {
                improved = true;
                break;
            }
            lambda *= 0.5;
        }
        if (!improved)
            break;
        x = trial;
        residuals(x, f, &Jf);
        fNorm = f.norm();
        if ((lambda * step).norm() < 1e-15)
            break;
    }
    r.iterations = it;
    r.pose = Pose::fromVector(x);
    double worst = 0.0;
    for (std::size_t i = 0; i < 4; ++i)
        worst = std::max(worst, std::abs((B[i] - E[i]).norm() - g.forearm));
    r.residual = worst;
    r.status = (worst <= 1e-9 && x.allFinite()) ? FkStatus::Ok : FkStatus::NoConvergence;
    return r;
}

FkResult DeltaKinematics::forwardThreeArms(const JointVector &joints) const
{
    // Three spheres of radius L2 centred at S_i = E_i − c_i meet at the tool centre P.
    const auto &g = m_geometry;
    std::array<Vec3, 3> S;
    for (std::size_t i = 0; i < 3; ++i)
        S[i] = elbowPosition(m_frames[i], g.upperArm, joints[Eigen::Index(i)]) - m_plateOffset[i];

    FkResult r;
    const Vec3 ex = (S[1] - S[0]).normalized();
    const double i = ex.dot(S[2] - S[0]);
    Vec3 ey = S[2] - S[0] - i * ex;
    const double eyNorm = ey.norm();
    const double d = (S[1] - S[0]).norm();
    if (eyNorm < 1e-12 || d < 1e-12) {
        r.status = FkStatus::NoSolution;
        return r;
    }
    ey /= eyNorm;
    const Vec3 ez = ex.cross(ey);
    const double j = ey.dot(S[2] - S[0]);
    const double L2sq = g.forearm * g.forearm;
    const double xLocal = d / 2.0;                       // equal radii
    const double yLocal = (i * i + j * j - 2 * i * xLocal) / (2 * j);
    const double zz = L2sq - xLocal * xLocal - yLocal * yLocal;
    if (!(zz >= 0.0)) {
        r.status = FkStatus::NoSolution;
        return r;
    }
    const double zLocal = std::sqrt(zz);
    const Vec3 base = S[0] + xLocal * ex + yLocal * ey;
    Vec3 p1 = base + zLocal * ez, p2 = base - zLocal * ez;
    const Vec3 P = p1.z() < p2.z() ? p1 : p2; // the platform hangs below the elbows
    r.pose = Pose{P.x(), P.y(), P.z(), joints[3] - g.rotaryOffset};
    double worst = 0.0;
    for (std::size_t k = 0; k < 3; ++k)
        worst = std::max(worst, std::abs((P - S[k]).norm() - g.forearm));
    r.residual = worst;
    r.status = worst <= 1e-9 ? FkStatus::Ok : FkStatus::NoSolution;
    return r;
}

MechanismPoints DeltaKinematics::mechanism(const Pose &pose, const JointVector &joints) const
{
    MechanismPoints m;
    m.arms = m_arms;
    std::array<Vec3, 4> dB;
    attachmentPoints(pose, m.attach, dB);
    for (std::size_t i = 0; i < 4; ++i) {
        m.motor[i] = m_frames[i].axisPoint;
        m.elbow[i] = elbowPosition(m_frames[i], m_geometry.upperArm, joints[Eigen::Index(i)]);
    }
    return m;
}

} // namespace deltapick::kinematics
