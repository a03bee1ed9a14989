#include "ui/cell_scene/cell_scene_painter.h"

#include "ui/robot_view/overlay_painter.h"
#include "ui/robot_view/paint_helpers.h"

#include <QFontMetricsF>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace deltapick::ui {

using kinematics::Vec3;
using namespace paint;

namespace {

constexpr double kToolStub = 0.045; // tool drawn below the tool centre point in the side view [m]
constexpr double kMinPartHalfLength = 5.0; // [px]
constexpr double kMinPartHalfWidth = 3.0;  // [px]

QColor beltColour() { return {0x60, 0x7d, 0x8b}; }
QColor windowColour() { return {0x39, 0x49, 0xab}; }
QColor rimColour() { return {0x26, 0x32, 0x38}; }

} // namespace

QColor partColour(const std::vector<QColor> &classColours, int classIndex)
{
    if (classIndex < 0)
        return colors::inactive();
    if (std::size_t(classIndex) < classColours.size())
        return classColours[std::size_t(classIndex)];
    // Distinct hues kept away from the red / amber / green of the states.
    static const std::array<QColor, 6> palette{QColor(0x1f, 0x77, 0xb4), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                                               QColor(0xe3, 0x77, 0xc2), QColor(0x17, 0xbe, 0xcf), QColor(0xbc, 0xbd, 0x22)};
    return palette[std::size_t(classIndex) % palette.size()];
}

CellScenePainter::CellScenePainter(QPainter &painter, const CellScene &scene, const std::vector<QColor> &classColours,
                                   const QFont &font)
    : m_p(painter)
    , m_scene(scene)
    , m_classColours(classColours)
    , m_font(font)
    , m_small(font)
{
    m_small.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
}

QPointF CellScenePainter::project(const ViewProjection &view, ViewPlane plane, const Vec3 &p)
{
    return plane == ViewPlane::Top ? view.toPixel(p.x(), p.y()) : view.toPixel(p.x(), p.z());
}

void CellScenePainter::paintPane(const QRectF &pane, const ViewProjection &view, ViewPlane plane)
{
    m_p.save();
    m_p.setRenderHint(QPainter::Antialiasing, true);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.setBrush(colors::paneBackground());
    m_p.drawRoundedRect(pane.adjusted(0.5, 0.5, -0.5, -0.5), 6, 6);

    m_p.save();
    m_p.setClipRect(view.pixels());
    paintGrid(view);
    paintBelt(view, plane);
    paintPickWindow(view, plane);
    paintEnvelope(view, plane);
    paintBase(view, plane);
    paintTrajectory(view, plane);
    paintParts(view, plane);
    paintMechanism(view, plane);
    paintTool(view, plane);
    m_p.restore();

    OverlayPainter overlay(m_p, m_scene.robot(), m_font);
    overlay.paintTitle(pane, plane);
    overlay.paintScaleBar(view);
    overlay.paintAxisTriad(view, plane);
    if (plane == ViewPlane::Top) {
        overlay.paintPhiDial(view);
        paintProblems(view);
    } else {
        paintLegend(view);
    }
    m_p.restore();
}

void CellScenePainter::paintGrid(const ViewProjection &view)
{
    const double step = niceStep(view.scale(), 40.0);
    const QRectF world = view.visibleWorld();
    const QRectF px = view.pixels();
    m_p.setPen(pen(colors::grid(), 1.0));
    for (auto k = static_cast<long>(std::ceil(world.left() / step)); double(k) * step <= world.right(); ++k) {
        const double x = view.toPixel(double(k) * step, 0).x();
        m_p.drawLine(QPointF(x, px.top()), QPointF(x, px.bottom()));
    }
    for (auto k = static_cast<long>(std::ceil(world.top() / step)); double(k) * step <= world.bottom(); ++k) {
        const double y = view.toPixel(0, double(k) * step).y();
        m_p.drawLine(QPointF(px.left(), y), QPointF(px.right(), y));
    }
    const QPointF o = view.toPixel(0, 0);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.drawLine(QPointF(px.left(), o.y()), QPointF(px.right(), o.y()));
    m_p.drawLine(QPointF(o.x(), px.top()), QPointF(o.x(), px.bottom()));
}

