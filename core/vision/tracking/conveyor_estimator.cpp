#include "core/vision/tracking/conveyor_estimator.h"

namespace deltapick::vision {

void ConveyorEstimator::update(double time, double counts)
{
    if (m_samples > 0 && !(time > m_time))
        return;
    if (m_samples > 0) {
        const double raw = (counts - m_counts) / (time - m_time);
        m_speed = m_samples == 1 ? raw : m_speed + m_smoothing * (raw - m_speed);
    }
    m_counts = counts;
    m_time = time;
    ++m_samples;
}

void ConveyorEstimator::reset()
{
    m_counts = m_time = m_speed = 0.0;
    m_samples = 0;
}

} // namespace deltapick::vision
