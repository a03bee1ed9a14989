#pragma once
/// The colours of DeltaPick's user interface. Each colour has one meaning, the same in every widget:
/// red = error or refused (unreachable, limit exceeded), amber = a limit is near, green = fine.
/// Mechanism and annotation colours are kept away from these three so they never read as a state.

#include <QColor>
#include <QString>

namespace deltapick::ui {

/// How serious a state is; drives the colour of status lines, banners and markers.
enum class Severity { Ok, Warning, Error };

namespace colors {

[[nodiscard]] QColor severity(Severity s);           ///< green / amber / red
[[nodiscard]] QColor severityBackground(Severity s); ///< a pale tint of severity() for banners
[[nodiscard]] QColor severityText(Severity s);       ///< readable text on severityBackground()

[[nodiscard]] QColor mechanism();     ///< upper arms, elbows
[[nodiscard]] QColor forearm();       ///< forearms
[[nodiscard]] QColor platform();      ///< travelling plate, bars
[[nodiscard]] QColor base();          ///< base plate and motors
[[nodiscard]] QColor inactive();      ///< a greyed (last valid, no longer current) mechanism
[[nodiscard]] QColor workspace();     ///< workspace envelope outline (its fill is a pale tint)
[[nodiscard]] QColor testCube();      ///< the ISO 9283 test cube
[[nodiscard]] QColor trajectory();    ///< planned paths
[[nodiscard]] QColor tool();          ///< tool centre point and φ indicator
[[nodiscard]] QColor grid();          ///< minor grid lines
[[nodiscard]] QColor gridMajor();     ///< major grid lines and axes
[[nodiscard]] QColor annotation();    ///< labels and scale bars
[[nodiscard]] QColor paneBackground();

/// Style sheet fragment for a QLabel that shows a state: tinted background, matching border and text.
[[nodiscard]] QString statusStyleSheet(Severity s);

} // namespace colors
} // namespace deltapick::ui