void CellScenePainter::paintBelt(const ViewProjection &view, ViewPlane plane)
{
    if (!m_scene.belt())
        return;
    const SceneBelt &belt = *m_scene.belt();
    const QColor c = beltColour();
    m_p.setBrush(withAlpha(c, 45));
    m_p.setPen(pen(c, 1.5));
    m_p.setFont(m_small);
    if (plane == ViewPlane::Top) {
        QPolygonF outline;
        for (const Vec3 &corner : belt.corners)
            outline << project(view, plane, corner);
        m_p.drawPolygon(outline);
        // Centre line with a chevron pointing downstream.
        const QPointF up = project(view, plane, belt.upstream), down = project(view, plane, belt.downstream);
        m_p.setPen(pen(withAlpha(c, 120), 1.0, Qt::DashLine));
        m_p.drawLine(up, down);
        const QPointF d = down - up;
        const double length = std::hypot(d.x(), d.y());
        if (length > 1.0) {
            const QPointF u = d / length, n(-u.y(), u.x());
            const QPointF tip = up + 0.8 * d;
            m_p.setPen(pen(c, 2.0));
            m_p.drawLine(tip, tip - 9.0 * u + 6.0 * n);
            m_p.drawLine(tip, tip - 9.0 * u - 6.0 * n);
        }
        return;
    }
    double xMin = belt.corners[0].x(), xMax = xMin, z = 0.0;
    for (const Vec3 &corner : belt.corners) {
        xMin = std::min(xMin, corner.x());
        xMax = std::max(xMax, corner.x());
        z += 0.25 * corner.z();
    }
    const QRectF slab(view.toPixel(xMin, z), view.toPixel(xMax, z - CellScene::kBeltThickness));
    m_p.drawRect(slab.normalized());
    m_p.setPen(c);
    m_p.drawText(QRectF(std::max(slab.left(), view.pixels().left()) + 6, slab.bottom() + 2, 200, 16),
                 Qt::AlignLeft | Qt::AlignTop, tr("belt"));
}

void CellScenePainter::paintPickWindow(const ViewProjection &view, ViewPlane plane)
{
    if (!m_scene.pickWindow())
        return;
    const cell::PickWindow &w = *m_scene.pickWindow();
    const Eigen::Vector2d b = w.direction, n(-b.y(), b.x());
    // Across the belt where there is one, else across the envelope.
    double tMin = -m_scene.robot().envelopeMaxRadius, tMax = m_scene.robot().envelopeMaxRadius;
    if (m_scene.belt()) {
        tMin = tMax = n.dot(m_scene.belt()->corners[0].head<2>());
        for (const Vec3 &c : m_scene.belt()->corners) {
            tMin = std::min(tMin, n.dot(c.head<2>()));
            tMax = std::max(tMax, n.dot(c.head<2>()));
        }
    }
    const auto at = [&](double s, double t) { return Eigen::Vector2d(s * b + t * n); };
    const std::array<Eigen::Vector2d, 4> corners{at(w.begin, tMin), at(w.end, tMin), at(w.end, tMax), at(w.begin, tMax)};
    const QColor c = windowColour();
    m_p.setBrush(withAlpha(c, 28));
    m_p.setFont(m_small);
    if (plane == ViewPlane::Top) {
        QPolygonF band;
        for (const auto &p : corners)
            band << view.toPixel(p.x(), p.y());
        m_p.setPen(Qt::NoPen);
        m_p.drawPolygon(band);
        m_p.setPen(pen(c, 1.5, Qt::DashLine));
        m_p.drawLine(band[0], band[3]);
        m_p.drawLine(band[1], band[2]);
        m_p.setPen(c);
        m_p.drawText(band[0] + QPointF(4, 14), tr("pick window"));
        return;
    }
    double xMin = corners[0].x(), xMax = xMin;
    for (const auto &p : corners) {
        xMin = std::min(xMin, p.x());
        xMax = std::max(xMax, p.x());
    }
    const QRectF px = view.pixels();
    const double left = view.toPixel(xMin, 0).x(), right = view.toPixel(xMax, 0).x();
    m_p.setPen(Qt::NoPen);
    m_p.drawRect(QRectF(QPointF(left, px.top()), QPointF(right, px.bottom())));
    m_p.setPen(pen(c, 1.5, Qt::DashLine));
    m_p.drawLine(QPointF(left, px.top()), QPointF(left, px.bottom()));
    m_p.drawLine(QPointF(right, px.top()), QPointF(right, px.bottom()));
}

