#include "ui/plots/plot_chart.h"

#include <QChart>
#include <QChartView>
#include <QCoreApplication>
#include <QLineSeries>
#include <QPainter>
#include <QPen>
#include <QValueAxis>

#include <algorithm>
#include <cmath>
#include <limits>

namespace deltapick::ui {

PlotChart::PlotChart(const QString &title, const QString &valueTitle, QWidget *parent)
    : m_chart(new QChart)
    , m_time(new QValueAxis)
    , m_value(new QValueAxis)
{
    m_chart->setTitle(title);
    m_chart->legend()->setAlignment(Qt::AlignRight);
    m_chart->setMargins(QMargins(4, 4, 4, 4));
    m_time->setTitleText(QCoreApplication::translate("deltapick::ui::PlotChart", "time [s]"));
    m_time->setLabelFormat(QStringLiteral("%.1f"));
    m_value->setTitleText(valueTitle);
    m_value->setLabelFormat(QStringLiteral("%.3g"));
    m_chart->addAxis(m_time, Qt::AlignBottom);
    m_chart->addAxis(m_value, Qt::AlignLeft);
    m_view = new QChartView(m_chart, parent); // the view owns the chart
    m_view->setRenderHint(QPainter::Antialiasing);
    m_view->setMinimumHeight(160);
}

QLineSeries *PlotChart::addSeries(const QString &name, const QColor &colour, Qt::PenStyle style)
{
    auto *series = new QLineSeries;
    series->setName(name);
    QPen pen(colour);
    pen.setWidthF(1.5);
    pen.setStyle(style);
    series->setPen(pen);
    m_chart->addSeries(series); // the chart owns it
    series->attachAxis(m_time);
    series->attachAxis(m_value);
    m_series.push_back(series);
    return series;
}

void PlotChart::setData(const std::vector<QList<QPointF>> &points, double from, double to)
{
    double low = std::numeric_limits<double>::infinity();
    double high = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < m_series.size(); ++i) {
        const QList<QPointF> empty;
        const QList<QPointF> &p = i < points.size() ? points[i] : empty;
        m_series[i]->replace(p);
        if (!m_series[i]->isVisible())
            continue;
        for (const QPointF &q : p) {
            low = std::min(low, q.y());
            high = std::max(high, q.y());
        }
    }
    m_time->setRange(from, to > from ? to : from + 1.0);
    if (!std::isfinite(low)) {
        m_value->setRange(-1.0, 1.0);
        return;
    }
    // A flat curve still gets a readable band; otherwise 5 % headroom on both sides.
    const double margin = std::max((high - low) * 0.05, std::max(std::abs(high), std::abs(low)) * 1e-3 + 1e-6);
    m_value->setRange(low - margin, high + margin);
}

} // namespace deltapick::ui
