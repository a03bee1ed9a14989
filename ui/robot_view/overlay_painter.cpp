#include "ui/robot_view/overlay_painter.h"

#include "ui/robot_view/paint_helpers.h"

#include <QFontMetricsF>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

namespace deltapick::ui {

using namespace paint;

OverlayPainter::OverlayPainter(QPainter &painter, const RobotScene &scene, const QFont &font)
    : m_p(painter)
    , m_scene(scene)
    , m_font(font)
    , m_small(font)
    , m_bold(font)
{
    m_small.setPointSizeF(std::max(7.0, font.pointSizeF() * 0.85));
    m_bold.setBold(true);
}

double OverlayPainter::titleHeight(const QFont &font)
{
    QFont bold(font);
    bold.setBold(true);
    return QFontMetricsF(bold).height() + 2 * kPanePadding;
}

void OverlayPainter::paintTitle(const QRectF &pane, ViewPlane plane)
{
    const QString title = plane == ViewPlane::Top ? tr("Top view") : tr("Side view");
    const QString detail = plane == ViewPlane::Top ? tr("x–y plane, looking down") : tr("x–z plane, looking along +y");
    QRectF r = pane.adjusted(kPanePadding + 4, kPanePadding, -kPanePadding, 0);
    r.setHeight(QFontMetricsF(m_bold).height());
    m_p.setFont(m_bold);
    m_p.setPen(colors::annotation());
    m_p.drawText(r, Qt::AlignLeft | Qt::AlignVCenter, title);
    const double w = QFontMetricsF(m_bold).horizontalAdvance(title);
    m_p.setFont(m_font);
    m_p.setPen(mixed(colors::annotation(), colors::paneBackground(), 0.35));
    m_p.drawText(r.adjusted(w + 10, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, detail);
    m_p.drawText(r, Qt::AlignRight | Qt::AlignVCenter, tr("[mm]"));
}

void OverlayPainter::paintAxisTriad(const ViewProjection &view, ViewPlane plane)
{
    // A small frame gizmo in the bottom-right corner: which way +x and +y (or +z) point.
    const double len = 30.0;
    const QPointF o = view.pixels().bottomRight() + QPointF(-len - 26, -22);
    const QColor c = colors::annotation();
    m_p.setPen(pen(c, 1.5));
    m_p.setBrush(c);
    const QPointF ex = o + QPointF(len, 0), ey = o + QPointF(0, -len);
    m_p.drawLine(o, ex);
    m_p.drawLine(o, ey);
    m_p.drawPolygon(QPolygonF{ex + QPointF(2, 0), ex + QPointF(-5, -3.5), ex + QPointF(-5, 3.5)});
    m_p.drawPolygon(QPolygonF{ey + QPointF(0, -2), ey + QPointF(-3.5, 5), ey + QPointF(3.5, 5)});
    m_p.setFont(m_small);
    m_p.drawText(ex + QPointF(5, 4), QStringLiteral("x"));
    m_p.drawText(ey + QPointF(-3, -6), plane == ViewPlane::Top ? QStringLiteral("y") : QStringLiteral("z"));
}

void OverlayPainter::paintPhiDial(const ViewProjection &view)
{
    // Tool rotation φ as a dial in the top-right corner: 0° reference along +x, pointer at φ,
    // counter-clockwise positive as seen from above.
    if (!m_scene.mechanism)
        return;
    const double phi = m_scene.mechanismPose.phi;
    const double r = 26.0;
    const QPointF c = view.pixels().topRight() + QPointF(-r - 16, r + 10);
    QColor colour = m_scene.mechanismCurrent ? colors::tool() : colors::inactive();
    if (m_scene.mechanismCurrent && m_scene.state == RobotViewState::NearLimit)
        colour = colors::severity(Severity::Warning);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.setBrush(colors::paneBackground());
    m_p.drawEllipse(c, r, r);
    m_p.setPen(pen(withAlpha(colors::annotation(), 140), 1.0, Qt::DashLine));
    m_p.drawLine(c, c + QPointF(r, 0));
    const int span = static_cast<int>(std::lround(phi * kRadToDeg * 16.0));
    m_p.setPen(pen(colour, 2.0));
    m_p.setBrush(Qt::NoBrush);
    if (span != 0)
        m_p.drawArc(QRectF(c.x() - 0.55 * r, c.y() - 0.55 * r, 1.1 * r, 1.1 * r), 0, span);
    const QPointF dir(std::cos(phi), -std::sin(phi));
    const QPointF tip = c + (r - 3) * dir;
    m_p.setPen(pen(colour, 2.5));
    m_p.drawLine(c, tip);
    const QPointF back = -7.0 * dir, side(-dir.y() * 4.0, dir.x() * 4.0);
    m_p.setBrush(colour);
    m_p.drawPolygon(QPolygonF{tip, tip + back + side, tip + back - side});
    m_p.drawEllipse(c, 2.5, 2.5);
    m_p.setFont(m_small);
    m_p.setPen(colors::annotation());
    m_p.drawText(QRectF(c.x() - r - 30, c.y() + r + 2, 2 * r + 60, 16), Qt::AlignHCenter | Qt::AlignTop,
                 tr("φ = %1°").arg(phi * kRadToDeg, 0, 'f', 1));
}

void OverlayPainter::paintScaleBar(const ViewProjection &view)
{
    const double length = niceStep(view.scale(), 70.0);
    const double px = view.toPixels(length);
    const QPointF start = view.pixels().bottomLeft() + QPointF(kPanePadding + 4, -kPanePadding - 4);
    const QPointF end = start + QPointF(px, 0);
    m_p.setPen(pen(colors::annotation(), 1.5));
    m_p.drawLine(start, end);
    m_p.drawLine(start + QPointF(0, -4), start + QPointF(0, 4));
    m_p.drawLine(end + QPointF(0, -4), end + QPointF(0, 4));
    m_p.setFont(m_small);
    m_p.drawText(QRectF(start.x(), start.y() - 20, px, 16), Qt::AlignCenter, tr("%1 mm").arg(millimetres(length)));
}

void OverlayPainter::paintLegend(const ViewProjection &view)
{
    struct Entry
    {
        QString text;
        std::function<void(const QRectF &)> swatch;
    };
    std::vector<Entry> entries;
    const auto line = [this](const QColor &c, double width, Qt::PenStyle style) {
        return [this, c, width, style](const QRectF &r) {
            m_p.setPen(pen(c, width, style));
            m_p.drawLine(QPointF(r.left() + 2, r.center().y()), QPointF(r.right() - 2, r.center().y()));
        };
    };
    entries.push_back({tr("upper arm"), line(colors::mechanism(), 5.0, Qt::SolidLine)});
    entries.push_back({tr("forearm pair"), [this](const QRectF &r) {
                           m_p.setPen(pen(colors::forearm(), 1.5));
                           for (double dy : {-2.5, 2.5})
                               m_p.drawLine(QPointF(r.left() + 2, r.center().y() + dy), QPointF(r.right() - 2, r.center().y() + dy));
                       }});
    entries.push_back({tr("platform"), line(colors::platform(), 5.0, Qt::SolidLine)});
    if (!m_scene.envelope.empty()) {
        entries.push_back({tr("usable workspace"), [this](const QRectF &r) {
                               m_p.setPen(pen(colors::workspace(), 1.2));
                               m_p.setBrush(withAlpha(colors::workspace(), 26));
                               m_p.drawRect(r.adjusted(2, 2, -2, -2));
                           }});
    }
    if (m_scene.cube.side > 0.0)
        entries.push_back({tr("ISO 9283 test cube"), line(colors::testCube(), 1.2, Qt::DashDotLine)});
    if (m_scene.trajectory.size() >= 2)
        entries.push_back({tr("trajectory"), line(colors::trajectory(), 2.0, Qt::SolidLine)});
    if (m_scene.state == RobotViewState::Unreachable) {
        entries.push_back({tr("refused target"), [this](const QRectF &r) {
                               const QPointF c = r.center();
                               m_p.setPen(pen(colors::severity(Severity::Error), 2.5));
                               m_p.drawLine(c + QPointF(-4, -4), c + QPointF(4, 4));
                               m_p.drawLine(c + QPointF(-4, 4), c + QPointF(4, -4));
                           }});
        if (m_scene.mechanism)
            entries.push_back({tr("last valid pose"), line(colors::inactive(), 5.0, Qt::SolidLine)});
    }

    const QFontMetricsF fm(m_small);
    const double rowHeight = std::max(14.0, fm.height() + 2.0);
    const double swatchWidth = 26.0;
    double textWidth = 0.0;
    for (const Entry &e : entries)
        textWidth = std::max(textWidth, fm.horizontalAdvance(e.text));
    const QRectF box(view.pixels().left() + kPanePadding + 4,
                     view.pixels().bottom() - kPanePadding - 36 - rowHeight * double(entries.size()) - 8,
                     swatchWidth + textWidth + 24, rowHeight * double(entries.size()) + 8);
    m_p.setPen(pen(colors::gridMajor(), 1.0));
    m_p.setBrush(withAlpha(colors::paneBackground(), 235));
    m_p.drawRoundedRect(box, 4, 4);
    m_p.setFont(m_small);
    for (std::size_t k = 0; k < entries.size(); ++k) {
        const QRectF row(box.left() + 6, box.top() + 4 + rowHeight * double(k), box.width() - 12, rowHeight);
        m_p.setBrush(Qt::NoBrush);
        entries[k].swatch(QRectF(row.left(), row.top(), swatchWidth, row.height()));
        m_p.setPen(colors::annotation());
        m_p.drawText(row.adjusted(swatchWidth + 8, 0, 0, 0), Qt::AlignLeft | Qt::AlignVCenter, entries[k].text);
    }
}

void OverlayPainter::paintStatusStrip(const QRectF &rect)
{
    Severity severity = Severity::Ok;
    QString text;
    switch (m_scene.state) {
    case RobotViewState::Empty:
        text = tr("No pose");
        break;
    case RobotViewState::Reachable:
        text = m_scene.target.message;
        break;
    case RobotViewState::NearLimit:
        severity = Severity::Warning;
        text = m_scene.target.message;
        break;
    case RobotViewState::Unreachable:
        severity = Severity::Error;
        text = m_scene.target.message;
        if (m_scene.mechanism)
            text += tr(" — showing the last valid pose (grey)");
        break;
    }
    m_p.save();
    m_p.setRenderHint(QPainter::Antialiasing, true);
    m_p.setPen(pen(colors::severity(severity), 1.0));
    m_p.setBrush(colors::severityBackground(severity));
    m_p.drawRoundedRect(rect.adjusted(0.5, 0.5, -0.5, -0.5), 5, 5);
    const double dot = 5.0;
    const QPointF dotCentre(rect.left() + 12 + dot, rect.center().y());
    m_p.setPen(Qt::NoPen);
    m_p.setBrush(colors::severity(severity));
    m_p.drawEllipse(dotCentre, dot, dot);

    QString pose;
    const auto &p = m_scene.target.pose;
    if (m_scene.state != RobotViewState::Empty && p.isFinite()) {
        pose = tr("x %1  y %2  z %3 mm   φ %4°")
                   .arg(p.x * 1000.0, 0, 'f', 1)
                   .arg(p.y * 1000.0, 0, 'f', 1)
                   .arg(p.z * 1000.0, 0, 'f', 1)
                   .arg(p.phi * kRadToDeg, 0, 'f', 1);
    }
    const QRectF textRect = rect.adjusted(12 + 2 * dot + 10, 0, -12, 0);
    m_p.setFont(m_font);
    m_p.setPen(colors::annotation());
    const double poseWidth = QFontMetricsF(m_font).horizontalAdvance(pose);
    m_p.drawText(textRect, Qt::AlignRight | Qt::AlignVCenter, pose);
    m_p.setFont(severity == Severity::Ok ? m_font : m_bold);
    m_p.setPen(colors::severityText(severity));
    const QRectF messageRect = textRect.adjusted(0, 0, -poseWidth - 16, 0);
    m_p.drawText(messageRect, Qt::AlignLeft | Qt::AlignVCenter,
                 QFontMetricsF(m_p.font()).elidedText(text, Qt::ElideRight, messageRect.width()));
    m_p.restore();
}

} // namespace deltapick::ui
