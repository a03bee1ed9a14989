#pragma once
/// One joint on a test bench: a rigid inertia driven through the gearbox, with viscous friction and an
/// optional constant load torque. The plant of a drive on a bench (and of the "drives only" rig mode),
/// not a mock:
///
///   J θ̈ = τ_joint − b θ̇ + τ_load              integrated with semi-implicit Euler
///
/// J must include the reflected rotor and gearbox inertia N² (J_rotor + J_gear) (benchPlantFor()).

#include "core/rig/drive/drive_train_params.h"
#include "core/rig/drive/simulated_kinco_drive.h"

namespace deltapick::rig {

struct SingleJointPlantParams
{
    double inertia = 0.0;         ///< J at the joint [kg·m²], > 0
    double viscousFriction = 0.0; ///< b [N·m·s/rad]
    double loadTorque = 0.0;      ///< τ_load [N·m]; positive pushes toward +θ (e.g. gravity)
    double initialAngle = 0.0;    ///< [rad]
    double initialVelocity = 0.0; ///< [rad/s]
};

/// Bench parameters for a drive train: J = N² (J_rotor + J_gear) + `loadInertia` [kg·m² at the joint].
[[nodiscard]] SingleJointPlantParams benchPlantFor(const DriveTrainParams &train, double loadInertia,
                                                   double viscousFriction = 0.0);

class SingleJointPlant
{
public:
    explicit SingleJointPlant(const SingleJointPlantParams &params);

    /// Advances by `dt` [s] under `jointTorque` [N·m].
    void step(double dt, double jointTorque);

    [[nodiscard]] double angle() const { return m_angle; }               ///< [rad]
    [[nodiscard]] double velocity() const { return m_velocity; }         ///< [rad/s]
    [[nodiscard]] double acceleration() const { return m_acceleration; } ///< [rad/s²] of the last step
    [[nodiscard]] DriveFeedback feedback() const { return {m_angle, m_velocity, 0}; }
    [[nodiscard]] const SingleJointPlantParams &params() const { return m_params; }
    void setLoadTorque(double torque) { m_params.loadTorque = torque; }

private:
    SingleJointPlantParams m_params;
    double m_angle;
    double m_velocity;
    double m_acceleration = 0.0;
};

} // namespace deltapick::rig
