/// ExplorerPanel: the controls drive the model's IK, the readouts show what DeltaKinematics::inverse
/// gives, unreachable poses are reported, NaN cannot get in, and the platform model switch recomputes.

#include "ui/explorer/axis_control.h"
#include "ui/explorer/explorer_panel.h"
#include "ui/robot_model/robot_model.h"
#include "gui_test_util.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSlider>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>
#include <limits>
#include <numbers>

using namespace deltapick;
using namespace deltapick::ui;
using kinematics::PlatformKind;
using kinematics::Pose;

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;

/// The joint angle θi as the panel's label shows it [deg]; NaN when it shows no number.
double shownJoint(const ExplorerPanel &panel, int i)
{
    auto *label = panel.findChild<QLabel *>(QStringLiteral("theta%1Value").arg(i + 1));
    if (!label)
        return std::numeric_limits<double>::infinity();
    QString text = label->text();
    text.remove(QChar(0x00B0));
    bool ok = false;
    const double v = text.toDouble(&ok);
    return ok ? v : std::numeric_limits<double>::quiet_NaN();
}

/// Fails the calling test unless every readout matches inverse() of the controls' pose to 0.01°.
void verifyReadoutsMatchInverse(const ExplorerPanel &panel, const RobotModel &model)
{
    const auto ik = model.kinematics()->inverse(panel.controlPose());
    QVERIFY2(ik.ok(), ik.message().c_str());
    for (int i = 0; i < 4; ++i) {
        const double expected = ik.joints[i] * kToDeg;
        const double shown = shownJoint(panel, i);
        QVERIFY2(std::abs(shown - expected) <= 0.0051,
                 qPrintable(QStringLiteral("θ%1 shows %2°, inverse() gives %3°").arg(i + 1).arg(shown).arg(expected)));
    }
}

void selectPlatform(ExplorerPanel &panel, PlatformKind kind)
{
    QComboBox *combo = panel.platformCombo();
    const int index = combo->findData(static_cast<int>(kind));
    QVERIFY(index >= 0);
    combo->setCurrentIndex(index);
}

} // namespace

