#pragma once
/// Errors [m] of a calibration on points (held out from the fit, or all of them for a residual), with
/// their RMS, mean and maximum.

#include <QString>

#include <vector>

namespace deltapick::vision {

struct ValidationReport
{
    int count = 0;
    double rms = 0.0;    ///< [m]
    double mean = 0.0;   ///< [m]
    double max = 0.0;    ///< [m]
    std::vector<double> errors; ///< [m] per point

    [[nodiscard]] static ValidationReport fromErrors(std::vector<double> errors);
    /// "12 points: RMS 0.21 mm, max 0.48 mm".
    [[nodiscard]] QString summaryMm() const;
};

} // namespace deltapick::vision
