#pragma once
/// Conveyor position and speed from timestamped encoder samples: the position is the latest count
/// (an encoder is exact), the speed a low-pass filtered finite difference, so that positions between
/// and after samples can be predicted: E(t) = E_k + Ė (t − t_k).

namespace deltapick::vision {

class ConveyorEstimator
{
public:
    /// `smoothing` in (0, 1]: weight of the newest finite difference in the speed (1 = no filtering).
    explicit ConveyorEstimator(double smoothing = 0.3) : m_smoothing(smoothing) {}

    /// A sample: encoder `counts` at steady-clock `time` [s]. Samples older than the last are ignored.
    void update(double time, double counts);
    void reset();

    [[nodiscard]] bool hasPosition() const { return m_samples > 0; }
    [[nodiscard]] bool hasSpeed() const { return m_samples > 1; }
    [[nodiscard]] double counts() const { return m_counts; }        ///< [counts] latest
    [[nodiscard]] double time() const { return m_time; }            ///< [s] of the latest sample
    [[nodiscard]] double speed() const { return m_speed; }          ///< [counts/s] filtered
    /// [counts] predicted at `time` [s].
    [[nodiscard]] double countsAt(double time) const { return m_counts + m_speed * (time - m_time); }

private:
    double m_smoothing;
    double m_counts = 0.0, m_time = 0.0, m_speed = 0.0;
    int m_samples = 0;
};

} // namespace deltapick::vision
