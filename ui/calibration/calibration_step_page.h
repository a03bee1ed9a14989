#pragma once
/// One page of the calibration wizard: what to do, a progress bar, the measured residuals with units,
/// PASS or FAIL against the stated limit, and Retry. The step runs in a worker thread
/// (QThreadPool::globalInstance(), reporting through a QPromise), so the page stays responsive; leaving
/// the page or cancelling the wizard cancels the run and discards its result. The last page adds Save.

#include "ui/calibration/calibration_steps.h"

#include <QFutureWatcher>
#include <QWizardPage>

class QFormLayout;
class QLabel;
class QProgressBar;
class QPushButton;

namespace deltapick::ui {

class CalibrationWizard;

class CalibrationStepPage : public QWizardPage
{
    Q_OBJECT

public:
    CalibrationStepPage(WizardStep step, CalibrationWizard *wizard);
    ~CalibrationStepPage() override;

    [[nodiscard]] WizardStep step() const { return m_step; }
    /// True while the step's worker runs.
    [[nodiscard]] bool isRunning() const { return m_watcher.isRunning(); }
    /// True when the last run passed.
    [[nodiscard]] bool passed() const { return m_passed; }
    /// The verdict shown: "PASS", "FAIL" or empty (not run yet / running), as translated.
    [[nodiscard]] QString verdictText() const;
    /// The error and warnings shown under the verdict.
    [[nodiscard]] QString messageText() const;
    /// The readings shown, one "label: value unit" line each.
    [[nodiscard]] QStringList readingLines() const;
    /// Attempts made on this page (the first uses the wizard's seed).
    [[nodiscard]] int attempts() const { return m_attempt; }

    void initializePage() override;
    void cleanupPage() override;
    [[nodiscard]] bool isComplete() const override;

public slots:
    /// Runs the step again (a new attempt, new frames); ignored while it runs.
    void retry();
    /// Stops a running step; its result is discarded.
    void cancelRun();
    /// Last page: writes the calibration (after a PASS).
    void save();

private:
    void start();
    void finished();
    void resetDisplay();
    void showRun(const StepRun &run);

    WizardStep m_step;
    CalibrationWizard *m_wizard;
    QFutureWatcher<StepRun> m_watcher;
    int m_attempt = 0;
    bool m_passed = false;
    bool m_saved = false;
    QLabel *m_instructions = nullptr;
    QLabel *m_simulated = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_progressText = nullptr;
    QFormLayout *m_readings = nullptr;
    QLabel *m_threshold = nullptr;
    QLabel *m_verdict = nullptr;
    QLabel *m_message = nullptr;
    QPushButton *m_retry = nullptr;
    QPushButton *m_save = nullptr;
    QLabel *m_savedTo = nullptr;
};

} // namespace deltapick::ui
