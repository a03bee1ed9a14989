#include "core/rig/drive/single_joint_plant.h"

#include <stdexcept>
#include <string>

namespace deltapick::rig {

SingleJointPlantParams benchPlantFor(const DriveTrainParams &train, double loadInertia, double viscousFriction)
{
    SingleJointPlantParams p;
    p.inertia = train.reflectedInertia() + loadInertia;
    p.viscousFriction = viscousFriction;
    return p;
}

SingleJointPlant::SingleJointPlant(const SingleJointPlantParams &params)
    : m_params(params)
    , m_angle(params.initialAngle)
    , m_velocity(params.initialVelocity)
{
    if (!(params.inertia > 0.0))
        throw std::invalid_argument("SingleJointPlantParams: inertia = " + std::to_string(params.inertia)
                                    + " must be > 0");
}

void SingleJointPlant::step(double dt, double jointTorque)
{
    m_acceleration = (jointTorque - m_params.viscousFriction * m_velocity + m_params.loadTorque) / m_params.inertia;
    m_velocity += m_acceleration * dt;
    m_angle += m_velocity * dt;
}

} // namespace deltapick::rig
