#include "core/vision/calibration/validation_report.h"

#include <algorithm>
#include <cmath>

namespace deltapick::vision {

ValidationReport ValidationReport::fromErrors(std::vector<double> errors)
{
    ValidationReport r;
    r.count = int(errors.size());
    double sum = 0.0, sum2 = 0.0;
    for (double e : errors) {
        sum += e;
        sum2 += e * e;
        r.max = std::max(r.max, e);
    }
    if (r.count > 0) {
        r.mean = sum / r.count;
        r.rms = std::sqrt(sum2 / r.count);
    }
    r.errors = std::move(errors);
    return r;
}

QString ValidationReport::summaryMm() const
{
    return QStringLiteral("%1 points: RMS %2 mm, max %3 mm")
        .arg(count)
        .arg(rms * 1e3, 0, 'f', 2)
        .arg(max * 1e3, 0, 'f', 2);
}

} // namespace deltapick::vision
