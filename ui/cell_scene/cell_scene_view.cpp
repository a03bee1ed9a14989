#include "ui/cell_scene/cell_scene_view.h"

#include "ui/cell_scene/cell_scene_painter.h"
#include "ui/robot_view/overlay_painter.h"
#include "ui/robot_view/paint_helpers.h"

#include <QPaintEvent>
#include <QPainter>

#include <algorithm>

namespace deltapick::ui {

namespace {
constexpr double kMargin = 10.0; // [px] around and between the panes
} // namespace

CellSceneView::CellSceneView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("cellSceneView"));
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAccessibleName(tr("Robot and cell view"));
}

void CellSceneView::setRobot(const kinematics::DeltaKinematics &kinematics, const kinematics::WorkspaceEnvelope &envelope)
{
    m_scene.setRobot(kinematics, envelope);
    update();
}

bool CellSceneView::setBelt(const Eigen::Isometry3d &robotFromBelt, double width, double xMin, double xMax)
{
    const bool ok = m_scene.setBelt(robotFromBelt, width, xMin, xMax);
    update();
    return ok;
}

bool CellSceneView::setPickWindow(const cell::PickWindow &window)
{
    const bool ok = m_scene.setPickWindow(window);
    update();
    return ok;
}

void CellSceneView::setParts(std::vector<ScenePart> parts)
{
    m_scene.setParts(std::move(parts));
    update();
}

void CellSceneView::setTrajectory(std::shared_ptr<const motion::Trajectory> trajectory)
{
    m_scene.setTrajectory(trajectory);
    update();
}

void CellSceneView::setToolPose(const kinematics::Pose &pose)
{
    m_scene.setToolPose(pose);
    update();
}

void CellSceneView::setClasses(const std::vector<vision::ColourClass> &classes)
{
    m_classColours.clear();
    for (const vision::ColourClass &c : classes) {
        const cv::Scalar &bgr = c.overlayColour;
        const auto channel = [](double v) { return std::clamp(static_cast<int>(v), 0, 255); };
        m_classColours.emplace_back(channel(bgr[2]), channel(bgr[1]), channel(bgr[0]));
    }
    update();
}

QColor CellSceneView::classColour(int classIndex) const
{
    return partColour(m_classColours, classIndex);
}

QSize CellSceneView::sizeHint() const
{
    return {900, 640};
}

QSize CellSceneView::minimumSizeHint() const
{
    return {400, 300};
}

CellSceneView::Layout CellSceneView::layout() const
{
    // Top pane over side pane, one scale and the same x columns in both, heights in proportion to
    // the world's y and z spans. Polished first: the title strips follow the style's font.
    ensurePolished();
    const SceneExtent e = m_scene.extent();
    const double xSpan = e.xMax - e.xMin, ySpan = e.yMax - e.yMin, zSpan = e.zMax - e.zMin;
    const double title = OverlayPainter::titleHeight(font());
    const double pad = paint::kPanePadding;
    const QRectF all = QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    const double areaWidth = std::max(1.0, all.width() - 2 * pad);
    const double areaHeights = std::max(2.0, all.height() - kMargin - 2 * (title + pad));
    const double topHeight = areaHeights * ySpan / (ySpan + zSpan);
    const double sideHeight = areaHeights - topHeight;

    Layout l;
    l.topPane = QRectF(all.left(), all.top(), all.width(), title + topHeight + pad);
    l.sidePane = QRectF(all.left(), l.topPane.bottom() + kMargin, all.width(), title + sideHeight + pad);
    const QRectF topArea(l.topPane.left() + pad, l.topPane.top() + title, areaWidth, topHeight);
    const QRectF sideArea(l.sidePane.left() + pad, l.sidePane.top() + title, areaWidth, sideHeight);
    const double scale = std::min(ViewProjection::fitScale(topArea, xSpan, ySpan), ViewProjection::fitScale(sideArea, xSpan, zSpan));
    l.top = ViewProjection(topArea, e.xMin, e.xMax, e.yMin, e.yMax, scale);
    l.side = ViewProjection(sideArea, e.xMin, e.xMax, e.zMin, e.zMax, scale);
    return l;
}

QPointF CellSceneView::topViewPosition(const kinematics::Vec3 &p) const
{
    return CellScenePainter::project(layout().top, ViewPlane::Top, p);
}

QPointF CellSceneView::sideViewPosition(const kinematics::Vec3 &p) const
{
    return CellScenePainter::project(layout().side, ViewPlane::Side, p);
}

void CellSceneView::paintEvent(QPaintEvent *event)
{
    QPainter p(this);
    p.fillRect(event->rect(), palette().window());
    const Layout l = layout();
    CellScenePainter painter(p, m_scene, m_classColours, font());
    painter.paintPane(l.topPane, l.top, ViewPlane::Top);
    painter.paintPane(l.sidePane, l.side, ViewPlane::Side);
}

} // namespace deltapick::ui
