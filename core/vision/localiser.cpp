#include "core/vision/localiser.h"

#include <algorithm>
#include <utility>

namespace deltapick::vision {

namespace {

/// Sides [m] of the detection's minimum-area rectangle on the belt, at the top face's height: long, short.
std::pair<double, double> sidesOnBelt(const BeltMapping &mapping, const Detection &d, double height)
{
    cv::Point2f corner[4];
    d.box.points(corner);
    const cv::Point2d a = mapping.pixelToBelt(corner[0], height), b = mapping.pixelToBelt(corner[1], height),
                      c = mapping.pixelToBelt(corner[2], height);
    const double s1 = cv::norm(b - a), s2 = cv::norm(c - b);
    return {std::max(s1, s2), std::min(s1, s2)};
}

} // namespace

std::vector<PartObservation> locateParts(const BeltMapping &mapping, const std::vector<Detection> &detections,
                                         const DetectorParams &params, std::size_t *oversize)
{
    std::vector<PartObservation> parts;
    parts.reserve(detections.size());
    for (std::size_t i = 0; i < detections.size(); ++i) {
        const Detection &d = detections[i];
        if (d.classIndex < 0 || std::size_t(d.classIndex) >= params.classes.size())
            continue;
        const ColourClass &cls = params.classes[std::size_t(d.classIndex)];
        if (cls.partLength > 0.0) {
            const auto [longSide, shortSide] = sidesOnBelt(mapping, d, cls.partHeight);
            const double width = cls.partWidth > 0.0 ? cls.partWidth : cls.partLength;
            if (longSide > params.sizeTolerance * cls.partLength || shortSide > params.sizeTolerance * width) {
                if (oversize)
                    ++*oversize;
                continue;
            }
        }
        PartObservation o;
        o.classIndex = d.classIndex;
        o.height = cls.partHeight;
        o.position = mapping.pixelToBelt(d.centroid, o.height);
        o.angle = mapping.imageAngleToBelt(d.centroid, d.angle, o.height);
        o.aspect = d.aspect();
        o.detection = i;
        parts.push_back(o);
    }
    return parts;
}

Eigen::Vector3d beltToRobot(const Eigen::Isometry3d &robotFromBelt, const cv::Point2d &belt, double height)
{
    return robotFromBelt * Eigen::Vector3d(belt.x, belt.y, height);
}

} // namespace deltapick::vision
