#include "ui/plots/telemetry_plot_panel.h"

#include "core/control/telemetry_csv.h"
#include "ui/common/status_colors.h"

#include <QChartView>
#include <QComboBox>
#include <QFileDialog>
#include <QHBoxLayout>
#include <QImageWriter>
#include <QLabel>
#include <QLineSeries>
#include <QPushButton>
#include <QSaveFile>
#include <QVBoxLayout>

#include <algorithm>
#include <functional>

namespace deltapick::ui {

namespace {

/// Four joint colours kept apart from the red / amber / green of the status colours.
QColor jointColour(std::size_t joint)
{
    static const std::array<QColor, 4> colours{colors::mechanism(), colors::testCube(), colors::workspace(),
                                               QColor(0x5d, 0x40, 0x37)};
    return colours[joint % colours.size()];
}

/// Every k-th sample's value (and always the newest), so a curve has at most `maxPoints` points.
QList<QPointF> curve(const std::vector<control::TelemetrySample> &samples, std::size_t maxPoints,
                     const std::function<double(const control::TelemetrySample &)> &value)
{
    QList<QPointF> points;
    if (samples.empty())
        return points;
    const std::size_t stride = (samples.size() + maxPoints - 1) / maxPoints;
    points.reserve(qsizetype(samples.size() / stride + 1));
    for (std::size_t i = 0; i < samples.size(); i += stride)
        points.append(QPointF(samples[i].time, value(samples[i])));
    if ((samples.size() - 1) % stride != 0)
        points.append(QPointF(samples.back().time, value(samples.back())));
    return points;
}

} // namespace

TelemetryPlotPanel::TelemetryPlotPanel(QWidget *parent)
    : QWidget(parent)
    , m_live(kWindowChoices.back())
    , m_frozen(kWindowChoices.back())
{
    auto *layout = new QVBoxLayout(this);
    layout->addWidget(buildControls());
    m_noSource = new QLabel(tr("No telemetry source: the motion controller is not running, so there is nothing to plot."), this);
    m_noSource->setObjectName(QStringLiteral("noSourceNote"));
    m_noSource->setStyleSheet(colors::statusStyleSheet(Severity::Warning));
    m_noSource->setWordWrap(true);
    layout->addWidget(m_noSource);
    layout->addWidget(buildCharts(), 1);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("exportStatus"));
    m_status->setWordWrap(true);
    m_status->hide();
    layout->addWidget(m_status);

    m_timer.setInterval(kPollInterval);
    connect(&m_timer, &QTimer::timeout, this, &TelemetryPlotPanel::updateFromSource);
    applyJointVisibility();
    redraw();
}

TelemetryPlotPanel::~TelemetryPlotPanel() = default;

QWidget *TelemetryPlotPanel::buildControls()
{
    auto *bar = new QWidget(this);
    auto *row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);

    m_jointBox = new QComboBox(bar);
    m_jointBox->addItem(tr("All joints"), kAllJoints);
    for (int j = 0; j < 4; ++j)
        m_jointBox->addItem(tr("Joint %1").arg(j + 1), j);
    connect(m_jointBox, &QComboBox::currentIndexChanged, this,
            [this](int index) { setJoint(m_jointBox->itemData(index).toInt()); });

    m_windowBox = new QComboBox(bar);
    for (const double s : kWindowChoices)
        m_windowBox->addItem(tr("%1 s").arg(s), s);
    m_windowBox->setCurrentIndex(m_windowBox->findData(kDefaultWindow));
    connect(m_windowBox, &QComboBox::currentIndexChanged, this,
            [this](int index) { setWindowSeconds(m_windowBox->itemData(index).toDouble()); });

    m_pause = new QPushButton(tr("Pause"), bar);
    m_pause->setCheckable(true);
    m_pause->setToolTip(tr("Freeze the plots; the controller keeps recording and Resume catches up."));
    connect(m_pause, &QPushButton::toggled, this, &TelemetryPlotPanel::setPaused);

    auto *csv = new QPushButton(tr("Export CSV…"), bar);
    csv->setToolTip(tr("Save the samples of the visible window as CSV."));
    connect(csv, &QPushButton::clicked, this, &TelemetryPlotPanel::exportCsvInteractive);
    auto *png = new QPushButton(tr("Export PNG…"), bar);
    png->setToolTip(tr("Save an image of the plots."));
    connect(png, &QPushButton::clicked, this, &TelemetryPlotPanel::exportPngInteractive);

    row->addWidget(new QLabel(tr("Joint:"), bar));
    row->addWidget(m_jointBox);
    row->addWidget(new QLabel(tr("Window:"), bar));
    row->addWidget(m_windowBox);
    row->addWidget(m_pause);
    row->addStretch(1);
    row->addWidget(csv);
    row->addWidget(png);
    return bar;
}

