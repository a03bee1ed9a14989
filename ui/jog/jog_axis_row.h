#pragma once
/// One row of the jog panel for one axis: its name, the "−" and "+" buttons, the limit bar and a
/// readout of the position and the distance to each limit (mm or degrees). A button towards a limit
/// that is reached is disabled. The row emits what the operator does with its buttons; it sends
/// nothing to a cell itself.

#include "core/control/motion_controller.h"
#include "ui/jog/jog_limits.h"

#include <QObject>

class QGridLayout;
class QLabel;
class QPushButton;
class QWidget;

namespace deltapick::ui {

class LimitBar;

class JogAxisRow : public QObject
{
    Q_OBJECT

public:
    /// Creates the row's widgets as children of `parent` in row `row` of `grid`; `axis` is 0..3.
    JogAxisRow(int axis, QGridLayout *grid, int row, QWidget *parent);

    /// Relabels the row for Cartesian (X, Y, Z, φ) or joint (q1..q4) jog; the limit is cleared.
    void setMode(control::JogMode mode);
    /// Shows the position inside its limits; `warningFraction` as in JogLimitSettings.
    void setLimit(const AxisLimit &limit, double warningFraction);
    /// No measurement or no limits: an empty bar, "—" as readout, both buttons disabled.
    void clearLimit();
    /// Whether jogging is possible at all now; the buttons also follow the limit.
    void setJogEnabled(bool enabled);

    [[nodiscard]] int axis() const { return m_axis; }
    [[nodiscard]] const AxisLimit &limit() const { return m_limit; }
    /// direction −1: the "−" button, +1: the "+" button.
    [[nodiscard]] QPushButton *button(int direction) const;
    [[nodiscard]] LimitBar *bar() const { return m_bar; }
    [[nodiscard]] QLabel *readout() const { return m_readout; }

signals:
    void pressed(int axis, int direction);
    void released(int axis, int direction);
    void clicked(int axis, int direction);

private:
    void applyEnabled();
    [[nodiscard]] QString format(double value) const; ///< in display units, with the unit

    int m_axis = 0;
    control::JogMode m_mode = control::JogMode::Cartesian;
    AxisLimit m_limit;
    bool m_jogEnabled = false;
    QLabel *m_name = nullptr;
    QPushButton *m_minus = nullptr;
    QPushButton *m_plus = nullptr;
    LimitBar *m_bar = nullptr;
    QLabel *m_readout = nullptr;
};

} // namespace deltapick::ui
