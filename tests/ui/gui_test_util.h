#pragma once
/// Helpers shared by the ui tests: pixel checks on rendered widgets, and keeping QSettings away from
/// the user's files.

#include <QColor>
#include <QImage>
#include <QRect>
#include <QSet>
#include <QSettings>
#include <QStandardPaths>
#include <QString>

#include <functional>

namespace deltapick::test {

/// QSettings redirected into `dir` (a QTemporaryDir), so tests never read or write the user's settings.
inline void redirectSettings(const QString &dir)
{
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, dir);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, dir);
}

/// Pixels of `image` inside `region` that satisfy `match`.
inline int countPixels(const QImage &image, const QRect &region, const std::function<bool(const QColor &)> &match)
{
    const QRect r = region.intersected(image.rect());
    int n = 0;
    for (int y = r.top(); y <= r.bottom(); ++y) {
        for (int x = r.left(); x <= r.right(); ++x) {
            if (match(image.pixelColor(x, y)))
                ++n;
        }
    }
    return n;
}

/// The error red of ui/common/status_colors (#d32f2f) and anti-aliased shades of it.
inline bool isErrorRed(const QColor &c)
{
    return c.red() > 170 && c.green() < 120 && c.blue() < 120 && c.red() - c.green() > 90;
}

/// A saturated blue like the mechanism colour (#1565c0).
inline bool isMechanismBlue(const QColor &c)
{
    return c.blue() > 150 && c.red() < 90 && c.blue() - c.red() > 100;
}

/// Number of distinct colours in an image, counting up to `limit`.
inline int distinctColours(const QImage &image, int limit = 1000)
{
    QSet<QRgb> seen;
    for (int y = 0; y < image.height(); y += 2) {
        for (int x = 0; x < image.width(); x += 2) {
            seen.insert(image.pixel(x, y));
            if (seen.size() >= limit)
                return int(seen.size());
        }
    }
    return int(seen.size());
}

/// A square around a point, for pixel checks.
inline QRect around(const QPointF &p, int half)
{
    return {int(p.x()) - half, int(p.y()) - half, 2 * half + 1, 2 * half + 1};
}

} // namespace deltapick::test
