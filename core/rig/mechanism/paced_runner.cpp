#include "core/rig/mechanism/paced_runner.h"

#include "core/platform/thread_scheduling.h"

#include <time.h>

#include <cerrno>
#include <cmath>

namespace deltapick::rig {

namespace {

constexpr std::int64_t kNanosPerSecond = 1'000'000'000;

std::int64_t nowNanos()
{
    timespec ts{};
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return std::int64_t(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

void sleepUntil(std::int64_t deadline)
{
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(deadline / kNanosPerSecond);
    ts.tv_nsec = static_cast<long>(deadline % kNanosPerSecond);
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
    }
}

} // namespace

PacedRunner::PacedRunner(const PacedRunnerOptions &options)
    : m_options(options)
{
    if (!std::isfinite(m_options.period) || m_options.period <= 0.0)
        m_options.period = 1.0e-3;
    if (!std::isfinite(m_options.realTimeFactor) || m_options.realTimeFactor <= 0.0)
        m_options.realTimeFactor = 1.0;
    if (m_options.maxCatchUpSteps < 1)
        m_options.maxCatchUpSteps = 1;
    if (!std::isfinite(m_options.holdOffThreshold) || m_options.holdOffThreshold <= 0.0)
        m_options.holdOffThreshold = 0.025;
}

PacedRunner::~PacedRunner()
{
    stop();
}

bool PacedRunner::start(StepFunction step)
{
    if (!step || m_thread.joinable())
        return false;
    m_stop = false;
    m_steps = 0;
    m_overruns = 0;
    m_lostNanos = 0;
    m_maxLagNanos = 0;
    m_holdOffs = 0;
    m_lastHoldOffNanos = 0;
    m_achievedFactor = 0.0;
    m_realTime = false;
    m_dueNanos = nowNanos();
    m_running = true;
    m_thread = std::thread(&PacedRunner::run, this, std::move(step));
    return true;
}

void PacedRunner::stop()
{
    m_stop = true;
    if (m_thread.joinable())
        m_thread.join();
    m_running = false;
}

void PacedRunner::run(StepFunction step)
{
    if (!m_options.freeRunning && m_options.realTimePriority != 0)
        m_realTime = platform::requestRealTimeScheduling(m_options.realTimePriority).realTime;
    const auto wallPeriod = static_cast<std::int64_t>(
        std::llround(m_options.period / m_options.realTimeFactor * double(kNanosPerSecond)));
    const auto holdOffThreshold = static_cast<std::int64_t>(std::llround(m_options.holdOffThreshold * double(kNanosPerSecond)));
    bool heldOff = false; // inside a hold-off episode (lag above the threshold)
    const std::int64_t start = nowNanos();
    std::int64_t scheduleStart = start;
    std::uint64_t scheduled = 0; // steps released since scheduleStart
    std::uint64_t done = 0;
    while (!m_stop.load(std::memory_order_relaxed)) {
        if (!m_options.freeRunning) {
            const std::int64_t deadline = scheduleStart + std::int64_t(scheduled) * wallPeriod;
            const std::int64_t now = nowNanos();
            const std::int64_t lag = now - deadline;
            if (lag <= 0)
                sleepUntil(deadline);
            else if (lag > m_maxLagNanos.load(std::memory_order_relaxed))
                m_maxLagNanos.store(lag, std::memory_order_relaxed);
            if (lag > holdOffThreshold) {
                if (!heldOff) {
                    heldOff = true;
                    m_lastHoldOffNanos.store(lag, std::memory_order_relaxed);
                    m_holdOffs.fetch_add(1, std::memory_order_release);
                } else if (lag > m_lastHoldOffNanos.load(std::memory_order_relaxed)) {
                    m_lastHoldOffNanos.store(lag, std::memory_order_relaxed);
                }
            } else {
                heldOff = false;
            }
            if (now >= deadline && now - deadline > std::int64_t(m_options.maxCatchUpSteps) * wallPeriod) {
                m_overruns.fetch_add(1, std::memory_order_relaxed);
                m_lostNanos.fetch_add(now - deadline, std::memory_order_relaxed);
                scheduleStart = now;
                scheduled = 0;
            }
            m_dueNanos.store(scheduleStart + std::int64_t(scheduled) * wallPeriod, std::memory_order_relaxed);
            ++scheduled;
        } else {
            m_dueNanos.store(nowNanos(), std::memory_order_relaxed);
        }
        const bool more = step();
        ++done;
        m_steps.store(done, std::memory_order_relaxed);
        const std::int64_t elapsed = nowNanos() - start;
        if (elapsed > 0)
            m_achievedFactor.store(double(done) * m_options.period * double(kNanosPerSecond) / double(elapsed),
                                   std::memory_order_relaxed);
        if (!more)
            break;
    }
    m_running = false;
}

} // namespace deltapick::rig
