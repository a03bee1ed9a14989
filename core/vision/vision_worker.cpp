#include "core/vision/vision_worker.h"

#include "core/vision/detector_fast.h"

#include <algorithm>

namespace deltapick::vision {
namespace {
constexpr int kBorder = 2; ///< [px] a bounding box reaching this close to the image edge is cut off
} // namespace

VisionWorker::VisionWorker(CaptureWorker &capture, std::shared_ptr<DetectorSettings> settings, BeltMapping mapping,
                           bool keepImages, QObject *parent)
    : QObject(parent), m_capture(capture), m_settings(std::move(settings)), m_mapping(std::move(mapping)), m_keepImages(keepImages)
{
    qRegisterMetaType<std::shared_ptr<const VisionResult>>();
}

VisionWorker::~VisionWorker() { stop(); }

void VisionWorker::start()
{
    if (m_thread.joinable())
        return;
    m_stop = false;
    // Called in the capture thread: only a notification, the work happens in ours.
    m_connection = connect(&m_capture, &CaptureWorker::frameReady, this, [this](quint64 sequence) {
        {
            std::lock_guard lock(m_mutex);
            m_announced = std::max<std::uint64_t>(m_announced, sequence);
        }
        m_wake.notify_one();
    }, Qt::DirectConnection);
    m_thread = std::thread([this] { run(); });
}

void VisionWorker::stop()
{
    disconnect(m_connection);
    {
        std::lock_guard lock(m_mutex);
        m_stop = true;
    }
    m_wake.notify_one();
    if (m_thread.joinable())
        m_thread.join();
}

VisionStatistics VisionWorker::statistics() const
{
    std::lock_guard lock(m_statsMutex);
    return m_stats;
}

void VisionWorker::run()
{
    FastDetector detector(*m_settings->snapshot().params);
    std::uint64_t revision = m_settings->revision();
    std::uint64_t done = 0;
    while (true) {
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stop.load() || m_announced > done; });
            if (m_stop)
                return;
        }
        std::optional<Frame> frame = m_capture.frames().newerThan(done);
        if (!frame)
            continue;
        const std::uint64_t skipped = done > 0 && frame->sequence > done + 1 ? frame->sequence - done - 1 : 0;
        done = frame->sequence;
        const ParamsSnapshot params = m_settings->snapshot();
        if (params.revision != revision) {
            detector.setParams(*params.params);
            revision = params.revision;
        }
        auto result = std::make_shared<VisionResult>();
        const double t0 = steadyNow();
        DetectionResult detection = detector.detect(frame->bgr);
        result->sequence = frame->sequence;
        result->exposureMid = frame->exposureMid;
        result->conveyorCounts = frame->conveyorPosition;
        result->status = detection.status;
        result->message = detection.message;
        if (detection.ok()) {
            result->observations = locateParts(m_mapping, detection.detections, detector.params(), &result->oversize);
            const cv::Rect inner(kBorder, kBorder, frame->bgr.cols - 2 * kBorder, frame->bgr.rows - 2 * kBorder);
            std::erase_if(result->observations, [&](const PartObservation &o) {
                const cv::Rect box = detection.detections[o.detection].boundingBox;
                return (box & inner) != box;
            });
        }
        result->detections = std::move(detection.detections);
        if (m_keepImages)
            result->image = frame->bgr;
        result->processedAt = steadyNow();
        result->processingTime = result->processedAt - t0;
        {
            std::lock_guard lock(m_statsMutex);
            ++m_stats.processed;
            m_stats.superseded += skipped;
            if (result->status != FrameStatus::Ok)
                ++m_stats.unusable;
            m_stats.oversize += result->oversize;
            m_stats.meanProcessing += (result->processingTime - m_stats.meanProcessing) / double(m_stats.processed);
            m_stats.maxProcessing = std::max(m_stats.maxProcessing, result->processingTime);
        }
        emit resultReady(std::move(result));
    }
}

} // namespace deltapick::vision
