#include "ui/calibration/calibration_wizard.h"

#include "ui/calibration/calibration_step_page.h"

#include <QFileInfo>

#include <algorithm>

namespace deltapick::ui {

namespace {

CalibrationSetup defaultSetup(const rig::CellParams &cell, const rig::RigCameraSettings &camera)
{
    CalibrationSetup setup;
    setup.cell = cell;
    setup.camera = camera;
    setup.seed = camera.seed;
    return setup;
}

} // namespace

CalibrationWizard::CalibrationWizard(const rig::CellParams &cell, const rig::RigCameraSettings &camera,
                                     const QString &storeDirectory, QWidget *parent)
    : CalibrationWizard(defaultSetup(cell, camera), storeDirectory, parent)
{
}

CalibrationWizard::CalibrationWizard(CalibrationSetup setup, const QString &storeDirectory, QWidget *parent)
    : QWizard(parent), m_setup(std::move(setup)), m_storeDirectory(storeDirectory)
{
    setWindowTitle(tr("Calibration wizard"));
    setWizardStyle(QWizard::ClassicStyle);
    setOption(QWizard::NoBackButtonOnStartPage, true);
    for (int i = 0; i < kWizardStepCount; ++i) {
        m_pages[std::size_t(i)] = new CalibrationStepPage(WizardStep(i), this);
        setPage(i, m_pages[std::size_t(i)]);
    }
    setStartId(0);
    setMinimumSize(640, 520);
}

CalibrationWizard::~CalibrationWizard() = default;

CalibrationStepPage *CalibrationWizard::stepPage(WizardStep step) const
{
    const int i = int(step);
    return i >= 0 && i < kWizardStepCount ? m_pages[std::size_t(i)] : nullptr;
}

const CalibrationChain &CalibrationWizard::chainAfter(WizardStep step) const
{
    return m_chains[std::size_t(std::clamp(int(step), 0, kWizardStepCount - 1))];
}

CalibrationChain CalibrationWizard::chainBefore(WizardStep step) const
{
    const int i = int(step);
    return i <= 0 || i > kWizardStepCount ? CalibrationChain{} : m_chains[std::size_t(i - 1)];
}

void CalibrationWizard::reject()
{
    for (CalibrationStepPage *page : m_pages)
        page->cancelRun();
    QWizard::reject();
}

void CalibrationWizard::recordStep(WizardStep step, bool passed, const CalibrationChain &chain)
{
    m_chains[std::size_t(step)] = chain;
    m_savedDirectory.clear();
    emit stepFinished(int(step), passed);
}

QString CalibrationWizard::save()
{
    const QString error = saveCalibrationChain(m_setup, m_chains[std::size_t(WizardStep::EndToEnd)], m_storeDirectory);
    if (!error.isEmpty())
        return error;
    m_savedDirectory = QFileInfo(m_storeDirectory).absoluteFilePath();
    emit calibrationSaved(m_savedDirectory);
    return {};
}

} // namespace deltapick::ui
