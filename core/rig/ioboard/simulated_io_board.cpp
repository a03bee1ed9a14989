#include "core/rig/ioboard/simulated_io_board.h"

#include "core/platform/thread_scheduling.h"
#include "core/rig/ioboard/io_board_pins.h"
#include "core/rig/ioboard/pwm_decoder.h"
#include "core/rig/ioboard/quadrature_generator.h"
#include "core/rig/ioboard/uart_bridge.h"

#include <sim_avr.h>
#include <sim_elf.h>
#include <avr_ioport.h>
#include <avr_uart.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <system_error>
#include <thread>

#include <unistd.h>

#ifndef DELTAPICK_IO_BOARD_ELF_PATH
#error "DELTAPICK_IO_BOARD_ELF_PATH must name the firmware ELF built by packaging/firmware"
#endif

namespace deltapick::rig {

namespace pins = ioboard_pins;
using Clock = std::chrono::steady_clock;

namespace {

constexpr std::uint64_t kTickCycles = pins::kCpuFrequency / 1000u; // 1 ms of MCU time
constexpr auto kMaxLag = std::chrono::milliseconds(20);             // pacing gives up catching up

// simavr logs through one process-wide hook; keep its chatter (watchdog messages, "Starting
// atmega328p") off stdout, show errors, everything with DELTAPICK_SIMAVR_VERBOSE=1.
__attribute__((format(printf, 3, 0))) void simavrLogger(avr_t *, const int level, const char *format,
                                                        va_list arguments)
{
    static const bool verbose = std::getenv("DELTAPICK_SIMAVR_VERBOSE") != nullptr;
    if (level > LOG_ERROR && !verbose)
        return;
    std::vfprintf(stderr, format, arguments);
}

void installLogger()
{
    static std::once_flag once;
    std::call_once(once, [] { avr_global_logger_set(&simavrLogger); });
}

std::uint32_t ioctlId(char a, char b, char c, char d)
{
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(a)) << 24)
           | (static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 16)
           | (static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 8)
           | static_cast<std::uint32_t>(static_cast<unsigned char>(d));
}

std::string uniquePortPath()
{
    static std::atomic<int> counter{0};
    const auto name = "deltapick-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
    return (std::filesystem::temp_directory_path() / name).string();
}

void freeFirmware(elf_firmware_t &firmware)
{
    std::free(firmware.flash);
    std::free(firmware.eeprom);
    firmware.flash = nullptr;
    firmware.eeprom = nullptr;
#if ELF_SYMBOLS
    if (firmware.symbol) {
        for (std::uint32_t i = 0; i < firmware.symbolcount; ++i)
            std::free(firmware.symbol[i]);
        std::free(firmware.symbol);
        firmware.symbol = nullptr;
    }
#endif
}

} // namespace

struct SimulatedIoBoard::Impl
{
    enum class Hold { None, Bootloader, PoweredOff, Crashed };

    explicit Impl(SimulatedIoBoardOptions o) : options(std::move(o)) {}

    // ---- configuration (immutable after start) ----
    SimulatedIoBoardOptions options;
    std::string linkPath;
    std::uint64_t edgeCycles = 400;

    // ---- simulator (simulator thread only, after start) ----
    avr_t *avr = nullptr;
    elf_firmware_t firmware{};
    avr_irq_t *uartInput = nullptr;
    avr_irq_t *pinEncoderA = nullptr;
    avr_irq_t *pinEncoderB = nullptr;
    avr_irq_t *pinEStop = nullptr;
    avr_irq_t *pinVacuum = nullptr;
    UartBridge bridge;
    Hold hold = Hold::None;
    Clock::time_point holdUntil;
    bool resetOnOpenPending = false;
    bool xon = true;
    bool encoderTimerActive = false;
    std::uint64_t tickDeadline = 0;  ///< cycle by which the next tick must have run
    std::uint64_t armedAtCycle = 0;
    std::uint64_t paceCycle0 = 0;
    Clock::time_point paceWall0;
    double filteredVolts = 0.0;
    double lastDuty = 0.0;
    QuadratureGenerator encoder;
    std::uint8_t externalMaskB = 0; ///< input pins of port B the rig drives
    std::uint8_t externalValueB = 0;
    std::uint8_t externalMaskD = 0;
    std::uint8_t externalValueD = 0;

