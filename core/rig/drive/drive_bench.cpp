#include "core/rig/drive/drive_bench.h"

#include <stdexcept>
#include <time.h>

namespace deltapick::rig {

namespace {

constexpr int kMaxCatchUpSteps = 20;

timespec toTimespec(std::chrono::nanoseconds t)
{
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(t.count() / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(t.count() % 1'000'000'000);
    return ts;
}

std::chrono::nanoseconds monotonicNow()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::chrono::seconds(ts.tv_sec) + std::chrono::nanoseconds(ts.tv_nsec);
}

} // namespace

DriveBench::DriveBench(std::chrono::nanoseconds period)
    : m_period(period)
{
    if (period <= std::chrono::nanoseconds::zero())
        throw std::invalid_argument("DriveBench: period must be > 0");
}

DriveBench::~DriveBench()
{
    stop();
}

std::size_t DriveBench::addAxis(std::shared_ptr<SimulatedKincoDrive> drive, const SingleJointPlantParams &plant)
{
    if (isRunning())
        throw std::logic_error("DriveBench::addAxis while running");
    if (!drive)
        throw std::invalid_argument("DriveBench::addAxis: no drive");
    const std::lock_guard lock(m_mutex);
    m_axes.push_back(Axis{std::move(drive), SingleJointPlant(plant), {}});
    m_axes.back().last.angle = plant.initialAngle;
    m_axes.back().last.velocity = plant.initialVelocity;
    return m_axes.size() - 1;
}

void DriveBench::stepLocked()
{
    const double dt = std::chrono::duration<double>(m_period).count();
    for (Axis &axis : m_axes) {
        const double motorTorque = axis.drive->update(dt, axis.plant.feedback());
        const double jointTorque = axis.drive->jointTorque();
        axis.plant.step(dt, jointTorque);
        axis.last = {axis.plant.angle(), axis.plant.velocity(), motorTorque, jointTorque};
    }
    m_steps.fetch_add(1);
}

void DriveBench::step()
{
    const std::lock_guard lock(m_mutex);
    stepLocked();
}

void DriveBench::run(std::size_t count)
{
    const std::lock_guard lock(m_mutex);
    for (std::size_t i = 0; i < count; ++i)
        stepLocked();
}

void DriveBench::start()
{
    if (isRunning())
        return;
    m_stop = false;
    m_thread = std::thread([this] { threadMain(); });
}

void DriveBench::stop()
{
    if (!isRunning())
        return;
    m_stop = true;
    m_thread.join();
}

void DriveBench::threadMain()
{
    std::chrono::nanoseconds deadline = monotonicNow();
    while (!m_stop.load()) {
        deadline += m_period;
        const timespec ts = toTimespec(deadline);
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
        }
        step();
        // Catch up a short backlog; drop a long one rather than burst.
        int catchUp = 0;
        while (monotonicNow() > deadline + m_period && catchUp < kMaxCatchUpSteps && !m_stop.load()) {
            deadline += m_period;
            step();
            ++catchUp;
        }
        if (monotonicNow() > deadline + m_period)
            deadline = monotonicNow();
    }
}

DriveBench::AxisState DriveBench::axisState(std::size_t index) const
{
    const std::lock_guard lock(m_mutex);
    return m_axes.at(index).last;
}

std::size_t DriveBench::axisCount() const
{
    const std::lock_guard lock(m_mutex);
    return m_axes.size();
}

std::shared_ptr<SimulatedKincoDrive> DriveBench::drive(std::size_t index) const
{
    const std::lock_guard lock(m_mutex);
    return m_axes.at(index).drive;
}

void DriveBench::setLoadTorque(std::size_t index, double torque)
{
    const std::lock_guard lock(m_mutex);
    m_axes.at(index).plant.setLoadTorque(torque);
}

double DriveBench::simulatedTime() const
{
    return static_cast<double>(m_steps.load()) * std::chrono::duration<double>(m_period).count();
}

} // namespace deltapick::rig
