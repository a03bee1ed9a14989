#include "ui/robot_view/view_projection.h"

#include <algorithm>

namespace deltapick::ui {

ViewProjection::ViewProjection(const QRectF &pixels, double uMin, double uMax, double vMin, double vMax, double scale)
    : m_pixels(pixels)
    , m_uCentre(0.5 * (uMin + uMax))
    , m_vCentre(0.5 * (vMin + vMax))
    , m_scale(scale > 0.0 ? scale : 1.0)
{
}

double ViewProjection::fitScale(const QRectF &pixels, double uSpan, double vSpan)
{
    if (uSpan <= 0.0 || vSpan <= 0.0 || pixels.width() <= 0.0 || pixels.height() <= 0.0)
        return 1.0;
    return std::min(pixels.width() / uSpan, pixels.height() / vSpan);
}

QPointF ViewProjection::toPixel(double u, double v) const
{
    const QPointF c = m_pixels.center();
    return {c.x() + (u - m_uCentre) * m_scale, c.y() - (v - m_vCentre) * m_scale};
}

QRectF ViewProjection::visibleWorld() const
{
    const double w = m_pixels.width() / m_scale;
    const double h = m_pixels.height() / m_scale;
    return {m_uCentre - 0.5 * w, m_vCentre - 0.5 * h, w, h};
}

} // namespace deltapick::ui
