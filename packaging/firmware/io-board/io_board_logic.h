#pragma once
/// The IO board's behaviour without its hardware: command handling, the link watchdog and its
/// trip latch, input debouncing, the lamp pattern and the status frames
/// (docs/io-board-protocol.md). io-board.ino feeds it received bytes, input levels and the time,
/// and copies outputs() to the pins; the host build runs the same code in unit tests.
///
/// Safety behaviour:
/// - The board starts tripped (cause BOOT): the conveyor stays stopped until the PC sends CLEAR.
/// - No valid frame for Config::linkTimeoutMs → trip (cause LINK).
/// - E-stop input active → trip (cause ESTOP); CLEAR is refused while the input is active.
/// - On a trip the conveyor set-point drops to 0, the valve goes to its configured safe state
///   (OFF, or KEEP its state so a held part is not dropped), actuator commands are refused
///   (NAK TRIPPED) and the latch holds until CLEAR.
///
/// Plain C++11 without the standard library (avr-gcc and host builds).

#include "fw_line_reader.h"
#include "fw_line_writer.h"
#include "io_protocol_fw.h"

#include <stdint.h>

namespace iofw {

struct Config
{
    static const uint16_t kMinLinkTimeoutMs = 100;
    static const uint16_t kMaxLinkTimeoutMs = 10000;
    static const uint16_t kMinStatusPeriodMs = 20;
    static const uint16_t kMaxStatusPeriodMs = 5000;

    uint16_t linkTimeoutMs = 500;  ///< trip after this long without a valid frame [ms]
    uint16_t statusPeriodMs = 100; ///< periodic status frames, 0 = only on change or request [ms]
    ValveSafeState valveSafe = ValveSafeState::Off;
    EncoderMode encoderMode = EncoderMode::Quadrature;
};

/// Input levels, already translated to their meaning (wiring in docs/io-board-wiring.md).
struct Inputs
{
    bool vacuumPresent = false; ///< vacuum switch closed: the cup holds a part
    bool estopActive = false;   ///< e-stop chain open (pressed or wire broken)
    int32_t encoderCount = 0;   ///< counted by the interrupt handlers [counts]
};

struct Outputs
{
    static const uint16_t kPwmFullScale = 256;
    /// Conveyor PWM on-time in 1/256 of the period: 0 = pin low, 256 = pin high, n = n/256 duty.
    uint16_t pwmCounts = 0;
    bool valve = false; ///< relay energised: vacuum on
    bool lamp = false;  ///< run/fault lamp lit
};

/// Where frames go (the UART on the board).
class Sink
{
public:
    virtual void write(const char *data, uint8_t length) = 0;

protected:
    ~Sink() = default;
};

class BoardLogic
{
public:
    static const uint16_t kMaxSpeedPermille = 1000;
    static const uint16_t kVacuumDebounceMs = 10;  ///< vacuum switch must be stable this long [ms]
    static const uint16_t kEStopReleaseMs = 20;    ///< e-stop acts at once, releases after [ms]
    static const uint16_t kTripBlinkHalfMs = 500;  ///< lamp half period while tripped [ms]
    static const uint16_t kEStopBlinkHalfMs = 125; ///< lamp half period while e-stop active [ms]

    explicit BoardLogic(Sink &sink) : m_sink(sink) {}

    /// Power-up: sends an empty line, the identity frame and a status frame; the board starts
    /// tripped (BOOT).
    void begin(ResetCause cause, uint32_t nowMs, const Inputs &inputs);
    /// One received byte at `nowMs` [ms].
    void receive(uint8_t byte, uint32_t nowMs);
    /// Periodic work: inputs, link watchdog, timeouts, status frames. Call every loop.
    void update(uint32_t nowMs, const Inputs &inputs);

    const Outputs &outputs() const { return m_outputs; }
    /// False once "TEST WDT" was accepted: the sketch stops resetting the MCU watchdog.
    bool feedHardwareWatchdog() const { return m_feedWatchdog; }
    const Config &config() const { return m_config; }
    bool tripped() const { return m_tripCause != TripCause::None; }
    TripCause tripCause() const { return m_tripCause; }
    uint16_t speedPermille() const { return m_speedPermille; }
    bool vacuumPresent() const { return m_vacuum; }
    bool estopActive() const { return m_estop; }
    /// Frames refused since power-up (all NAK reasons) [frames].
    uint16_t rejectedFrames() const { return m_rejected; }

private:
    void handleLine(char *line, uint8_t length, uint32_t nowMs);
    void execute(const Frame &frame, uint32_t nowMs);
    void executeConfig(const Frame &frame);
    void ack(const Frame &frame);
    void ackFinish();
    void nak(int16_t seq, NakReason reason);
    void sendIdentity();
    void sendStatus(uint32_t nowMs);
    void trip(TripCause cause, uint32_t nowMs);
    void debounce(uint32_t nowMs, const Inputs &inputs);
    void refreshOutputs(uint32_t nowMs);
    void send();

    Sink &m_sink;
    LineReader m_reader;
    LineWriter m_writer;
    Config m_config;
    Outputs m_outputs;
    ResetCause m_resetCause = ResetCause::Unknown;
    TripCause m_tripCause = TripCause::Boot;
    uint16_t m_speedPermille = 0;
    bool m_valve = false;
    bool m_lampRequest = false;
    bool m_feedWatchdog = true;
    bool m_vacuum = false;
    bool m_vacuumRaw = false;
    uint32_t m_vacuumChangeMs = 0;
    bool m_estop = false;
    uint32_t m_estopInactiveSinceMs = 0;
    int32_t m_encoder = 0;
    uint32_t m_lastValidMs = 0;
    uint32_t m_lastStatusMs = 0;
    bool m_statusDue = false;
    uint8_t m_boardSeq = 0;
    uint16_t m_rejected = 0;
};

} // namespace iofw
