#pragma once
/// Configuration of one simulated Kinco FD422: identity, drive train, control and alarm tuning, the
/// power-up parameter values and the Modbus refusal policy where Kinco's behaviour is not confirmed.

#include "core/modbus/pdu.h"
#include "core/rig/drive/drive_alarms.h"
#include "core/rig/drive/drive_train_params.h"
#include "core/rig/drive/speed_loop.h"

#include <cstdint>

namespace deltapick::rig {

/// How the register server refuses requests. Defaults are what a standard Modbus slave sends; every
/// choice marked [U] is not confirmed for the FD422 (docs/virtual-drives.md, "Exception policy").
struct RegisterPolicy
{
    /// Function code byte of exception replies. Standard (fc | 0x80) by default, which Qt and mbpoll
    /// decode; KincoManual sends 0x81 for FC 0x03 as the manuals print it (Qt 6.4 then times out).
    modbus::ExceptionStyle exceptionStyle = modbus::ExceptionStyle::Standard;
    /// Address in a gap of the table (Modbus: 0x02 illegal data address).
    modbus::ExceptionCode unknownAddress = modbus::ExceptionCode::IllegalDataAddress;
    /// Write to a read-only object [U]: 0x02 by default (the address is not writable).
    modbus::ExceptionCode readOnlyWrite = modbus::ExceptionCode::IllegalDataAddress;
    /// [U] Answer writes to read-only objects normally and ignore them, instead of refusing.
    bool acknowledgeReadOnlyWrites = false;
    /// [U] Allow reading or writing one word of a 32-bit object (FC 0x06 to 0x6F00, a 1-register read
    /// of 0x3700). Refused with `unknownAddress` by default: the register map has no block access.
    bool allowPartialObjectAccess = false;
    /// A value the object does not take (mode 7, invert 2, store 5) [U]: 0x03 illegal data value.
    modbus::ExceptionCode invalidValue = modbus::ExceptionCode::IllegalDataValue;
    /// [U] Read-back of operation mode −3: 0xFFFD (sign-extended) or 0x00FD.
    bool signExtendOperationMode = true;
};

/// Parameter values at power-up (the drive's EEPROM), in engineering units.
struct DriveParameterDefaults
{
    double maxSpeedRpm = 0.0;              ///< 0x6080 [rpm]; 0 = the motor's max speed
    double profileSpeedRpm = 1000.0;       ///< 0x6081 [rpm] (assumption)
    double profileAcceleration = 100.0;    ///< 0x6083 [rps/s] (assumption: 0 → 3000 rpm in 0.5 s)
    double profileDeceleration = 100.0;    ///< 0x6084 [rps/s] (assumption)
    double quickStopDeceleration = 500.0;  ///< 0x6085 [rps/s] (assumption)
    std::uint32_t maxFollowingError = 10000; ///< 0x6065 [increments] (assumption: one motor turn)
    bool invertDirection = false;          ///< 0x607E
};

struct SimulatedKincoDriveConfig
{
    std::uint8_t unitId = 1;                        ///< Modbus station id, 1..247 (Kinco default 1)
    DriveTrainParams train = kincoSme80sWithApex50();
    double drivePeakCurrent = 21.0;                 ///< FD422 peak current [A] for the current register (assumption)
    SpeedLoopParams speedLoop;
    AlarmParams alarms;
    double positionGain = 50.0;                     ///< profile position loop Kpp [1/s] (assumption)
    double speedWindowRpm = 10.0;                   ///< velocity mode "target reached" window [rpm]
    std::uint32_t positionWindow = 100;             ///< profile position "target reached" window [increments]
    double standstillRpm = 2.0;                     ///< quick stop ends below this speed [rpm]
    bool quickStopHolds = false;                    ///< stay in quick stop active holding 0 (DS402 option 6) [U]
    DriveParameterDefaults parameters;
    RegisterPolicy registers;
};

} // namespace deltapick::rig
