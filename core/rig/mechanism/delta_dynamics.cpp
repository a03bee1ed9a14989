#include "core/rig/mechanism/delta_dynamics.h"

#include "core/kinematics/arm_solver.h"

#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>

namespace deltapick::rig {

using kinematics::JointVector;
using kinematics::Pose;
using kinematics::Vec3;

namespace {

/// Below this |det Â| (A with unit rows, see JacobianResult::parallelMeasure) the plate is treated as
/// parallel-singular: Jx = A⁻¹ B would amplify joint motion by more than ~10⁶.
constexpr double kParallelSingular = 1e-7;
/// Below this sine of the upper-arm/forearm angle the arm is treated as stretched (serial singular).
constexpr double kSerialSingular = 1e-6;
/// Step of the central difference that gives ∂²B/∂φ² from the kinematics' ∂B/∂φ [rad]: truncation
/// error ~ h²/6 ‖∂⁴B‖ ≈ 1e-10 m, round-off ~ ε ‖∂B‖ / h ≈ 1e-13 m.
constexpr double kPhiStep = 1e-4;

} // namespace

const char *configurationStatusName(ConfigurationStatus status)
{
    switch (status) {
    case ConfigurationStatus::Ok: return "ok";
    case ConfigurationStatus::NonFinite: return "non-finite joints or guess";
    case ConfigurationStatus::NoAssembly: return "no assembly: forward kinematics found no pose";
    case ConfigurationStatus::SerialSingular: return "serial singularity: an arm is stretched or folded";
    case ConfigurationStatus::ParallelSingular: return "parallel singularity: the plate has a free motion";
    }
    return "unknown";
}

DeltaDynamics::DeltaDynamics(const kinematics::DeltaKinematics &kinematics, const MechanismParams &params)
    : m_kin(kinematics)
    , m_params(params)
{
    if (validate(m_params)) {
        m_valid = false;
        m_params = MechanismParams::deltaPickDefault();
    }
    m_arms = m_kin.motorArms();
    updateDerived();
}

void DeltaDynamics::setPayloadMass(double kg)
{
    m_params.payloadMass = std::isfinite(kg) ? std::max(0.0, kg) : 0.0;
    updateDerived();
}

void DeltaDynamics::updateDerived()
{
    const double L1 = m_kin.geometry().upperArm;
    const double reflected = m_params.drive.reflectedInertia();
    for (int i = 0; i < 4; ++i) {
        const bool rotary = i >= m_arms;
        m_jointInertia[i] = (rotary ? m_params.rotaryAxisInertia : m_params.armInertia(L1)) + reflected;
        m_gravityMoment[i] = rotary ? 0.0 : m_params.gravity * m_params.armMassMoment(L1);
    }
    m_travellingMass = m_params.travellingMass(m_arms);
}

Eigen::Vector4d DeltaDynamics::platformMassDiagonal() const
{
    return {m_travellingMass, m_travellingMass, m_travellingMass, m_params.toolInertia};
}

DynamicsConfiguration DeltaDynamics::configure(const JointVector &q, const Pose &guess) const
{
    DynamicsConfiguration c;
    c.q = q;
    if (!q.allFinite()) {
        c.status = ConfigurationStatus::NonFinite;
        return c;
    }
    const kinematics::FkResult fk = m_kin.forward(q, guess.isFinite() ? guess : m_kin.homePose());
    if (!fk.ok()) {
        c.status = ConfigurationStatus::NoAssembly;
        return c;
    }
    c.pose = fk.pose;
    c.jacobian = m_kin.jacobian(c.pose, q);
    if (!c.jacobian.ok || c.jacobian.serialMeasure < kSerialSingular) {
        c.status = ConfigurationStatus::SerialSingular;
        return c;
    }
    if (c.jacobian.parallelMeasure < kParallelSingular) {
        c.status = ConfigurationStatus::ParallelSingular;
        return c;
    }
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(c.jacobian.A);
    c.Jx = lu.solve(Eigen::Matrix4d(c.jacobian.B.asDiagonal()));
    c.status = c.Jx.allFinite() ? ConfigurationStatus::Ok : ConfigurationStatus::ParallelSingular;
    return c;
}

DynamicsConfiguration DeltaDynamics::configure(const JointVector &q) const
{
    return configure(q, m_kin.homePose());
}

Eigen::Matrix4d DeltaDynamics::massMatrix(const DynamicsConfiguration &c) const
{
    Eigen::Matrix4d M = c.Jx.transpose() * platformMassDiagonal().asDiagonal() * c.Jx;
    M.diagonal() += m_jointInertia;
    // The product is symmetric in exact arithmetic; make it so in floating point for the solver.
    return 0.5 * (M + M.transpose());
}

Eigen::Vector4d DeltaDynamics::biasAcceleration(const DynamicsConfiguration &c, const JointRateVector &qd) const
{
    const auto &g = m_kin.geometry();
    const Eigen::Vector4d xd = c.Jx * qd;
    const Vec3 pd = xd.head<3>();
    const double phid = xd[3];

    std::array<Vec3, 4> B, dB, Bp, dBp, Bm, dBm;
    m_kin.attachmentPoints(c.pose, B, dB);
    Pose plus = c.pose, minus = c.pose;
    plus.phi += kPhiStep;
    minus.phi -= kPhiStep;
    m_kin.attachmentPoints(plus, Bp, dBp);
    m_kin.attachmentPoints(minus, Bm, dBm);

    Eigen::Vector4d gamma = Eigen::Vector4d::Zero();
    for (int i = 0; i < m_arms; ++i) {
        const auto ui = std::size_t(i);
        const kinematics::ArmFrame &arm = m_kin.arm(i);
        const double theta = c.q[i];
        const double thetad = qd[i];
        const Vec3 E = kinematics::elbowPosition(arm, g.upperArm, theta);
        const Vec3 dE = kinematics::elbowDerivative(arm, g.upperArm, theta);
        const Vec3 ddE = -(E - arm.axisPoint);
        const Vec3 ddB = (dBp[ui] - dBm[ui]) / (2.0 * kPhiStep);
        const Vec3 e = B[ui] - E;
        const Vec3 ed = pd + dB[ui] * phid - dE * thetad;
        gamma[i] = ed.squaredNorm() + e.dot(ddB) * phid * phid - e.dot(ddE) * thetad * thetad;
    }
    // ThreeArmsRotary: the 4th constraint φ̇ = θ̇4 is linear, γ4 = 0.
    const Eigen::PartialPivLU<Eigen::Matrix4d> lu(c.jacobian.A);
    return -lu.solve(gamma);
}

JointTorque DeltaDynamics::velocityTorque(const DynamicsConfiguration &c, const JointRateVector &qd) const
{
    return c.Jx.transpose() * (platformMassDiagonal().asDiagonal() * biasAcceleration(c, qd));
}

JointTorque DeltaDynamics::gravityTorque(const DynamicsConfiguration &c) const
{
    JointTorque tau = c.Jx.transpose() * Eigen::Vector4d(0.0, 0.0, -m_travellingMass * m_params.gravity, 0.0);
    for (int i = 0; i < m_arms; ++i)
        tau[i] += m_gravityMoment[i] * std::cos(c.q[i]);
    return tau;
}

JointTorque DeltaDynamics::frictionTorque(const JointRateVector &qd) const
{
    const double vEps = m_params.coulombSmoothingVelocity;
    JointTorque f;
    for (int i = 0; i < 4; ++i)
        f[i] = m_params.viscousFriction * qd[i] + m_params.coulombFriction * std::tanh(qd[i] / vEps);
    return f;
}

JointTorque DeltaDynamics::inverseDynamics(const DynamicsConfiguration &c, const JointRateVector &qd,
                                           const JointRateVector &qdd) const
{
    return massMatrix(c) * qdd + velocityTorque(c, qd) - gravityTorque(c) + frictionTorque(qd);
}

JointRateVector DeltaDynamics::forwardDynamics(const DynamicsConfiguration &c, const JointRateVector &qd,
                                               const JointTorque &tau) const
{
    const Eigen::Matrix4d M = massMatrix(c);
    const JointTorque rhs = tau - velocityTorque(c, qd) + gravityTorque(c) - frictionTorque(qd);
    return M.llt().solve(rhs);
}

JointTorque DeltaDynamics::staticHoldingTorque(const DynamicsConfiguration &c) const
{
    return -gravityTorque(c);
}

std::optional<JointTorque> DeltaDynamics::inverseDynamics(const JointVector &q, const JointRateVector &qd,
                                                          const JointRateVector &qdd) const
{
    const DynamicsConfiguration c = configure(q);
    if (!c.ok())
        return std::nullopt;
    return inverseDynamics(c, qd, qdd);
}

std::optional<JointRateVector> DeltaDynamics::forwardDynamics(const JointVector &q, const JointRateVector &qd,
                                                         const JointTorque &tau) const
{
    const DynamicsConfiguration c = configure(q);
    if (!c.ok())
        return std::nullopt;
    return forwardDynamics(c, qd, tau);
}

std::optional<JointTorque> DeltaDynamics::staticHoldingTorque(const JointVector &q) const
{
    const DynamicsConfiguration c = configure(q);
    if (!c.ok())
        return std::nullopt;
    return staticHoldingTorque(c);
}

Eigen::Vector4d DeltaDynamics::toolVelocity(const DynamicsConfiguration &c, const JointRateVector &qd) const
{
    return c.Jx * qd;
}

Eigen::Vector4d DeltaDynamics::toolAcceleration(const DynamicsConfiguration &c, const JointRateVector &qd,
                                                const JointRateVector &qdd) const
{
    return c.Jx * qdd + biasAcceleration(c, qd);
}

double DeltaDynamics::kineticEnergy(const DynamicsConfiguration &c, const JointRateVector &qd) const
{
    return 0.5 * qd.dot(massMatrix(c) * qd);
}

double DeltaDynamics::potentialEnergy(const DynamicsConfiguration &c) const
{
    // Elbow height is −L1 sin θ, so the arm's potential is −g κ sin θ.
    double v = m_travellingMass * m_params.gravity * c.pose.z;
    for (int i = 0; i < m_arms; ++i)
        v -= m_gravityMoment[i] * std::sin(c.q[i]);
    return v;
}

JointTorque DeltaDynamics::motorTorqueFromJoint(const JointTorque &tauJoint, const JointRateVector &qd) const
{
    const double N = m_params.drive.gearRatio;
    const double eta = m_params.drive.efficiency;
    JointTorque m;
    for (int i = 0; i < 4; ++i) {
        const bool loadDrives = tauJoint[i] * qd[i] < 0.0;
        m[i] = loadDrives ? tauJoint[i] * eta / N : tauJoint[i] / (N * eta);
    }
    return m;
}

JointTorque DeltaDynamics::jointTorqueFromMotor(const JointTorque &tauMotor, const JointRateVector &qd) const
{
    const double N = m_params.drive.gearRatio;
    const double eta = m_params.drive.efficiency;
    const double vEps = m_params.coulombSmoothingVelocity;
    JointTorque t;
    for (int i = 0; i < 4; ++i) {
        // w = 1 while the motor drives (τ_m q̇ > 0), 0 while it is driven, smooth in between.
        const double sign = tauMotor[i] >= 0.0 ? 1.0 : -1.0;
        const double w = 0.5 * (1.0 + std::tanh(sign * qd[i] / vEps));
        t[i] = N * tauMotor[i] * (w * eta + (1.0 - w) / eta);
    }
    return t;
}

} // namespace deltapick::rig
