#include "ui/robot_view/robot_painter.h"

#include "ui/robot_view/overlay_painter.h"
#include "ui/robot_view/paint_helpers.h"

#include <QFontMetricsF>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace deltapick::ui {

using kinematics::Vec3;
using namespace paint;

namespace {

constexpr double kMotorLength = 0.070;   // drawn motor body along its axis [m]
constexpr double kMotorWidth = 0.045;    // [m]
constexpr double kForearmGap = 0.022;    // half the spacing of a parallelogram forearm pair [m]
constexpr double kToolStub = 0.045;      // tool drawn below the tool centre point in the side view [m]

} // namespace

RobotPainter::RobotPainter(QPainter &painter, const RobotScene &scene, const QFont &font)
    : m_p(painter)
    , m_scene(scene)
    , m_font(font)
    , m_small(font)
    , m_bold(font)
{
    m_small.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
    m_bold.setBold(true);
}

QPointF RobotPainter::project(const ViewProjection &view, ViewPlane plane, const Vec3 &p)
{
    return plane == ViewPlane::Top ? view.toPixel(p.x(), p.y()) : view.toPixel(p.x(), p.z());
}

QColor RobotPainter::tint(const QColor &c, bool far) const
{
    QColor out = m_scene.mechanismCurrent ? c : colors::inactive();
    if (far)
        out = mixed(out, colors::paneBackground(), 0.5);
    return out;
}

void RobotPainter::paintPane(const QRectF &pane, const ViewProjection &view, ViewPlane plane)
{
    m_p.save();
    m_p.setRenderHint(QPainter::Antialiasing, true);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.setBrush(colors::paneBackground());
    m_p.drawRoundedRect(pane.adjusted(0.5, 0.5, -0.5, -0.5), 6, 6);

    m_p.save();
    m_p.setClipRect(view.pixels());
    paintGrid(view);
    paintOriginLines(view);
    paintEnvelope(view, plane);
    paintTrajectory(view, plane);
    paintBase(view, plane);
    paintCube(view, plane);
    if (plane == ViewPlane::Side)
        paintTargetHeight(view);
    paintMechanism(view, plane);
    if (plane == ViewPlane::Top)
        paintArmLabels(view);
    else
        paintJointArcs(view);
    if (m_scene.state == RobotViewState::Unreachable)
        paintRefusedTarget(view, plane);
    m_p.restore();

    OverlayPainter overlay(m_p, m_scene, m_font);
    overlay.paintTitle(pane, plane);
    overlay.paintScaleBar(view);
    overlay.paintAxisTriad(view, plane);
    if (plane == ViewPlane::Top) {
        overlay.paintPhiDial(view);
        overlay.paintLegend(view);
    }
    m_p.restore();
}

void RobotPainter::paintGrid(const ViewProjection &view)
{
    const double minor = niceStep(view.scale(), 14.0);
    const double leading = minor / std::pow(10.0, std::floor(std::log10(minor) + 1e-9));
    const int majorEvery = leading > 4.0 ? 2 : 5; // 5 mm → 10, 10 → 50, 20 → 100, 50 → 100
    const QRectF world = view.visibleWorld();
    const QRectF px = view.pixels();
    for (int axis = 0; axis < 2; ++axis) {
        const double lo = axis == 0 ? world.left() : world.top();
        const double hi = axis == 0 ? world.right() : world.bottom();
        for (auto k = static_cast<long>(std::ceil(lo / minor)); double(k) * minor <= hi; ++k) {
            const double w = double(k) * minor;
            const bool major = k % majorEvery == 0;
            m_p.setPen(pen(major ? colors::gridMajor() : colors::grid(), 1.0));
            if (axis == 0) {
                const double x = view.toPixel(w, 0).x();
                m_p.drawLine(QPointF(x, px.top()), QPointF(x, px.bottom()));
            } else {
                const double y = view.toPixel(0, w).y();
                m_p.drawLine(QPointF(px.left(), y), QPointF(px.right(), y));
            }
        }
    }
}

