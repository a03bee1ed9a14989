#pragma once
/// Maps one plane of the base frame onto a rectangle of pixels at a fixed scale, with the second
/// coordinate pointing up on the screen. Pure math: no QPainter here.

#include <QPointF>
#include <QRectF>

namespace deltapick::ui {

class ViewProjection
{
public:
    ViewProjection() = default;
    /// `pixels`: the drawing area; (uMin..uMax, vMin..vMax): the world area [m] centred in it;
    /// `scale`: [px/m], the same in u and v so circles stay round.
    ViewProjection(const QRectF &pixels, double uMin, double uMax, double vMin, double vMax, double scale);

    /// Largest scale [px/m] at which a world area of uSpan × vSpan [m] fits in `pixels`.
    [[nodiscard]] static double fitScale(const QRectF &pixels, double uSpan, double vSpan);

    [[nodiscard]] QPointF toPixel(double u, double v) const;
    [[nodiscard]] double toPixels(double length) const { return length * m_scale; } ///< [m] → [px]
    [[nodiscard]] double scale() const { return m_scale; }                          ///< [px/m]
    [[nodiscard]] const QRectF &pixels() const { return m_pixels; }
    /// The world rectangle actually visible in pixels() [m], as (uMin, vMin, width, height).
    [[nodiscard]] QRectF visibleWorld() const;

private:
    QRectF m_pixels;
    double m_uCentre = 0.0;
    double m_vCentre = 0.0;
    double m_scale = 1.0;
};

} // namespace deltapick::ui