void CellScenePainter::paintEnvelope(const ViewProjection &view, ViewPlane plane)
{
    const RobotScene &robot = m_scene.robot();
    if (!m_scene.hasRobot() || robot.envelope.empty())
        return;
    const QColor c = colors::workspace();
    m_p.setFont(m_small);
    if (plane == ViewPlane::Top) {
        const QPointF o = view.toPixel(0, 0);
        const double rMax = view.toPixels(robot.envelopeMaxRadius);
        m_p.setPen(pen(withAlpha(c, 110), 1.0, Qt::DotLine));
        m_p.setBrush(Qt::NoBrush);
        m_p.drawEllipse(o, rMax, rMax);
        const std::optional<double> z = m_scene.discHeight();
        const double radius = z ? robot.radiusAt(*z) : 0.0;
        if (radius <= 0.0)
            return;
        const double r = view.toPixels(radius);
        m_p.setPen(pen(c, 1.5, Qt::DashLine));
        m_p.setBrush(withAlpha(c, 26));
        m_p.drawEllipse(o, r, r);
        m_p.setPen(c);
        m_p.drawText(o + QPointF(r * 0.7071 + 4, -r * 0.7071 - 4),
                     m_scene.belt() ? tr("r(z) at the belt = %1 mm").arg(millimetres(radius))
                                    : tr("r(z) = %1 mm").arg(millimetres(radius)));
        return;
    }
    QPolygonF outline;
    for (const auto &[z, r] : robot.envelope)
        outline << view.toPixel(r, z);
    for (auto it = robot.envelope.rbegin(); it != robot.envelope.rend(); ++it)
        outline << view.toPixel(-it->second, it->first);
    m_p.setPen(pen(c, 1.5));
    m_p.setBrush(withAlpha(c, 26));
    m_p.drawPolygon(outline);
}

void CellScenePainter::paintTrajectory(const ViewProjection &view, ViewPlane plane)
{
    const auto &path = m_scene.trajectory();
    if (path.size() < 2)
        return;
    QPolygonF line;
    for (const Vec3 &p : path)
        line << project(view, plane, p);
    const QColor c = colors::trajectory();
    m_p.setPen(pen(c, 2.0));
    m_p.setBrush(Qt::NoBrush);
    m_p.drawPolyline(line);
    m_p.setBrush(c);
    m_p.drawEllipse(line.first(), 3.5, 3.5);
    m_p.setBrush(colors::paneBackground());
    m_p.drawEllipse(line.last(), 3.5, 3.5);
}

void CellScenePainter::paintParts(const ViewProjection &view, ViewPlane plane)
{
    const double halfLength = std::max(kMinPartHalfLength, view.toPixels(0.5 * kPartLength));
    const double halfWidth = std::max(kMinPartHalfWidth, view.toPixels(0.5 * kPartWidth));
    const bool onBelt = m_scene.belt().has_value();
    const double beltZ = onBelt ? m_scene.belt()->upstream.z() : 0.0;
    m_p.setFont(m_small);
    for (const ScenePart &part : m_scene.parts()) {
        const QPointF c = project(view, plane, Vec3(part.position.x(), part.position.y(), part.z));
        const bool tentative = part.state == vision::TrackState::Tentative;
        const QColor colour = tentative ? mixed(partColour(m_classColours, part.classIndex), colors::paneBackground(), 0.55)
                                        : partColour(m_classColours, part.classIndex);
        m_p.setPen(pen(rimColour(), 1.2, tentative ? Qt::DashLine : Qt::SolidLine));
        m_p.setBrush(colour);
        double ringRadius = 0.0;
        if (plane == ViewPlane::Top) {
            const QPointF u(std::cos(part.phi), -std::sin(part.phi)), n(-u.y(), u.x());
            m_p.drawPolygon(QPolygonF{c + halfLength * u + halfWidth * n, c - halfLength * u + halfWidth * n,
                                      c - halfLength * u - halfWidth * n, c + halfLength * u - halfWidth * n});
            ringRadius = std::hypot(halfLength, halfWidth) + 4.0;
        } else {
            const double halfX = std::abs(std::cos(part.phi)) * halfLength + std::abs(std::sin(part.phi)) * halfWidth;
            const double bottom = onBelt && beltZ < part.z ? project(view, plane, Vec3(0, 0, beltZ)).y() : c.y() + 4.0;
            m_p.drawRect(QRectF(QPointF(c.x() - halfX, c.y()), QPointF(c.x() + halfX, std::max(bottom, c.y() + 3.0))));
            ringRadius = halfX + 6.0;
        }
        if (part.state == vision::TrackState::Claimed) {
            m_p.setBrush(Qt::NoBrush);
            m_p.setPen(pen(colors::trajectory(), 1.5));
            m_p.drawEllipse(c, ringRadius, ringRadius);
        }
        if (part.nextTarget) {
            m_p.setBrush(Qt::NoBrush);
            m_p.setPen(pen(colors::paneBackground(), 5.0));
            m_p.drawEllipse(c, ringRadius + 3.0, ringRadius + 3.0);
            m_p.setPen(pen(colors::tool(), 2.5));
            m_p.drawEllipse(c, ringRadius + 3.0, ringRadius + 3.0);
        }
        if (plane == ViewPlane::Top && part.trackId > 0) {
            m_p.setPen(colors::annotation());
            const QString label = part.nextTarget ? tr("#%1 next").arg(part.trackId) : tr("#%1").arg(part.trackId);
            m_p.drawText(c + QPointF(ringRadius + 4.0, -ringRadius), label);
        }
    }
}

