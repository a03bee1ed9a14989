#include "core/rig/mechanism/mechanism_sim.h"

#include <algorithm>
#include <cmath>

namespace deltapick::rig {

using kinematics::JointVector;

const char *mechanismFaultName(MechanismFault fault)
{
    switch (fault) {
    case MechanismFault::None: return "none";
    case MechanismFault::NonFiniteCommand: return "non-finite motor torque command (replaced by 0)";
    case MechanismFault::NoAssembly: return "the joints reached a position with no assembled pose";
    case MechanismFault::Singular: return "the mechanism reached a singular pose";
    case MechanismFault::NonFiniteState: return "the integrator produced a non-finite state";
    }
    return "unknown";
}

namespace {

MechanismFault faultFrom(ConfigurationStatus status)
{
    switch (status) {
    case ConfigurationStatus::Ok: return MechanismFault::None;
    case ConfigurationStatus::NonFinite: return MechanismFault::NonFiniteState;
    case ConfigurationStatus::NoAssembly: return MechanismFault::NoAssembly;
    case ConfigurationStatus::SerialSingular:
    case ConfigurationStatus::ParallelSingular: return MechanismFault::Singular;
    }
    return MechanismFault::NonFiniteState;
}

} // namespace

MechanismSim::MechanismSim(const kinematics::DeltaKinematics &kinematics, const MechanismParams &params,
                           const MechanismSimConfig &config)
    : m_dyn(kinematics, params)
    , m_config(config)
{
    m_h = std::isfinite(config.step) ? std::clamp(config.step, 1e-5, 1e-2) : 1e-3;
    const auto &g = kinematics.geometry();
    for (int i = 0; i < 4; ++i) {
        const auto ui = std::size_t(i);
        if (i < kinematics.motorArms()) {
            m_lower[i] = g.jointMin[ui];
            m_upper[i] = g.jointMax[ui];
        } else {
            m_lower[i] = -g.rotaryJointLimit;
            m_upper[i] = g.rotaryJointLimit;
        }
    }
    updateStopDamping();
    const kinematics::IkResult home = kinematics.inverse(kinematics.homePose());
    reset(home.ok() ? home.joints : JointVector::Zero());
}

void MechanismSim::updateStopDamping()
{
    const double k = std::max(0.0, m_config.stops.stiffness);
    const double zeta = std::max(0.0, m_config.stops.dampingRatio);
    for (int i = 0; i < 4; ++i)
        m_stopDamping[i] = 2.0 * zeta * std::sqrt(k * m_dyn.jointInertia(i));
}

ConfigurationStatus MechanismSim::reset(const JointVector &q, const JointRateVector &qd)
{
    if (!qd.allFinite())
        return ConfigurationStatus::NonFinite;
    DynamicsConfiguration c = m_dyn.configure(q);
    if (!c.ok())
        return c.status;
    const JointTorque previousCommand = m_command;
    m_command.setZero(); // a reset starts unpowered, at t = 0
    const Derivative d = evaluate(c, qd);
    if (!d.ok) {
        m_command = previousCommand;
        return ConfigurationStatus::NonFinite;
    }
    m_current = c;
    m_state = MechanismState{};
    updateState(c, qd, d.qdd);
    return ConfigurationStatus::Ok;
}

bool MechanismSim::resetToPose(const kinematics::Pose &pose)
{
    const kinematics::IkResult ik = m_dyn.kinematics().inverse(pose);
    return ik.ok() && reset(ik.joints) == ConfigurationStatus::Ok;
}

void MechanismSim::setMotorTorques(const JointTorque &tauMotor)
{
    for (int i = 0; i < 4; ++i)
        setMotorTorque(i, tauMotor[i]);
}

double MechanismSim::sanitised(double tau)
{
    if (std::isfinite(tau))
        return tau;
    if (m_fault == MechanismFault::None)
        m_fault = MechanismFault::NonFiniteCommand;
    return 0.0;
}

void MechanismSim::setMotorTorque(int joint, double tauMotor)
{
    if (joint < 0 || joint > 3)
        return;
    m_command[joint] = sanitised(tauMotor);
    m_jointSide[std::size_t(joint)] = false;
    m_state.motorTorque[joint] = m_command[joint];
}

void MechanismSim::setJointTorques(const JointTorque &tauJoint)
{
    for (int i = 0; i < 4; ++i)
        setJointTorque(i, tauJoint[i]);
}

void MechanismSim::setJointTorque(int joint, double tauJoint)
{
    if (joint < 0 || joint > 3)
        return;
    m_command[joint] = sanitised(tauJoint);
    m_jointSide[std::size_t(joint)] = true;
    m_state.driveTorque[joint] = m_command[joint];
}

JointTorque MechanismSim::driveTorque(const JointRateVector &qd) const
{
    const JointTorque fromMotor = m_dyn.jointTorqueFromMotor(m_command, qd);
    JointTorque tau;
    for (int i = 0; i < 4; ++i)
        tau[i] = m_jointSide[std::size_t(i)] ? m_command[i] : fromMotor[i];
    return tau;
}

void MechanismSim::setPayloadMass(double kg)
{
    m_dyn.setPayloadMass(kg);
}

JointTorque MechanismSim::stopTorque(const JointVector &q, const JointRateVector &qd) const
{
    const double k = m_config.stops.stiffness;
    JointTorque tau = JointTorque::Zero();
    for (int i = 0; i < 4; ++i) {
        if (q[i] > m_upper[i])
            tau[i] = std::min(0.0, -k * (q[i] - m_upper[i]) - m_stopDamping[i] * qd[i]);
        else if (q[i] < m_lower[i])
            tau[i] = std::max(0.0, k * (m_lower[i] - q[i]) - m_stopDamping[i] * qd[i]);
    }
    return tau;
}

MechanismSim::Derivative MechanismSim::evaluate(const DynamicsConfiguration &c, const JointRateVector &qd) const
{
    Derivative d;
    const JointTorque tau = driveTorque(qd) + stopTorque(c.q, qd);
    d.qdd = m_dyn.forwardDynamics(c, qd, tau);
    d.ok = d.qdd.allFinite();
    d.fault = d.ok ? MechanismFault::None : MechanismFault::NonFiniteState;
    return d;
}

MechanismSim::Derivative MechanismSim::evaluateAt(const JointVector &q, const JointRateVector &qd,
                                                  DynamicsConfiguration &c) const
{
    if (!q.allFinite() || !qd.allFinite())
        return Derivative{false, MechanismFault::NonFiniteState, JointRateVector::Zero()};
    c = m_dyn.configure(q, m_current.pose);
    if (!c.ok())
        return Derivative{false, faultFrom(c.status), JointRateVector::Zero()};
    return evaluate(c, qd);
}

bool MechanismSim::step()
{
    const double h = m_h;
    const JointVector q0 = m_state.q;
    const JointRateVector v0 = m_state.qd;

    const Derivative k1 = evaluate(m_current, v0);
    if (!k1.ok) {
        failStep(k1.fault);
        return false;
    }
    DynamicsConfiguration c;
    const JointRateVector v2 = v0 + 0.5 * h * k1.qdd;
    const Derivative k2 = evaluateAt(q0 + 0.5 * h * v0, v2, c);
    if (!k2.ok) {
        failStep(k2.fault);
        return false;
    }
    const JointRateVector v3 = v0 + 0.5 * h * k2.qdd;
    const Derivative k3 = evaluateAt(q0 + 0.5 * h * v2, v3, c);
    if (!k3.ok) {
        failStep(k3.fault);
        return false;
    }
    const JointRateVector v4 = v0 + h * k3.qdd;
    const Derivative k4 = evaluateAt(q0 + h * v3, v4, c);
    if (!k4.ok) {
        failStep(k4.fault);
        return false;
    }
    const JointVector q1 = q0 + (h / 6.0) * (v0 + 2.0 * v2 + 2.0 * v3 + v4);
    const JointRateVector v1 = v0 + (h / 6.0) * (k1.qdd + 2.0 * k2.qdd + 2.0 * k3.qdd + k4.qdd);
    const Derivative end = evaluateAt(q1, v1, c);
    if (!end.ok) {
        failStep(end.fault);
        return false;
    }
    m_current = c;
    ++m_state.steps;
    updateState(c, v1, end.qdd);
    return true;
}

bool MechanismSim::advance(double duration)
{
    if (!std::isfinite(duration) || duration <= 0.0)
        return true;
    const auto n = static_cast<std::uint64_t>(std::llround(duration / m_h));
    bool ok = true;
    for (std::uint64_t i = 0; i < n; ++i)
        ok = step() && ok;
    return ok;
}

void MechanismSim::failStep(MechanismFault fault)
{
    if (m_fault == MechanismFault::None)
        m_fault = fault;
    ++m_failedSteps;
    ++m_state.steps;
    // Back to the last good position, at rest: the arm "freezes" rather than carrying a bad velocity on.
    const Derivative d = evaluate(m_current, JointRateVector::Zero());
    updateState(m_current, JointRateVector::Zero(), d.ok ? d.qdd : JointRateVector::Zero());
}

void MechanismSim::updateState(const DynamicsConfiguration &c, const JointRateVector &qd, const JointRateVector &qdd)
{
    MechanismState &s = m_state;
    s.time = static_cast<double>(s.steps) * m_h;
    s.q = c.q;
    s.qd = qd;
    s.qdd = qdd;
    s.pose = c.pose;
    s.toolVelocity = m_dyn.toolVelocity(c, qd);
    s.driveTorque = driveTorque(qd);
    const JointTorque motorFromJoint = m_dyn.motorTorqueFromJoint(s.driveTorque, qd);
    for (int i = 0; i < 4; ++i)
        s.motorTorque[i] = m_jointSide[std::size_t(i)] ? motorFromJoint[i] : m_command[i];
    s.loadTorque = s.driveTorque - m_dyn.params().drive.reflectedInertia() * qdd;
    s.gravityTorque = m_dyn.gravityTorque(c);
    s.frictionTorque = m_dyn.frictionTorque(qd);
    s.stopTorque = stopTorque(c.q, qd);
    s.kineticEnergy = m_dyn.kineticEnergy(c, qd);
    s.potentialEnergy = m_dyn.potentialEnergy(c);
    s.onStop = ((c.q - m_upper).array() > 0.0).any() || ((c.q - m_lower).array() < 0.0).any();
}

double MechanismSim::motorAngle(int joint) const
{
    if (joint < 0 || joint > 3)
        return 0.0;
    return m_dyn.params().drive.gearRatio * m_state.q[joint];
}

double MechanismSim::motorVelocity(int joint) const
{
    if (joint < 0 || joint > 3)
        return 0.0;
    return m_dyn.params().drive.gearRatio * m_state.qd[joint];
}

std::string MechanismSim::faultMessage() const
{
    if (m_fault == MechanismFault::None)
        return "ok";
    return std::string(mechanismFaultName(m_fault)) + " (" + std::to_string(m_failedSteps) + " failed steps)";
}

void MechanismSim::clearFault()
{
    m_fault = MechanismFault::None;
    m_failedSteps = 0;
}

} // namespace deltapick::rig
