#pragma once
/// The vision thread of the cell: takes the newest frame from a CaptureWorker, detects parts
/// (FastDetector, with the live-tunable DetectorSettings), maps them to the belt frame (localiser.h)
/// and publishes one VisionResult per frame. Frames that arrive while one is being processed are
/// superseded by the next (never a backlog: a late answer is worth less than a fresh one), and counted.
/// Parts cut by the image border are detected but not located: the visible piece's centroid is not
/// the part's (a part entering the view would seem to move slower than the belt).
///
/// Threads: the worker runs its own std::thread; resultReady() is emitted from it (connect with a
/// queued connection). The tracker lives with the consumer (the cell), which claims parts from it.

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/capture_worker.h"
#include "core/vision/detection_types.h"
#include "core/vision/detector_settings.h"
#include "core/vision/localiser.h"

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace deltapick::vision {

struct VisionResult
{
    std::uint64_t sequence = 0;
    double exposureMid = 0.0;     ///< [s] steady clock
    double conveyorCounts = 0.0;  ///< [counts] latched at mid-exposure (NaN when unknown)
    double processedAt = 0.0;     ///< [s] steady clock when the result was ready
    double processingTime = 0.0;  ///< [s] detection + localisation
    FrameStatus status = FrameStatus::Ok;
    QString message;              ///< why the frame was unusable (status != Ok)
    std::vector<Detection> detections;
    std::vector<PartObservation> observations; ///< located parts, without those cut by the image border
    std::size_t oversize = 0;     ///< blobs larger than their class's part (touching parts), not located
    cv::Mat image;                ///< the frame, when the worker keeps images (for the operator's view)
};

struct VisionStatistics
{
    std::uint64_t processed = 0;  ///< frames detected
    std::uint64_t superseded = 0; ///< frames replaced by a newer one before they were processed
    std::uint64_t unusable = 0;   ///< frames whose status was not Ok
    std::uint64_t oversize = 0;   ///< blobs not located: larger than one part of their class
    double meanProcessing = 0.0;  ///< [s]
    double maxProcessing = 0.0;   ///< [s]
};

class VisionWorker : public QObject
{
    Q_OBJECT

public:
    /// `capture` must outlive the worker. `keepImages`: attach each frame to its result.
    VisionWorker(CaptureWorker &capture, std::shared_ptr<DetectorSettings> settings, BeltMapping mapping,
                 bool keepImages = false, QObject *parent = nullptr);
    ~VisionWorker() override;

    void start();
    void stop();
    [[nodiscard]] VisionStatistics statistics() const;

signals:
    void resultReady(std::shared_ptr<const deltapick::vision::VisionResult> result);

private:
    void run();

    CaptureWorker &m_capture;
    std::shared_ptr<DetectorSettings> m_settings;
    BeltMapping m_mapping;
    bool m_keepImages;
    std::thread m_thread;
    std::atomic<bool> m_stop{false};
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::uint64_t m_announced = 0; ///< newest sequence the capture announced (under m_mutex)
    mutable std::mutex m_statsMutex;
    VisionStatistics m_stats;
    QMetaObject::Connection m_connection;
};

} // namespace deltapick::vision

Q_DECLARE_METATYPE(std::shared_ptr<const deltapick::vision::VisionResult>)