class TestExplorer : public QObject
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
    }

    void startup_showsHomePoseAndItsJoints()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        const Pose home = model.kinematics()->homePose();
        QCOMPARE(panel.axis(ExplorerPanel::Axis::Z)->spinBox()->value(), std::round(home.z * 10000.0) / 10.0);
        QCOMPARE(model.platform(), PlatformKind::ArticulatedPlate);
        QCOMPARE(panel.platformCombo()->currentIndex(), 0);
        verifyReadoutsMatchInverse(panel, model);
    }

    void xSpinBox_updatesJointReadouts_data()
    {
        QTest::addColumn<double>("xMm");
        QTest::newRow("x = 73.4 mm") << 73.4;
        QTest::newRow("x = -150 mm") << -150.0;
        QTest::newRow("x = 250 mm") << 250.0;
    }

    void xSpinBox_updatesJointReadouts()
    {
        QFETCH(double, xMm);
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        const double before = shownJoint(panel, 0);
        panel.axis(ExplorerPanel::Axis::X)->spinBox()->setValue(xMm);
        QCOMPARE(model.target().x, xMm / 1000.0);
        QVERIFY(shownJoint(panel, 0) != before);
        verifyReadoutsMatchInverse(panel, model);
        // The slider follows the spin box (0.1 mm per tick).
        QCOMPARE(panel.axis(ExplorerPanel::Axis::X)->slider()->value(), int(std::lround(xMm * 10.0)));
    }

    void typingIntoSpinBox_updatesJointReadouts()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        QDoubleSpinBox *y = panel.axis(ExplorerPanel::Axis::Y)->spinBox();
        y->selectAll();
        QTest::keyClicks(y, QStringLiteral("120.5"));
        QTest::keyClick(y, Qt::Key_Return);
        QCOMPARE(y->value(), 120.5);
        QCOMPARE(model.target().y, 0.1205);
        verifyReadoutsMatchInverse(panel, model);
    }

    void slider_movesSpinBoxAndModel()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        panel.axis(ExplorerPanel::Axis::Phi)->slider()->setValue(300); // 30.0°
        QCOMPARE(panel.axis(ExplorerPanel::Axis::Phi)->spinBox()->value(), 30.0);
        QVERIFY(std::abs(model.target().phi - 30.0 / kToDeg) < 1e-12);
        verifyReadoutsMatchInverse(panel, model);
    }

    void unreachableZ_showsArmMessageAndNoJoints()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        QDoubleSpinBox *z = panel.axis(ExplorerPanel::Axis::Z)->spinBox();
        z->setValue(z->minimum());
        QVERIFY(!model.ik().ok());
        QVERIFY2(panel.statusText().startsWith(QStringLiteral("unreachable: arm ")), qPrintable(panel.statusText()));
        QVERIFY(panel.statusText().contains(QStringLiteral("mm")));
        QCOMPARE(panel.statusText(), QString::fromStdString(model.kinematics()->inverse(panel.controlPose()).message()));
        auto *status = panel.findChild<QLabel *>(QStringLiteral("statusLabel"));
        QVERIFY(status);
        QCOMPARE(status->property("severity").toInt(), static_cast<int>(Severity::Error));
        for (int i = 0; i < 4; ++i)
            QVERIFY(std::isnan(shownJoint(panel, i)));
        // Back to a reachable z: readouts return.
        panel.setTarget(model.kinematics()->homePose());
        QVERIFY(model.ik().ok());
        verifyReadoutsMatchInverse(panel, model);
        QCOMPARE(status->property("severity").toInt(), static_cast<int>(Severity::Ok));
    }

    void nearEnvelopeEdge_isAmber()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        const Pose home = model.kinematics()->homePose();
        // Just outside the usable disc at the home height, but reachable.
        const double r = model.envelope().radiusAt(home.z);
        panel.setTarget(Pose{r + 0.02, 0.0, home.z, 0.0});
        QVERIFY2(model.ik().ok(), model.ik().message().c_str());
        auto *status = panel.findChild<QLabel *>(QStringLiteral("statusLabel"));
        QCOMPARE(status->property("severity").toInt(), static_cast<int>(Severity::Warning));
        QVERIFY2(panel.statusText().contains(QStringLiteral("outside the usable workspace")), qPrintable(panel.statusText()));
    }

    void nanCannotBeEntered()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        QDoubleSpinBox *x = panel.axis(ExplorerPanel::Axis::X)->spinBox();
        const double before = x->value();
        for (const QString &text : {QStringLiteral("nan"), QStringLiteral("inf"), QStringLiteral("-inf")}) {
            x->selectAll();
            QTest::keyClicks(x, text);
            QTest::keyClick(x, Qt::Key_Return);
            QVERIFY(std::isfinite(x->value()));
            QVERIFY(model.target().isFinite());
        }
        QCOMPARE(x->value(), before);

        const double nan = std::numeric_limits<double>::quiet_NaN();
        const Pose target = model.target();
        QVERIFY(!panel.setTarget(Pose{nan, 0.0, -0.6, 0.0}));
        QVERIFY(!model.setTarget(Pose{0.0, std::numeric_limits<double>::infinity(), -0.6, 0.0}));
        QCOMPARE(model.target().x, target.x);
        QCOMPARE(model.target().y, target.y);
        QVERIFY(model.ik().ok());
    }

    void platformSwitch_recomputesJoints_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("paper rigid") << static_cast<int>(PlatformKind::PaperRigid);
        QTest::newRow("three arms + rotary") << static_cast<int>(PlatformKind::ThreeArmsRotary);
    }

    void platformSwitch_recomputesJoints()
    {
        QFETCH(int, kind);
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        panel.axis(ExplorerPanel::Axis::X)->spinBox()->setValue(30.0);
        panel.axis(ExplorerPanel::Axis::Phi)->spinBox()->setValue(20.0);
        std::array<double, 4> before{};
        for (int i = 0; i < 4; ++i)
            before[std::size_t(i)] = shownJoint(panel, i);
        const auto *oldKinematics = model.kinematics().get();

        selectPlatform(panel, static_cast<PlatformKind>(kind));
        QCOMPARE(static_cast<int>(model.platform()), kind);
        QVERIFY(model.kinematics().get() != oldKinematics);
        QCOMPARE(panel.controlPose().x, 0.030);
        verifyReadoutsMatchInverse(panel, model);
        double change = 0.0;
        for (int i = 0; i < 4; ++i)
            change += std::abs(shownJoint(panel, i) - before[std::size_t(i)]);
        QVERIFY2(change > 0.1, "the joints did not change with the platform model");

        selectPlatform(panel, PlatformKind::ArticulatedPlate);
        for (int i = 0; i < 4; ++i)
            QCOMPARE(shownJoint(panel, i), before[std::size_t(i)]);
    }

    void threeArmsRotary_labelsTheRotaryAxis()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        selectPlatform(panel, PlatformKind::ThreeArmsRotary);
        panel.axis(ExplorerPanel::Axis::Phi)->spinBox()->setValue(45.0);
        QCOMPARE(shownJoint(panel, 3), 45.0); // θ4 = φ + rotaryOffset (0)
        const auto labels = panel.findChildren<QLabel *>();
        const bool found = std::any_of(labels.begin(), labels.end(),
                                       [](const QLabel *l) { return l->text() == QStringLiteral("θ4 (rotary)"); });
        QVERIFY(found);
    }

    void paperModel_tooltipSaysReproductionOnly()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        QComboBox *combo = panel.platformCombo();
        const int index = combo->findData(static_cast<int>(PlatformKind::PaperRigid));
        QVERIFY(combo->itemText(index).contains(QStringLiteral("reproduction only")));
        QVERIFY(combo->itemData(index, Qt::ToolTipRole).toString().contains(QStringLiteral("reproducing the paper only")));
        QCOMPARE(combo->itemData(0).toInt(), static_cast<int>(PlatformKind::ArticulatedPlate));
    }

    void ranges_comeFromTheEnvelope()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        const PoseBounds &b = model.bounds();
        const auto &env = model.envelope();
        QVERIFY(!env.empty());
        const double maxRadius = *std::max_element(env.radii().begin(), env.radii().end());
        QVERIFY(b.xMax >= maxRadius && b.xMax <= 1.25 * maxRadius + 0.05 + 1e-9);
        QVERIFY(b.zMin < env.zBottom() && b.zMax > env.zTop() && b.zMax <= 0.0);
        QCOMPARE(panel.axis(ExplorerPanel::Axis::X)->spinBox()->maximum(), b.xMax * 1000.0);
        QCOMPARE(panel.axis(ExplorerPanel::Axis::Z)->spinBox()->minimum(), b.zMin * 1000.0);
        QCOMPARE(panel.axis(ExplorerPanel::Axis::Z)->slider()->minimum(), int(std::lround(b.zMin * 10000.0)));
    }

    void jacobianReadouts_matchTheModel()
    {
        RobotModel model{kinematics::DeltaGeometry{}};
        ExplorerPanel panel(&model);
        panel.setTarget(Pose{0.1, -0.05, -0.65, 0.2});
        const auto ik = model.kinematics()->inverse(model.target());
        const auto j = model.kinematics()->jacobian(model.target(), ik.joints);
        auto *serial = panel.findChild<QLabel *>(QStringLiteral("serialMeasureValue"));
        QVERIFY(serial);
        QCOMPARE(serial->text(), QString::number(j.serialMeasure, 'f', 3));
        auto *parallel = panel.findChild<QLabel *>(QStringLiteral("parallelMeasureValue"));
        QCOMPARE(parallel->text(), QString::number(j.parallelMeasure, 'g', 3));
    }
};

QTEST_MAIN(TestExplorer)
#include "test_explorer.moc"
