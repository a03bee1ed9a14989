#include "ui/cell_scene/scene_parts.h"

#include "core/vision/localiser.h"

#include <cmath>

namespace deltapick::ui {

bool ScenePart::isFinite() const
{
    return position.allFinite() && std::isfinite(z) && std::isfinite(phi);
}

std::vector<ScenePart> scenePartsFrom(const vision::Tracker &tracker, double beltCounts,
                                      const Eigen::Isometry3d &robotFromBelt, std::optional<int> nextTarget)
{
    std::vector<ScenePart> parts;
    if (!std::isfinite(beltCounts) || !robotFromBelt.matrix().allFinite())
        return parts;
    const Eigen::Matrix3d rotation = robotFromBelt.linear();
    parts.reserve(tracker.tracks().size());
    for (const vision::Track &track : tracker.tracks()) {
        if (track.isTerminal())
            continue;
        const auto predicted = tracker.predictAtCounts(track.id, beltCounts);
        if (!predicted)
            continue;
        const Eigen::Vector3d p = vision::beltToRobot(
            robotFromBelt, cv::Point2d(predicted->position.x(), predicted->position.y()), predicted->height);
        // The long axis as a direction in the belt plane, turned into the robot frame.
        const Eigen::Vector3d axis = rotation * Eigen::Vector3d(std::cos(predicted->angle), std::sin(predicted->angle), 0.0);
        ScenePart part;
        part.position = p.head<2>();
        part.z = p.z();
        part.phi = std::atan2(axis.y(), axis.x());
        part.classIndex = track.classIndex;
        part.trackId = track.id;
        part.state = track.state;
        part.nextTarget = nextTarget && *nextTarget == track.id;
        parts.push_back(part);
    }
    return parts;
}

} // namespace deltapick::ui
