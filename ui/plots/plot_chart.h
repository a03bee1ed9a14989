#pragma once
/// One chart of the telemetry plot panel: a time axis [s], a value axis titled with its quantity and
/// unit, and one line series per curve. The panel fills the series; the chart only lays them out.

#include <QColor>
#include <QList>
#include <QPointF>
#include <QString>

#include <vector>

class QChart;
class QChartView;
class QLineSeries;
class QValueAxis;
class QWidget;

namespace deltapick::ui {

class PlotChart
{
public:
    /// A chart view (owned by `parent`) titled `title`, value axis titled `valueTitle` (with its unit).
    PlotChart(const QString &title, const QString &valueTitle, QWidget *parent);

    /// Adds a curve drawn in `colour` and `style`; the chart owns it.
    QLineSeries *addSeries(const QString &name, const QColor &colour, Qt::PenStyle style);
    /// Replaces every curve's points (one list per addSeries() call, in that order; an empty list for
    /// a hidden curve), sets the time axis to [from, to] [s] and fits the value axis to the visible points.
    void setData(const std::vector<QList<QPointF>> &points, double from, double to);

    [[nodiscard]] QChartView *view() const { return m_view; }
    [[nodiscard]] QValueAxis *timeAxis() const { return m_time; }
    [[nodiscard]] QValueAxis *valueAxis() const { return m_value; }
    [[nodiscard]] const std::vector<QLineSeries *> &series() const { return m_series; }

private:
    QChartView *m_view = nullptr;
    QChart *m_chart = nullptr;
    QValueAxis *m_time = nullptr;
    QValueAxis *m_value = nullptr;
    std::vector<QLineSeries *> m_series;
};

} // namespace deltapick::ui
