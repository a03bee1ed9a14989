#pragma once
/// The planes of the base frame that the robot view projects onto.

namespace deltapick::ui {

/// Which plane of the base frame a pane shows.
enum class ViewPlane {
    Top,  ///< x–y, looking down the z axis (x right, y up)
    Side, ///< x–z, looking along +y from the front (x right, z up)
};

} // namespace deltapick::ui
