#include "ui/robot_view/robot_view.h"

#include "ui/robot_view/overlay_painter.h"
#include "ui/robot_view/robot_painter.h"

#include <QFontMetricsF>
#include <QPaintEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace deltapick::ui {

namespace {
constexpr double kMargin = 10.0; // [px] around and between the panes
constexpr double kPadding = 8.0; // [px] inside a pane around its drawing area
} // namespace

RobotView::RobotView(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("robotView"));
    setAttribute(Qt::WA_OpaquePaintEvent);
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Expanding);
    setAccessibleName(tr("Robot view"));
}

void RobotView::setKinematics(std::shared_ptr<const kinematics::DeltaKinematics> kinematics,
                              const kinematics::WorkspaceEnvelope &envelope, const kinematics::TestCube &cube,
                              const PoseBounds &bounds)
{
    m_kin = std::move(kinematics);
    if (m_kin)
        m_scene.setWorkspace(*m_kin, envelope, cube, bounds);
    update();
}

void RobotView::setPose(const kinematics::Pose &pose, const kinematics::JointVector &joints, bool ok,
                        const QString &message)
{
    RobotPoseState s;
    s.pose = pose;
    s.joints = joints;
    s.ok = ok;
    s.message = message;
    s.severity = Severity::Error;
    if (ok) {
        const double r = m_scene.radiusAt(pose.z);
        const bool inside = r > 0.0 && std::hypot(pose.x, pose.y) <= r;
        s.severity = inside ? Severity::Ok : Severity::Warning;
    }
    setPoseState(s);
}

void RobotView::setPoseState(const RobotPoseState &state)
{
    if (!m_kin)
        return;
    m_scene.setPose(*m_kin, state);
    setAccessibleDescription(m_scene.target.message);
    update();
}

void RobotView::setTrajectory(std::vector<kinematics::Pose> path)
{
    path.erase(std::remove_if(path.begin(), path.end(), [](const kinematics::Pose &p) { return !p.isFinite(); }),
               path.end());
    m_scene.trajectory = std::move(path);
    update();
}

QSize RobotView::sizeHint() const
{
    return {960, 620};
}

QSize RobotView::minimumSizeHint() const
{
    return {480, 300};
}

RobotView::Layout RobotView::layout() const
{
    Layout l;
    const QFontMetricsF fm(font());
    const double statusHeight = std::ceil(fm.height() * 2.0);
    const QRectF all = QRectF(rect()).adjusted(kMargin, kMargin, -kMargin, -kMargin);
    l.status = QRectF(all.left(), all.bottom() - statusHeight, all.width(), statusHeight);
    const double paneHeight = std::max(1.0, all.height() - statusHeight - kMargin);
    const double paneWidth = std::max(1.0, (all.width() - kMargin) / 2.0);
    l.topPane = QRectF(all.left(), all.top(), paneWidth, paneHeight);
    l.sidePane = QRectF(all.left() + paneWidth + kMargin, all.top(), paneWidth, paneHeight);

    const double title = OverlayPainter::titleHeight(font());
    const auto inner = [&](const QRectF &pane) { return pane.adjusted(kPadding, title, -kPadding, -kPadding); };
    const QRectF topArea = inner(l.topPane), sideArea = inner(l.sidePane);
    const RobotScene &s = m_scene;
    const double width = 2.0 * s.halfWidth;
    const double height = s.zTop - s.zBottom;
    // One scale for both panes so lengths compare directly between them.
    const double scale = std::min(ViewProjection::fitScale(topArea, width, width),
                                  ViewProjection::fitScale(sideArea, width, height));
    l.top = ViewProjection(topArea, -s.halfWidth, s.halfWidth, -s.halfWidth, s.halfWidth, scale);
    l.side = ViewProjection(sideArea, -s.halfWidth, s.halfWidth, s.zBottom, s.zTop, scale);
    return l;
}

QPointF RobotView::topViewPosition(const kinematics::Vec3 &p) const
{
    return RobotPainter::project(layout().top, ViewPlane::Top, p);
}

QPointF RobotView::sideViewPosition(const kinematics::Vec3 &p) const
{
    return RobotPainter::project(layout().side, ViewPlane::Side, p);
}

void RobotView::paintEvent(QPaintEvent *event)
{
    QPainter p(this);
    p.fillRect(event->rect(), palette().window());
    const Layout l = layout();
    RobotPainter painter(p, m_scene, font());
    painter.paintPane(l.topPane, l.top, ViewPlane::Top);
    painter.paintPane(l.sidePane, l.side, ViewPlane::Side);
    OverlayPainter(p, m_scene, font()).paintStatusStrip(l.status);
}

} // namespace deltapick::ui
