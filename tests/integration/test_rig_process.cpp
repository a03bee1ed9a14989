// deltapick-rig as a process: it prints the device it serves, a standard Modbus client (mbpoll)
// reads a drive through it, SIGTERM stops it cleanly and its pseudo-terminal is gone afterwards;
// a bad flag is refused with a message.
#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QSerialPort>
#include <QStandardPaths>
#include <QTest>

#include <csignal>

class TestRigProcess : public QObject
{
    Q_OBJECT

private:
    QString rigPath() const { return QString::fromUtf8(qgetenv("DELTAPICK_BINARY_DIR")) + QStringLiteral("/app/deltapick-rig/deltapick-rig"); }

private slots:
    void servesDrives_toStandardClient_andStopsCleanly()
    {
        QProcess rig;
        rig.start(rigPath(), {QStringLiteral("--baud"), QStringLiteral("19200")});
        QVERIFY2(rig.waitForStarted(5000), qPrintable(rig.errorString()));
        QString out;
        QVERIFY(QTest::qWaitFor([&] {
            out += QString::fromUtf8(rig.readAllStandardOutput());
            return out.contains(QLatin1String("ready"));
        }, 10000));
        const auto m = QRegularExpression(QStringLiteral("bus 1: (\\S+)")).match(out);
        QVERIFY2(m.hasMatch(), qPrintable(out));
        const QString device = m.captured(1);
        QVERIFY(QFileInfo::exists(device));

        const QString mbpoll = QStandardPaths::findExecutable(QStringLiteral("mbpoll"));
        if (!mbpoll.isEmpty()) {
            QProcess client;
            // Statusword of drive 3 (0x3200, mbpoll counts references from 1).
            client.start(mbpoll, {QStringLiteral("-m"), QStringLiteral("rtu"), QStringLiteral("-a"), QStringLiteral("3"),
                                  QStringLiteral("-b"), QStringLiteral("19200"), QStringLiteral("-P"), QStringLiteral("none"),
                                  QStringLiteral("-t"), QStringLiteral("4"), QStringLiteral("-r"), QString::number(0x3200 + 1),
                                  QStringLiteral("-c"), QStringLiteral("1"), QStringLiteral("-1"), device});
            QVERIFY(client.waitForFinished(10000));
            const QString reply = QString::fromUtf8(client.readAllStandardOutput());
            QVERIFY2(reply.contains(QStringLiteral("[%1]:").arg(0x3200 + 1)), qPrintable(reply));
        } else {
            qWarning("mbpoll not installed: standard-client part not exercised");
        }

        // The IO board's real firmware answers on its own port: opening it resets the board (as a Uno's
        // DTR does) and the firmware announces itself.
        const auto io = QRegularExpression(QStringLiteral("io board: (\\S+)")).match(out);
        if (io.hasMatch()) {
            QSerialPort port;
            port.setPortName(io.captured(1));
            port.setBaudRate(115200);
            QVERIFY2(port.open(QIODevice::ReadWrite), qPrintable(port.errorString()));
            QByteArray seen;
            QVERIFY2(QTest::qWaitFor([&] {
                port.waitForReadyRead(20);
                seen += port.readAll();
                return seen.contains("DELTAPICK-IO");
            }, 10000), seen.constData());
        } else {
            qWarning("this build has no IO-board simulator");
        }

        ::kill(pid_t(rig.processId()), SIGTERM);
        QVERIFY(rig.waitForFinished(5000));
        QCOMPARE(rig.exitStatus(), QProcess::NormalExit);
        QCOMPARE(rig.exitCode(), 0);
        QVERIFY(QString::fromUtf8(rig.readAllStandardOutput()).contains(QLatin1String("stopped")));
        QVERIFY2(!QFileInfo::exists(device), "the pseudo-terminal outlived the rig");
    }

    void badFaultFlag_isRefusedWithMessage()
    {
        QProcess rig;
        rig.start(rigPath(), {QStringLiteral("--fault-crc"), QStringLiteral("2")});
        QVERIFY(rig.waitForFinished(5000));
        QCOMPARE(rig.exitCode(), 2);
        QVERIFY(QString::fromUtf8(rig.readAllStandardError()).contains(QLatin1String("--fault-crc 2")));
    }
};

QTEST_GUILESS_MAIN(TestRigProcess)
#include "test_rig_process.moc"
