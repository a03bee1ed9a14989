#pragma once
// A virtual rig plus DeltaPick's motion controller in its worker thread, connected over the rig's
// pseudo-terminals exactly as the application connects to real drives.
#include "core/control/motion_thread.h"
#include "core/motion/path.h"
#include "core/motion/path_trajectory.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QSignalSpy>
#include <QTest>

#include <memory>

namespace deltapick::testing {

struct RigFixture
{
    explicit RigFixture(rig::VirtualRigConfig rigConfig = {}, control::MotionConfig motion = {})
    {
        rigConfig.withCell = false;
        rig = std::make_unique<rig::VirtualRig>(rigConfig);
        std::string why;
        ok = rig->start(&why);
        if (!ok) {
            error = QString::fromStdString(why);
            return;
        }
        motion.geometry = rigConfig.geometry;
        motion.buses = rig->driveBusConfigs(30);
        thread = std::make_unique<control::MotionThread>(motion);
        thread->start();
        controller = thread->controller();
    }
    ~RigFixture()
    {
        thread.reset();
        rig.reset();
    }

    /// Waits (processing events) until the controller reaches `state`, at most `ms`.
    bool waitFor(control::MotionState state, int ms = 5000)
    {
        return QTest::qWaitFor([&] { return stateNow() == state; }, ms);
    }
    control::MotionState stateNow()
    {
        control::MotionState s{};
        QMetaObject::invokeMethod(controller, [&] { s = controller->state(); }, Qt::BlockingQueuedConnection);
        return s;
    }
    /// connect → reference at the rig's power-up pose → enable.
    bool bringUp()
    {
        thread->invoke([](control::MotionController &c) { c.connectDrives(); });
        if (!waitFor(control::MotionState::Connected))
            return false;
        const kinematics::Pose home = rig->initialPose();
        thread->invoke([home](control::MotionController &c) {
            c.referenceAt(home);
            c.enableDrives();
        });
        return waitFor(control::MotionState::Enabled);
    }
    std::shared_ptr<const motion::Trajectory> line(const kinematics::Pose &from, const kinematics::Pose &to, double seconds)
    {
        auto path = std::make_shared<motion::LinePath>(from, to);
        auto t = motion::PathTrajectory::withLaw(path, motion::MotionLaw::Polynomial345, seconds);
        return t ? std::make_shared<motion::PathTrajectory>(t.value()) : nullptr;
    }

    std::unique_ptr<rig::VirtualRig> rig;
    std::unique_ptr<control::MotionThread> thread;
    control::MotionController *controller = nullptr;
    bool ok = false;
    QString error;
};

} // namespace deltapick::testing
