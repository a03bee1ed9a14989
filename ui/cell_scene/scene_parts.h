#pragma once
/// The parts on the belt as the cell scene draws them: the tracker's parts carried to the belt's
/// current encoder count and placed in the robot base frame through the registration. Pure functions,
/// no painting: the main window calls scenePartsFrom() with the cell's tracker and the conveyor
/// clock's counts now, and hands the result to CellSceneView::setParts().

#include "core/vision/tracking/tracker.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace deltapick::ui {

/// One part on the belt, robot base frame.
struct ScenePart
{
    Eigen::Vector2d position{0.0, 0.0}; ///< top-face centre x, y [m]
    double z = 0.0;                     ///< top-face height [m] (negative: below the motor plane)
    double phi = 0.0;                   ///< long axis about z [rad]
    int classIndex = -1;                ///< detector class (colour); −1 unknown
    int trackId = 0;                    ///< tracker ID, 0 = none
    vision::TrackState state = vision::TrackState::Confirmed;
    bool nextTarget = false;            ///< the part the robot picks next (highlighted)

    /// Position, height and angle are all finite numbers.
    [[nodiscard]] bool isFinite() const;
};

/// Every track of `tracker` that is still on the belt (tentative, confirmed or claimed; picked and
/// lost ones are left out), predicted at encoder count `beltCounts` [counts] and transformed by
/// `robotFromBelt` (belt frame → robot base frame). Its angle is the belt-frame long axis turned by the
/// transform's rotation about z. `nextTarget` marks that track ID. Non-finite counts or a non-finite
/// transform give no parts (nothing can be placed).
[[nodiscard]] std::vector<ScenePart> scenePartsFrom(const vision::Tracker &tracker, double beltCounts,
                                                    const Eigen::Isometry3d &robotFromBelt,
                                                    std::optional<int> nextTarget);

} // namespace deltapick::ui
