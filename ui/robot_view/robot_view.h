#pragma once
/// The robot view: a top view (x–y) and a side view (x–z) of the delta robot side by side, drawn with
/// QPainter so it renders the same on screen, offscreen and into images. Shows the base and motors,
/// upper arms, elbows, forearm pairs, the platform, the tool point with its rotation φ, the workspace
/// envelope (top: the disc r(z) at the target's height; side: the r(z) profile), the ISO 9283 test cube,
/// a millimetre grid and scale bars. A refused pose never draws a broken mechanism: the target is a red
/// cross with the reason, and the last valid mechanism stays on screen, greyed.

#include "ui/robot_view/robot_scene.h"
#include "ui/robot_view/view_projection.h"

#include <QPointF>
#include <QWidget>

#include <memory>
#include <vector>

namespace deltapick::ui {

class RobotView : public QWidget
{
    Q_OBJECT

public:
    explicit RobotView(QWidget *parent = nullptr);

    /// The kinematics to draw with (shared, never copied: the same instance the caller solves with),
    /// with its envelope, test cube and the pose range to keep in view. Clears the pose.
    void setKinematics(std::shared_ptr<const kinematics::DeltaKinematics> kinematics,
                       const kinematics::WorkspaceEnvelope &envelope, const kinematics::TestCube &cube,
                       const PoseBounds &bounds);
    [[nodiscard]] const std::shared_ptr<const kinematics::DeltaKinematics> &kinematics() const { return m_kin; }

    /// Shows a pose [m, rad] with its joints [rad]. `ok` false: refused, `message` says why. The state
    /// is Reachable, or NearLimit when the pose lies outside the workspace envelope.
    void setPose(const kinematics::Pose &pose, const kinematics::JointVector &joints, bool ok, const QString &message);
    /// Shows a pose with an explicit severity and the arm to highlight.
    void setPoseState(const RobotPoseState &state);
    /// A path to draw in both views (e.g. a planned move) [m]; empty clears it.
    void setTrajectory(std::vector<kinematics::Pose> path);

    [[nodiscard]] RobotViewState state() const { return m_scene.state; }
    [[nodiscard]] QString message() const { return m_scene.target.message; }
    [[nodiscard]] const RobotScene &scene() const { return m_scene; }

    /// Where a base-frame point [m] appears in the top / side view, in widget pixels.
    [[nodiscard]] QPointF topViewPosition(const kinematics::Vec3 &p) const;
    [[nodiscard]] QPointF sideViewPosition(const kinematics::Vec3 &p) const;

    [[nodiscard]] QSize sizeHint() const override;
    [[nodiscard]] QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    struct Layout
    {
        QRectF topPane, sidePane, status;
        ViewProjection top, side;
    };
    [[nodiscard]] Layout layout() const;

    std::shared_ptr<const kinematics::DeltaKinematics> m_kin;
    RobotScene m_scene;
};

} // namespace deltapick::ui
