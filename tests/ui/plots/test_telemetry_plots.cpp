/// The telemetry plot panel on a TelemetryBuffer filled with synthetic samples: the curves hold the
/// window's points (and their values), the window and joint choices, pause and resume, one redraw per
/// 10 Hz tick, the CSV and PNG exports, and the panel without a source.

#include "core/control/telemetry_csv.h"
#include "ui/gui_test_util.h"
#include "ui/plots/telemetry_plot_panel.h"

#include <QChartView>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QImage>
#include <QLabel>
#include <QLineSeries>
#include <QTemporaryDir>
#include <QValueAxis>
#include <QtTest>

#include <cmath>

using namespace deltapick;
using namespace deltapick::ui;

namespace {

constexpr double kPeriod = 1.0 / 128.0; // [s], exact in binary so window edges are exact

/// Sample `cycle` of a smooth synthetic motion: joint j follows q_d = 0.3 sin(t) + 0.1 j with a
/// following error of (j + 1) mrad, command = 0.3 cos(t) + j.
control::TelemetrySample sample(std::uint64_t cycle, double period = kPeriod)
{
    control::TelemetrySample s;
    s.cycle = cycle;
    s.time = double(cycle) * period;
    s.period = period;
    s.state = 1;
    for (std::size_t j = 0; j < 4; ++j) {
        s.desired[j] = 0.3 * std::sin(s.time) + 0.1 * double(j);
        s.measured[j] = s.desired[j] - 1e-3 * double(j + 1);
        s.command[j] = 0.3 * std::cos(s.time) + double(j);
    }
    return s;
}

/// Pushes cycles [from, to).
void feed(control::TelemetryBuffer &buffer, std::uint64_t from, std::uint64_t to, double period = kPeriod)
{
    for (std::uint64_t c = from; c < to; ++c)
        buffer.push(sample(c, period));
}

QLabel *note(const TelemetryPlotPanel &panel, const char *name)
{
    return panel.findChild<QLabel *>(QLatin1String(name));
}

} // namespace

class TestTelemetryPlots : public QObject
{
    Q_OBJECT

private slots:
    void noSource_showsNoteAndDoesNotCrash()
    {
        TelemetryPlotPanel panel;
        panel.resize(900, 900);
        panel.show();
        QVERIFY(!panel.hasSource());
        QVERIFY(note(panel, "noSourceNote")->isVisibleTo(&panel));
        panel.updateFromSource();
        QCOMPARE(panel.measuredSeries(0)->count(), 0);
        QVERIFY(panel.visibleSamples().empty());
        panel.setPaused(true);
        panel.setPaused(false);
        panel.setSource(nullptr);
        QVERIFY(note(panel, "noSourceNote")->isVisibleTo(&panel));
        QVERIFY(!panel.measuredSeries(4));
        QVERIFY(!panel.errorSeries(-1));
    }

    void torqueIsANoteNotACurve()
    {
        TelemetryPlotPanel panel;
        panel.resize(900, 900);
        panel.show();
        QLabel *torque = note(panel, "torqueNote");
        QVERIFY(torque && torque->isVisibleTo(&panel));
        QVERIFY(torque->text().contains(QStringLiteral("not measured")));
        QCOMPARE(panel.findChildren<QChartView *>().size(), 3); // position, error, command: no torque chart
    }

