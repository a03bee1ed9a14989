// The calibration wizard on the virtual cell's camera, offscreen: every page passes with the residuals
// commissionVirtualCell reports for the same seed, Save writes a store production loads, Cancel (midway
// or before Save) writes nothing, and a bad step (too few views, sloppy touches) shows FAIL with Next
// disabled. The lowest view count the intrinsics step accepts (10) keeps it quick.
#include "ui/calibration/calibration_step_page.h"
#include "ui/calibration/calibration_wizard.h"

#include "core/rig/camera/cell_layout.h"
#include "core/rig/camera/rig_calibration.h"

#include <QAbstractButton>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>

using namespace deltapick;
using namespace deltapick::ui;

namespace {

constexpr std::uint64_t kSeed = 2024;
constexpr int kViews = 10;

CalibrationSetup makeSetup(int views, double touchNoise = rig::CommissioningSettings{}.touchNoise)
{
    CalibrationSetup s;
    s.cell = rig::virtualCellLayout();
    s.camera = rig::defaultRigCamera();
    s.settings.intrinsicsViews = views;
    s.settings.touchNoise = touchNoise;
    s.seed = kSeed;
    return s;
}

/// Waits for stepFinished(step); returns its `passed`, or fails the test on a timeout.
bool waitForStep(QSignalSpy &spy, int step, bool &passed, int timeoutMs = 20000)
{
    QElapsedTimer timer;
    timer.start();
    int seen = 0;
    while (timer.elapsed() < timeoutMs) {
        for (; seen < spy.count(); ++seen)
            if (spy.at(seen).at(0).toInt() == step) {
                passed = spy.at(seen).at(1).toBool();
                return true;
            }
        spy.wait(200);
    }
    return false;
}

bool close(double a, double b)
{
    return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(b));
}

bool storeHasFiles(const QString &dir)
{
    return QDir(dir).exists() && !QDir(dir).entryList(QDir::Files).isEmpty();
}

} // namespace

class TestCalibrationWizard : public QObject
{
    Q_OBJECT

