#pragma once
/// Draws a CellScene with QPainter, one pane per projection of the robot base frame (top: x–y, side:
/// x–z), back to front: grid, belt, pick window, workspace envelope, the robot's base (see-through),
/// trajectory, parts, then the mechanism and the tool with φ, and the annotations (title, scale bar, axis triad, φ dial, legend,
/// problems). Positions come from the scene in metres and go to pixels through a ViewProjection.

#include "ui/cell_scene/cell_scene.h"
#include "ui/robot_view/view_plane.h"
#include "ui/robot_view/view_projection.h"

#include <QColor>
#include <QCoreApplication>
#include <QFont>
#include <QPainter>

#include <vector>

namespace deltapick::ui {

/// The colour of a part class: `classColours[classIndex]`, a fixed palette beyond the list, grey for
/// an unknown class (classIndex < 0).
[[nodiscard]] QColor partColour(const std::vector<QColor> &classColours, int classIndex);

class CellScenePainter
{
    Q_DECLARE_TR_FUNCTIONS(CellScenePainter)

public:
    CellScenePainter(QPainter &painter, const CellScene &scene, const std::vector<QColor> &classColours,
                     const QFont &font);

    /// Paints a whole pane; `view` maps the scene into its drawing area (inside `pane`).
    void paintPane(const QRectF &pane, const ViewProjection &view, ViewPlane plane);

    /// Position of a base-frame point [m] in a pane [px].
    [[nodiscard]] static QPointF project(const ViewProjection &view, ViewPlane plane, const kinematics::Vec3 &p);

    static constexpr double kPartLength = 0.040; ///< drawn part size along its long axis [m]
    static constexpr double kPartWidth = 0.025;  ///< … across it [m]

private:
    void paintGrid(const ViewProjection &view);
    void paintBelt(const ViewProjection &view, ViewPlane plane);
    void paintPickWindow(const ViewProjection &view, ViewPlane plane);
    void paintEnvelope(const ViewProjection &view, ViewPlane plane);
    void paintTrajectory(const ViewProjection &view, ViewPlane plane);
    void paintParts(const ViewProjection &view, ViewPlane plane);
    void paintBase(const ViewProjection &view, ViewPlane plane);
    void paintMechanism(const ViewProjection &view, ViewPlane plane);
    void paintTool(const ViewProjection &view, ViewPlane plane);
    void paintLegend(const ViewProjection &view);
    void paintProblems(const ViewProjection &view);

    QPainter &m_p;
    const CellScene &m_scene;
    const std::vector<QColor> &m_classColours;
    QFont m_font;
    QFont m_small;
};

} // namespace deltapick::ui
