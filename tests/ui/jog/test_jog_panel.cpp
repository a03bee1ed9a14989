// The jog panel without a cell: every jog and manual control is disabled and the reason line says
// there is no cell; switching modes relabels the axes and the step choices; the limit bar shows red
// only at a limit.
#include "ui/jog/jog_limits.h"
#include "ui/jog/jog_panel.h"
#include "ui/jog/limit_bar.h"
#include "ui/jog/manual_io_controls.h"
#include "../gui_test_util.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;

class TestJogPanel : public QObject
{
    Q_OBJECT

private:
    static void verifyAllDisabled(const JogPanel &panel)
    {
        for (int axis = 0; axis < 4; ++axis) {
            for (int direction : {-1, +1}) {
                QVERIFY(panel.jogButton(axis, direction));
                QVERIFY2(!panel.jogButton(axis, direction)->isEnabled(), qPrintable(panel.jogButton(axis, direction)->text()));
                QVERIFY(!panel.jogButton(axis, direction)->toolTip().isEmpty());
            }
        }
        QVERIFY(!panel.enterManualButton()->isEnabled());
        QVERIFY(!panel.manualIo()->valveButton()->isEnabled());
        QVERIFY(!panel.manualIo()->conveyorSpeed()->isEnabled());
        QVERIFY(!panel.manualIo()->applyConveyorButton()->isEnabled());
        QVERIFY(!panel.manualIo()->stopConveyorButton()->isEnabled());
        QVERIFY(!panel.speedSlider()->isEnabled());
        QVERIFY(!panel.stepBox()->isEnabled());
        QVERIFY(!panel.jogging());
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void withoutCell_allJogButtonsDisabled_reasonSaysSo()
    {
        JogPanel panel;
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        verifyAllDisabled(panel);
        QVERIFY2(panel.reasonText().contains(QLatin1String("No cell")), qPrintable(panel.reasonText()));

        // A measurement alone enables nothing, and a press does not start a jog.
        kinematics::DeltaKinematics kin;
        panel.setMeasured(kin.homePose(), kin.inverse(kin.homePose()).joints);
        verifyAllDisabled(panel);
        QTest::mousePress(panel.jogButton(0, +1), Qt::LeftButton);
        QVERIFY(!panel.jogging());
        QTest::mouseRelease(panel.jogButton(0, +1), Qt::LeftButton);
        QCOMPARE(panel.jogCommandsSent(), 0);

        panel.detach(QStringLiteral("the virtual cell could not be opened"));
        verifyAllDisabled(panel);
        QVERIFY2(panel.reasonText().contains(QLatin1String("could not be opened")), qPrintable(panel.reasonText()));
    }

    void everyControlHasATooltip()
    {
        JogPanel panel;
        const auto widgets = panel.findChildren<QWidget *>();
        int checked = 0;
        for (const QWidget *w : widgets) {
            if (qobject_cast<const QAbstractButton *>(w) || qobject_cast<const QComboBox *>(w)
                || qobject_cast<const QSlider *>(w) || qobject_cast<const QAbstractSpinBox *>(w)) {
                QVERIFY2(!w->toolTip().isEmpty(), qPrintable(w->objectName()));
                ++checked;
            }
        }
        QVERIFY(checked >= 15); // 8 jog buttons, enter manual, valve, apply, stop, mode, step, speed, conveyor
    }

    void modeSwitch_relabelsAxesAndSteps()
    {
        JogPanel panel;
        QCOMPARE(panel.mode(), control::JogMode::Cartesian);
        QCOMPARE(panel.jogButton(0, +1)->text(), QStringLiteral("+X"));
        QCOMPARE(panel.jogButton(3, -1)->text(), QStringLiteral("\u2212\u03c6"));
        QVERIFY(panel.stepBox()->itemText(3).contains(QLatin1String("10 mm")));
        panel.setMode(control::JogMode::Joint);
        QCOMPARE(panel.modeBox()->currentIndex(), 1);
        QCOMPARE(panel.jogButton(0, +1)->text(), QStringLiteral("+q1"));
        QCOMPARE(panel.jogButton(3, -1)->text(), QStringLiteral("\u2212q4"));
        QCOMPARE(panel.stepBox()->count(), 4);
        QCOMPARE(panel.stepBox()->itemText(3), QStringLiteral("5°"));
        panel.modeBox()->setCurrentIndex(0);
        QCOMPARE(panel.mode(), control::JogMode::Cartesian);
        QCOMPARE(panel.jogButton(1, -1)->text(), QStringLiteral("\u2212Y"));
    }

    void limitBar_isRedOnlyAtALimit()
    {
        const JogLimits limits;
        auto redPixels = [](const AxisLimit &a) {
            LimitBar bar;
            bar.resize(160, 16);
            bar.setLimit(a, 0.1);
            const QImage image = bar.grab().toImage();
            return test::countPixels(image, image.rect(), test::isErrorRed);
        };
        const AxisLimit middle = limits.joint(0.45, -0.6, 1.5);
        const AxisLimit atMax = limits.joint(1.499, -0.6, 1.5);
        QCOMPARE(middle.severity, Severity::Ok);
        QCOMPARE(atMax.severity, Severity::Error);
        QCOMPARE(redPixels(middle), 0);
        QVERIFY(redPixels(atMax) > 20);
    }
};

QTEST_MAIN(TestJogPanel)
#include "test_jog_panel.moc"
