#include "ui/calibration/calibration_step_page.h"

#include "ui/calibration/calibration_step_text.h"
#include "ui/calibration/calibration_wizard.h"
#include "ui/common/status_colors.h"

#include "core/vision/calibration/calibration_store.h"

#include <QDir>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QProgressBar>
#include <QPromise>
#include <QPushButton>
#include <QThreadPool>
#include <QVBoxLayout>

#include <memory>

namespace deltapick::ui {

namespace {

QLabel *wrappedLabel(QWidget *parent)
{
    auto *label = new QLabel(parent);
    label->setWordWrap(true);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

} // namespace

CalibrationStepPage::CalibrationStepPage(WizardStep step, CalibrationWizard *wizard)
    : QWizardPage(wizard), m_step(step), m_wizard(wizard)
{
    const CalibrationSetup &setup = wizard->setup();
    setTitle(CalibrationStepText::title(step));
    auto *layout = new QVBoxLayout(this);
    m_instructions = wrappedLabel(this);
    m_instructions->setText(CalibrationStepText::instructions(step, setup));
    m_simulated = wrappedLabel(this);
    m_simulated->setText(CalibrationStepText::simulated(step, setup));
    QFont italic = m_simulated->font();
    italic.setItalic(true);
    m_simulated->setFont(italic);
    layout->addWidget(m_instructions);
    layout->addWidget(m_simulated);

    auto *progressRow = new QHBoxLayout;
    m_progress = new QProgressBar(this);
    m_progress->setTextVisible(false);
    m_progressText = new QLabel(this);
    progressRow->addWidget(m_progress, 1);
    progressRow->addWidget(m_progressText);
    layout->addLayout(progressRow);

    auto *measured = new QGroupBox(tr("Measured"), this);
    m_readings = new QFormLayout(measured);
    layout->addWidget(measured);

    m_threshold = wrappedLabel(this);
    m_threshold->setText(CalibrationStepText::threshold(step, setup));
    layout->addWidget(m_threshold);
    auto *verdictRow = new QHBoxLayout;
    m_verdict = new QLabel(this);
    m_verdict->setMinimumWidth(80);
    m_verdict->setAlignment(Qt::AlignCenter);
    m_retry = new QPushButton(tr("Retry"), this);
    m_retry->setToolTip(tr("Run this step again with new frames"));
    verdictRow->addWidget(m_verdict);
    verdictRow->addStretch(1);
    verdictRow->addWidget(m_retry);
    layout->addLayout(verdictRow);
    m_message = wrappedLabel(this);
    layout->addWidget(m_message);
    if (step == WizardStep::EndToEnd) {
        auto *saveRow = new QHBoxLayout;
        m_save = new QPushButton(tr("Save calibration"), this);
        m_savedTo = wrappedLabel(this);
        saveRow->addWidget(m_save);
        saveRow->addWidget(m_savedTo, 1);
        layout->addLayout(saveRow);
        connect(m_save, &QPushButton::clicked, this, &CalibrationStepPage::save);
    }
    layout->addStretch(1);

    connect(m_retry, &QPushButton::clicked, this, &CalibrationStepPage::retry);
    connect(&m_watcher, &QFutureWatcher<StepRun>::progressRangeChanged, m_progress, &QProgressBar::setRange);
    connect(&m_watcher, &QFutureWatcher<StepRun>::progressValueChanged, this, [this](int value) {
        m_progress->setValue(value);
        m_progressText->setText(CalibrationStepText::progress(m_step, value, m_watcher.progressMaximum()));
    });
    connect(&m_watcher, &QFutureWatcher<StepRun>::finished, this, &CalibrationStepPage::finished);
    resetDisplay();
}

CalibrationStepPage::~CalibrationStepPage()
{
    // The worker holds copies of its inputs only; waiting just keeps no thread behind the wizard.
    QFuture<StepRun> future = m_watcher.future();
    future.cancel();
    future.waitForFinished();
}

QString CalibrationStepPage::verdictText() const
{
    return m_verdict->text();
}

QString CalibrationStepPage::messageText() const
{
    return m_message->text();
}

QStringList CalibrationStepPage::readingLines() const
{
    QStringList lines;
    for (int row = 0; row < m_readings->rowCount(); ++row) {
        const auto *label = qobject_cast<QLabel *>(m_readings->itemAt(row, QFormLayout::LabelRole)->widget());
        const auto *value = qobject_cast<QLabel *>(m_readings->itemAt(row, QFormLayout::FieldRole)->widget());
        if (label && value)
            lines << QStringLiteral("%1 %2").arg(label->text(), value->text());
    }
    return lines;
}

void CalibrationStepPage::initializePage()
{
    start();
}

void CalibrationStepPage::cleanupPage()
{
    cancelRun();
    resetDisplay();
    QWizardPage::cleanupPage();
}

bool CalibrationStepPage::isComplete() const
{
    return !isRunning() && m_passed && (m_step != WizardStep::EndToEnd || m_saved);
}

void CalibrationStepPage::retry()
{
    if (!isRunning())
        start();
}

void CalibrationStepPage::cancelRun()
{
    if (isRunning())
        m_watcher.future().cancel();
}

void CalibrationStepPage::start()
{
    cancelRun(); // a run still finishing from an earlier visit: its result is discarded
    resetDisplay();
    m_progressText->setText(tr("Running…"));
    // Attempt 0 uses the wizard's seed (commissionVirtualCell's frames); each retry takes new frames.
    constexpr std::uint64_t retryStride = 0x9E3779B97F4A7C15u;
    const std::uint64_t attempt = static_cast<unsigned>(m_attempt);
    const std::uint64_t seed = m_wizard->setup().seed + attempt * retryStride;
    ++m_attempt;
    auto promise = std::make_shared<QPromise<StepRun>>();
    m_watcher.setFuture(promise->future());
    promise->start();
    QThreadPool::globalInstance()->start(
        [promise, step = m_step, setup = m_wizard->setup(), chain = m_wizard->chainBefore(m_step), seed]() {
            StepControl control;
            control.progress = [&promise](int done, int total) {
                promise->setProgressRange(0, total);
                promise->setProgressValue(done);
            };
            control.cancelled = [&promise] { return promise->isCanceled(); };
            promise->addResult(runWizardStep(step, setup, chain, seed, control));
            promise->finish();
        });
    m_retry->setEnabled(false);
    emit completeChanged();
}

void CalibrationStepPage::finished()
{
    const QFuture<StepRun> future = m_watcher.future();
    m_retry->setEnabled(true);
    if (future.isCanceled() || future.resultCount() == 0 || future.result().cancelled) {
        m_progressText->setText(tr("Stopped"));
        emit completeChanged();
        return;
    }
    const StepRun run = future.result();
    m_passed = run.passed;
    showRun(run);
    emit completeChanged();
    m_wizard->recordStep(m_step, run.passed, run.chain);
}

void CalibrationStepPage::resetDisplay()
{
    m_passed = false;
    m_saved = false;
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_progressText->clear();
    while (m_readings->rowCount() > 0)
        m_readings->removeRow(0);
    m_verdict->clear();
    m_verdict->setStyleSheet({});
    m_message->clear();
    if (m_save) {
        m_save->setEnabled(false);
        m_savedTo->clear();
        m_savedTo->setStyleSheet({});
    }
}

void CalibrationStepPage::showRun(const StepRun &run)
{
    m_progress->setValue(m_progress->maximum());
    for (const CalibrationStepText::Reading &r : CalibrationStepText::readings(m_step, run.chain)) {
        auto *value = new QLabel(r.second);
        value->setTextInteractionFlags(Qt::TextSelectableByMouse);
        m_readings->addRow(r.first, value);
    }
    m_verdict->setText(run.passed ? tr("PASS") : tr("FAIL"));
    m_verdict->setStyleSheet(colors::statusStyleSheet(run.passed ? Severity::Ok : Severity::Error));
    QStringList lines;
    if (!run.error.isEmpty())
        lines << run.error;
    for (const QString &w : run.warnings)
        lines << tr("Warning: %1").arg(w);
    m_message->setText(lines.join(QLatin1Char('\n')));
    if (m_save)
        m_save->setEnabled(run.passed);
}

void CalibrationStepPage::save()
{
    if (!m_save || !m_passed || m_saved)
        return;
    const QString error = m_wizard->save();
    if (!error.isEmpty()) {
        m_savedTo->setText(tr("Not saved: %1").arg(error));
        m_savedTo->setStyleSheet(colors::statusStyleSheet(Severity::Error));
        return;
    }
    m_saved = true;
    m_save->setEnabled(false);
    const vision::CalibrationStore store(m_wizard->savedDirectory());
    QStringList files;
    for (const vision::CalibrationStep s : vision::kCalibrationSteps)
        files << QDir::toNativeSeparators(store.filePath(s));
    m_savedTo->setText(tr("Saved to %1:\n%2").arg(QDir::toNativeSeparators(m_wizard->savedDirectory()),
                                                 files.join(QLatin1Char('\n'))));
    m_savedTo->setStyleSheet(colors::statusStyleSheet(Severity::Ok));
    emit completeChanged();
}

} // namespace deltapick::ui