void RobotPainter::paintOriginLines(const ViewProjection &view)
{
    const QPointF o = view.toPixel(0, 0);
    const QRectF px = view.pixels();
    m_p.setPen(pen(mixed(colors::gridMajor(), colors::annotation(), 0.25), 1.0));
    m_p.drawLine(QPointF(px.left(), o.y()), QPointF(px.right(), o.y()));
    m_p.drawLine(QPointF(o.x(), px.top()), QPointF(o.x(), px.bottom()));
}

void RobotPainter::paintEnvelope(const ViewProjection &view, ViewPlane plane)
{
    const QColor c = colors::workspace();
    const QBrush fill(withAlpha(c, 26));
    m_p.setFont(m_small);
    if (m_scene.envelope.empty()) {
        m_p.setPen(colors::annotation());
        const QRectF r = view.pixels().adjusted(12, 8, -12, -12);
        m_p.drawText(r, Qt::AlignHCenter | Qt::AlignTop | Qt::TextWordWrap,
                     tr("No usable workspace for this platform model: no pose passes the reach, limit and "
                        "singularity checks at every sampled φ"));
        return;
    }
    if (plane == ViewPlane::Top) {
        const QPointF o = view.toPixel(0, 0);
        const double rMax = view.toPixels(m_scene.envelopeMaxRadius);
        m_p.setPen(pen(withAlpha(c, 110), 1.0, Qt::DotLine));
        m_p.setBrush(Qt::NoBrush);
        m_p.drawEllipse(o, rMax, rMax);
        if (m_scene.state == RobotViewState::Empty)
            return;
        const double r = view.toPixels(m_scene.radiusAtTarget);
        if (m_scene.radiusAtTarget > 0.0) {
            m_p.setPen(pen(c, 1.5, Qt::DashLine));
            m_p.setBrush(fill);
            m_p.drawEllipse(o, r, r);
            const QPointF label = o + QPointF(r * 0.7071 + 4, -r * 0.7071 - 4);
            m_p.setPen(c);
            m_p.drawText(label, tr("r(z) = %1 mm").arg(millimetres(m_scene.radiusAtTarget)));
        } else {
            m_p.setPen(colors::severityText(Severity::Warning));
            m_p.drawText(o + QPointF(rMax * 0.7071 + 4, -rMax * 0.7071 - 4),
                         tr("z outside the usable workspace (%1 … %2 mm)")
                             .arg(millimetres(m_scene.envelope.back().first), millimetres(m_scene.envelope.front().first)));
        }
        return;
    }
    QPolygonF outline;
    for (const auto &[z, r] : m_scene.envelope)
        outline << view.toPixel(r, z);
    for (auto it = m_scene.envelope.rbegin(); it != m_scene.envelope.rend(); ++it)
        outline << view.toPixel(-it->second, it->first);
    m_p.setPen(pen(c, 1.5));
    m_p.setBrush(fill);
    m_p.drawPolygon(outline);
    m_p.setPen(c);
    const QPointF bottom = view.toPixel(0.0, m_scene.envelope.back().first);
    m_p.drawText(QRectF(bottom.x() - 100, bottom.y() + 4, 200, 16), Qt::AlignHCenter | Qt::AlignTop,
                 tr("usable workspace"));
}

void RobotPainter::paintCube(const ViewProjection &view, ViewPlane plane)
{
    if (m_scene.cube.side <= 0.0)
        return;
    const double h = 0.5 * m_scene.cube.side;
    const QPointF a = plane == ViewPlane::Top ? view.toPixel(-h, h) : view.toPixel(-h, m_scene.cube.centreZ + h);
    const QPointF b = plane == ViewPlane::Top ? view.toPixel(h, -h) : view.toPixel(h, m_scene.cube.centreZ - h);
    const QColor c = colors::testCube();
    m_p.setPen(pen(withAlpha(c, 170), 1.2, Qt::DashDotLine));
    m_p.setBrush(Qt::NoBrush);
    const QRectF box(a, b);
    m_p.drawRect(box);
    m_p.setFont(m_small);
    m_p.setPen(withAlpha(c, 220));
    // Labelled in the side view only; the top view's legend names it (its square sits on the base).
    if (plane == ViewPlane::Side)
        m_p.drawText(box.bottomLeft() + QPointF(3, -5), tr("ISO 9283 cube %1 mm").arg(millimetres(m_scene.cube.side)));
}

