// The settings dialog: each invalid value is answered by a red message next to its field and disables
// OK / Apply; a valid edit is saved and read back; a failed save keeps the dialog open with the reason;
// a typed pty path is accepted when no serial port is listed.
#include "ui/settings/settings_dialog.h"

#include "ui/settings/hsv_tuning_widget.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cstdlib>
#include <fcntl.h>
#include <unistd.h>

using namespace deltapick;
using deltapick::ui::SettingsDialog;

namespace {

/// Types `text` into the field `key` as the operator would (the edit signals fire).
void type(SettingsDialog &dialog, const QString &key, const QString &text)
{
    QWidget *w = dialog.fieldEditor(key);
    QVERIFY2(w, qPrintable(key));
    if (auto *edit = qobject_cast<QLineEdit *>(w)) {
        edit->setText(text);
        emit edit->textEdited(text);
    } else if (auto *combo = qobject_cast<QComboBox *>(w)) {
        combo->setEditText(text);
    } else {
        QFAIL(qPrintable(key + QStringLiteral(": unknown editor")));
    }
}

QString textOf(const QWidget *w)
{
    if (const auto *edit = qobject_cast<const QLineEdit *>(w))
        return edit->text();
    if (const auto *combo = qobject_cast<const QComboBox *>(w))
        return combo->currentText();
    return {};
}

/// A pseudo-terminal like the virtual rig's buses; closed by the destructor.
struct Pty
{
    int fd = posix_openpt(O_RDWR | O_NOCTTY);
    Pty()
    {
        if (fd >= 0 && (grantpt(fd) != 0 || unlockpt(fd) != 0)) {
            ::close(fd);
            fd = -1;
        }
    }
    ~Pty()
    {
        if (fd >= 0)
            ::close(fd);
    }
    [[nodiscard]] QString path() const { return fd >= 0 ? QString::fromLocal8Bit(ptsname(fd)) : QString(); }
};

} // namespace

