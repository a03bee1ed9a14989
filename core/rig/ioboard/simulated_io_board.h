#pragma once
/// The virtual rig's IO board: the real firmware ELF (packaging/firmware/io-board) executing in
/// libsimavr, its UART bridged (UartBridge, PtyEndpoint) to a pseudo-terminal that the application
/// opens with the same serial driver it uses for a real Uno (core/io SerialIoBoard). Wire it to the
/// cell's conveyor and suction models with IoBoardCellLink.
///
/// What is modelled
/// - Paced to real time (a 1 ms simulator tick sleeps until the wall clock catches up; when the
///   host falls more than 20 ms behind, the schedule restarts from now and an overrun is counted,
///   so firmware timeouts never shrink, they can only stretch on a loaded host).
/// - Outputs read from the MCU registers every tick: conveyor PWM duty on D6 (Timer0/OC0A; see
///   pwm_decoder.h for why registers and not the pin) scaled to the speed set-point voltage, the
///   valve relay on D7, the lamp on D13. Pins that are not outputs (in reset) read as off.
/// - Inputs driven on the MCU pins: vacuum switch D8 (LOW = vacuum), e-stop D4 (HIGH = active),
///   encoder quadrature A/B on D2/D3 (INT0/INT1) generated edge by edge.
/// - The Uno's DTR auto-reset: when a process opens the port the MCU is reset and held in the
///   bootloader for bootloaderTime; bytes sent meanwhile are lost, as with optiboot.
/// - External reset, power cycle, unplug (the pty disappears; with power loss the MCU is held in
///   reset), replug (a new pty under the same port path).
/// - The MCU watchdog: simavr resets the MCU with WDRF set when the firmware stops feeding it.
/// - Line noise on demand (injectNoiseToBoard/FromBoard) for tests of the protocol's error paths.
/// What simavr cannot do and how it is stood in for: docs/io-board-protocol.md, last section.
///
/// Threads: the AVR runs on its own std::thread; every public function may be called from any
/// thread. Inputs and events are applied by the simulator thread within one tick.

#include <cstdint>
#include <memory>
#include <string>

namespace deltapick::rig {

struct SimulatedIoBoardOptions
{
    /// Firmware ELF; empty: $DELTAPICK_IO_BOARD_ELF if set, else the build's io-board.elf.
    std::string firmwarePath;
    /// Port name the application opens (a symlink to the current pty); empty: a unique path in
    /// the temporary directory.
    std::string portPath;
    /// Set-point output stage: 5 V behind the RC filter, 10 V behind the ×2 op-amp stage [V].
    double outputFullScale = 5.0;
    /// RC filter of the set-point output; 0 = the ideal mean of the PWM [s].
    double outputFilterTimeConstant = 0.0;
    /// Reset the MCU when the port is opened (the Uno's DTR auto-reset).
    bool resetOnOpen = true;
    /// Time spent in the bootloader after an external reset before the sketch runs [s].
    double bootloaderTime = 0.5;
    /// Simulated seconds per wall second (> 0).
    double realTimeFactor = 1.0;
    /// Spacing of generated encoder edges, i.e. 1 / maximum edge rate [s].
    double encoderEdgeInterval = 25.0e-6;
    /// SCHED_FIFO priority [1, 99] the simulator thread asks for (platform/thread_scheduling.h); 0 =
    /// normal scheduling. It stands for the board's own MCU, which no load on the PC holds off; it
    /// sleeps between its 1 ms ticks (about 2 % of a core).
    int realTimePriority = 0;
};

class SimulatedIoBoard
{
public:
    struct Stats
    {
        std::uint64_t resets = 0;          ///< MCU starts, power-on included
        std::uint64_t watchdogResets = 0;  ///< of which caused by the MCU watchdog
        std::uint64_t bytesToBoard = 0;    ///< delivered to the UART
        std::uint64_t bytesFromBoard = 0;  ///< written by the firmware
        std::uint64_t droppedToBoard = 0;  ///< arrived while in reset/bootloader
        std::uint64_t droppedFromBoard = 0;///< sent while no process had the port open
        std::uint64_t overruns = 0;        ///< times the pacing restarted its schedule
        double simulatedTime = 0.0;        ///< MCU time since start(), 1 ms resolution [s]
        double lastByteToBoardAt = 0.0;    ///< MCU time the last received byte entered the UART [s]
        double lastConveyorChangeAt = 0.0; ///< MCU time the set-point duty last changed [s]
    };