    void series_holdTheWindowPointsAndValues()
    {
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        feed(*buffer, 0, 1921); // 0 .. 15 s
        TelemetryPlotPanel panel;
        panel.setSource(buffer);
        QVERIFY(!note(panel, "noSourceNote")->isVisibleTo(&panel));
        QCOMPARE(panel.windowSeconds(), 10.0);
        // 10 s window over 128 Hz samples ending at 15 s: t = 5 … 15 s.
        QCOMPARE(panel.visibleSamples().size(), std::size_t(1281));
        for (int j = 0; j < 4; ++j) {
            QCOMPARE(panel.measuredSeries(j)->count(), 1281);
            QCOMPARE(panel.desiredSeries(j)->count(), 1281);
            QCOMPARE(panel.errorSeries(j)->count(), 1281);
            QCOMPARE(panel.commandSeries(j)->count(), 1281);
        }
        const QLineSeries *q2 = panel.measuredSeries(2);
        QVERIFY(std::abs(q2->at(0).x() - 5.0) < 1e-9);
        QVERIFY(std::abs(q2->at(q2->count() - 1).x() - 15.0) < 1e-9);
        const control::TelemetrySample last = sample(1920);
        QVERIFY(std::abs(q2->at(q2->count() - 1).y() - last.measured[2]) < 1e-12);
        QVERIFY(std::abs(panel.desiredSeries(2)->at(q2->count() - 1).y() - last.desired[2]) < 1e-12);
        // Following error in mrad: (j + 1) for joint j.
        for (int j = 0; j < 4; ++j)
            QVERIFY(std::abs(panel.errorSeries(j)->at(640).y() - double(j + 1)) < 1e-6);
        QVERIFY(std::abs(panel.commandSeries(3)->at(0).y() - sample(640).command[3]) < 1e-12);

        const auto *axis = qobject_cast<QValueAxis *>(panel.errorSeries(0)->attachedAxes().at(1));
        QVERIFY(axis);
        QVERIFY(axis->titleText().contains(QStringLiteral("[mrad]")));
        QVERIFY(axis->min() <= 1.0 && axis->max() >= 4.0);
        const auto *time = qobject_cast<QValueAxis *>(panel.errorSeries(0)->attachedAxes().at(0));
        QVERIFY(time->titleText().contains(QStringLiteral("[s]")));
        QCOMPARE(time->min(), 5.0);
        QCOMPARE(time->max(), 15.0);

        QVERIFY(panel.setWindowSeconds(2.0));
        QCOMPARE(panel.measuredSeries(0)->count(), 257);
        QVERIFY(!panel.setWindowSeconds(5.0));
        QCOMPARE(panel.windowSeconds(), 2.0);
        QVERIFY(panel.setWindowSeconds(30.0));
        QCOMPARE(panel.measuredSeries(0)->count(), 1921);

        QVERIFY(panel.setJoint(1));
        QCOMPARE(panel.measuredSeries(0)->count(), 0);
        QVERIFY(!panel.measuredSeries(0)->isVisible());
        QVERIFY(panel.measuredSeries(1)->isVisible());
        QCOMPARE(panel.measuredSeries(1)->count(), 1921);
        QVERIFY(!panel.setJoint(4));
        QCOMPARE(panel.joint(), 1);
        QVERIFY(panel.setJoint(TelemetryPlotPanel::kAllJoints));
        QCOMPARE(panel.measuredSeries(0)->count(), 1921);
    }

    void longWindow_isDecimatedButEndsAtTheNewestSample()
    {
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        feed(*buffer, 0, 8192, 0.001); // a 1 kHz controller: 8.2 s fill the ring
        TelemetryPlotPanel panel;
        panel.setSource(buffer);
        QCOMPARE(panel.visibleSamples().size(), std::size_t(8192));
        const QLineSeries *q = panel.measuredSeries(0);
        QVERIFY(q->count() <= int(TelemetryPlotPanel::kMaxPointsPerSeries) + 1);
        QVERIFY(q->count() >= int(TelemetryPlotPanel::kMaxPointsPerSeries) / 2);
        QCOMPARE(q->at(q->count() - 1).x(), sample(8191, 0.001).time);
    }

    void pause_freezesWhileTheBufferFills_resumeCatchesUp()
    {
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        feed(*buffer, 0, 641); // 0 .. 5 s
        TelemetryPlotPanel panel;
        panel.setSource(buffer);
        QCOMPARE(panel.measuredSeries(0)->count(), 641);
        panel.setPaused(true);
        QVERIFY(panel.isPaused());
        const int redraws = panel.redrawCount();
        feed(*buffer, 641, 1025); // 3 s more while paused
        panel.updateFromSource();
        panel.updateFromSource();
        QCOMPARE(panel.redrawCount(), redraws);
        QCOMPARE(panel.measuredSeries(0)->count(), 641);
        QCOMPARE(panel.measuredSeries(0)->at(640).x(), 5.0);
        QCOMPARE(panel.visibleSamples().back().cycle, std::uint64_t(640));
        // The window can still be changed over the frozen samples.
        QVERIFY(panel.setWindowSeconds(2.0));
        QCOMPARE(panel.measuredSeries(0)->count(), 257);
        QCOMPARE(panel.visibleSamples().back().cycle, std::uint64_t(640));

        panel.setPaused(false);
        QCOMPARE(panel.visibleSamples().back().cycle, std::uint64_t(1024));
        const QLineSeries *q = panel.measuredSeries(0);
        QCOMPARE(q->at(q->count() - 1).x(), 8.0);
        QCOMPARE(q->count(), 257);
    }