class TestSettingsDialog : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void invalidValue_showsMessageNextToField_andDisablesOk_data()
    {
        QTest::addColumn<QString>("key");
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("expected");
        QTest::newRow("baud 0") << QStringLiteral("driveBuses[0].baud") << QStringLiteral("0")
                                << QStringLiteral("baud = 0: must be one of 9600");
        QTest::newRow("baud 1234") << QStringLiteral("driveBuses[0].baud") << QStringLiteral("1234")
                                   << QStringLiteral("baud = 1234: must be one of");
        QTest::newRow("empty port") << QStringLiteral("driveBuses[0].portName") << QString()
                                    << QStringLiteral("portName: empty");
        QTest::newRow("duplicate slave id") << QStringLiteral("driveBuses[0].drives[1].slaveId") << QStringLiteral("1")
                                            << QStringLiteral("slaveId = 1: used twice on this bus");
        QTest::newRow("negative link") << QStringLiteral("geometry.upperArm") << QStringLiteral("-0.3")
                                       << QStringLiteral("upperArm = -0.3: must be a positive length");
        QTest::newRow("NaN gain") << QStringLiteral("controller.kp") << QStringLiteral("nan")
                                  << QStringLiteral("kp = \"nan\": not a finite number");
        QTest::newRow("negative gain") << QStringLiteral("controller.ki") << QStringLiteral("-4")
                                       << QStringLiteral("ki = -4: must be in [0, 100000]");
        QTest::newRow("camera fps") << QStringLiteral("camera.fps") << QStringLiteral("0")
                                    << QStringLiteral("fps = 0: must be in (0, 1000]");
    }

    void invalidValue_showsMessageNextToField_andDisablesOk()
    {
        QFETCH(QString, key);
        QFETCH(QString, text);
        QFETCH(QString, expected);
        QTemporaryDir dir;
        SettingsDialog dialog(config::defaultConfig(), dir.filePath(QStringLiteral("deltapick.json")));
        QVERIFY2(dialog.isValid(), qPrintable(dialog.generalError()));
        QVERIFY(dialog.okButton()->isEnabled());
        const QString before = textOf(dialog.fieldEditor(key));

        type(dialog, key, text);
        QVERIFY2(dialog.fieldError(key).startsWith(expected), qPrintable(dialog.fieldError(key)));
        QVERIFY(!dialog.isValid());
        QVERIFY(!dialog.okButton()->isEnabled());
        QVERIFY(!dialog.applyButton()->isEnabled());
        // The message is in the red label of that field, in the same cell as its editor.
        auto *label = dialog.findChild<QLabel *>(QStringLiteral("error:") + key);
        QVERIFY(label);
        QVERIFY(!label->isHidden());
        QCOMPARE(label->text(), dialog.fieldError(key));
        QCOMPARE(label->parentWidget(), dialog.fieldEditor(key)->parentWidget());
        QVERIFY(dialog.generalError().isEmpty());

        type(dialog, key, before);
        QVERIFY2(dialog.isValid(), qPrintable(dialog.fieldError(key)));
        QVERIFY(dialog.fieldError(key).isEmpty());
        QVERIFY(label->isHidden());
        QVERIFY(dialog.okButton()->isEnabled());
    }

    void validEdit_isSavedAndReadBack()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deltapick.json"));
        SettingsDialog dialog(config::defaultConfig(), path);
        QSignalSpy saved(&dialog, &SettingsDialog::configSaved);
        type(dialog, QStringLiteral("geometry.forearm"), QStringLiteral("0.65"));
        type(dialog, QStringLiteral("driveBuses[0].baud"), QStringLiteral("57600"));
        type(dialog, QStringLiteral("driveBuses[0].drives[3].slaveId"), QStringLiteral("9"));
        type(dialog, QStringLiteral("driveTrain.gearRatio"), QStringLiteral("30"));
        type(dialog, QStringLiteral("controller.kp"), QStringLiteral("12.5"));
        type(dialog, QStringLiteral("camera.fps"), QStringLiteral("60"));
        type(dialog, QStringLiteral("camera.devicePath"), QStringLiteral("/dev/video2"));
        QVERIFY2(dialog.isValid(), qPrintable(dialog.generalError()));
        dialog.okButton()->click();
        QCOMPARE(dialog.result(), int(QDialog::Accepted));
        QCOMPARE(saved.size(), 1);

        const config::ConfigLoadResult r = config::loadConfigFile(path);
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.config.geometry.forearm, 0.65);
        QCOMPARE(r.config.buses[0].baud, 57600);
        QCOMPARE(r.config.buses[0].drives[3].slaveId, 9);
        QCOMPARE(r.config.driveTrain.gearRatio, 30.0);
        QCOMPARE(r.config.gains.kp, 12.5);
        QCOMPARE(r.config.camera.fps, 60.0);
        QCOMPARE(r.config.camera.devicePath, QStringLiteral("/dev/video2"));
        QCOMPARE(saved.at(0).at(0).value<config::AppConfig>().gains.kp, 12.5);
    }

    void unwritablePath_showsError_andStaysOpen()
    {
        QTemporaryDir dir;
        QFile blocker(dir.filePath(QStringLiteral("not-a-folder")));
        QVERIFY(blocker.open(QIODevice::WriteOnly));
        blocker.close();
        SettingsDialog dialog(config::defaultConfig(), dir.filePath(QStringLiteral("not-a-folder/deltapick.json")));
        QSignalSpy saved(&dialog, &SettingsDialog::configSaved);
        dialog.show();
        type(dialog, QStringLiteral("geometry.forearm"), QStringLiteral("0.65"));
        dialog.okButton()->click();
        QVERIFY(dialog.isVisible());
        QVERIFY(dialog.result() != int(QDialog::Accepted));
        QVERIFY2(dialog.generalError().startsWith(QStringLiteral("Not saved: cannot create folder")), qPrintable(dialog.generalError()));
        QCOMPARE(saved.size(), 0);
        dialog.applyButton()->click();
        QVERIFY(dialog.isVisible());
        QVERIFY(!dialog.generalError().isEmpty());
    }

    void noSerialPorts_typedPtyPathIsAccepted()
    {
        const Pty pty;
        QVERIFY2(!pty.path().isEmpty(), "no pseudo-terminal available");
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deltapick.json"));
        SettingsDialog dialog(config::defaultConfig(), path);
        dialog.refreshPorts({});
        const QString key = QStringLiteral("driveBuses[0].portName");
        auto *combo = qobject_cast<QComboBox *>(dialog.fieldEditor(key));
        QVERIFY(combo);
        QCOMPARE(combo->count(), 0);
        QVERIFY(combo->isEditable());

        type(dialog, key, QStringLiteral("/dev/deltapick-no-such-port"));
        QVERIFY(dialog.isValid()); // a port missing on this machine is a warning, not a refusal
        QVERIFY2(dialog.fieldWarning(key).contains(QStringLiteral("/dev/deltapick-no-such-port")), qPrintable(dialog.fieldWarning(key)));

        type(dialog, key, pty.path());
        QVERIFY(dialog.isValid());
        QVERIFY2(dialog.fieldWarning(key).isEmpty(), qPrintable(dialog.fieldWarning(key)));
        QVERIFY(dialog.apply());
        QCOMPARE(config::loadConfigFile(path).config.buses[0].portName, pty.path());

        dialog.refreshPorts({drivebus::SerialPortCandidate{QStringLiteral("ttyUSB3"), QStringLiteral("/dev/ttyUSB3"), {}, {}, {}, {}, {}, true}});
        QCOMPARE(combo->count(), 1);
        QCOMPARE(combo->currentText(), pty.path()); // what was typed stays
    }

    void colourPage_tunesAPrivateCopy_withoutALiveDetector()
    {
        QTemporaryDir dir;
        SettingsDialog dialog(config::defaultConfig(), dir.filePath(QStringLiteral("deltapick.json")));
        QVERIFY(dialog.hsvTuning());
        QCOMPARE(dialog.hsvTuning()->paramsPath(), dir.filePath(QStringLiteral("detector-params.json")));
        type(dialog, QStringLiteral("vision.detectorParams"), QStringLiteral("colours/cell3.json"));
        QCOMPARE(dialog.hsvTuning()->paramsPath(), dir.filePath(QStringLiteral("colours/cell3.json")));
    }
};

QTEST_MAIN(TestSettingsDialog)
#include "test_settings_dialog.moc"
