#include "core/headless/hardware_run.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSocketNotifier>
#include <QTimer>

#include <csignal>
#include <sys/socket.h>
#include <unistd.h>

namespace deltapick::headless {
namespace {

int g_signalPipe[2] = {-1, -1};

void onStopSignal(int)
{
    const char c = 1;
    [[maybe_unused]] const auto n = ::write(g_signalPipe[1], &c, 1); // async-signal-safe
}

/// SIGINT and SIGTERM end the loop (through a socket pair, the only safe way out of a handler).
class StopSignals
{
public:
    explicit StopSignals(QEventLoop &loop)
    {
        if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signalPipe) != 0)
            return;
        m_notifier = std::make_unique<QSocketNotifier>(g_signalPipe[0], QSocketNotifier::Read);
        QObject::connect(m_notifier.get(), &QSocketNotifier::activated, &loop, [&loop] {
            char c = 0;
            [[maybe_unused]] const auto n = ::read(g_signalPipe[0], &c, 1);
            loop.quit();
        });
        struct sigaction sa = {};
        sa.sa_handler = onStopSignal;
        sigemptyset(&sa.sa_mask);
        sigaction(SIGINT, &sa, &m_oldInt);
        sigaction(SIGTERM, &sa, &m_oldTerm);
    }
    ~StopSignals()
    {
        sigaction(SIGINT, &m_oldInt, nullptr);
        sigaction(SIGTERM, &m_oldTerm, nullptr);
        m_notifier.reset();
        for (int &fd : g_signalPipe)
            if (fd >= 0) {
                ::close(fd);
                fd = -1;
            }
    }
    StopSignals(const StopSignals &) = delete;
    StopSignals &operator=(const StopSignals &) = delete;

private:
    std::unique_ptr<QSocketNotifier> m_notifier;
    struct sigaction m_oldInt = {};
    struct sigaction m_oldTerm = {};
};

} // namespace

int runHardwareHeadless(const HardwareRunOptions &o, QTextStream &out)
{
    HardwareCell hw(o.cell);
    QString error;
    if (!hw.open(&error)) {
        const QJsonObject json{{QStringLiteral("benchmark"), QStringLiteral("cell-run")},
                               {QStringLiteral("devices"), QStringLiteral("hardware")},
                               {QStringLiteral("error"), error}};
        out << "DeltaPick headless run failed: " << error << "\n" << QJsonDocument(json).toJson(QJsonDocument::Compact) << Qt::endl;
        return 1;
    }
    out << "DeltaPick headless production on " << hw.devicesDescription() << "\n";
    for (const QString &p : hw.productionProblems())
        out << "  not ready: " << p << "\n";
    out.flush();

    cell::CellController *cell = hw.cell();
    QEventLoop loop;
    QElapsedTimer wall;
    wall.start();
    bool everRan = false;
    double runningSince = -1.0;
    QObject::connect(cell, &cell::CellController::stateChanged, &loop, [&](cell::CellState s, const QString &reason) {
        out << QStringLiteral("%1 s  %2: %3\n").arg(double(wall.elapsed()) * 1e-3, 7, 'f', 2).arg(QLatin1String(cell::cellStateName(s)), reason);
        out.flush();
        if (s == cell::CellState::Running && runningSince < 0.0) {
            everRan = true;
            runningSince = double(wall.elapsed()) * 1e-3;
        }
        if (s == cell::CellState::Fault || s == cell::CellState::EStop)
            loop.quit(); // safe state reached: an operator decides what happens next
    });
    QObject::connect(cell, &cell::CellController::alarm, &loop, [&](const QString &source, const QString &severity, const QString &message) {
        out << QStringLiteral("%1 s  %2 (%3): %4\n").arg(double(wall.elapsed()) * 1e-3, 7, 'f', 2).arg(severity, source, message);
        out.flush();
    });
    StopSignals stopSignals(loop);
    QTimer end;
    end.setSingleShot(true);
    if (o.duration > 0.0) {
        QObject::connect(&end, &QTimer::timeout, &loop, &QEventLoop::quit);
        end.start(int(o.duration * 1e3));
    }
    QTimer::singleShot(0, cell, [cell] { cell->start(); });
    loop.exec();

    const cell::CellState endState = cell->state();
    const QString endReason = cell->stateReason();
    const cell::CellCounters counters = cell->counters();
    if (endState != cell::CellState::Fault && endState != cell::CellState::EStop)
        cell->stop();
    QJsonObject misses;
    std::uint64_t missed = 0;
    for (const auto &[reason, n] : counters.misses) {
        misses.insert(reason, qint64(n));
        missed += n;
    }
    const double ranFor = everRan ? double(wall.elapsed()) * 1e-3 - runningSince : 0.0;
    const double perMinute = ranFor > 0.0 ? double(counters.picked) * 60.0 / ranFor : 0.0;
    out << "\n  measured by the cell on " << hw.devicesDescription() << "\n";
    out << QStringLiteral("  parts confirmed by the camera   %1\n").arg(counters.confirmed);
    out << QStringLiteral("  picks commanded / picked        %1 / %2\n").arg(counters.commanded).arg(counters.picked);
    out << QStringLiteral("  missed                          %1\n").arg(missed);
    out << QStringLiteral("  picks per minute (while running) %1\n").arg(perMinute, 0, 'f', 1);
    out << QStringLiteral("  end state                       %1 (%2)\n").arg(QLatin1String(cell::cellStateName(endState)), endReason);
    const QJsonObject json{{QStringLiteral("benchmark"), QStringLiteral("cell-run")},
                           {QStringLiteral("devices"), QStringLiteral("hardware")},
                           {QStringLiteral("simulated"), false},
                           {QStringLiteral("confirmed"), qint64(counters.confirmed)},
                           {QStringLiteral("commanded"), qint64(counters.commanded)},
                           {QStringLiteral("picked"), qint64(counters.picked)},
                           {QStringLiteral("misses"), misses},
                           {QStringLiteral("running_s"), ranFor},
                           {QStringLiteral("picks_per_min"), perMinute},
                           {QStringLiteral("end_state"), QLatin1String(cell::cellStateName(endState))},
                           {QStringLiteral("end_reason"), endReason}};
    out << QJsonDocument(json).toJson(QJsonDocument::Compact) << Qt::endl;
    hw.close();
    return endState == cell::CellState::Fault || endState == cell::CellState::EStop || !everRan ? 1 : 0;
}

} // namespace deltapick::headless