void CellScenePainter::paintBase(const ViewProjection &view, ViewPlane plane)
{
    if (!m_scene.hasRobot())
        return;
    const QColor c = colors::base();
    const double R = m_scene.robot().baseRadius;
    // Under the parts and the trajectory, see-through: what lies below the base stays visible.
    m_p.setBrush(withAlpha(mixed(c, colors::paneBackground(), 0.6), 70));
    m_p.setPen(pen(c, 1.5));
    if (plane == ViewPlane::Top) {
        const double r = view.toPixels(R);
        m_p.drawEllipse(view.toPixel(0, 0), r, r);
    } else {
        const double t = 0.018; // plate thickness drawn [m]
        m_p.drawRect(QRectF(view.toPixel(-R - 0.03, t), view.toPixel(R + 0.03, 0)));
    }
}

void CellScenePainter::paintMechanism(const ViewProjection &view, ViewPlane plane)
{
    const RobotScene &robot = m_scene.robot();
    if (!robot.mechanism)
        return;
    const auto &m = *robot.mechanism;
    const auto tint = [&](const QColor &c, bool far) {
        const QColor base = robot.mechanismCurrent ? c : colors::inactive();
        return far ? mixed(base, colors::paneBackground(), 0.5) : base;
    };
    const auto arm = [&](std::size_t i, bool far) {
        m_p.setPen(pen(tint(colors::forearm(), far), 2.0));
        m_p.drawLine(project(view, plane, m.elbow[i]), project(view, plane, m.attach[i]));
        m_p.setPen(pen(tint(colors::mechanism(), far), 5.0));
        m_p.drawLine(project(view, plane, m.motor[i]), project(view, plane, m.elbow[i]));
    };
    // Side view: the arms on the far side (y > 0) first and faded, then the platform, then the near ones.
    const auto isFar = [&](std::size_t i) { return plane == ViewPlane::Side && m.motor[i].y() > 1e-6; };
    const auto arms = std::size_t(std::clamp(robot.arms, 0, 4));
    for (std::size_t i = 0; i < arms; ++i) {
        if (isFar(i))
            arm(i, true);
    }
    QPolygonF plate;
    for (std::size_t i = 0; i < arms; ++i)
        plate << project(view, plane, m.attach[i]);
    const QColor pc = tint(colors::platform(), false);
    m_p.setPen(pen(pc, 2.5));
    m_p.setBrush(withAlpha(pc, 40));
    m_p.drawPolygon(plate);
    for (std::size_t i = 0; i < arms; ++i) {
        if (!isFar(i))
            arm(i, false);
    }
}

