#pragma once
/// Live plots of the motion controller's telemetry: joint position q and set-point q_d [rad], the
/// following error q_d − q [mrad] and the velocity command [rad/s] over a sliding window (2, 10 or
/// 30 s) for one joint or all four. A 10 Hz timer reads the new samples from the lock-free
/// TelemetryBuffer and redraws once per tick whatever the control cycle rate. Pause freezes the view
/// while the buffer keeps filling; Resume catches up. Motor torque is not plotted: the drives' current
/// is not read, and the panel says so instead of drawing a curve.
///
/// Export CSV writes the visible window (core/control/telemetry_csv); Export PNG saves the chart
/// area. Both take a path (the "…" slots ask for it with a file dialog).

#include "core/control/motion_controller.h"
#include "ui/plots/plot_chart.h"
#include "ui/plots/telemetry_window.h"

#include <QTimer>
#include <QWidget>

#include <array>
#include <memory>
#include <vector>

class QComboBox;
class QLabel;
class QLineSeries;
class QPushButton;

namespace deltapick::ui {

class TelemetryPlotPanel : public QWidget
{
    Q_OBJECT

public:
    /// The windows the operator can choose [s].
    static constexpr std::array<double, 3> kWindowChoices{2.0, 10.0, 30.0};
    /// The window shown at start [s].
    static constexpr double kDefaultWindow = 10.0;
    /// Polling period of the buffer (10 Hz) [ms].
    static constexpr int kPollInterval = 100;
    /// At most this many points per curve; a longer window is drawn with every k-th sample.
    static constexpr std::size_t kMaxPointsPerSeries = 3000;
    /// Selects all four joints in setJoint().
    static constexpr int kAllJoints = -1;

    explicit TelemetryPlotPanel(QWidget *parent = nullptr);
    ~TelemetryPlotPanel() override;

    /// The telemetry to plot (MotionThread::telemetry()); nullptr = none: a note says so and the
    /// plots are cleared. Replacing the source starts the window afresh.
    void setSource(std::shared_ptr<control::TelemetryBuffer> buffer);
    [[nodiscard]] bool hasSource() const { return m_source != nullptr; }

    /// Joint 0..3, or kAllJoints. False (nothing changed) for any other value.
    bool setJoint(int joint);
    [[nodiscard]] int joint() const { return m_joint; }
    /// One of kWindowChoices [s]. False (nothing changed) for any other value.
    bool setWindowSeconds(double seconds);
    [[nodiscard]] double windowSeconds() const { return m_windowSeconds; }

    void setPaused(bool paused);
    [[nodiscard]] bool isPaused() const { return m_paused; }

    /// The samples on screen (the frozen ones while paused), oldest first.
    [[nodiscard]] std::vector<control::TelemetrySample> visibleSamples() const;

    /// Writes visibleSamples() as telemetry CSV to `path` atomically. False with `*error` set.
    bool exportCsv(const QString &path, QString *error) const;
    /// Saves an image of the chart area as PNG to `path` (written to a temporary file, then renamed).
    /// False with `*error` set.
    bool exportPng(const QString &path, QString *error);

    /// Curves of joint `joint` (0..3); nullptr for another index.
    [[nodiscard]] QLineSeries *measuredSeries(int joint) const;
    [[nodiscard]] QLineSeries *desiredSeries(int joint) const;
    [[nodiscard]] QLineSeries *errorSeries(int joint) const;
    [[nodiscard]] QLineSeries *commandSeries(int joint) const;
    /// Redraws since construction (one per poll at most).
    [[nodiscard]] int redrawCount() const { return m_redraws; }
    /// The last export's result or error; empty before any.
    [[nodiscard]] QString statusText() const;

public slots:
    /// Reads the samples written since the last call and, unless paused, redraws once. The 10 Hz
    /// timer calls it.
    void updateFromSource();
    void exportCsvInteractive();
    void exportPngInteractive();

private:
    [[nodiscard]] QWidget *buildControls();
    [[nodiscard]] QWidget *buildCharts();
    [[nodiscard]] const TelemetryWindow &shown() const { return m_paused ? m_frozen : m_live; }
    void redraw();
    void applyJointVisibility();
    void showStatus(const QString &text, bool failed);

    std::shared_ptr<control::TelemetryBuffer> m_source;
    std::uint64_t m_next = 0;            ///< next ring index to read
    std::vector<control::TelemetrySample> m_readBuffer;
    TelemetryWindow m_live;              ///< the longest window, kept filled even while paused
    TelemetryWindow m_frozen;            ///< copy of m_live taken when paused
    int m_joint = kAllJoints;
    double m_windowSeconds = kDefaultWindow;
    bool m_paused = false;
    int m_redraws = 0;
    QTimer m_timer;

    QComboBox *m_jointBox = nullptr;
    QComboBox *m_windowBox = nullptr;
    QPushButton *m_pause = nullptr;
    QLabel *m_noSource = nullptr;
    QLabel *m_status = nullptr;
    QWidget *m_chartArea = nullptr;
    std::unique_ptr<PlotChart> m_position;
    std::unique_ptr<PlotChart> m_error;
    std::unique_ptr<PlotChart> m_command;
};

} // namespace deltapick::ui
