#pragma once
// Energies of the simplified delta model computed the long way, from the kinematics core and the raw
// parameters only (no DeltaDynamics code), so the dynamics tests compare two independent derivations.

#include "core/kinematics/arm_solver.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/rig/mechanism/mechanism_params.h"

#include <Eigen/LU>

#include <optional>

namespace deltapick::rig::testing {

/// Lumped masses of the model: per arm the upper arm at l_cg plus elbow + r m_fa at the elbow; the
/// travelling plate m_nt at the tool centre; joint inertias about their own axes.
struct LumpedModel
{
    double elbowLumpedMass = 0.0;  ///< m_elbow + r m_fa [kg]
    double travellingMass = 0.0;   ///< m_nt [kg]
    Eigen::Vector4d jointInertia = Eigen::Vector4d::Zero();
};

inline LumpedModel lumpedModel(const kinematics::DeltaKinematics &kin, const MechanismParams &p)
{
    LumpedModel m;
    const double L1 = kin.geometry().upperArm;
    const int arms = kin.motorArms();
    m.elbowLumpedMass = p.elbowMass + p.forearmSplit * p.forearmMass;
    m.travellingMass = p.platformMass + p.payloadMass + arms * (1.0 - p.forearmSplit) * p.forearmMass;
    const double rotor = p.drive.gearRatio * p.drive.gearRatio * (p.drive.motorInertia + p.drive.gearboxInertia);
    for (int i = 0; i < 4; ++i)
        m.jointInertia[i] = (i < arms ? p.upperArmInertia + m.elbowLumpedMass * L1 * L1 : p.rotaryAxisInertia) + rotor;
    return m;
}

/// Potential energy [J] of arms and plate at joints q, with the plate pose found by FK from `guess`.
inline std::optional<double> potentialEnergy(const kinematics::DeltaKinematics &kin, const MechanismParams &p,
                                             const kinematics::JointVector &q, const kinematics::Pose &guess)
{
    const kinematics::FkResult fk = kin.forward(q, guess);
    if (!fk.ok())
        return std::nullopt;
    const LumpedModel m = lumpedModel(kin, p);
    const double L1 = kin.geometry().upperArm;
    double v = m.travellingMass * p.gravity * fk.pose.z;
    for (int i = 0; i < kin.motorArms(); ++i) {
        const kinematics::Vec3 A = kin.arm(i).axisPoint;
        const kinematics::Vec3 E = kinematics::elbowPosition(kin.arm(i), L1, q[i]);
        const kinematics::Vec3 cg = A + (p.upperArmCentreOfMass / L1) * (E - A);
        v += p.gravity * (p.upperArmMass * cg.z() + m.elbowLumpedMass * E.z());
    }
    return v;
}

/// Kinetic energy [J] with the tool velocity from the kinematics Jacobian (q̇ = J ẋ solved for ẋ).
inline double kineticEnergy(const kinematics::DeltaKinematics &kin, const MechanismParams &p,
                            const kinematics::JointVector &q, const kinematics::Pose &pose, const Eigen::Vector4d &qd)
{
    const LumpedModel m = lumpedModel(kin, p);
    const kinematics::JacobianResult j = kin.jacobian(pose, q);
    const Eigen::Vector4d xd = j.J.fullPivLu().solve(qd);
    double t = 0.0;
    for (int i = 0; i < 4; ++i)
        t += 0.5 * m.jointInertia[i] * qd[i] * qd[i];
    t += 0.5 * m.travellingMass * xd.head<3>().squaredNorm() + 0.5 * p.toolInertia * xd[3] * xd[3];
    return t;
}

} // namespace deltapick::rig::testing
