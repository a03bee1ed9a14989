#include "ui/jog/limit_bar.h"

#include <QPainter>

#include <algorithm>
#include <cmath>

namespace deltapick::ui {

LimitBar::LimitBar(QWidget *parent)
    : QWidget(parent)
{
    setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
}

void LimitBar::setLimit(const AxisLimit &limit, double warningFraction)
{
    m_limit = limit;
    m_warningFraction = std::isfinite(warningFraction) ? std::clamp(warningFraction, 0.0, 0.5) : 0.0;
    update();
}

void LimitBar::clear()
{
    m_limit = AxisLimit{};
    update();
}

QSize LimitBar::sizeHint() const { return {140, 16}; }

QSize LimitBar::minimumSizeHint() const { return {60, 12}; }

void LimitBar::paintEvent(QPaintEvent *)
{
    QPainter p(this);
    p.setRenderHint(QPainter::Antialiasing);
    const QRectF track = QRectF(rect()).adjusted(3.0, 4.0, -3.0, -4.0);
    p.setPen(Qt::NoPen);
    p.setBrush(colors::inactive().lighter(130));
    p.drawRoundedRect(track, 2.0, 2.0);
    if (!m_limit.valid)
        return;
    const double zone = track.width() * m_warningFraction;
    p.setBrush(colors::severityBackground(Severity::Warning).darker(110));
    p.drawRect(QRectF(track.left(), track.top(), zone, track.height()));
    p.drawRect(QRectF(track.right() - zone, track.top(), zone, track.height()));
    // The marker: a bar across the track, wider than a hairline so its colour reads at a glance.
    const double x = track.left() + m_limit.fraction() * track.width();
    p.setBrush(colors::severity(m_limit.severity));
    p.drawRoundedRect(QRectF(x - 3.0, rect().top() + 1.0, 6.0, rect().height() - 2.0), 1.5, 1.5);
}

} // namespace deltapick::ui
