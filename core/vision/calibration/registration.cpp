#include "core/vision/calibration/registration.h"

#include <Eigen/SVD>

namespace deltapick::vision {

namespace {

Eigen::Isometry3d fit(const std::vector<PointPair> &pairs, std::size_t skip = std::size_t(-1))
{
    const Eigen::Index n = Eigen::Index(pairs.size() - (skip < pairs.size() ? 1 : 0));
    Eigen::Matrix3Xd src(3, n), dst(3, n);
    Eigen::Index j = 0;
    for (std::size_t i = 0; i < pairs.size(); ++i) {
        if (i == skip)
            continue;
        src.col(j) = pairs[i].belt;
        dst.col(j) = pairs[i].robot;
        ++j;
    }
    Eigen::Isometry3d t;
    t.matrix() = Eigen::umeyama(src, dst, false);
    return t;
}

std::vector<double> errors(const Eigen::Isometry3d &t, const std::vector<PointPair> &pairs)
{
    std::vector<double> e;
    for (const PointPair &p : pairs)
        e.push_back((t * p.belt - p.robot).norm());
    return e;
}

/// Second singular value of the centred belt points relative to the first: 0 for collinear points.
double spread(const std::vector<PointPair> &pairs)
{
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const PointPair &p : pairs)
        mean += p.belt;
    mean /= double(pairs.size());
    Eigen::Matrix3Xd centred(3, Eigen::Index(pairs.size()));
    for (std::size_t i = 0; i < pairs.size(); ++i)
        centred.col(Eigen::Index(i)) = pairs[i].belt - mean;
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(centred);
    const Eigen::Vector3d s = svd.singularValues();
    return s[0] > 0 ? s[1] / s[0] : 0.0;
}

} // namespace

RegistrationResult registerBeltToRobot(const std::vector<PointPair> &fitPoints,
                                       const std::vector<PointPair> &validationPoints, double maxResidual)
{
    RegistrationResult result;
    if (fitPoints.size() < 3) {
        result.error = QStringLiteral("%1 touched point(s): at least 3 (better 4-6) are needed").arg(fitPoints.size());
        return result;
    }
    for (const PointPair &p : fitPoints)
        if (!p.belt.allFinite() || !p.robot.allFinite()) {
            result.error = QStringLiteral("a touched point is not a finite number");
            return result;
        }
    if (spread(fitPoints) < 0.05) {
        result.error = QStringLiteral("the touched points are (nearly) on one line: spread them over the pick area");
        return result;
    }
    RegistrationCalibration &c = result.calibration;
    c.fitPoints = fitPoints;
    c.validationPoints = validationPoints;
    c.robotFromBelt = fit(fitPoints);
    c.residual = ValidationReport::fromErrors(errors(c.robotFromBelt, fitPoints));
    if (fitPoints.size() >= 4) {
        std::vector<double> loo;
        for (std::size_t i = 0; i < fitPoints.size(); ++i) {
            const Eigen::Isometry3d t = fit(fitPoints, i);
            loo.push_back((t * fitPoints[i].belt - fitPoints[i].robot).norm());
        }
        c.leaveOneOut = ValidationReport::fromErrors(loo);
    }
    c.validation = ValidationReport::fromErrors(errors(c.robotFromBelt, validationPoints));
    if (c.residual.rms > maxResidual) {
        result.error = QStringLiteral("registration residual %1 exceeds %2 mm: a point was touched off its mark, "
                                      "or the belt moved between locating and touching")
                           .arg(c.residual.summaryMm())
                           .arg(maxResidual * 1e3, 0, 'f', 2);
        return result;
    }
    if (c.validation.count > 0 && c.validation.rms > maxResidual) {
        result.error = QStringLiteral("registration validation error %1 exceeds %2 mm")
                           .arg(c.validation.summaryMm())
                           .arg(maxResidual * 1e3, 0, 'f', 2);
        return result;
    }
    result.ok = true;
    return result;
}

} // namespace deltapick::vision