    // ---- shared with other threads ----
    std::thread thread;
    std::atomic<bool> stopRequested{false};
    std::atomic<bool> isRunning{false};
    std::atomic<bool> realTime{false};
    std::atomic<bool> requestPending{false};
    mutable std::mutex mutex; // guards the requests and the path strings below
    bool requestReset = false;
    bool requestPowerCycle = false;
    bool requestUnplug = false;
    bool requestUnplugPowerLoss = true;
    bool requestReplug = false;
    std::string ptyPathCopy;
    std::atomic<bool> vacuumPresent{false};
    std::atomic<bool> estopActive{false};
    std::atomic<bool> pulseMode{false};
    std::atomic<bool> inputsDirty{true};
    std::atomic<double> duty{0.0};
    std::atomic<double> volts{0.0};
    std::atomic<bool> relay{false};
    std::atomic<bool> lampOn{false};
    std::atomic<bool> inReset{true};
    std::atomic<bool> isPlugged{false};
    std::atomic<std::uint64_t> resets{0};
    std::atomic<std::uint64_t> watchdogResets{0};
    std::atomic<std::uint64_t> overruns{0};
    std::atomic<std::uint64_t> cycles{0};
    std::atomic<std::uint64_t> lastByteToBoardCycle{0};
    std::atomic<std::uint64_t> lastConveyorChangeCycle{0};

    bool load(std::string *error);
    void run();
    void processRequests();
    void arm();
    void release(std::uint8_t mcusrFlag);
    void enterHold(Hold kind);
    void holdStep();
    void tick();
    void pace();
    void serviceBridge();
    void feedUart();
    void publishOutputs(double dt);
    void driveInputs(bool force);
    void driveLevel(const pins::Pin &pin, avr_irq_t *irq, bool level, bool force);
    avr_irq_t *pinIrq(const pins::Pin &pin) const;
    void setPlugged(bool on);

    static avr_cycle_count_t onTick(avr_t *, avr_cycle_count_t when, void *param);
    static avr_cycle_count_t onEncoderEdge(avr_t *, avr_cycle_count_t when, void *param);
    static void onUartOutput(avr_irq_t *, std::uint32_t value, void *param);
    static void onUartXon(avr_irq_t *, std::uint32_t, void *param);
    static void onUartXoff(avr_irq_t *, std::uint32_t, void *param);
};

avr_irq_t *SimulatedIoBoard::Impl::pinIrq(const pins::Pin &pin) const
{
    return avr_io_getirq(avr, ioctlId('i', 'o', 'g', pin.port), pin.bit);
}

bool SimulatedIoBoard::Impl::load(std::string *error)
{
    const std::string &path = options.firmwarePath;
    if (!std::filesystem::is_regular_file(path)) {
        if (error)
            *error = "IO-board firmware not found: " + path;
        return false;
    }
    installLogger();
    if (elf_read_firmware(path.c_str(), &firmware) != 0) {
        if (error)
            *error = "cannot read the IO-board firmware ELF: " + path;
        return false;
    }
    avr = avr_make_mcu_by_name("atmega328p");
    if (!avr) {
        if (error)
            *error = "libsimavr does not know the atmega328p";
        return false;
    }
    avr_init(avr);
    firmware.frequency = pins::kCpuFrequency; // Arduino ELFs carry no simavr MCU section
    avr_load_firmware(avr, &firmware);
    avr->frequency = pins::kCpuFrequency;
    avr->log = LOG_ERROR;

    const std::uint32_t uart = ioctlId('u', 'a', 'r', '0');
    std::uint32_t flags = 0;
    avr_ioctl(avr, ioctlId('u', 'a', 'g', '0'), &flags);
    flags &= ~static_cast<std::uint32_t>(AVR_UART_FLAG_POLL_SLEEP | AVR_UART_FLAG_STDIO);
    avr_ioctl(avr, ioctlId('u', 'a', 's', '0'), &flags);
    uartInput = avr_io_getirq(avr, uart, UART_IRQ_INPUT);
    avr_irq_register_notify(avr_io_getirq(avr, uart, UART_IRQ_OUTPUT), &Impl::onUartOutput, this);
    avr_irq_register_notify(avr_io_getirq(avr, uart, UART_IRQ_OUT_XON), &Impl::onUartXon, this);
    avr_irq_register_notify(avr_io_getirq(avr, uart, UART_IRQ_OUT_XOFF), &Impl::onUartXoff, this);
    pinEncoderA = pinIrq(pins::kEncoderA);
    pinEncoderB = pinIrq(pins::kEncoderB);
    pinEStop = pinIrq(pins::kEStop);
    pinVacuum = pinIrq(pins::kVacuumSwitch);

    edgeCycles = std::max<std::uint64_t>(
        1, static_cast<std::uint64_t>(std::llround(options.encoderEdgeInterval * pins::kCpuFrequency)));
    if (!bridge.open(linkPath, error))
        return false;
    setPlugged(true);
    return true;
}