void RobotPainter::paintTargetHeight(const ViewProjection &view)
{
    if (m_scene.state == RobotViewState::Empty || !m_scene.target.pose.isFinite())
        return;
    const double y = view.toPixel(0, m_scene.target.pose.z).y();
    const QRectF px = view.pixels();
    m_p.setPen(pen(withAlpha(colors::annotation(), 120), 1.0, Qt::DashLine));
    m_p.drawLine(QPointF(px.left(), y), QPointF(px.right(), y));
    m_p.setFont(m_small);
    m_p.setPen(colors::annotation());
    m_p.drawText(QRectF(px.left() + 8, y - 18, px.width() - 16, 16), Qt::AlignLeft | Qt::AlignBottom,
                 tr("z = %1 mm").arg(millimetres(m_scene.target.pose.z)));
}

void RobotPainter::paintTrajectory(const ViewProjection &view, ViewPlane plane)
{
    const auto &path = m_scene.trajectory;
    if (path.size() < 2)
        return;
    QPolygonF line;
    for (const auto &pose : path)
        line << project(view, plane, pose.position());
    const QColor c = colors::trajectory();
    m_p.setPen(pen(c, 2.0));
    m_p.setBrush(Qt::NoBrush);
    m_p.drawPolyline(line);
    m_p.setBrush(c);
    m_p.drawEllipse(line.first(), 3.5, 3.5);
    m_p.setBrush(colors::paneBackground());
    m_p.drawEllipse(line.last(), 3.5, 3.5);
}

void RobotPainter::paintBase(const ViewProjection &view, ViewPlane plane)
{
    const QColor c = colors::base();
    const double R = m_scene.baseRadius;
    m_p.setBrush(mixed(c, colors::paneBackground(), 0.85));
    m_p.setPen(pen(c, 1.5));
    if (plane == ViewPlane::Top) {
        const double r = view.toPixels(R);
        m_p.drawEllipse(view.toPixel(0, 0), r, r);
    } else {
        const double t = 0.018; // plate thickness drawn [m]
        m_p.drawRect(QRectF(view.toPixel(-R - 0.03, t), view.toPixel(R + 0.03, 0)));
    }
}

void RobotPainter::paintArm(const ViewProjection &view, ViewPlane plane, int arm, bool far)
{
    const auto i = std::size_t(arm);
    const auto &m = *m_scene.mechanism;
    const Vec3 &t = m_scene.armTangential[i];
    const Vec3 &r = m_scene.armRadial[i];

    // Motor: a box along the motor axis at A.
    QPolygonF motor;
    for (const auto &[a, b] : std::array<std::pair<double, double>, 4>{{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}}) {
        const Vec3 corner = plane == ViewPlane::Top
                                ? Vec3(m.motor[i] + 0.5 * a * kMotorLength * t + 0.5 * b * kMotorWidth * r)
                                : Vec3(m.motor[i] + 0.5 * a * kMotorLength * t + 0.5 * b * kMotorWidth * Vec3::UnitZ());
        motor << project(view, plane, corner);
    }
    const bool fault = m_scene.state == RobotViewState::Unreachable && m_scene.target.faultArm == arm;
    const QColor baseColour = fault ? colors::severity(Severity::Error) : tint(colors::base(), far);
    m_p.setPen(pen(baseColour, 1.2));
    m_p.setBrush(mixed(baseColour, colors::paneBackground(), 0.55));
    m_p.drawPolygon(motor);

    const QPointF A = project(view, plane, m.motor[i]);
    const QPointF E = project(view, plane, m.elbow[i]);
    // Forearm: the parallelogram pair, offset along the motor axis at both ends.
    m_p.setPen(pen(tint(colors::forearm(), far), 2.0));
    for (double s : {-1.0, 1.0}) {
        const Vec3 off = s * kForearmGap * t;
        m_p.drawLine(project(view, plane, m.elbow[i] + off), project(view, plane, m.attach[i] + off));
    }
    m_p.setPen(pen(tint(colors::mechanism(), far), 6.0));
    m_p.drawLine(A, E);
    m_p.setPen(pen(tint(colors::mechanism(), far), 2.0));
    m_p.setBrush(colors::paneBackground());
    m_p.drawEllipse(E, 4.0, 4.0);
}