    QTemporaryDir m_dir;
    rig::RigCalibrationResult m_reference;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        const CalibrationSetup s = makeSetup(kViews);
        m_reference = rig::commissionVirtualCell(s.cell, s.camera, m_dir.filePath(QStringLiteral("reference")), kSeed, s.settings);
        QVERIFY2(m_reference.ok, qPrintable(m_reference.error));
    }

    void walkThrough_everyStepPassesAsCommissioningAndSaves()
    {
        const QString storeDir = m_dir.filePath(QStringLiteral("wizard-store"));
        CalibrationWizard wizard(makeSetup(kViews), storeDir);
        QSignalSpy steps(&wizard, &CalibrationWizard::stepFinished);
        QSignalSpy saved(&wizard, &CalibrationWizard::calibrationSaved);
        // The GUI thread keeps turning while a step runs.
        int ticks = 0;
        QTimer ticker;
        connect(&ticker, &QTimer::timeout, this, [&ticks] { ++ticks; });
        ticker.start(10);
        wizard.show();
        QCOMPARE(wizard.currentId(), 0);
        QVERIFY(wizard.stepPage(WizardStep::Intrinsics)->isRunning());
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        for (int step = 0; step < kWizardStepCount; ++step) {
            bool passed = false;
            QVERIFY2(waitForStep(steps, step, passed), qPrintable(QStringLiteral("step %1 did not finish").arg(step)));
            CalibrationStepPage *page = wizard.stepPage(WizardStep(step));
            qInfo("%s: %s", qPrintable(page->title()), qPrintable(page->readingLines().join(QStringLiteral("; "))));
            QVERIFY2(passed, qPrintable(page->messageText()));
            QCOMPARE(page->verdictText(), QStringLiteral("PASS"));
            QVERIFY(!page->readingLines().isEmpty());
            QVERIFY(!page->readingLines().join(QLatin1Char(' ')).contains(QStringLiteral("—")));
            if (step == 0)
                QVERIFY2(ticks >= 5, qPrintable(QString::number(ticks)));
            if (step + 1 < kWizardStepCount) {
                QVERIFY(page->isComplete());
                QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
                wizard.next();
                QCOMPARE(wizard.currentId(), step + 1);
            }
        }
        const CalibrationChain &c = wizard.chainAfter(WizardStep::EndToEnd);
        QCOMPARE(c.viewsPlanned, kViews);
        QCOMPARE(c.viewsFound, kViews);
        const rig::RigCalibrationResult &r = m_reference;
        QVERIFY(close(c.intrinsics.calibration.rms, r.intrinsicsRmsPx));
        QVERIFY(close(c.plane.calibration.heldOut.rms * 1e3, r.beltPlaneRmsMm));
        QVERIFY(close(c.motion.calibration.scale, r.motion.scale));
        QVERIFY(close(c.motion.calibration.residual, r.motion.residual));
        QVERIFY(close(c.registration.calibration.residual.rms * 1e3, r.registrationRmsMm));
        QVERIFY(close(c.registration.calibration.validation.rms * 1e3, r.validationRmsMm));
        const CalibrationSetup &s = wizard.setup();
        QVERIFY(c.intrinsics.calibration.rms <= vision::IntrinsicsOptions{}.acceptRms);
        QVERIFY(c.plane.calibration.heldOut.rms <= kBeltPlaneLimit);
        QVERIFY(c.motion.calibration.residual <= kBeltMotionLimit);
        QVERIFY(c.registration.calibration.residual.rms <= s.settings.maxRegistrationResidual);
        QVERIFY(c.endToEnd.points == s.settings.beltBoard.innerCorners.area());
        QVERIFY(c.endToEnd.maxMm <= s.maxEndToEndError * 1e3);
        QVERIFY(std::abs(c.measuredFullSpeed / c.nominalFullSpeed - 1.0) < 2e-3);
        qInfo("end-to-end at the robot axis: RMS %.3f mm, max %.3f mm over %d corners (%.0f counts)", c.endToEnd.rmsMm,
              c.endToEnd.maxMm, c.endToEnd.points, c.endToEnd.deltaCounts);

        // The last page: nothing written and Finish disabled until Save.
        QVERIFY(!storeHasFiles(storeDir));
        QVERIFY(!wizard.button(QWizard::FinishButton)->isEnabled());
        CalibrationStepPage *last = wizard.stepPage(WizardStep::EndToEnd);
        last->save();
        QCOMPARE(saved.count(), 1);
        QCOMPARE(saved.at(0).at(0).toString(), QFileInfo(storeDir).absoluteFilePath());
        QVERIFY(wizard.button(QWizard::FinishButton)->isEnabled());
        QVERIFY(!QDir(storeDir).entryList({QStringLiteral(".staging-*")}, QDir::Dirs | QDir::Hidden).size());
        const rig::RigCalibrationResult loaded = rig::loadCellCalibration(storeDir, rig::cameraConfigHash(s.camera));
        QVERIFY2(loaded.ok, qPrintable(loaded.error));
        QVERIFY(close(loaded.intrinsicsRmsPx, r.intrinsicsRmsPx));
        QVERIFY(close(loaded.registrationRmsMm, r.registrationRmsMm));
        QVERIFY(close(loaded.motion.scale, r.motion.scale));
    }

    void cancel_beforeSaveAndWhileRunning_writesNothing()
    {
        // Every step passed, then Cancel instead of Save.
        const QString storeDir = m_dir.filePath(QStringLiteral("cancelled-store"));
        {
            CalibrationWizard wizard(makeSetup(kViews), storeDir);
            QSignalSpy steps(&wizard, &CalibrationWizard::stepFinished);
            QSignalSpy saved(&wizard, &CalibrationWizard::calibrationSaved);
            wizard.show();
            for (int step = 0; step < kWizardStepCount; ++step) {
                bool passed = false;
                QVERIFY(waitForStep(steps, step, passed));
                QVERIFY(passed);
                if (step + 1 < kWizardStepCount)
                    wizard.next();
            }
            wizard.reject();
            QVERIFY(!wizard.isVisible());
            QCOMPARE(saved.count(), 0);
        }
        QVERIFY(!storeHasFiles(storeDir));
        // Cancel while the first step runs: it stops, reports nothing, and the wizard goes away cleanly.
        auto *wizard = new CalibrationWizard(makeSetup(kViews), storeDir);
        QSignalSpy steps(wizard, &CalibrationWizard::stepFinished);
        wizard->show();
        QVERIFY(wizard->stepPage(WizardStep::Intrinsics)->isRunning());
        QTest::qWait(30);
        wizard->reject();
        QTRY_VERIFY_WITH_TIMEOUT(!wizard->stepPage(WizardStep::Intrinsics)->isRunning(), 10000);
        QCOMPARE(steps.count(), 0);
        QVERIFY(!wizard->stepPage(WizardStep::Intrinsics)->passed());
        delete wizard;
        QVERIFY(!storeHasFiles(storeDir));
    }

    void tooFewViews_showsFailAndKeepsNextDisabled()
    {
        CalibrationWizard wizard(makeSetup(6), m_dir.filePath(QStringLiteral("few-views")));
        QSignalSpy steps(&wizard, &CalibrationWizard::stepFinished);
        wizard.show();
        bool passed = true;
        QVERIFY(waitForStep(steps, 0, passed));
        CalibrationStepPage *page = wizard.stepPage(WizardStep::Intrinsics);
        QVERIFY(!passed);
        QCOMPARE(page->verdictText(), QStringLiteral("FAIL"));
        QVERIFY(!page->isComplete());
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        QVERIFY(page->readingLines().join(QLatin1Char(' ')).contains(QStringLiteral("6 of 6")));
        // Retry takes new frames: still too few.
        steps.clear();
        page->retry();
        QCOMPARE(page->attempts(), 2);
        QVERIFY(waitForStep(steps, 0, passed));
        QVERIFY(!passed);
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
    }

    void sloppyTouches_failTheRegistration()
    {
        CalibrationWizard wizard(makeSetup(kViews, 0.003), m_dir.filePath(QStringLiteral("sloppy")));
        QSignalSpy steps(&wizard, &CalibrationWizard::stepFinished);
        wizard.show();
        for (int step = 0; step < 3; ++step) {
            bool passed = false;
            QVERIFY(waitForStep(steps, step, passed));
            QVERIFY(passed);
            wizard.next();
        }
        bool passed = true;
        QVERIFY(waitForStep(steps, 3, passed));
        CalibrationStepPage *page = wizard.stepPage(WizardStep::Registration);
        qInfo("sloppy touches: %s", qPrintable(page->readingLines().join(QStringLiteral("; "))));
        QVERIFY(!passed);
        QCOMPARE(page->verdictText(), QStringLiteral("FAIL"));
        QVERIFY(wizard.chainAfter(WizardStep::Registration).registration.calibration.residual.rms
                > wizard.setup().settings.maxRegistrationResidual);
        QVERIFY(!wizard.button(QWizard::NextButton)->isEnabled());
        // Back to the belt-motion page: its PASS stands and Next leads on again.
        wizard.back();
        QCOMPARE(wizard.currentId(), int(WizardStep::BeltMotion));
        QVERIFY(wizard.button(QWizard::NextButton)->isEnabled());
    }
};

QTEST_MAIN(TestCalibrationWizard)
#include "test_calibration_wizard.moc"