void SimulatedIoBoard::Impl::setPlugged(bool on)
{
    isPlugged = on;
    std::lock_guard lock(mutex);
    ptyPathCopy = on ? bridge.slavePath() : std::string();
}

void SimulatedIoBoard::Impl::driveLevel(const pins::Pin &pin, avr_irq_t *irq, bool level, bool force)
{
    // An input pin with its pull-up on is re-driven HIGH by simavr whenever the firmware writes
    // its port: register the level as the pin's external drive so that it wins, then raise it.
    std::uint8_t &mask = pin.port == 'B' ? externalMaskB : externalMaskD;
    std::uint8_t &value = pin.port == 'B' ? externalValueB : externalValueD;
    const auto bit = static_cast<std::uint8_t>(1u << pin.bit);
    mask = static_cast<std::uint8_t>(mask | bit);
    value = static_cast<std::uint8_t>(level ? (value | bit) : (value & ~bit));
    avr_ioport_external_t external{};
    external.name = static_cast<unsigned char>(pin.port) & 0x7Fu; // a 7-bit field
    external.mask = mask;
    external.value = value;
    avr_ioctl(avr, ioctlId('i', 'o', 'p', pin.port), &external);
    if (force) // after a reset the PIN register is clear but simavr still filters the old level
        avr_raise_irq(irq, level ? 0u : 1u);
    avr_raise_irq(irq, level ? 1u : 0u);
}

void SimulatedIoBoard::Impl::driveInputs(bool force)
{
    inputsDirty = false;
    // A closed vacuum switch pulls D8 LOW; an open e-stop chain lets D4 go HIGH.
    driveLevel(pins::kVacuumSwitch, pinVacuum, !vacuumPresent, force);
    driveLevel(pins::kEStop, pinEStop, estopActive, force);
    encoder.setPulseMode(pulseMode);
    const QuadratureGenerator::Levels levels = encoder.levels();
    driveLevel(pins::kEncoderA, pinEncoderA, levels.a, force);
    driveLevel(pins::kEncoderB, pinEncoderB, levels.b, force);
}

void SimulatedIoBoard::Impl::arm()
{
    // Every MCU reset clears simavr's cycle timers: (re-)register ours and restart the pacing.
    avr_cycle_timer_register(avr, kTickCycles, &Impl::onTick, this);
    tickDeadline = avr->cycle + 2 * kTickCycles;
    armedAtCycle = avr->cycle;
    encoderTimerActive = false;
    xon = true;
    paceCycle0 = avr->cycle;
    paceWall0 = Clock::now();
    driveInputs(true);
    inReset = false;
    resets.fetch_add(1);
}

void SimulatedIoBoard::Impl::release(std::uint8_t mcusrFlag)
{
    avr_reset(avr);
    avr->data[pins::kRegMcusr] = mcusrFlag;
    hold = Hold::None;
    arm();
}

void SimulatedIoBoard::Impl::enterHold(Hold kind)
{
    // In reset every pin floats: the outputs drop at once.
    avr_reset(avr);
    hold = kind;
    inReset = true;
    bridge.clearToBoard();
    if (kind == Hold::Bootloader)
        holdUntil = Clock::now()
                    + std::chrono::duration_cast<Clock::duration>(
                        std::chrono::duration<double>(options.bootloaderTime / options.realTimeFactor));
    publishOutputs(0.0);
}

void SimulatedIoBoard::Impl::processRequests()
{
    requestPending = false;
    bool reset = false;
    bool powerCycle = false;
    bool unplug = false;
    bool powerLoss = true;
    bool replug = false;
    {
        std::lock_guard lock(mutex);
        std::swap(reset, requestReset);
        std::swap(powerCycle, requestPowerCycle);
        std::swap(unplug, requestUnplug);
        std::swap(replug, requestReplug);
        powerLoss = requestUnplugPowerLoss;
    }
    if (unplug && bridge.isOpen()) {
        // Power (USB) and data go together; the outputs drop before the PC can notice the hang-up.
        if (powerLoss)
            enterHold(Hold::PoweredOff);
        bridge.close();
        setPlugged(false);
    }
    if (replug && !bridge.isOpen()) {
        std::string error;
        if (bridge.open(linkPath, &error)) {
            setPlugged(true);
            if (hold == Hold::PoweredOff)
                release(pins::kPorf);
        } else {
            std::fprintf(stderr, "SimulatedIoBoard: replug failed: %s\n", error.c_str());
        }
    }
    if (powerCycle && hold != Hold::PoweredOff)
        release(pins::kPorf);
    if (reset && hold != Hold::PoweredOff)
        enterHold(Hold::Bootloader);
    if (inputsDirty && hold == Hold::None)
        driveInputs(false);
}

