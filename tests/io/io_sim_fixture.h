#pragma once
/// Shared set-up of the firmware-in-the-loop tests: the real io-board.elf in SimulatedIoBoard,
/// reached by SerialIoBoard through the board's pty, with timings shortened for tests (bootloader
/// 0.1 s instead of ~0.5 s, reconnect every 0.2 s) but the real protocol, firmware and driver.

#include "core/io/serial_io_board.h"
#include "core/rig/ioboard/simulated_io_board.h"

#include <QFileInfo>
#include <QSignalSpy>
#include <QtTest>

#include <chrono>
#include <memory>

namespace iosim {

/// Generous: the CI host may be loaded (the pacing then stretches MCU time, never shrinks it).
inline constexpr int kConnectTimeoutMs = 8000;
inline constexpr int kEventTimeoutMs = 3000;
/// Link watchdog for the tests that are not about it: long, so that a host too loaded to run the
/// heartbeat on time cannot trip them. (The board's own default is 500 ms; after a reset it is
/// back to that until the handshake sends this again.) The watchdog tests set their own.
inline constexpr std::chrono::milliseconds kTestLinkTimeout{2000};

inline deltapick::rig::SimulatedIoBoardOptions boardOptions()
{
    deltapick::rig::SimulatedIoBoardOptions options;
    options.bootloaderTime = 0.1;
    return options;
}

inline deltapick::io::SerialIoBoardSettings driverSettings(const deltapick::rig::SimulatedIoBoard &board)
{
    using namespace std::chrono_literals;
    deltapick::io::SerialIoBoardSettings settings;
    settings.portName = QString::fromStdString(board.portPath());
    settings.reconnectInterval = 200ms;
    settings.linkTimeout = kTestLinkTimeout;
    settings.commandTimeout = 200ms; // room for a loaded host; the retry logic is what is tested
    return settings;
}

/// Starts `board` (QVERIFY-fails the calling test if the ELF is missing: CI must never skip).
inline bool startBoard(deltapick::rig::SimulatedIoBoard &board)
{
    std::string error;
    if (!board.start(&error)) {
        qWarning("SimulatedIoBoard: %s (firmware: %s)", error.c_str(),
                 deltapick::rig::SimulatedIoBoard::defaultFirmwarePath().c_str());
        return false;
    }
    return true;
}

/// Opens `driver` and waits for the handshake.
inline bool connectDriver(deltapick::io::SerialIoBoard &driver)
{
    QSignalSpy connected(&driver, &deltapick::io::IoBoard::connected);
    driver.open();
    return connected.wait(kConnectTimeoutMs) || driver.isConnected();
}

/// A started board and a connected driver, torn down in the right order (driver first).
struct Rig
{
    explicit Rig(const deltapick::rig::SimulatedIoBoardOptions &options = boardOptions())
        : board(std::make_unique<deltapick::rig::SimulatedIoBoard>(options))
    {
    }

    bool up(const std::function<void(deltapick::io::SerialIoBoardSettings &)> &tweak = {})
    {
        if (!startBoard(*board))
            return false;
        deltapick::io::SerialIoBoardSettings settings = driverSettings(*board);
        if (tweak)
            tweak(settings);
        driver = std::make_unique<deltapick::io::SerialIoBoard>(settings);
        return connectDriver(*driver);
    }

    ~Rig()
    {
        driver.reset();
        board.reset();
    }

    std::unique_ptr<deltapick::rig::SimulatedIoBoard> board;
    std::unique_ptr<deltapick::io::SerialIoBoard> driver;
};

/// One line of state for failure messages: what the pins, the board and the driver say.
inline QByteArray describe(const deltapick::rig::SimulatedIoBoard &board, const deltapick::io::SerialIoBoard &driver)
{
    const deltapick::io::IoStatus s = driver.status();
    const deltapick::io::IoCounters c = driver.counters();
    const deltapick::rig::SimulatedIoBoard::Stats b = board.stats();
    return QStringLiteral("duty %1 relay %2 | status valid %3 tripped %4 cause %5 age %6 ms | sent %7 retries %8 "
                          "timeouts %9 naks %10 resets %11 | sim resets %12 overruns %13 t %14 s")
        .arg(board.conveyorDuty())
        .arg(board.valveRelay())
        .arg(s.valid)
        .arg(s.tripped)
        .arg(QString::fromUtf8(deltapick::io::tripCauseName(s.tripCause).data()))
        .arg(s.linkAgeMs)
        .arg(c.commandsSent)
        .arg(c.retries)
        .arg(c.timeouts)
        .arg(c.naks)
        .arg(c.boardResets)
        .arg(b.resets)
        .arg(b.overruns)
        .arg(b.simulatedTime)
        .toUtf8();
}

/// Waits for the next commandFinished of `command` and returns it (command empty on timeout).
inline deltapick::io::IoCommandResult waitForResult(QSignalSpy &spy, const QString &command,
                                                    int timeoutMs = kEventTimeoutMs)
{
    QElapsedTimer timer;
    timer.start();
    int seen = 0;
    while (timer.elapsed() < timeoutMs) {
        for (; seen < spy.count(); ++seen) {
            const auto result = spy.at(seen).at(0).value<deltapick::io::IoCommandResult>();
            if (result.command == command)
                return result;
        }
        spy.wait(20);
    }
    return {};
}

} // namespace iosim
