// DeltaPick IO board: Arduino Uno (ATmega328P, 16 MHz) firmware.
//
// This sketch only touches the hardware: pins, Timer0 PWM, the encoder interrupts, the UART and the
// MCU watchdog. Everything the board decides (protocol, link watchdog, trip latch, debouncing,
// lamp) lives in io_board_logic.cpp, which is also built and tested on the PC.
// Protocol: docs/io-board-protocol.md. Wiring: docs/io-board-wiring.md.
//
// Pins
//   D2  encoder A (INT0, pull-up)          D6  conveyor set-point PWM (OC0A, 976.6 Hz fast PWM)
//   D3  encoder B (INT1, pull-up)          D7  vacuum valve relay (HIGH = energised)
//   D4  e-stop input (pull-up, HIGH = stop) D8  vacuum switch (pull-up, LOW = vacuum present)
//   D13 run/fault lamp (and the on-board LED)
//
// Functions are declared before use: the CMake build compiles this file as plain C++.

#include <avr/io.h>
#include <avr/wdt.h>
#include <util/atomic.h>

#include "io_board_logic.h"

#ifndef IO_BOARD_RELAY_ACTIVE_LOW
#define IO_BOARD_RELAY_ACTIVE_LOW 0 // 1 for relay modules that energise on a LOW input
#endif

namespace {

const uint8_t kPinEncoderA = 2;
const uint8_t kPinEncoderB = 3;
const uint8_t kPinEStop = 4;
const uint8_t kPinConveyorPwm = 6;
const uint8_t kPinValve = 7;
const uint8_t kPinVacuumSwitch = 8;
const uint8_t kPinLamp = 13;
const uint32_t kBaudRate = 115200;

// x4 quadrature decoding: index = previous AB << 2 | new AB, with A in bit 0 and B in bit 1.
// A leading B counts up; impossible double steps count nothing.
const int8_t kQuadratureStep[16] = {0, +1, -1, 0, -1, 0, 0, +1, +1, 0, 0, -1, 0, -1, +1, 0};

volatile int32_t g_encoderCount = 0;
volatile uint8_t g_encoderState = 0;
volatile bool g_encoderPulseMode = false;

class SerialSink final : public iofw::Sink
{
public:
    void write(const char *data, uint8_t length) override
    {
        Serial.write(reinterpret_cast<const uint8_t *>(data), length);
    }
};

SerialSink g_sink;
iofw::BoardLogic g_logic(g_sink);
uint16_t g_appliedPwm = 0xFFFF;

uint8_t encoderPins()
{
    return static_cast<uint8_t>((PIND >> PIND2) & 0x03); // A = PD2 (bit 0), B = PD3 (bit 1)
}

void encoderEdge(bool fromA)
{
    const uint8_t ab = encoderPins();
    if (g_encoderPulseMode) {
        if (fromA && (ab & 0x01) != 0)
            ++g_encoderCount;
    } else {
        g_encoderCount += kQuadratureStep[(g_encoderState << 2) | ab];
    }
    g_encoderState = ab;
}

iofw::ResetCause resetCause(uint8_t mcusr)
{
    if (mcusr & _BV(WDRF))
        return iofw::ResetCause::Watchdog;
    if (mcusr & _BV(BORF))
        return iofw::ResetCause::BrownOut;
    if (mcusr & _BV(EXTRF))
        return iofw::ResetCause::External;
    if (mcusr & _BV(PORF))
        return iofw::ResetCause::PowerOn;
    return iofw::ResetCause::Unknown; // the Uno's stock bootloader clears MCUSR
}

iofw::Inputs readInputs()
{
    iofw::Inputs inputs;
    inputs.vacuumPresent = digitalRead(kPinVacuumSwitch) == LOW;
    inputs.estopActive = digitalRead(kPinEStop) == HIGH;
    ATOMIC_BLOCK(ATOMIC_RESTORESTATE)
    {
        inputs.encoderCount = g_encoderCount;
    }
    return inputs;
}

// counts/256 duty on OC0A: 0 and 256 drive the pin statically, as fast PWM cannot reach 0 %.
void applyPwm(uint16_t counts)
{
    if (counts == g_appliedPwm)
        return;
    g_appliedPwm = counts;
    if (counts == 0 || counts >= iofw::Outputs::kPwmFullScale) {
        TCCR0A &= static_cast<uint8_t>(~_BV(COM0A1));
        digitalWrite(kPinConveyorPwm, counts == 0 ? LOW : HIGH);
    } else {
        OCR0A = static_cast<uint8_t>(counts - 1);
        TCCR0A |= _BV(COM0A1);
    }
}

void applyOutputs(const iofw::Outputs &outputs)
{
    applyPwm(outputs.pwmCounts);
    const bool relayHigh = IO_BOARD_RELAY_ACTIVE_LOW ? !outputs.valve : outputs.valve;
    digitalWrite(kPinValve, relayHigh ? HIGH : LOW);
    digitalWrite(kPinLamp, outputs.lamp ? HIGH : LOW);
}

} // namespace

// MCUSR survives only until the first instructions: read and clear it, and stop a watchdog left
// running by a watchdog reset, before the C runtime starts (avr-libc FAQ "How do I disable the
// watchdog on reset?").
uint8_t g_mcusr __attribute__((section(".noinit")));
void captureResetCause() __attribute__((naked, used, section(".init3")));
void captureResetCause()
{
    g_mcusr = MCUSR;
    MCUSR = 0;
    wdt_disable();
}

ISR(INT0_vect)
{
    encoderEdge(true);
}

ISR(INT1_vect)
{
    encoderEdge(false);
}

void setup()
{
    // Safe outputs first: conveyor stopped, relay released, lamp off.
    digitalWrite(kPinConveyorPwm, LOW);
    pinMode(kPinConveyorPwm, OUTPUT);
    digitalWrite(kPinValve, IO_BOARD_RELAY_ACTIVE_LOW ? HIGH : LOW);
    pinMode(kPinValve, OUTPUT);
    pinMode(kPinLamp, OUTPUT);
    pinMode(kPinEStop, INPUT_PULLUP);
    pinMode(kPinVacuumSwitch, INPUT_PULLUP);
    pinMode(kPinEncoderA, INPUT_PULLUP);
    pinMode(kPinEncoderB, INPUT_PULLUP);

    g_encoderState = encoderPins();
    EICRA = _BV(ISC00) | _BV(ISC10); // INT0 and INT1 on any change
    EIFR = _BV(INTF0) | _BV(INTF1);
    EIMSK = _BV(INT0) | _BV(INT1);

    Serial.begin(kBaudRate);
    wdt_enable(WDTO_250MS);
    const uint32_t now = millis();
    g_logic.begin(resetCause(g_mcusr), now, readInputs());
    applyOutputs(g_logic.outputs());
}

void loop()
{
    if (g_logic.feedHardwareWatchdog())
        wdt_reset();
    while (Serial.available() > 0)
        g_logic.receive(static_cast<uint8_t>(Serial.read()), millis());
    g_logic.update(millis(), readInputs());
    g_encoderPulseMode = g_logic.config().encoderMode == iofw::EncoderMode::Pulse;
    applyOutputs(g_logic.outputs());
}
