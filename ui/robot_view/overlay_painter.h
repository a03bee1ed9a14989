#pragma once
/// Draws the annotations of the robot view over a pane: title, scale bar, axis triad, the tool-rotation
/// dial and the legend, plus the status strip under the panes. Reads the scene, never changes it.

#include "ui/robot_view/robot_scene.h"
#include "ui/robot_view/view_plane.h"
#include "ui/robot_view/view_projection.h"

#include <QCoreApplication>
#include <QFont>
#include <QPainter>

namespace deltapick::ui {

class OverlayPainter
{
    Q_DECLARE_TR_FUNCTIONS(OverlayPainter)

public:
    OverlayPainter(QPainter &painter, const RobotScene &scene, const QFont &font);

    /// Height of a pane's title strip [px] for a font.
    [[nodiscard]] static double titleHeight(const QFont &font);

    /// "Top view  x–y plane, looking down" and the unit, in the pane's title strip.
    void paintTitle(const QRectF &pane, ViewPlane plane);
    /// A 1-2-5 length bar of about 70 px in the bottom-left corner.
    void paintScaleBar(const ViewProjection &view);
    /// Which way +x and +y (top) or +z (side) point, in the bottom-right corner.
    void paintAxisTriad(const ViewProjection &view, ViewPlane plane);
    /// The tool rotation φ of the drawn mechanism as a dial, top-right corner.
    void paintPhiDial(const ViewProjection &view);
    /// What each line and colour means, for the elements currently shown.
    void paintLegend(const ViewProjection &view);
    /// The one-line state strip: severity colour, message and the target pose.
    void paintStatusStrip(const QRectF &rect);

private:
    QPainter &m_p;
    const RobotScene &m_scene;
    QFont m_font;
    QFont m_small;
    QFont m_bold;
};

} // namespace deltapick::ui
