#include "core/headless/rehearsal_config.h"

#include "core/drives/kinco_units.h"

namespace deltapick::headless {

config::AppConfig rehearsalConfig(const rig::VirtualRig &rig, int replyTimeoutMs)
{
    config::AppConfig c = config::defaultConfig();
    c.devices = config::DeviceMode::Hardware;
    c.geometry = rig.config().geometry;
    c.buses = rig.driveBusConfigs(replyTimeoutMs);
    const kinematics::IkResult home = kinematics::DeltaKinematics(c.geometry).inverseChecked(rig.initialPose());
    for (auto &bus : c.buses)
        for (auto &d : bus.drives)
            d.zeroOffset = -drives::kinco::jointAngleToIncrements(double(d.direction) * home.joints[d.joint], d.gearRatio,
                                                                  d.encoderResolution);
    if (!rig.ioBoardPortPath().empty())
        c.ioBoard.portName = QString::fromStdString(rig.ioBoardPortPath());
    return c;
}

} // namespace deltapick::headless
