#include "core/vision/capture_worker.h"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace deltapick::vision {

namespace {

bool identicalImages(const cv::Mat &a, const cv::Mat &b)
{
    if (a.empty() || b.empty() || a.size() != b.size() || a.type() != b.type())
        return false;
    const std::size_t rowBytes = std::size_t(a.cols) * a.elemSize();
    for (int r = 0; r < a.rows; ++r)
        if (std::memcmp(a.ptr(r), b.ptr(r), rowBytes) != 0)
            return false;
    return true;
}

} // namespace

CaptureWorker::CaptureWorker(std::unique_ptr<CameraSource> source, CaptureSettings settings, QObject *parent)
    : QObject(parent), m_source(std::move(source)), m_settings(settings)
{
    if (m_source)
        m_description = m_source->description();
}

CaptureWorker::~CaptureWorker() { stop(); }

void CaptureWorker::setConveyorClock(ConveyorClock clock) { m_clock = std::move(clock); }

const char *CaptureWorker::stateName(State state)
{
    switch (state) {
    case State::Stopped: return "stopped";
    case State::Opening: return "opening";
    case State::Running: return "running";
    case State::Frozen: return "frozen";
    case State::Lost: return "lost";
    case State::Ended: return "ended";
    }
    return "unknown";
}

void CaptureWorker::start()
{
    if (m_thread.joinable() || !m_source)
        return;
    m_stopRequested = false;
    updatePeriod();
    m_thread = std::thread([this] { run(); });
    m_watchdog = std::thread([this] { watchdog(); });
}

void CaptureWorker::stop()
{
    if (!m_thread.joinable())
        return;
    {
        const std::lock_guard lock(m_wakeMutex);
        m_stopRequested = true;
    }
    m_wake.notify_all();
    m_thread.join();
    m_watchdog.join();
    m_source->close();
    setState(State::Stopped, QStringLiteral("capture stopped"));
}

CaptureWorker::State CaptureWorker::state() const
{
    const std::lock_guard lock(m_stateMutex);
    return m_state;
}

QString CaptureWorker::stateMessage() const
{
    const std::lock_guard lock(m_stateMutex);
    return m_message;
}

CaptureStatistics CaptureWorker::statistics() const
{
    const std::lock_guard lock(m_stateMutex);
    return m_stats;
}

QString CaptureWorker::sourceDescription() const
{
    const std::lock_guard lock(m_stateMutex);
    return m_description;
}

void CaptureWorker::setState(State state, const QString &message)
{
    {
        const std::lock_guard lock(m_stateMutex);
        if (m_state == state)
            return;
        m_state = state;
        m_message = message;
    }
    emit stateChanged(state, message);
}

bool CaptureWorker::sleepFor(double seconds)
{
    std::unique_lock lock(m_wakeMutex);
    return !m_wake.wait_for(lock, std::chrono::duration<double>(std::max(0.0, seconds)),
                            [this] { return m_stopRequested.load(); });
}

double CaptureWorker::period() const { return m_period.load(); }

void CaptureWorker::updatePeriod()
{
    const double rate = m_settings.frameRate > 0 ? m_settings.frameRate : m_source->frameRate();
    m_period = rate > 0 ? 1.0 / rate : 1.0 / 30.0;
}

void CaptureWorker::publish(Frame frame)
{
    frame.sequence = ++m_sequence;
    if (frame.exposureMid == 0.0)
        frame.exposureMid = frame.timestamp - m_settings.transferDelay - 0.5 * m_settings.exposure;
    if ((!frame.hasConveyorPosition() || m_settings.alwaysUseClock) && m_clock)
        frame.conveyorPosition = m_clock(frame.exposureMid);
    const std::uint64_t sequence = frame.sequence;
    m_frames.put(std::move(frame));
    {
        const std::lock_guard lock(m_stateMutex);
        ++m_stats.published;
    }
    emit frameReady(sequence);
}

void CaptureWorker::watchdog()
{
    // A device that blocks in grab() cannot report its own stall: watch the time since the last new frame.
    while (sleepFor(0.5 * period())) {
        const State s = state();
        if (s != State::Running)
            continue;
        const double silent = steadyNow() - m_lastNewFrame.load();
        if (silent > m_settings.stallPeriods * period())
            setState(State::Frozen, QStringLiteral("camera frozen: no new frame for %1 s (%2)")
                                        .arg(silent, 0, 'f', 2)
                                        .arg(sourceDescription()));
    }
}