void RobotPainter::paintPlatform(const ViewProjection &view, ViewPlane plane, bool far)
{
    const auto &m = *m_scene.mechanism;
    const QColor c = tint(colors::platform(), far);
    auto at = [&](std::size_t i) { return project(view, plane, m.attach[i]); };
    switch (m_scene.platform) {
    case kinematics::PlatformKind::ArticulatedPlate: {
        // Two translating bars (arms 1-2 and 3-4) joined by the parallelogram link at their centres.
        const Vec3 cA = 0.5 * (m.attach[0] + m.attach[1]);
        const Vec3 cB = 0.5 * (m.attach[2] + m.attach[3]);
        m_p.setPen(pen(c, 3.0));
        m_p.drawLine(project(view, plane, cA), project(view, plane, cB));
        m_p.setPen(pen(c, 6.0));
        m_p.drawLine(at(0), at(1));
        m_p.drawLine(at(2), at(3));
        break;
    }
    case kinematics::PlatformKind::PaperRigid:
    case kinematics::PlatformKind::ThreeArmsRotary: {
        QPolygonF plate;
        for (int i = 0; i < m_scene.arms; ++i)
            plate << at(std::size_t(i));
        m_p.setPen(pen(c, 2.5));
        m_p.setBrush(withAlpha(c, 40));
        m_p.drawPolygon(plate);
        break;
    }
    }
    m_p.setBrush(c);
    m_p.setPen(Qt::NoPen);
    for (int i = 0; i < m_scene.arms; ++i)
        m_p.drawEllipse(at(std::size_t(i)), 3.0, 3.0);
}

void RobotPainter::paintMechanism(const ViewProjection &view, ViewPlane plane)
{
    if (!m_scene.mechanism)
        return;
    // Side view: the arms on the far side (y > 0, away from the viewer) first and faded, then the
    // platform, then the near arms on top.
    const auto isFar = [&](int i) { return plane == ViewPlane::Side && m_scene.mechanism->motor[std::size_t(i)].y() > 1e-6; };
    for (int i = 0; i < m_scene.arms; ++i) {
        if (isFar(i))
            paintArm(view, plane, i, true);
    }
    paintPlatform(view, plane, false);
    for (int i = 0; i < m_scene.arms; ++i) {
        if (!isFar(i))
            paintArm(view, plane, i, false);
    }
    paintTool(view, plane);
}

void RobotPainter::paintTool(const ViewProjection &view, ViewPlane plane)
{
    const kinematics::Pose &pose = m_scene.mechanismPose;
    QColor c = tint(colors::tool(), false);
    if (m_scene.mechanismCurrent && m_scene.state == RobotViewState::NearLimit)
        c = colors::severity(Severity::Warning);
    const QPointF P = project(view, plane, pose.position());
    if (plane == ViewPlane::Side) {
        m_p.setPen(pen(c, 4.0));
        m_p.drawLine(P, project(view, plane, pose.position() - Vec3(0, 0, kToolStub)));
    } else {
        // The tool's own direction at φ (the dial in the corner gives the number).
        const QPointF dir(std::cos(pose.phi), -std::sin(pose.phi));
        m_p.setPen(pen(c, 2.5));
        m_p.drawLine(P, P + 16.0 * dir);
    }
    m_p.setPen(pen(c, 1.5));
    m_p.setBrush(colors::paneBackground());
    m_p.drawEllipse(P, 5.0, 5.0);
    m_p.drawLine(P + QPointF(-9, 0), P + QPointF(9, 0));
    m_p.drawLine(P + QPointF(0, -9), P + QPointF(0, 9));
}

