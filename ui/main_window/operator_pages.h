#pragma once
/// The pages of the main window beside the Cell page: Manual (jog and teach side by side), Plots (the
/// control loop's telemetry) and Alarms (from the production database). They attach to the cell when
/// the Cell page has opened it and detach before it closes; the measured pose reaches jog and teach at
/// the Cell page's readout rate. Nothing here touches a device: every command goes through the cell
/// controller, every reading comes from the telemetry ring or the database.

#include <QObject>
#include <QString>

class QWidget;

namespace deltapick::headless {
class CellAssembly;
}

namespace deltapick::ui {

class AlarmsPanel;
class CellPage;
class JogPanel;
class TeachPanel;
class TelemetryPlotPanel;

class OperatorPages : public QObject
{
    Q_OBJECT

public:
    /// Builds the pages (parented to `pageParent`) and follows `cellPage`'s cell.
    OperatorPages(CellPage *cellPage, QWidget *pageParent);

    [[nodiscard]] QWidget *manualPage() const { return m_manualPage; }
    [[nodiscard]] JogPanel *jog() const { return m_jog; }
    [[nodiscard]] TeachPanel *teach() const { return m_teach; }
    [[nodiscard]] TelemetryPlotPanel *plots() const { return m_plots; }
    [[nodiscard]] AlarmsPanel *alarms() const { return m_alarms; }

signals:
    /// Unacknowledged alarms of the current run (for the Alarms tab's title).
    void unacknowledgedAlarmsChanged(int count);

private:
    void attach(headless::CellAssembly *cell);
    void detach(const QString &why);

    CellPage *m_cellPage = nullptr;
    QWidget *m_manualPage = nullptr;
    JogPanel *m_jog = nullptr;
    TeachPanel *m_teach = nullptr;
    TelemetryPlotPanel *m_plots = nullptr;
    AlarmsPanel *m_alarms = nullptr;
};

} // namespace deltapick::ui
