#pragma once
/// The drive's protective alarms, evaluated every control step. Each returns error-state bits of
/// 0x1F00 (kinco::error_bit) when it trips; the drive then drops to Fault with the torque off.
///
///   over-current   |i| ≥ I_oc continuously for longer than t_oc            → bit 7
///                  (a drive stuck at its current limit; the hardware short-circuit trip is not modelled)
///   I²t            x' = (i² − x) / τ_th, trips when x > (k · I_rated)²      → bit 11
///                  (first-order thermal image of the winding; reset is refused until x < r · limit)
///   following      |position demand − actual| > window (profile position) → bit 9

#include <cstdint>

namespace deltapick::rig {

struct AlarmParams
{
    double overCurrentLevel = 0.0;  ///< I_oc [A]; 0 = the motor's peak current
    double overCurrentTime = 0.5;   ///< t_oc [s] (assumption); 0 disables the alarm
    double i2tTimeConstant = 20.0;  ///< τ_th [s] (assumption); 0 disables the alarm
    double i2tLimitFactor = 1.0;    ///< k: sustained current allowed, in multiples of the rated current
    double i2tResetRatio = 0.8;     ///< r: fault reset accepted once x < r · (k I_rated)²
};

class AlarmMonitor
{
public:
    /// `ratedCurrent` and `peakCurrent` [A] of the motor.
    AlarmMonitor(const AlarmParams &params, double ratedCurrent, double peakCurrent);

    /// One step of `dt` [s] with motor current `current` [A]; `followingError` and `followingWindow`
    /// [increments] are checked when `checkFollowing`. Returns the newly tripped error bits.
    std::uint16_t update(double dt, double current, bool checkFollowing, double followingError,
                         double followingWindow);

    /// x / limit: 1.0 is the I²t trip level.
    [[nodiscard]] double i2tLevel() const;
    /// False while the I²t image is above the reset level.
    [[nodiscard]] bool resetAllowed() const;
    /// Clears the over-current timer (after a fault reset). The thermal image keeps its value.
    void clearTimers() { m_overCurrentTime = 0.0; }

private:
    AlarmParams m_params;
    double m_i2tLimit;       ///< (k I_rated)² [A²]
    double m_overCurrentLevel;
    double m_i2t = 0.0;      ///< x [A²]
    double m_overCurrentTime = 0.0;
};

} // namespace deltapick::rig
