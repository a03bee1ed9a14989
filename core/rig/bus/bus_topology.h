#pragma once
/// How the simulated drives are wired to the PC: all on one RS485 bus (multi-drop, the paper's setup),
/// or each drive on its own bus (one USB-RS485 adapter per drive: the four queues run in parallel).

#include "core/modbus/slave_device.h"
#include "core/rig/bus/rtu_bus_server.h"

#include <memory>
#include <string>
#include <vector>

namespace deltapick::rig {

enum class BusTopology {
    SharedBus,   ///< one pseudo-terminal, every drive on it, dispatched by unit id
    BusPerDrive, ///< one pseudo-terminal per drive
};

/// Builds (not started) RTU buses for `devices` from the template `base`. With `linkPrefix`, bus i
/// gets the symlink linkPrefix + i ("…0" for the shared bus); otherwise base.linkPath is used for a
/// shared bus and no links for per-drive buses. Per-drive buses get seeds base.seed + i.
[[nodiscard]] std::vector<std::unique_ptr<RtuBusServer>>
makeRtuBuses(const std::vector<std::shared_ptr<modbus::SlaveDevice>> &devices, BusTopology topology,
             const RtuBusConfig &base, const std::string &linkPrefix = {});

} // namespace deltapick::rig
