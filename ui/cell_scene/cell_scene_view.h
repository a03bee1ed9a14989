#pragma once
/// The robot/cell view of the Cell page: a top view (x–y) over a side view (x–z) of the robot base
/// frame, at one scale and with the same x columns, showing the robot with its workspace envelope,
/// the belt, the pick window, the parts on the belt (class colours, the next pick ringed), the
/// current trajectory and the tool with its rotation φ. Data is pushed in; the view never touches a
/// device. Every setter schedules one coalesced repaint (update()). Inputs with NaN or nonsense are
/// left out and named in a warning box in the top view (problems()).

#include "ui/cell_scene/cell_scene.h"
#include "ui/cell_scene/scene_parts.h"
#include "ui/robot_view/view_projection.h"

#include "core/vision/detection_types.h"

#include <QColor>
#include <QPointF>
#include <QStringList>
#include <QWidget>

#include <memory>
#include <vector>

namespace deltapick::ui {

class CellSceneView : public QWidget
{
    Q_OBJECT

public:
    explicit CellSceneView(QWidget *parent = nullptr);

    /// The robot (copied) and its workspace envelope; the tool pose shown is solved with it.
    void setRobot(const kinematics::DeltaKinematics &kinematics, const kinematics::WorkspaceEnvelope &envelope);
    /// The belt: `robotFromBelt` places the belt frame in the robot frame; `width` [m] across, belt
    /// x from `xMin` to `xMax` [m]. False when rejected (see CellScene::setBelt).
    bool setBelt(const Eigen::Isometry3d &robotFromBelt, double width, double xMin, double xMax);
    /// The pick window (robot frame, cell::CellConfig::window). False when rejected.
    bool setPickWindow(const cell::PickWindow &window);
    /// The parts on the belt, robot frame (scenePartsFrom()); non-finite ones are left out.
    void setParts(std::vector<ScenePart> parts);
    /// The motion under way, drawn as the polyline of its tool positions; null clears it.
    void setTrajectory(std::shared_ptr<const motion::Trajectory> trajectory);
    /// The tool pose [m, rad] (measured or commanded). A non-finite one hides the tool.
    void setToolPose(const kinematics::Pose &pose);
    /// Part colours per class index, as the detector draws them (BGR overlay colours).
    void setClasses(const std::vector<vision::ColourClass> &classes);

    [[nodiscard]] const CellScene &scene() const { return m_scene; }
    [[nodiscard]] QStringList problems() const { return m_scene.problems(); }
    /// The colour parts of `classIndex` are filled with.
    [[nodiscard]] QColor classColour(int classIndex) const;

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
        QRectF topPane, sidePane;
        ViewProjection top, side;
    };
    [[nodiscard]] Layout layout() const;

    CellScene m_scene;
    std::vector<QColor> m_classColours;
};

} // namespace deltapick::ui
