#pragma once
/// A small horizontal bar showing where one axis stands between its limits: the track, its end zones
/// within the warning fraction tinted amber, and a marker at the position coloured by severity
/// (green, amber near a limit, red at it or outside). Grey and empty when the limits are unknown.

#include "ui/jog/jog_limits.h"

#include <QWidget>

namespace deltapick::ui {

class LimitBar : public QWidget
{
    Q_OBJECT

public:
    explicit LimitBar(QWidget *parent = nullptr);

    /// Shows `limit`; `warningFraction` is the width of each amber end zone as a fraction of the track.
    void setLimit(const AxisLimit &limit, double warningFraction);
    /// No limits known: an empty grey track.
    void clear();

    [[nodiscard]] const AxisLimit &limit() const { return m_limit; }
    /// The marker's severity; Error also when nothing is shown.
    [[nodiscard]] Severity severity() const { return m_limit.severity; }

    [[nodiscard]] QSize sizeHint() const override;
    [[nodiscard]] QSize minimumSizeHint() const override;

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    AxisLimit m_limit;
    double m_warningFraction = 0.1;
};

} // namespace deltapick::ui