void SimulatedIoBoard::Impl::serviceBridge()
{
    // A port opened by the PC resets the MCU (DTR), applied by the run loop outside simavr's callbacks.
    if (bridge.service(hold == Hold::None) && options.resetOnOpen)
        resetOnOpenPending = true;
}

void SimulatedIoBoard::Impl::feedUart()
{
    while (xon) {
        const std::optional<std::uint8_t> byte = bridge.popToBoard();
        if (!byte)
            break;
        avr_raise_irq(uartInput, *byte);
        lastByteToBoardCycle = avr->cycle;
    }
}

void SimulatedIoBoard::Impl::publishOutputs(double dt)
{
    const std::uint8_t *data = avr->data;
    const auto bit = [data](std::uint16_t reg, std::uint8_t b) { return (data[reg] & (1u << b)) != 0; };
    Timer0Snapshot timer;
    timer.tccr0a = data[pins::kRegTccr0A];
    timer.tccr0b = data[pins::kRegTccr0B];
    timer.ocr0a = data[pins::kRegOcr0A];
    timer.pinIsOutput = bit(pins::kRegDdrD, pins::kConveyorPwm.bit);
    timer.portBit = bit(pins::kRegPortD, pins::kConveyorPwm.bit);
    const double d = oc0aDuty(timer);
    if (d != lastDuty) {
        lastDuty = d;
        lastConveyorChangeCycle = avr->cycle;
    }
    duty = d;
    const double target = d * options.outputFullScale;
    const double tau = options.outputFilterTimeConstant;
    if (tau <= 0.0)
        filteredVolts = target;
    else
        filteredVolts += (target - filteredVolts) * (1.0 - std::exp(-dt / tau));
    volts = filteredVolts;
    relay = bit(pins::kRegDdrD, pins::kValveRelay.bit) && bit(pins::kRegPortD, pins::kValveRelay.bit);
    lampOn = bit(pins::kRegDdrB, pins::kLamp.bit) && bit(pins::kRegPortB, pins::kLamp.bit);
}

void SimulatedIoBoard::Impl::pace()
{
    const double simSeconds = static_cast<double>(avr->cycle - paceCycle0) / pins::kCpuFrequency;
    const auto target = paceWall0
                        + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(simSeconds / options.realTimeFactor));
    const auto now = Clock::now();
    if (now < target) {
        std::this_thread::sleep_until(target);
    } else if (now - target > kMaxLag) {
        overruns.fetch_add(1);
        paceCycle0 = avr->cycle;
        paceWall0 = now;
    }
}

void SimulatedIoBoard::Impl::tick()
{
    serviceBridge();
    feedUart();
    publishOutputs(1.0e-3);
    cycles = avr->cycle;
    if (!encoderTimerActive && encoder.pending() != 0) {
        encoderTimerActive = true;
        avr_cycle_timer_register(avr, edgeCycles, &Impl::onEncoderEdge, this);
    }
    pace();
}

