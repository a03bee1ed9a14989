#pragma once
/// Settings of the serial IO-board driver (SerialIoBoard). Immutable once the driver is built; the
/// worker thread gets its own copy.

#include <QString>

#include <chrono>

namespace deltapick::io {

struct SerialIoBoardSettings
{
    /// Port to open: "/dev/ttyACM0", "ttyACM0", or any device path (a pty, a udev symlink).
    QString portName;
    qint32 baudRate = 115200;
    /// After opening, wait this long for the board's identity frame: the Uno resets when the port
    /// opens (DTR) and sits in its bootloader for ~0.5-1 s. A board that did not reset is then
    /// greeted with HELLO anyway. [ms]
    std::chrono::milliseconds bootTimeout{2500};
    /// Reply timeout of one attempt [ms].
    std::chrono::milliseconds commandTimeout{150};
    /// Retransmissions of a command after its first attempt.
    int maxRetries = 3;
    /// Commands lost in a row (all retries timed out) before the link is declared dead.
    int maxConsecutiveFailures = 2;
    /// Heartbeat (PING) when the link has been quiet this long; well inside linkTimeout [ms].
    std::chrono::milliseconds heartbeatInterval{100};
    /// The board's link watchdog, sent as CONFIG WDT (100..10000) [ms].
    std::chrono::milliseconds linkTimeout{500};
    /// Period of the board's status frames, CONFIG STATUS (0 = on change only, else 20..5000) [ms].
    std::chrono::milliseconds statusPeriod{100};
    /// Valve on a trip: keep its state (true: a held part stays held) or close it (false: drop).
    bool valveSafeKeep = false;
    /// Single-channel encoder: count rising edges of A (true) instead of x4 quadrature (false).
    bool encoderPulseMode = false;
    /// Retry period for opening the port after a failure or an unplug [ms].
    std::chrono::milliseconds reconnectInterval{1000};
    /// Clear the BOOT trip of a board that reset because this driver opened the port. Trips of
    /// any other cause (link watchdog, e-stop, an unexpected reset) are only cleared by clearTrip().
    bool clearBootTrip = true;
    /// Commands waiting behind the one in flight.
    int queueCapacity = 32;
};

} // namespace deltapick::io
