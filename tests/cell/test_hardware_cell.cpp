// The cell assembled from a hardware configuration ("devices": "hardware"), pointed at the virtual
// rig's pseudo-terminals exactly as at USB-RS485 adapters and an Arduino: it references by the
// configured zero offsets (never by assuming a home pose), jogs the robot in manual operation, and
// refuses production with the reason while the calibration or the colour classes are missing; an IO
// board that is not there, or a configuration without drives, give a clear message and nothing moves.
// moc (Qt 6.4) fails to parse GCC 12's <numbers>; it needs none of these headers.
#ifndef Q_MOC_RUN
#include "cell_test_util.h"
#include "core/headless/hardware_cell.h"
#include "core/headless/rehearsal_config.h"
#include "core/rig/assembly/virtual_rig.h"
#include "core/rig/camera/cell_layout.h"
#endif

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick;
using cell::CellState;
using celltest::waitForState;

class TestHardwareCell : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<QTemporaryDir> m_dir;
    std::unique_ptr<rig::VirtualRig> m_rig;

    kinematics::Pose truePose() const { return m_rig->groundTruth().mechanism.pose; }

    /// What an integrator writes for this robot: its geometry, the adapters' ports, the zero offsets
    /// taken on the home fixture, the IO board's port, an empty calibration store.
    config::AppConfig hardwareConfig() const
    {
        config::AppConfig c = headless::rehearsalConfig(*m_rig);
        c.camera.devicePath = m_dir->path() + QStringLiteral("/no-camera.avi");
        c.cell.calibrationDirectory = m_dir->path() + QStringLiteral("/calibration");
        c.detectorParamsFile = m_dir->path() + QStringLiteral("/no-colours.json");
        return c;
    }

    std::unique_ptr<headless::HardwareCell> openCell(const config::AppConfig &c)
    {
        headless::HardwareCellOptions o;
        o.config = c;
        auto cell = std::make_unique<headless::HardwareCell>(o);
        QString error;
        if (!cell->open(&error)) {
            qWarning("open: %s", qPrintable(error));
            return nullptr;
        }
        return cell;
    }

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        if (!rig::VirtualRig::hasIoBoard())
            QSKIP("this build has no IO-board firmware");
    }

    void init()
    {
        m_dir = std::make_unique<QTemporaryDir>();
        rig::VirtualRigConfig rc;
        rc.cell = rig::virtualCellLayout();
        rc.cell.spawner.rate = 0.0001; // no parts: this is about the devices
        rc.withCell = true;
        rc.withIoBoard = true;
        m_rig = std::make_unique<rig::VirtualRig>(rc);
        std::string why;
        QVERIFY2(m_rig->start(&why), why.c_str());
    }

    void cleanup()
    {
        if (m_rig)
            m_rig->stop();
        m_rig.reset();
        m_dir.reset();
    }

    void withoutCalibration_productionIsRefused_andNothingMoves()
    {
        auto hw = openCell(hardwareConfig());
        QVERIFY(hw);
        QVERIFY(!hw->isSimulated());
        QVERIFY2(hw->devicesDescription().contains(QString::fromStdString(m_rig->ioBoardPortPath())), qPrintable(hw->devicesDescription()));
        const QString problems = hw->productionProblems().join(QLatin1Char('\n'));
        QVERIFY2(problems.contains(QLatin1String("calibration")), qPrintable(problems));
        QVERIFY2(problems.contains(QLatin1String("colour classes")), qPrintable(problems));
        QVERIFY(!hw->vision());
        const kinematics::Pose before = truePose();
        hw->cell()->start();
        QCOMPARE(hw->cell()->state(), CellState::Fault);
        QVERIFY2(hw->cell()->stateReason().contains(QLatin1String("production is not possible yet")), qPrintable(hw->cell()->stateReason()));
        QTest::qWait(300);
        QVERIFY((truePose().position() - before.position()).norm() < 1e-4);
        hw->close();
    }

    void manual_isReferencedByTheConfiguredOffsets_andJogsTheRobot()
    {
        auto hw = openCell(hardwareConfig());
        QVERIFY(hw);
        cell::CellController *c = hw->cell();
        c->enterManual();
        QVERIFY2(waitForState(c, CellState::Manual, 10000), qPrintable(c->stateReason()));
        // The measured pose comes from the encoders and the configured offsets alone.
        QTRY_VERIFY_WITH_TIMEOUT((c->currentPose().position() - m_rig->initialPose().position()).norm() < 0.001, 2000);
        const kinematics::Pose before = truePose();
        for (int i = 0; i < 6; ++i) {
            c->jog(control::JogMode::Cartesian, Eigen::Vector4d(0.0, 0.05, 0.0, 0.0));
            QTest::qWait(100);
        }
        c->jog(control::JogMode::Cartesian, Eigen::Vector4d::Zero());
        QTest::qWait(300);
        const kinematics::Pose moved = truePose();
        QVERIFY2(moved.y - before.y > 0.015, qPrintable(QString::number(moved.y - before.y)));
        QVERIFY(std::abs(moved.x - before.x) < 0.003);
        // The IO board answers the operator's valve too.
        c->setManualValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(hw->ioBoard()->status().valveOn, 3000);
        c->setManualValve(false);
        QTRY_VERIFY_WITH_TIMEOUT(!hw->ioBoard()->status().valveOn, 3000);
        c->stop();
        hw->close();
    }

    void missingIoBoard_faultsWithTheReason()
    {
        config::AppConfig cfg = hardwareConfig();
        cfg.ioBoard.portName = m_dir->path() + QStringLiteral("/ttyACM-unplugged");
        auto hw = openCell(cfg);
        QVERIFY(hw);
        const kinematics::Pose before = truePose();
        hw->cell()->enterManual();
        QVERIFY(waitForState(hw->cell(), CellState::Fault, 12000));
        QVERIFY2(hw->cell()->stateReason().contains(QLatin1String("IO board")), qPrintable(hw->cell()->stateReason()));
        QVERIFY((truePose().position() - before.position()).norm() < 1e-4);
        hw->close();
    }

    void configurationWithoutDrives_isRefused()
    {
        config::AppConfig cfg = hardwareConfig();
        cfg.buses.clear();
        headless::HardwareCellOptions o;
        o.config = cfg;
        headless::HardwareCell hw(o);
        QString error;
        QVERIFY(!hw.open(&error));
        QVERIFY2(error.contains(QLatin1String("no drive bus")), qPrintable(error));
        QVERIFY(!hw.cell());
    }
};

QTEST_GUILESS_MAIN(TestHardwareCell)
#include "test_hardware_cell.moc"