void SimulatedIoBoard::Impl::holdStep()
{
    serviceBridge();
    resetOnOpenPending = false; // a port opened while in reset changes nothing
    publishOutputs(1.0e-3);
    if (hold == Hold::Bootloader && Clock::now() >= holdUntil) {
        release(pins::kExtrf);
        return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

void SimulatedIoBoard::Impl::run()
{
    if (options.realTimePriority != 0)
        realTime = platform::requestRealTimeScheduling(options.realTimePriority).realTime;
    release(pins::kPorf);
    while (!stopRequested.load(std::memory_order_relaxed)) {
        if (requestPending.load(std::memory_order_relaxed) || inputsDirty.load(std::memory_order_relaxed))
            processRequests();
        if (hold != Hold::None) {
            holdStep();
            continue;
        }
        const int state = avr_run(avr);
        if (state == cpu_Done || state == cpu_Crashed) {
            std::fprintf(stderr, "SimulatedIoBoard: the firmware stopped (simavr state %d)\n", state);
            enterHold(Hold::Crashed);
            continue;
        }
        if (avr->pc == 0 || avr->cycle > tickDeadline || avr->cycle < armedAtCycle) {
            // simavr reset the MCU itself (its watchdog), which dropped our timers. Seen right
            // after the reset (pc back at the reset vector), before the sketch clears MCUSR.
            if ((avr->data[pins::kRegMcusr] & pins::kWdrf) != 0)
                watchdogResets.fetch_add(1);
            arm();
        }
        if (resetOnOpenPending) {
            resetOnOpenPending = false;
            enterHold(Hold::Bootloader);
        }
    }
    isRunning = false;
}

avr_cycle_count_t SimulatedIoBoard::Impl::onTick(avr_t *, avr_cycle_count_t when, void *param)
{
    auto *self = static_cast<Impl *>(param);
    self->tick();
    self->tickDeadline = when + 2 * kTickCycles;
    return when + kTickCycles;
}

avr_cycle_count_t SimulatedIoBoard::Impl::onEncoderEdge(avr_t *, avr_cycle_count_t when, void *param)
{
    auto *self = static_cast<Impl *>(param);
    QuadratureGenerator::Levels levels;
    if (!self->encoder.step(levels)) {
        self->encoderTimerActive = false;
        return 0;
    }
    self->driveLevel(pins::kEncoderA, self->pinEncoderA, levels.a, false);
    self->driveLevel(pins::kEncoderB, self->pinEncoderB, levels.b, false);
    return when + self->edgeCycles;
}

void SimulatedIoBoard::Impl::onUartOutput(avr_irq_t *, std::uint32_t value, void *param)
{
    static_cast<Impl *>(param)->bridge.pushFromBoard(static_cast<std::uint8_t>(value));
}

void SimulatedIoBoard::Impl::onUartXon(avr_irq_t *, std::uint32_t, void *param)
{
    auto *self = static_cast<Impl *>(param);
    self->xon = true;
    self->feedUart();
}

void SimulatedIoBoard::Impl::onUartXoff(avr_irq_t *, std::uint32_t value, void *param)
{
    // simavr raises XOFF with 1 when the UART's input FIFO fills and with 0 (followed by XON) once
    // the firmware finds it empty again.
    if (value != 0)
        static_cast<Impl *>(param)->xon = false;
}

// ---------------------------------------------------------------------------------------------

std::string SimulatedIoBoard::defaultFirmwarePath()
{
    // 1. an explicit override, returned even when missing so that the load error names it;
    // 2. an installed tree relative to the running executable (<prefix>/bin → <prefix>/share);
    // 3. the Debian package's location; 4. the firmware of the build tree this was compiled in.
    if (const char *path = std::getenv("DELTAPICK_IO_BOARD_ELF"); path && *path)
        return path;
    const std::filesystem::path installed = "share/deltapick/firmware/io-board.elf";
    std::error_code ec;
    const auto executable = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        const auto besideExecutable = executable.parent_path().parent_path() / installed;
        if (std::filesystem::is_regular_file(besideExecutable, ec))
            return besideExecutable.string();
    }
    const auto packaged = std::filesystem::path("/usr") / installed;
    if (std::filesystem::is_regular_file(packaged, ec))
        return packaged.string();
    return DELTAPICK_IO_BOARD_ELF_PATH;
}

SimulatedIoBoard::SimulatedIoBoard(SimulatedIoBoardOptions options)
    : m_impl(std::make_unique<Impl>(std::move(options)))
{
    if (m_impl->options.firmwarePath.empty())
        m_impl->options.firmwarePath = defaultFirmwarePath();
    if (!(m_impl->options.realTimeFactor > 0.0))
        m_impl->options.realTimeFactor = 1.0;
    m_impl->linkPath = m_impl->options.portPath.empty() ? uniquePortPath() : m_impl->options.portPath;
}

SimulatedIoBoard::~SimulatedIoBoard()
{
    stop();
    if (m_impl->avr) {
        avr_terminate(m_impl->avr);
        std::free(m_impl->avr);
        m_impl->avr = nullptr;
    }
    freeFirmware(m_impl->firmware);
}

bool SimulatedIoBoard::start(std::string *error)
{
    Impl &d = *m_impl;
    if (d.isRunning) {
        if (error)
            *error = "already running";
        return false;
    }
    if (!d.avr && !d.load(error))
        return false;
    if (!d.bridge.isOpen()) {
        if (!d.bridge.open(d.linkPath, error))
            return false;
        d.setPlugged(true);
    }
    d.resetOnOpenPending = false;
    d.stopRequested = false;
    d.isRunning = true;
    d.thread = std::thread([&d] { d.run(); });
    return true;
}

void SimulatedIoBoard::stop()
{
    Impl &d = *m_impl;
    if (!d.thread.joinable())
        return;
    d.stopRequested = true;
    d.thread.join();
    d.bridge.close();
    d.setPlugged(false);
    d.inReset = true;
}

bool SimulatedIoBoard::running() const
{
    return m_impl->isRunning;
}

bool SimulatedIoBoard::realTime() const
{
    return m_impl->realTime;
}

std::string SimulatedIoBoard::portPath() const
{
    return m_impl->linkPath;
}

std::string SimulatedIoBoard::ptyDevicePath() const
{
    std::lock_guard lock(m_impl->mutex);
    return m_impl->ptyPathCopy;
}

double SimulatedIoBoard::conveyorDuty() const
{
    return m_impl->duty;
}

double SimulatedIoBoard::conveyorSetpointVolts() const
{
    return m_impl->volts;
}

bool SimulatedIoBoard::valveRelay() const
{
    return m_impl->relay;
}

bool SimulatedIoBoard::lamp() const
{
    return m_impl->lampOn;
}

bool SimulatedIoBoard::inReset() const
{
    return m_impl->inReset;
}

void SimulatedIoBoard::setVacuumSwitch(bool vacuumPresent)
{
    m_impl->vacuumPresent = vacuumPresent;
    m_impl->inputsDirty = true;
}

void SimulatedIoBoard::setEStop(bool active)
{
    m_impl->estopActive = active;
    m_impl->inputsDirty = true;
}

void SimulatedIoBoard::addEncoderCounts(std::int64_t counts)
{
    m_impl->encoder.add(counts);
}

std::int64_t SimulatedIoBoard::pendingEncoderCounts() const
{
    return m_impl->encoder.pending();
}

void SimulatedIoBoard::setEncoderPulseMode(bool on)
{
    m_impl->pulseMode = on;
    m_impl->inputsDirty = true;
}

void SimulatedIoBoard::resetBoard()
{
    std::lock_guard lock(m_impl->mutex);
    m_impl->requestReset = true;
    m_impl->requestPending = true;
}

void SimulatedIoBoard::powerCycle()
{
    std::lock_guard lock(m_impl->mutex);
    m_impl->requestPowerCycle = true;
    m_impl->requestPending = true;
}

void SimulatedIoBoard::unplug(bool powerLoss)
{
    std::lock_guard lock(m_impl->mutex);
    m_impl->requestUnplug = true;
    m_impl->requestUnplugPowerLoss = powerLoss;
    m_impl->requestPending = true;
}

void SimulatedIoBoard::replug()
{
    std::lock_guard lock(m_impl->mutex);
    m_impl->requestReplug = true;
    m_impl->requestPending = true;
}

bool SimulatedIoBoard::plugged() const
{
    return m_impl->isPlugged;
}

void SimulatedIoBoard::injectNoiseToBoard(int bytes)
{
    m_impl->bridge.injectNoiseToBoard(bytes);
}

void SimulatedIoBoard::injectNoiseFromBoard(int bytes)
{
    m_impl->bridge.injectNoiseFromBoard(bytes);
}

SimulatedIoBoard::Stats SimulatedIoBoard::stats() const
{
    const Impl &d = *m_impl;
    Stats s;
    s.resets = d.resets;
    s.watchdogResets = d.watchdogResets;
    const UartBridge::Counters &uart = d.bridge.counters();
    s.bytesToBoard = uart.toBoard;
    s.bytesFromBoard = uart.fromBoard;
    s.droppedToBoard = uart.droppedToBoard;
    s.droppedFromBoard = uart.droppedFromBoard;
    s.overruns = d.overruns;
    s.simulatedTime = static_cast<double>(d.cycles.load()) / pins::kCpuFrequency;
    s.lastByteToBoardAt = static_cast<double>(d.lastByteToBoardCycle.load()) / pins::kCpuFrequency;
    s.lastConveyorChangeAt = static_cast<double>(d.lastConveyorChangeCycle.load()) / pins::kCpuFrequency;
    return s;
}

} // namespace deltapick::rig