    void timer_redrawsOncePerTickWhateverTheCycleRate()
    {
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        TelemetryPlotPanel panel;
        panel.setSource(buffer);
        const int before = panel.redrawCount();
        QElapsedTimer clock;
        clock.start();
        std::uint64_t cycle = 0;
        while (clock.elapsed() < 600) { // a fast producer: a batch every few ms
            feed(*buffer, cycle, cycle + 5);
            cycle += 5;
            QTest::qWait(3);
        }
        const qint64 elapsed = clock.elapsed();
        const int redraws = panel.redrawCount() - before;
        QVERIFY2(redraws >= 2, qPrintable(QString::number(redraws)));
        QVERIFY2(redraws <= int(elapsed / TelemetryPlotPanel::kPollInterval) + 2,
                 qPrintable(QStringLiteral("%1 redraws in %2 ms").arg(redraws).arg(elapsed)));
        QTRY_COMPARE(panel.visibleSamples().back().cycle, cycle - 1);
    }

    void restartedController_startsTheWindowAfresh()
    {
        TelemetryWindow window(10.0);
        window.append({sample(100), sample(200)});
        QCOMPARE(window.samples().size(), std::size_t(2));
        window.append({sample(5)});
        QCOMPARE(window.samples().size(), std::size_t(1));
        QCOMPARE(window.newestTime(), 5.0 * kPeriod);
        std::vector<control::TelemetrySample> many;
        for (std::uint64_t c = 0; c <= 2560; ++c) // 0 .. 20 s
            many.push_back(sample(c));
        window.append(many);
        QCOMPARE(window.samples().front().time, 10.0);
        QCOMPARE(window.newest(1.0).size(), std::size_t(129));
    }

    void csvExport_writesTheHeaderAndTheWindowRows()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        feed(*buffer, 0, 1281); // 0 .. 10 s
        TelemetryPlotPanel panel;
        panel.setSource(buffer);
        QVERIFY(panel.setWindowSeconds(2.0));
        const QString path = dir.filePath(QStringLiteral("window.csv"));
        QString error;
        QVERIFY2(panel.exportCsv(path, &error), qPrintable(error));
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QList<QByteArray> lines = file.readAll().split('\n');
        QCOMPARE(lines.size(), 1 + 257 + 1); // header, rows, the empty piece after the last '\n'
        QCOMPARE(lines.front(), control::telemetryCsvHeader());
        QCOMPARE(lines.at(1), control::telemetryCsvRow(sample(1024)));
        QCOMPARE(lines.at(257), control::telemetryCsvRow(sample(1280)));

        const QString bad = dir.filePath(QStringLiteral("missing/folder/window.csv"));
        QVERIFY(!panel.exportCsv(bad, &error));
        QVERIFY(error.contains(bad));
    }

    void pngExport_writesADecodableImage()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        auto buffer = std::make_shared<control::TelemetryBuffer>();
        feed(*buffer, 0, 1001);
        TelemetryPlotPanel panel;
        panel.resize(1000, 900);
        panel.show();
        panel.setSource(buffer);
        const QString path = dir.filePath(QStringLiteral("plots.png"));
        QString error;
        QVERIFY2(panel.exportPng(path, &error), qPrintable(error));
        const QImage image(path);
        QVERIFY(!image.isNull());
        const QWidget *area = panel.findChild<QWidget *>(QStringLiteral("chartArea"));
        QCOMPARE(image.size(), area->size() * area->devicePixelRatio());
        QVERIFY(test::distinctColours(image) > 20); // curves, axes and labels, not a blank grab
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden), QStringList{QStringLiteral("plots.png")});

        const QString bad = dir.filePath(QStringLiteral("missing/plots.png"));
        QVERIFY(!panel.exportPng(bad, &error));
        QVERIFY(error.contains(bad));
        QVERIFY(!QFile::exists(bad));
    }
};

QTEST_MAIN(TestTelemetryPlots)
#include "test_telemetry_plots.moc"
