#pragma once
/// The calibration wizard: walks the operator through the calibration chain on the current camera, one
/// page per step (camera intrinsics, belt plane, belt motion, camera → robot registration, end-to-end
/// check and save). Each page says what to do, runs its step in a worker thread with a progress bar,
/// shows the measured residuals with units and PASS or FAIL against the stated limit; Next is enabled
/// only on PASS, Retry repeats the step (a new attempt: new frames), Back returns to the step before.
/// Nothing is written until the operator presses Save on the last page; Cancel, at any time, stops the
/// running step and leaves the store as it was.
///
/// On the virtual rig the wizard places the boards and touches the marks itself (the pages say
/// "simulated"); the first attempt of every step reproduces rig::commissionVirtualCell for the seed.

#include "ui/calibration/calibration_steps.h"

#include <QString>
#include <QWizard>

#include <array>

namespace deltapick::ui {

class CalibrationStepPage;

class CalibrationWizard : public QWizard
{
    Q_OBJECT

public:
    /// Calibrates `camera` over `cell` into the store `storeDirectory`, with the default commissioning
    /// settings and the camera's seed (the seed VirtualCell commissions with).
    CalibrationWizard(const rig::CellParams &cell, const rig::RigCameraSettings &camera, const QString &storeDirectory,
                      QWidget *parent = nullptr);
    /// The same with every setting given.
    CalibrationWizard(CalibrationSetup setup, const QString &storeDirectory, QWidget *parent = nullptr);
    ~CalibrationWizard() override;

    [[nodiscard]] const CalibrationSetup &setup() const { return m_setup; }
    [[nodiscard]] QString storeDirectory() const { return m_storeDirectory; }
    /// The page of `step` (its QWizard id is int(step)).
    [[nodiscard]] CalibrationStepPage *stepPage(WizardStep step) const;
    /// The chain after the last step that ran up to `step` (empty before step 1).
    [[nodiscard]] const CalibrationChain &chainAfter(WizardStep step) const;
    /// The chain the step `step` starts from.
    [[nodiscard]] CalibrationChain chainBefore(WizardStep step) const;
    /// Where the calibration was written (empty until saved).
    [[nodiscard]] QString savedDirectory() const { return m_savedDirectory; }

    /// Stops a running step (without waiting) and closes the wizard; nothing is saved.
    void reject() override;

signals:
    /// A step finished (not emitted for a cancelled one); `step` is int(WizardStep).
    void stepFinished(int step, bool passed);
    /// The four calibration files were written into `directory`.
    void calibrationSaved(const QString &directory);

private:
    friend class CalibrationStepPage;
    void recordStep(WizardStep step, bool passed, const CalibrationChain &chain);
    /// Saves the chain after the end-to-end check; returns an empty string on success.
    QString save();

    CalibrationSetup m_setup;
    QString m_storeDirectory;
    QString m_savedDirectory;
    std::array<CalibrationChain, kWizardStepCount> m_chains;
    std::array<CalibrationStepPage *, kWizardStepCount> m_pages{};
};

} // namespace deltapick::ui