void CellScenePainter::paintTool(const ViewProjection &view, ViewPlane plane)
{
    if (!m_scene.tool())
        return;
    const kinematics::Pose &pose = *m_scene.tool();
    // Red when the kinematics refuse the pose (the mechanism is then the last solvable one, greyed).
    const bool refused = m_scene.hasRobot() && m_scene.robot().state == RobotViewState::Unreachable;
    const QColor c = refused ? colors::severity(Severity::Error) : colors::tool();
    const QPointF P = project(view, plane, pose.position());
    if (plane == ViewPlane::Side) {
        m_p.setPen(pen(c, 4.0));
        m_p.drawLine(P, project(view, plane, pose.position() - Vec3(0, 0, kToolStub)));
    } else {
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

void CellScenePainter::paintLegend(const ViewProjection &view)
{
    struct Entry
    {
        QString text;
        std::function<void(const QRectF &)> swatch;
    };
    const auto box = [this](const QColor &c, int alpha, Qt::PenStyle style) {
        return [this, c, alpha, style](const QRectF &r) {
            m_p.setPen(pen(c, 1.2, style));
            m_p.setBrush(withAlpha(c, alpha));
            m_p.drawRect(r.adjusted(2, 3, -2, -3));
        };
    };
    std::vector<Entry> entries;
    if (m_scene.belt())
        entries.push_back({tr("belt"), box(beltColour(), 45, Qt::SolidLine)});
    if (m_scene.pickWindow())
        entries.push_back({tr("pick window"), box(windowColour(), 28, Qt::DashLine)});
    if (m_scene.hasRobot() && !m_scene.robot().envelope.empty())
        entries.push_back({tr("usable workspace"), box(colors::workspace(), 26, Qt::SolidLine)});
    if (m_scene.trajectory().size() >= 2) {
        entries.push_back({tr("trajectory"), [this](const QRectF &r) {
                               m_p.setPen(pen(colors::trajectory(), 2.0));
                               m_p.drawLine(QPointF(r.left() + 2, r.center().y()), QPointF(r.right() - 2, r.center().y()));
                           }});
    }
    if (std::any_of(m_scene.parts().begin(), m_scene.parts().end(), [](const ScenePart &p) { return p.nextTarget; })) {
        entries.push_back({tr("next pick"), [this](const QRectF &r) {
                               m_p.setPen(pen(colors::tool(), 2.0));
                               m_p.setBrush(Qt::NoBrush);
                               m_p.drawEllipse(r.center(), 5.0, 5.0);
                           }});
    }
    if (entries.empty())
        return;
    const QFontMetricsF fm(m_small);
    const double rowHeight = std::max(14.0, fm.height() + 2.0);
    const double swatchWidth = 26.0;
    double textWidth = 0.0;
    for (const Entry &e : entries)
        textWidth = std::max(textWidth, fm.horizontalAdvance(e.text));
    const QRectF frame(view.pixels().left() + kPanePadding, view.pixels().top() + kPanePadding, swatchWidth + textWidth + 24,
                       rowHeight * double(entries.size()) + 8);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.setBrush(withAlpha(colors::paneBackground(), 235));
    m_p.drawRoundedRect(frame, 4, 4);
    m_p.setFont(m_small);
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const QRectF row(frame.left() + 6, frame.top() + 4 + rowHeight * double(k), frame.width() - 12, rowHeight);
        m_p.setBrush(Qt::NoBrush);
        entries[k].swatch(QRectF(row.left(), row.top(), swatchWidth, row.height()));
        m_p.setPen(colors::annotation());
        m_p.drawText(row.adjusted(swatchWidth + 8, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, entries[k].text);
    }
}

void CellScenePainter::paintProblems(const ViewProjection &view)
{
    const QStringList problems = m_scene.problems();
    if (problems.isEmpty())
        return;
    const QFontMetricsF fm(m_small);
    const QRectF area = view.pixels().adjusted(kPanePadding, kPanePadding, -kPanePadding, -kPanePadding);
    const double height = fm.height() * double(problems.size()) + 8;
    const QRectF box(area.left() + 0.2 * area.width(), area.top(), 0.6 * area.width(), height);
    m_p.setPen(pen(colors::severity(Severity::Warning), 1.0));
    m_p.setBrush(colors::severityBackground(Severity::Warning));
    m_p.drawRoundedRect(box, 4, 4);
    m_p.setFont(m_small);
    m_p.setPen(colors::severityText(Severity::Warning));
    for (qsizetype k = 0; k < problems.size(); ++k) {
        const QRectF row(box.left() + 6, box.top() + 4 + fm.height() * double(k), box.width() - 12, fm.height());
        m_p.drawText(row, Qt::AlignLeft | Qt::AlignVCenter, fm.elidedText(problems[k], Qt::ElideRight, row.width()));
    }
}

} // namespace deltapick::ui
