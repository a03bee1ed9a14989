#pragma once
/// Draws a RobotScene with QPainter: one pane per projection of the base frame (the annotations on top
/// of it come from OverlayPainter).
/// Only drawing lives here; every position comes ready-made from the scene [m] and is mapped to
/// pixels through a ViewProjection, so the same code renders on screen, offscreen and into images.

#include "ui/robot_view/robot_scene.h"
#include "ui/robot_view/view_plane.h"
#include "ui/robot_view/view_projection.h"

#include <QCoreApplication>
#include <QFont>
#include <QPainter>

namespace deltapick::ui {

class RobotPainter
{
    Q_DECLARE_TR_FUNCTIONS(RobotPainter)

public:
    RobotPainter(QPainter &painter, const RobotScene &scene, const QFont &font);

    /// Paints a whole pane: frame, grid, workspace, mechanism, target, then the overlays (title,
    /// scale bar, axis triad; φ dial and legend in the top view).
    /// `view` maps the scene into the pane's drawing area (inside `pane`).
    void paintPane(const QRectF &pane, const ViewProjection &view, ViewPlane plane);

    /// Position of a base-frame point [m] in a pane [px].
    [[nodiscard]] static QPointF project(const ViewProjection &view, ViewPlane plane, const kinematics::Vec3 &p);

private:
    void paintGrid(const ViewProjection &view);
    void paintOriginLines(const ViewProjection &view);
    void paintEnvelope(const ViewProjection &view, ViewPlane plane);
    void paintCube(const ViewProjection &view, ViewPlane plane);
    void paintTargetHeight(const ViewProjection &view);
    void paintTrajectory(const ViewProjection &view, ViewPlane plane);
    void paintBase(const ViewProjection &view, ViewPlane plane);
    void paintArm(const ViewProjection &view, ViewPlane plane, int arm, bool far);
    void paintPlatform(const ViewProjection &view, ViewPlane plane, bool far);
    void paintMechanism(const ViewProjection &view, ViewPlane plane);
    void paintTool(const ViewProjection &view, ViewPlane plane);
    void paintRefusedTarget(const ViewProjection &view, ViewPlane plane);
    void paintArmLabels(const ViewProjection &view);
    void paintJointArcs(const ViewProjection &view);

    /// Mechanism colours: normal, greyed (last valid pose) or faded (far side in the side view).
    [[nodiscard]] QColor tint(const QColor &c, bool far) const;

    QPainter &m_p;
    const RobotScene &m_scene;
    QFont m_font;
    QFont m_small;
    QFont m_bold;
};

} // namespace deltapick::ui
