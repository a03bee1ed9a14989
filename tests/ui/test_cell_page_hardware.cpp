/// The main window with a hardware configuration ("devices": "hardware") pointed at a virtual rig's
/// pseudo-terminals, as at a real cell's adapters: the Cell page opens a HardwareCell (banner says
/// hardware, not simulated), Start is refused with the reason while the cell is not calibrated, manual
/// operation jogs the robot from the window's cell, and the calibration wizard, which knows only the
/// virtual rig's camera, is not offered for a real one.

#include "ui/cell_view/cell_page.h"
#include "ui/main_window/main_window.h"
#include "gui_test_util.h"

#include "core/cell/cell_controller.h"
#include "core/headless/rehearsal_config.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QLabel>
#include <QMessageBox>
#include <QTemporaryDir>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;
using cell::CellState;

class TestCellPageHardware : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        test::redirectSettings(m_dir.path());
        if (!rig::VirtualRig::hasIoBoard())
            QSKIP("this build has no IO-board firmware");
    }

    void hardwareConfiguration_opensTheHardwareCell()
    {
        rig::VirtualRigConfig rc;
        rc.withIoBoard = true;
        rig::VirtualRig rig(rc);
        std::string why;
        QVERIFY2(rig.start(&why), why.c_str());
        StartupConfig startup;
        startup.config = headless::rehearsalConfig(rig);
        startup.config.camera.devicePath = m_dir.filePath(QStringLiteral("no-camera.avi"));
        startup.config.cell.calibrationDirectory = m_dir.filePath(QStringLiteral("calibration"));
        startup.path = m_dir.filePath(QStringLiteral("hardware.json"));
        MainWindow::Options o;
        o.rememberGeometry = false;
        auto *w = new MainWindow(startup, o);
        w->resize(1280, 800);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        CellPage *page = w->cellPage();
        QTRY_VERIFY_WITH_TIMEOUT(page->isOpen() || !page->openError().isEmpty(), 10000);
        QVERIFY2(page->isOpen(), qPrintable(page->openError()));
        QVERIFY(!page->assembly()->isSimulated());
        const auto *banner = page->findChild<QLabel *>(QStringLiteral("rigBanner"));
        QVERIFY(banner->text().contains(QStringLiteral("Hardware")));
        QVERIFY(!banner->text().contains(QStringLiteral("simulated")));

        // Not calibrated: Start is refused with the reason, nothing moves.
        const kinematics::Pose before = rig.groundTruth().mechanism.pose;
        page->start();
        QTRY_COMPARE_WITH_TIMEOUT(page->cellState(), std::optional<CellState>(CellState::Fault), 3000);
        QVERIFY2(page->cellController()->stateReason().contains(QStringLiteral("calibration")),
                 qPrintable(page->cellController()->stateReason()));
        QVERIFY((rig.groundTruth().mechanism.pose.position() - before.position()).norm() < 1e-4);
        page->stop();
        QTRY_COMPARE_WITH_TIMEOUT(page->cellState(), std::optional<CellState>(CellState::Stopped), 3000);

        // Manual operation needs only the drives and the IO board.
        cell::CellController *c = page->cellController();
        c->enterManual();
        QTRY_COMPARE_WITH_TIMEOUT(c->state(), CellState::Manual, 10000);
        for (int i = 0; i < 5; ++i) {
            c->jog(control::JogMode::Cartesian, Eigen::Vector4d(0.05, 0.0, 0.0, 0.0));
            QTest::qWait(100);
        }
        c->jog(control::JogMode::Cartesian, Eigen::Vector4d::Zero());
        QTRY_VERIFY_WITH_TIMEOUT(rig.groundTruth().mechanism.pose.x - before.x > 0.01, 2000);

        // The wizard calibrates the virtual rig's camera only: for hardware the window says so.
        QDialog *d = w->openCalibration(false);
        QCOMPARE(d->objectName(), QStringLiteral("calibrationUnavailable"));
        QVERIFY(qobject_cast<QMessageBox *>(d)->text().contains(startup.config.cell.calibrationDirectory));
        d->close();

        delete w; // closes the cell: drives disabled
        rig.stop();
    }
};

QTEST_MAIN(TestCellPageHardware)
#include "test_cell_page_hardware.moc"