    /// $DELTAPICK_IO_BOARD_ELF, or the ELF path compiled in from the build.
    [[nodiscard]] static std::string defaultFirmwarePath();

    explicit SimulatedIoBoard(SimulatedIoBoardOptions options = {});
    ~SimulatedIoBoard();
    SimulatedIoBoard(const SimulatedIoBoard &) = delete;
    SimulatedIoBoard &operator=(const SimulatedIoBoard &) = delete;

    /// Loads the firmware, creates the port and starts the MCU (power-on reset). False with
    /// `error` set if the ELF cannot be loaded or the pty cannot be created.
    bool start(std::string *error = nullptr);
    /// Stops the MCU thread and removes the port. Bounded: returns within a few ms.
    void stop();
    [[nodiscard]] bool running() const;
    /// Whether the simulator thread got SCHED_FIFO, as the kernel reported it (false before start()).
    [[nodiscard]] bool realTime() const;

    /// The path to open (stable across unplug/replug).
    [[nodiscard]] std::string portPath() const;
    /// The current pty slave, e.g. /dev/pts/7 (changes on replug).
    [[nodiscard]] std::string ptyDevicePath() const;

    // Outputs, as seen on the pins.
    /// Mean PWM duty of the conveyor set-point pin [0..1].
    [[nodiscard]] double conveyorDuty() const;
    /// Set-point voltage: duty × outputFullScale, through the optional RC filter [V].
    [[nodiscard]] double conveyorSetpointVolts() const;
    /// Valve relay pin driven high (relay energised, vacuum on).
    [[nodiscard]] bool valveRelay() const;
    /// Run/fault lamp pin driven high.
    [[nodiscard]] bool lamp() const;
    /// True while the MCU is held in reset (bootloader, powered off).
    [[nodiscard]] bool inReset() const;

    // Inputs.
    /// The vacuum switch closes (pin pulled LOW) when `vacuumPresent`.
    void setVacuumSwitch(bool vacuumPresent);
    /// The e-stop input opens (pin HIGH) when `active`.
    void setEStop(bool active);
    /// Queues encoder movement as quadrature edges; positive counts up [counts].
    void addEncoderCounts(std::int64_t counts);
    /// Encoder counts queued but not yet emitted as edges [counts].
    [[nodiscard]] std::int64_t pendingEncoderCounts() const;
    /// Single-channel encoder wiring: each count is one pulse on A, B stays low.
    void setEncoderPulseMode(bool on);

    // Events.
    /// RESET pin (or DTR) pulse: bootloader, then the sketch with EXTRF set.
    void resetBoard();
    /// Power off and on: the sketch starts at once with PORF set.
    void powerCycle();
    /// USB cable out: the port disappears; with `powerLoss` the MCU stays in reset.
    void unplug(bool powerLoss = true);
    /// USB cable in: a new pty under portPath(); powers the MCU up if it was off.
    void replug();
    [[nodiscard]] bool plugged() const;

    // Line noise, for tests of the protocol's error handling.
    /// Flips bit 0 of each of the next `bytes` bytes (LF excepted) going to the board.
    void injectNoiseToBoard(int bytes);
    /// Flips bit 0 of each of the next `bytes` bytes (LF excepted) coming from the board.
    void injectNoiseFromBoard(int bytes);

    [[nodiscard]] Stats stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace deltapick::rig
