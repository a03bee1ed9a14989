#pragma once
/// The transaction batches the controller sends to one bus: the cyclic read and write, and the
/// DS402 device-control sequences (drives-modbus.md: enable, disable, quick stop, fault reset).

#include "core/drivebus/transaction.h"
#include "core/drivebus/bus_config.h"

#include <Eigen/Core>

namespace deltapick::control {

/// Position of every drive, plus the statusword of drive `statusDrive` (−1: none).
[[nodiscard]] drivebus::TransactionBatch cyclicReadBatch(const drivebus::DriveBusConfig &bus, int statusDrive);
/// Target velocity of every drive from the joint velocity commands [rad/s] (indexed by joint).
[[nodiscard]] drivebus::TransactionBatch cyclicWriteBatch(const drivebus::DriveBusConfig &bus,
                                                          const Eigen::Vector4d &jointVelocity);
/// Zero speed, fault reset edge, shutdown, operation mode, enable operation — for every drive.
[[nodiscard]] drivebus::TransactionBatch enableBatch(const drivebus::DriveBusConfig &bus);
/// Statusword and error state of every drive (checks the outcome of a sequence).
[[nodiscard]] drivebus::TransactionBatch statusBatch(const drivebus::DriveBusConfig &bus);
/// Zero speed then controlword `controlword` for every drive (0x06 disable, 0x0B quick stop).
[[nodiscard]] drivebus::TransactionBatch controlwordBatch(const drivebus::DriveBusConfig &bus, std::uint16_t controlword);
/// Quick stop then disable: the e-stop sequence.
[[nodiscard]] drivebus::TransactionBatch emergencyBatch(const drivebus::DriveBusConfig &bus);
/// Fault reset edge (0x00 then 0x80) then shutdown (0x06) for every drive.
[[nodiscard]] drivebus::TransactionBatch faultResetBatch(const drivebus::DriveBusConfig &bus);

} // namespace deltapick::control