void RobotPainter::paintRefusedTarget(const ViewProjection &view, ViewPlane plane)
{
    const RobotPoseState &t = m_scene.target;
    if (!t.pose.isFinite())
        return;
    const QColor red = colors::severity(Severity::Error);
    const QPointF P = project(view, plane, t.pose.position());
    // The arm that cannot make it: a dashed line from its motor to where its forearm would attach.
    if (t.faultArm >= 0 && t.faultArm < m_scene.arms && m_scene.mechanism) {
        const auto i = std::size_t(t.faultArm);
        m_p.setPen(pen(withAlpha(red, 170), 1.5, Qt::DashLine));
        m_p.drawLine(project(view, plane, m_scene.mechanism->motor[i]), project(view, plane, m_scene.targetAttach[i]));
    }
    const double s = 9.0;
    m_p.setPen(pen(colors::paneBackground(), 7.0));
    m_p.drawLine(P + QPointF(-s, -s), P + QPointF(s, s));
    m_p.drawLine(P + QPointF(-s, s), P + QPointF(s, -s));
    m_p.setPen(pen(red, 4.0));
    m_p.drawLine(P + QPointF(-s, -s), P + QPointF(s, s));
    m_p.drawLine(P + QPointF(-s, s), P + QPointF(s, -s));
    m_p.setFont(m_bold);
    const QString label = tr("target");
    m_p.drawText(P + QPointF(s + 6, -s), label);
}

void RobotPainter::paintJointArcs(const ViewProjection &view)
{
    // Arms whose vertical plane is the x–z plane show their true joint angle in the side view: an arc
    // from the horizontal-outwards reference (θ = 0) to the upper arm, positive downwards.
    if (!m_scene.mechanism || !m_scene.mechanismCurrent)
        return;
    const auto &m = *m_scene.mechanism;
    m_p.setFont(m_small);
    for (int i = 0; i < m_scene.arms; ++i) {
        const auto ui = std::size_t(i);
        const Vec3 &r = m_scene.armRadial[ui];
        if (std::abs(r.y()) > 1e-6)
            continue;
        const Vec3 d = m.elbow[ui] - m.motor[ui];
        const double reference = r.x() > 0 ? 0.0 : 180.0; // [deg], screen angles counter-clockwise
        const double arm = std::atan2(d.z(), d.x()) * kRadToDeg;
        const double span = std::remainder(arm - reference, 360.0);
        const QPointF A = project(view, ViewPlane::Side, m.motor[ui]);
        const double radius = std::max(view.toPixels(0.09), 24.0);
        const QColor c = colors::annotation();
        m_p.setPen(pen(withAlpha(c, 150), 1.0, Qt::DashLine));
        m_p.drawLine(A, A + QPointF(r.x() > 0 ? radius * 1.25 : -radius * 1.25, 0));
        m_p.setPen(pen(c, 1.2));
        m_p.setBrush(Qt::NoBrush);
        m_p.drawArc(QRectF(A.x() - radius, A.y() - radius, 2 * radius, 2 * radius),
                    static_cast<int>(std::lround(reference * 16.0)), static_cast<int>(std::lround(span * 16.0)));
        const double mid = (reference + 0.5 * span) / kRadToDeg;
        const QPointF at = A + QPointF(std::cos(mid), -std::sin(mid)) * (radius + 10.0);
        const QString text = tr("θ%1").arg(i + 1);
        const QFontMetricsF fm(m_small);
        const double w = fm.horizontalAdvance(text);
        m_p.setPen(c);
        m_p.drawText(QRectF(at.x() - w / 2 - 2, at.y() - fm.height() / 2, w + 4, fm.height()), Qt::AlignCenter, text);
    }
}

void RobotPainter::paintArmLabels(const ViewProjection &view)
{
    m_p.setFont(m_small);
    const QFontMetricsF fm(m_small);
    const double radius = std::max(8.0, fm.height() * 0.62);
    for (int i = 0; i < m_scene.arms; ++i) {
        const auto ui = std::size_t(i);
        // Beside the motor, on the side its axis points to, clear of the upper arm.
        const Vec3 where = m_scene.baseRadius * m_scene.armRadial[ui] + 0.075 * m_scene.armTangential[ui];
        const QPointF c = project(view, ViewPlane::Top, where);
        const bool fault = m_scene.state == RobotViewState::Unreachable && m_scene.target.faultArm == i;
        const QColor colour = fault ? colors::severity(Severity::Error) : colors::base();
        m_p.setPen(pen(colour, 1.2));
        m_p.setBrush(fault ? colors::severityBackground(Severity::Error) : colors::paneBackground());
        m_p.drawEllipse(c, radius, radius);
        m_p.setPen(colour);
        m_p.drawText(QRectF(c.x() - radius, c.y() - radius, 2 * radius, 2 * radius), Qt::AlignCenter,
                     QString::number(i + 1));
    }
}

} // namespace deltapick::ui
