#pragma once
/// The words of the calibration wizard's pages: title, what to do, the limit, progress and the readings
/// with units, all through tr() (context "CalibrationStepText").

#include "ui/calibration/calibration_steps.h"

#include <QCoreApplication>
#include <QList>
#include <QPair>
#include <QString>

namespace deltapick::ui {

class CalibrationStepText
{
    Q_DECLARE_TR_FUNCTIONS(CalibrationStepText)

public:
    /// One reading: label, value with its unit ("—" when the step did not get that far).
    using Reading = QPair<QString, QString>;

    [[nodiscard]] static QString title(WizardStep step);
    /// What the operator does at this step on a real cell.
    [[nodiscard]] static QString instructions(WizardStep step, const CalibrationSetup &setup);
    /// What the wizard does instead on the virtual rig.
    [[nodiscard]] static QString simulated(WizardStep step, const CalibrationSetup &setup);
    /// The pass condition, with its numbers and units.
    [[nodiscard]] static QString threshold(WizardStep step, const CalibrationSetup &setup);
    /// "7 of 10 views", "1 of 2 frames" …
    [[nodiscard]] static QString progress(WizardStep step, int done, int total);
    [[nodiscard]] static QList<Reading> readings(WizardStep step, const CalibrationChain &chain);
};

} // namespace deltapick::ui
