#pragma once
/// Drives on a test bench: each SimulatedKincoDrive paired with its SingleJointPlant, stepped together
/// at a fixed period (1 ms by default) by one std::thread paced on CLOCK_MONOTONIC absolute deadlines.
/// This is the "drives only" rig mode and the plant thread of the drive tests.
///
/// Pacing: if the thread falls behind (a loaded machine) it catches up with up to 20 extra steps, then
/// drops the backlog; simulatedTime() is the exact sum of steps, so plant time may lag wall time then.
///
/// Thread-safety: addAxis() before start(); everything else from any thread. The bench mutex guards
/// the plants and is held for one step of all axes; each drive has its own mutex inside (lock order:
/// bench, then drive; bus threads take only the drive's).

#include "core/rig/drive/simulated_kinco_drive.h"
#include "core/rig/drive/single_joint_plant.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace deltapick::rig {

class DriveBench
{
public:
    explicit DriveBench(std::chrono::nanoseconds period = std::chrono::milliseconds(1));
    ~DriveBench();
    DriveBench(const DriveBench &) = delete;
    DriveBench &operator=(const DriveBench &) = delete;

    /// Adds an axis; returns its index. Only while stopped.
    std::size_t addAxis(std::shared_ptr<SimulatedKincoDrive> drive, const SingleJointPlantParams &plant);

    /// One period for every axis: drive.update(), then plant.step() with the drive's joint torque.
    void step();
    /// `count` steps at once (deterministic tests without the thread).
    void run(std::size_t count);

    void start();
    /// Stops and joins the thread (bounded by one period).
    void stop();
    [[nodiscard]] bool isRunning() const { return m_thread.joinable(); }

    struct AxisState
    {
        double angle = 0.0;       ///< [rad]
        double velocity = 0.0;    ///< [rad/s]
        double motorTorque = 0.0; ///< [N·m]
        double jointTorque = 0.0; ///< [N·m]
    };
    [[nodiscard]] AxisState axisState(std::size_t index) const;
    [[nodiscard]] std::size_t axisCount() const;
    [[nodiscard]] std::shared_ptr<SimulatedKincoDrive> drive(std::size_t index) const;
    void setLoadTorque(std::size_t index, double torque);
    /// Steps done, and the plant time they add up to [s].
    [[nodiscard]] std::uint64_t stepCount() const { return m_steps.load(); }
    [[nodiscard]] double simulatedTime() const;
    [[nodiscard]] std::chrono::nanoseconds period() const { return m_period; }

private:
    struct Axis
    {
        std::shared_ptr<SimulatedKincoDrive> drive;
        SingleJointPlant plant;
        AxisState last;
    };
    void stepLocked();
    void threadMain();

    const std::chrono::nanoseconds m_period;
    mutable std::mutex m_mutex;
    std::vector<Axis> m_axes;
    std::atomic<std::uint64_t> m_steps{0};
    std::atomic<bool> m_stop{false};
    std::thread m_thread;
};

} // namespace deltapick::rig