void CaptureWorker::run()
{
    double frozenSince = 0.0;
    double lostSince = 0.0;
    bool everOpened = false;
    double nextTick = steadyNow();
    while (!m_stopRequested) {
        if (!m_source->isOpen()) {
            // One Opening or Lost per outage: going back to Opening before every retry would make the
            // state flap and announce a recovery that did not happen (the cell logs each one).
            if (state() != State::Lost)
                setState(everOpened ? State::Lost : State::Opening,
                         everOpened ? QStringLiteral("camera lost, reconnecting: %1").arg(m_source->errorString())
                                    : QStringLiteral("opening %1").arg(m_source->description()));
            if (!m_source->open()) {
                if (lostSince == 0.0)
                    lostSince = steadyNow();
                const QString message = QStringLiteral("camera not available: %1 (retrying every %2 s)")
                                            .arg(m_source->errorString())
                                            .arg(m_settings.retryInterval);
                if (state() == State::Lost) {
                    const std::lock_guard lock(m_stateMutex); // the same outage: a better message, no new signal
                    m_message = message;
                } else {
                    setState(State::Lost, message);
                }
                if (!sleepFor(m_settings.retryInterval))
                    break;
                continue;
            }
            if (everOpened) {
                const std::lock_guard lock(m_stateMutex);
                ++m_stats.reconnects;
            }
            everOpened = true;
            {
                const std::lock_guard lock(m_stateMutex);
                m_description = m_source->description();
            }
            updatePeriod();
            m_lastNewFrame = steadyNow();
            nextTick = steadyNow();
        }

        if (!m_source->isDevicePaced()) {
            nextTick += period();
            const double wait = nextTick - steadyNow();
            if (wait < -period())
                nextTick = steadyNow(); // fell behind (slow render or a pause): do not try to catch up
            if (!sleepFor(wait))
                break;
        }

        Frame frame;
        const GrabStatus status = m_source->grab(frame);
        switch (status) {
        case GrabStatus::Ok: {
            if (identicalImages(frame.bgr, m_previous)) {
                ++m_identical;
                {
                    const std::lock_guard lock(m_stateMutex);
                    ++m_stats.repeated;
                }
                if (m_identical + 1 >= m_settings.freezeFrames) {
                    if (frozenSince == 0.0)
                        frozenSince = steadyNow();
                    setState(State::Frozen, QStringLiteral("camera frozen: %1 identical frames in a row (%2)")
                                                .arg(m_identical + 1)
                                                .arg(m_source->description()));
                }
                break;
            }
            m_identical = 0;
            m_previous = frame.bgr;
            const double now = steadyNow();
            m_lastNewFrame = now;
            const State before = state();
            if (before == State::Frozen || before == State::Lost) {
                const double since = before == State::Frozen ? frozenSince : lostSince;
                setState(State::Running, QStringLiteral("capture resumed after %1 s (%2)")
                                             .arg(since > 0 ? now - since : 0.0, 0, 'f', 2)
                                             .arg(m_source->description()));
            } else {
                setState(State::Running, QStringLiteral("capturing from %1").arg(m_source->description()));
            }
            frozenSince = lostSince = 0.0;
            publish(std::move(frame));
            break;
        }
        case GrabStatus::Timeout:
            break; // the watchdog turns a long silence into Frozen
        case GrabStatus::BadFrame: {
            {
                const std::lock_guard lock(m_stateMutex);
                ++m_stats.badFrames;
            }
            emit problem(m_source->errorString());
            break;
        }
        case GrabStatus::Disconnected:
            lostSince = steadyNow();
            m_source->close();
            setState(State::Lost, QStringLiteral("camera lost: %1").arg(m_source->errorString()));
            if (!sleepFor(m_settings.retryInterval))
                return;
            break;
        case GrabStatus::EndOfStream:
            setState(State::Ended, QStringLiteral("end of recording: %1").arg(m_source->description()));
            return;
        }
    }
}

} // namespace deltapick::vision
