// deltapick-bench-gui: does the operator window disturb the control loop? The main window runs the
// virtual cell in production; the control cycle's period is read from the telemetry ring while the
// Cell page is hidden (nothing drawn) and while it is shown (camera at 30 fps, frames with contours,
// track labels, the robot view and the readouts drawn at the page's coalesced rate), in alternating
// phases so drift of the machine's load cancels. Prints a table and, last, one JSON line. Measures; it
// asserts nothing. docs/benchmarks.md "GUI and control-loop jitter".
#include "ui/cell_view/camera_view.h"
#include "ui/cell_view/cell_page.h"
#include "ui/main_window/main_window.h"

#include "core/cell/cell_controller.h"
#include "core/control/motion_thread.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace deltapick;

namespace {

struct PhaseFigures
{
    std::vector<double> periods; ///< [s]
    double seconds = 0.0;
    std::uint64_t framesDrawn = 0;
};

double quantile(std::vector<double> v, double q)
{
    if (v.empty())
        return std::nan("");
    std::sort(v.begin(), v.end());
    return v[std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5))];
}

double stddev(const std::vector<double> &v)
{
    if (v.size() < 2)
        return std::nan("");
    double mean = 0.0;
    for (double x : v)
        mean += x;
    mean /= double(v.size());
    double ss = 0.0;
    for (double x : v)
        ss += (x - mean) * (x - mean);
    return std::sqrt(ss / double(v.size() - 1));
}

QJsonObject figuresJson(const PhaseFigures &f)
{
    return QJsonObject{{QStringLiteral("cycles"), qint64(f.periods.size())},
                       {QStringLiteral("period_median_ms"), quantile(f.periods, 0.5) * 1e3},
                       {QStringLiteral("period_p99_ms"), quantile(f.periods, 0.99) * 1e3},
                       {QStringLiteral("period_max_ms"), quantile(f.periods, 1.0) * 1e3},
                       {QStringLiteral("period_stddev_ms"), stddev(f.periods) * 1e3},
                       {QStringLiteral("frames_drawn_per_s"), f.seconds > 0 ? double(f.framesDrawn) / f.seconds : 0.0}};
}

} // namespace

int main(int argc, char **argv)
{
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("DeltaPick"));
    QCoreApplication::setApplicationName(QStringLiteral("deltapick-bench-gui"));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Control-loop cycle jitter with and without the operator window drawing the camera."));
    parser.addHelpOption();
    const QCommandLineOption quick(QStringLiteral("quick"), QStringLiteral("Short phases (smoke run)."));
    const QCommandLineOption phaseSeconds(QStringLiteral("phase"), QStringLiteral("Seconds per phase (default 10)."), QStringLiteral("s"), QStringLiteral("10"));
    const QCommandLineOption pairs(QStringLiteral("pairs"), QStringLiteral("Hidden/shown phase pairs (default 3)."), QStringLiteral("n"), QStringLiteral("3"));
    parser.addOptions({quick, phaseSeconds, pairs});
    parser.process(app);
    const double phase = parser.isSet(quick) ? 2.0 : std::clamp(parser.value(phaseSeconds).toDouble(), 1.0, 600.0);
    const int nPairs = parser.isSet(quick) ? 1 : std::clamp(parser.value(pairs).toInt(), 1, 50);

    QStandardPaths::setTestModeEnabled(true); // no user settings, no user calibration store
    QTemporaryDir dir;
    ui::MainWindow::Options o;
    o.rememberGeometry = false;
    o.startupDialogs = false;
    o.cell.calibrationDirectory = dir.filePath(QStringLiteral("calibration"));
    o.cell.partRate = 1.0; // parts in view most of the time: contours and labels to draw
    o.cell.seed = 12345;
    ui::MainWindow window(ui::StartupConfig{}, o);
    window.resize(1280, 800);
    window.show();
    (void)QTest::qWaitForWindowExposed(&window);
    ui::CellPage *page = window.cellPage();
    QElapsedTimer opening;
    opening.start();
    while (!page->isOpen() && page->openError().isEmpty() && opening.elapsed() < 30000)
        QTest::qWait(20);
    if (!page->isOpen()) {
        std::printf("{\"benchmark\":\"gui-jitter\",\"error\":\"%s\"}\n", qPrintable(page->openError()));
        return 1;
    }
    page->start();
    while (page->cellState() != cell::CellState::Running && opening.elapsed() < 40000)
        QTest::qWait(20);
    if (page->cellState() != cell::CellState::Running) {
        std::printf("{\"benchmark\":\"gui-jitter\",\"error\":\"the cell did not reach running\"}\n");
        return 1;
    }
    QTest::qWait(1000); // settle: the first parts enter the view

    const auto telemetry = page->assembly()->motion()->telemetry();
    std::uint64_t next = telemetry->written();
    PhaseFigures hidden, shown;
    std::vector<control::TelemetrySample> samples;
    for (int p = 0; p < 2 * nPairs; ++p) {
        const bool draw = p % 2 == 1;
        window.showPage(draw ? ui::MainWindow::Page::Cell : ui::MainWindow::Page::Explorer);
        QTest::qWait(200); // the page change itself is not measured
        next = telemetry->written();
        const std::uint64_t framesBefore = page->cameraView()->framesShown();
        QElapsedTimer t;
        t.start();
        while (t.elapsed() < qint64(phase * 1e3)) {
            QTest::qWait(50);
            samples.clear();
            next = telemetry->readSince(next, samples);
            for (const auto &s : samples)
                if (s.period > 0.0)
                    (draw ? shown : hidden).periods.push_back(s.period);
        }
        PhaseFigures &f = draw ? shown : hidden;
        f.seconds += double(t.elapsed()) * 1e-3;
        f.framesDrawn += page->cameraView()->framesShown() - framesBefore;
    }
    const cell::CellState endState = *page->cellState();
    page->stop();

    std::printf("DeltaPick GUI vs control loop: virtual cell in production (simulated), %d x %.0f s per phase\n", nPairs, phase);
    std::printf("  %-28s %12s %12s\n", "figure", "page hidden", "page shown");
    const QJsonObject h = figuresJson(hidden), s = figuresJson(shown);
    for (const char *key : {"cycles", "period_median_ms", "period_p99_ms", "period_max_ms", "period_stddev_ms", "frames_drawn_per_s"})
        std::printf("  %-28s %12.2f %12.2f\n", key, h.value(QLatin1String(key)).toDouble(), s.value(QLatin1String(key)).toDouble());
    std::printf("  cell state at the end: %s\n", cell::cellStateName(endState));
    const QJsonObject json{{QStringLiteral("benchmark"), QStringLiteral("gui-jitter")},
                           {QStringLiteral("simulated"), true},
                           {QStringLiteral("camera_fps"), 30},
                           {QStringLiteral("phase_s"), phase},
                           {QStringLiteral("pairs"), nPairs},
                           {QStringLiteral("page_hidden"), h},
                           {QStringLiteral("page_shown"), s},
                           {QStringLiteral("p99_ratio"), s.value(QStringLiteral("period_p99_ms")).toDouble() / h.value(QStringLiteral("period_p99_ms")).toDouble()},
                           {QStringLiteral("end_state"), QLatin1String(cell::cellStateName(endState))}};
    std::printf("%s\n", QJsonDocument(json).toJson(QJsonDocument::Compact).constData());
    return 0;
}
