#include "core/vision/localiser.h"

namespace deltapick::vision {

std::vector<PartObservation> locateParts(const BeltMapping &mapping, const std::vector<Detection> &detections,
                                         const DetectorParams &params)
{
    std::vector<PartObservation> parts;
    parts.reserve(detections.size());
    for (std::size_t i = 0; i < detections.size(); ++i) {
        const Detection &d = detections[i];
        if (d.classIndex < 0 || std::size_t(d.classIndex) >= params.classes.size())
            continue;
        PartObservation o;
        o.classIndex = d.classIndex;
        o.height = params.classes[std::size_t(d.classIndex)].partHeight;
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
