#pragma once
/// A hardware configuration ("devices": "hardware") for a running virtual rig: its geometry, its
/// pseudo-terminals as the drive buses and the IO board's port, and the zero offsets an integrator
/// would take with the robot on its home fixture (the rig's encoders read 0 at its initial pose).
/// `deltapick-rig --write-config FILE` writes it, so the hardware path of DeltaPick can be rehearsed,
/// and tested, against the rig exactly as against a real cell.

#include "core/config/app_config.h"
#include "core/rig/assembly/virtual_rig.h"

namespace deltapick::headless {

/// `replyTimeoutMs`: the drives' reply timeout on the buses (the rig shares the PC: 50 ms).
[[nodiscard]] config::AppConfig rehearsalConfig(const rig::VirtualRig &rig, int replyTimeoutMs = 50);

} // namespace deltapick::headless