QWidget *TelemetryPlotPanel::buildCharts()
{
    m_chartArea = new QWidget(this);
    m_chartArea->setObjectName(QStringLiteral("chartArea"));
    auto *column = new QVBoxLayout(m_chartArea);
    column->setContentsMargins(0, 0, 0, 0);
    m_position = std::make_unique<PlotChart>(tr("Joint position and set-point"), tr("joint angle [rad]"), m_chartArea);
    m_error = std::make_unique<PlotChart>(tr("Following error q_d − q"), tr("following error [mrad]"), m_chartArea);
    m_command = std::make_unique<PlotChart>(tr("Velocity command"), tr("velocity command [rad/s]"), m_chartArea);
    for (std::size_t j = 0; j < 4; ++j) {
        const int n = int(j) + 1;
        m_position->addSeries(tr("q%1 measured").arg(n), jointColour(j), Qt::SolidLine);
        m_position->addSeries(tr("q_d%1 set-point").arg(n), jointColour(j), Qt::DashLine);
        m_error->addSeries(tr("e%1").arg(n), jointColour(j), Qt::SolidLine);
        m_command->addSeries(tr("ω%1 command").arg(n), jointColour(j), Qt::SolidLine);
    }
    column->addWidget(m_position->view(), 1);
    column->addWidget(m_error->view(), 1);
    column->addWidget(m_command->view(), 1);
    auto *torque = new QLabel(tr("Motor torque: not measured. The drives' current is not read, so no torque "
                                 "curve is shown."),
                              m_chartArea);
    torque->setObjectName(QStringLiteral("torqueNote"));
    torque->setWordWrap(true);
    torque->setStyleSheet(colors::statusStyleSheet(Severity::Warning));
    column->addWidget(torque);
    return m_chartArea;
}

void TelemetryPlotPanel::setSource(std::shared_ptr<control::TelemetryBuffer> buffer)
{
    m_source = std::move(buffer);
    m_next = 0;
    m_live.clear();
    m_frozen.clear();
    m_noSource->setVisible(m_source == nullptr);
    if (m_source)
        m_timer.start();
    else
        m_timer.stop();
    updateFromSource();
    if (m_paused)
        redraw(); // the frozen view was cleared too
}

bool TelemetryPlotPanel::setJoint(int joint)
{
    if (joint != kAllJoints && (joint < 0 || joint > 3))
        return false;
    m_joint = joint;
    const QSignalBlocker block(m_jointBox);
    m_jointBox->setCurrentIndex(m_jointBox->findData(joint));
    applyJointVisibility();
    redraw();
    return true;
}

bool TelemetryPlotPanel::setWindowSeconds(double seconds)
{
    if (std::find(kWindowChoices.begin(), kWindowChoices.end(), seconds) == kWindowChoices.end())
        return false;
    m_windowSeconds = seconds;
    const QSignalBlocker block(m_windowBox);
    m_windowBox->setCurrentIndex(m_windowBox->findData(seconds));
    redraw();
    return true;
}

void TelemetryPlotPanel::setPaused(bool paused)
{
    if (paused == m_paused)
        return;
    if (paused)
        m_frozen = m_live;
    m_paused = paused;
    {
        const QSignalBlocker block(m_pause);
        m_pause->setChecked(paused);
    }
    m_pause->setText(paused ? tr("Resume") : tr("Pause"));
    if (!paused)
        updateFromSource();
}

std::vector<control::TelemetrySample> TelemetryPlotPanel::visibleSamples() const
{
    return shown().newest(m_windowSeconds);
}

void TelemetryPlotPanel::updateFromSource()
{
    if (m_source) {
        m_readBuffer.clear();
        m_next = m_source->readSince(m_next, m_readBuffer);
        m_live.append(m_readBuffer);
    }
    if (!m_paused)
        redraw();
}

