#include "core/rig/bus/bus_topology.h"

namespace deltapick::rig {

std::vector<std::unique_ptr<RtuBusServer>> makeRtuBuses(const std::vector<std::shared_ptr<modbus::SlaveDevice>> &devices,
                                                        BusTopology topology, const RtuBusConfig &base,
                                                        const std::string &linkPrefix)
{
    std::vector<std::unique_ptr<RtuBusServer>> buses;
    if (topology == BusTopology::SharedBus) {
        RtuBusConfig config = base;
        if (!linkPrefix.empty())
            config.linkPath = linkPrefix + "0";
        auto bus = std::make_unique<RtuBusServer>(config);
        for (const auto &device : devices)
            bus->addDevice(device);
        buses.push_back(std::move(bus));
        return buses;
    }
    for (std::size_t i = 0; i < devices.size(); ++i) {
        RtuBusConfig config = base;
        config.seed = base.seed + i;
        config.linkPath = linkPrefix.empty() ? std::string{} : linkPrefix + std::to_string(i);
        auto bus = std::make_unique<RtuBusServer>(config);
        bus->addDevice(devices[i]);
        buses.push_back(std::move(bus));
    }
    return buses;
}

} // namespace deltapick::rig
