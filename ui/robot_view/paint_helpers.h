#pragma once
/// Small drawing helpers shared by the robot view's painters: pens, colour mixing, scale steps.

#include <QColor>
#include <QPen>
#include <QString>

#include <cmath>
#include <numbers>

namespace deltapick::ui::paint {

inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
inline constexpr double kPanePadding = 8.0; ///< [px] between a pane's frame and its content

/// Linear mix of two colours: t = 0 gives a, t = 1 gives b.
inline QColor mixed(const QColor &a, const QColor &b, double t)
{
    const auto channel = [t](int x, int y) { return static_cast<int>(std::lround(x * (1.0 - t) + y * t)); };
    return {channel(a.red(), b.red()), channel(a.green(), b.green()), channel(a.blue(), b.blue()),
            channel(a.alpha(), b.alpha())};
}

/// The colour with another alpha (0-255).
inline QColor withAlpha(QColor c, int alpha)
{
    c.setAlpha(alpha);
    return c;
}

/// A cosmetic pen (width in pixels at any scale) with round caps and joins.
inline QPen pen(const QColor &c, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen p(c, width, style, Qt::RoundCap, Qt::RoundJoin);
    p.setCosmetic(true);
    return p;
}

/// A "nice" length (1, 2 or 5 × 10^k) [m] whose size on screen is at least `minPixels`.
inline double niceStep(double scale, double minPixels)
{
    for (double decade = 0.001; decade < 100.0; decade *= 10.0) {
        for (double m : {1.0, 2.0, 5.0}) {
            if (m * decade * scale >= minPixels)
                return m * decade;
        }
    }
    return 100.0;
}

/// A length [m] as whole millimetres, e.g. "330".
inline QString millimetres(double metres)
{
    return QString::number(std::lround(metres * 1000.0));
}

} // namespace deltapick::ui::paint