void TelemetryPlotPanel::applyJointVisibility()
{
    for (std::size_t j = 0; j < 4; ++j) {
        const bool on = m_joint == kAllJoints || m_joint == int(j);
        m_position->series()[2 * j]->setVisible(on);
        m_position->series()[2 * j + 1]->setVisible(on);
        m_error->series()[j]->setVisible(on);
        m_command->series()[j]->setVisible(on);
    }
}

void TelemetryPlotPanel::redraw()
{
    ++m_redraws;
    const std::vector<control::TelemetrySample> samples = visibleSamples();
    const double to = samples.empty() ? m_windowSeconds : samples.back().time;
    const double from = to - m_windowSeconds;
    std::vector<QList<QPointF>> position(8);
    std::vector<QList<QPointF>> error(4);
    std::vector<QList<QPointF>> command(4);
    for (std::size_t j = 0; j < 4; ++j) {
        if (m_joint != kAllJoints && m_joint != int(j))
            continue; // hidden curves stay empty: nothing to draw, nothing to fit
        position[2 * j] = curve(samples, kMaxPointsPerSeries, [j](const auto &s) { return s.measured[j]; });
        position[2 * j + 1] = curve(samples, kMaxPointsPerSeries, [j](const auto &s) { return s.desired[j]; });
        error[j] = curve(samples, kMaxPointsPerSeries,
                         [j](const auto &s) { return (s.desired[j] - s.measured[j]) * 1e3; });
        command[j] = curve(samples, kMaxPointsPerSeries, [j](const auto &s) { return s.command[j]; });
    }
    m_position->setData(position, from, to);
    m_error->setData(error, from, to);
    m_command->setData(command, from, to);
}

bool TelemetryPlotPanel::exportCsv(const QString &path, QString *error) const
{
    return control::writeTelemetryCsv(visibleSamples(), path, error);
}

bool TelemetryPlotPanel::exportPng(const QString &path, QString *error)
{
    const QImage image = m_chartArea->grab().toImage();
    QSaveFile file(path); // a temporary file beside `path`, renamed on commit()
    if (image.isNull() || !file.open(QIODevice::WriteOnly)) {
        if (error)
            *error = image.isNull() ? tr("cannot save %1: the plots could not be drawn").arg(path)
                                    : tr("cannot write %1: %2").arg(path, file.errorString());
        return false;
    }
    QImageWriter writer(&file, "png");
    if (!writer.write(image) || !file.flush()) {
        const QString why = writer.error() != QImageWriter::UnknownError ? writer.errorString() : file.errorString();
        file.cancelWriting();
        if (error)
            *error = tr("cannot write %1: %2").arg(path, why);
        return false;
    }
    if (!file.commit()) {
        if (error)
            *error = tr("cannot save %1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

void TelemetryPlotPanel::exportCsvInteractive()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export telemetry as CSV"), QStringLiteral("telemetry.csv"),
                                                      tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (exportCsv(path, &error))
        showStatus(tr("Saved %n sample(s) to %1.", nullptr, int(visibleSamples().size())).arg(path), false);
    else
        showStatus(error, true);
}

void TelemetryPlotPanel::exportPngInteractive()
{
    const QString path = QFileDialog::getSaveFileName(this, tr("Export plots as PNG"), QStringLiteral("telemetry.png"),
                                                      tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (exportPng(path, &error))
        showStatus(tr("Saved the plots to %1.").arg(path), false);
    else
        showStatus(error, true);
}

void TelemetryPlotPanel::showStatus(const QString &text, bool failed)
{
    m_status->setText(text);
    m_status->setStyleSheet(colors::statusStyleSheet(failed ? Severity::Error : Severity::Ok));
    m_status->show();
}

QString TelemetryPlotPanel::statusText() const { return m_status->text(); }

QLineSeries *TelemetryPlotPanel::measuredSeries(int joint) const
{
    return joint >= 0 && joint < 4 ? m_position->series()[std::size_t(2 * joint)] : nullptr;
}

QLineSeries *TelemetryPlotPanel::desiredSeries(int joint) const
{
    return joint >= 0 && joint < 4 ? m_position->series()[std::size_t(2 * joint + 1)] : nullptr;
}

QLineSeries *TelemetryPlotPanel::errorSeries(int joint) const
{
    return joint >= 0 && joint < 4 ? m_error->series()[std::size_t(joint)] : nullptr;
}

QLineSeries *TelemetryPlotPanel::commandSeries(int joint) const
{
    return joint >= 0 && joint < 4 ? m_command->series()[std::size_t(joint)] : nullptr;
}

} // namespace deltapick::ui
