#pragma once
/// Everything the cell scene view draws, in the robot base frame and in metres: the robot (its
/// mechanism at the tool pose and its workspace envelope, as the explorer's RobotScene holds them),
/// the belt outline, the pick window, the parts, the current trajectory as a polyline and the tool
/// pose. Built and checked here, drawn by CellScenePainter, so the painter never does kinematics and
/// this never paints. Rejected inputs are kept out of the scene and explained in problems().

#include "core/cell/pick_planner.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "core/motion/trajectory.h"
#include "ui/cell_scene/scene_parts.h"
#include "ui/robot_view/robot_scene.h"

#include <Eigen/Geometry>

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace deltapick::ui {

/// The belt as drawn: its surface rectangle in the robot frame.
struct SceneBelt
{
    std::array<kinematics::Vec3, 4> corners{}; ///< surface corners [m]: (xMin, −w/2), (xMax, −w/2), (xMax, w/2), (xMin, w/2)
    kinematics::Vec3 upstream{0, 0, 0};        ///< centre line at xMin [m]
    kinematics::Vec3 downstream{0, 0, 0};      ///< centre line at xMax [m]
    double width = 0.0;                        ///< [m]
};

/// The world box a view must show [m].
struct SceneExtent
{
    double xMin = -0.6, xMax = 0.6;
    double yMin = -0.6, yMax = 0.6;
    double zMin = -1.1, zMax = 0.2;
};

class CellScene
{
    Q_DECLARE_TR_FUNCTIONS(CellScene)

public:
    /// Takes a copy of the robot's kinematics and its envelope; the tool pose, if any, is solved again.
    void setRobot(const kinematics::DeltaKinematics &kinematics, const kinematics::WorkspaceEnvelope &envelope);
    /// Belt frame (x downstream, y across, z up; origin on the centre line) in the robot frame, its
    /// width [m] and the stretch xMin < xMax [m] of belt-frame x to draw. False (belt cleared, problem
    /// recorded) for a non-finite transform, a width that is not > 0 or an empty stretch.
    bool setBelt(const Eigen::Isometry3d &robotFromBelt, double width, double xMin, double xMax);
    /// The pick window (robot frame). False (window cleared) for a direction that is not finite or has
    /// no length, or edges that are not finite with begin < end. The direction is normalised.
    bool setPickWindow(const cell::PickWindow &window);
    /// The parts to draw; those with a non-finite position, height or angle are left out (problem
    /// recorded with the first one's track ID). Returns how many are kept.
    std::size_t setParts(std::vector<ScenePart> parts);
    /// Samples the trajectory's tool positions (every 10 ms, 2 to 400 samples); non-finite samples are
    /// left out. Null clears it.
    void setTrajectory(const std::shared_ptr<const motion::Trajectory> &trajectory);
    /// The tool pose [m, rad]: its mechanism is solved with the robot's kinematics (greyed at the last
    /// solvable pose when IK refuses it). A non-finite pose hides the tool (problem recorded).
    bool setToolPose(const kinematics::Pose &pose);

    [[nodiscard]] bool hasRobot() const { return m_kin.has_value(); }
    [[nodiscard]] const RobotScene &robot() const { return m_robot; }
    [[nodiscard]] const std::optional<SceneBelt> &belt() const { return m_belt; }
    [[nodiscard]] const std::optional<cell::PickWindow> &pickWindow() const { return m_window; }
    [[nodiscard]] const std::vector<ScenePart> &parts() const { return m_parts; }
    [[nodiscard]] const std::vector<kinematics::Vec3> &trajectory() const { return m_trajectory; }
    [[nodiscard]] const std::optional<kinematics::Pose> &tool() const { return m_tool; }
    /// Height [m] at which the top view shows the envelope's disc r(z): the belt surface if known,
    /// else the tool's height; nullopt when neither is known.
    [[nodiscard]] std::optional<double> discHeight() const;
    /// Why inputs were left out, one line per kind of input (belt, pick window, parts, tool).
    [[nodiscard]] QStringList problems() const;

    /// The box the views show: the robot's reach and envelope plus the belt, whose length is cut at
    /// kMaxBeltBeyondRobot past the robot's box.
    [[nodiscard]] SceneExtent extent() const;
    static constexpr double kMaxBeltBeyondRobot = 1.5; ///< [m]
    static constexpr double kBeltThickness = 0.03;     ///< drawn below the belt surface in the side view [m]

private:
    enum class Input { Belt, Window, Parts, Tool };
    void setProblem(Input input, const QString &text);

    std::optional<kinematics::DeltaKinematics> m_kin;
    RobotScene m_robot;
    std::optional<SceneBelt> m_belt;
    std::optional<cell::PickWindow> m_window;
    std::vector<ScenePart> m_parts;
    std::vector<kinematics::Vec3> m_trajectory;
    std::optional<kinematics::Pose> m_tool;
    std::map<Input, QString> m_problems;
};

} // namespace deltapick::ui
