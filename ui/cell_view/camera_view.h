#pragma once
/// The live camera view of the cell page: the newest frame scaled to fit (aspect kept), the detected
/// parts' contours in their class colours with a centroid cross and the long axis, and a label per
/// part (class name and track ID). Drawn with QPainter in widget pixels, so labels stay readable at
/// any size (the frame itself is 640 × 480 on the virtual rig). A frame the detector could not use
/// gets a red banner with the reason. Without a frame the view shows a message (connecting, no camera).
///
/// The view only draws: the page decides which result to show and when (coalesced, ≤ 15 Hz).

#include "ui/cell_view/track_labels.h"
#include "ui/common/status_colors.h"

#include "core/vision/detection_types.h"
#include "core/vision/vision_worker.h"

#include <QImage>
#include <QString>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <vector>

namespace deltapick::ui {

class CameraView : public QWidget
{
    Q_OBJECT

public:
    explicit CameraView(QWidget *parent = nullptr);

    /// Names and overlay colours (BGR, as the detector stores them) per class index.
    void setClasses(const std::vector<vision::ColourClass> &classes);
    /// Shows `result`'s image (CV_8UC3 BGR; a result without one keeps the previous image) with its
    /// detections and `labels` (one per detection, may be shorter). Repaints.
    void setResult(std::shared_ptr<const vision::VisionResult> result, std::vector<TrackLabel> labels = {});
    /// Clears the frame and shows `text` instead (e.g. "connecting…", or why there is no camera).
    void setMessage(const QString &text, Severity severity = Severity::Ok);

    [[nodiscard]] std::uint64_t framesShown() const { return m_framesShown; }
    /// Sequence number of the frame on screen (0: none).
    [[nodiscard]] std::uint64_t sequence() const { return m_result ? m_result->sequence : 0; }
    [[nodiscard]] bool hasImage() const { return !m_image.isNull(); }
    /// The frame on screen, without the overlay (null without one).
    [[nodiscard]] const QImage &image() const { return m_image; }
    [[nodiscard]] QString message() const { return m_message; }
    /// The label texts of the parts on screen, in detection order ("red #3", "blue").
    [[nodiscard]] QStringList partLabels() const;
    /// Where image pixel `p` [px] is drawn in the widget [px]; (NaN, NaN) without an image.
    [[nodiscard]] QPointF toWidget(const QPointF &p) const;
    /// The widget rectangle the image is drawn into [px] (empty without an image).
    [[nodiscard]] QRectF imageRect() const;

    [[nodiscard]] QSize sizeHint() const override { return {800, 600}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {320, 240}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    void paintOverlay(QPainter &painter) const;
    void paintBanner(QPainter &painter, const QString &text) const;
    [[nodiscard]] QColor classColour(int classIndex) const;
    [[nodiscard]] QString className(int classIndex) const;

    std::vector<vision::ColourClass> m_classes;
    std::shared_ptr<const vision::VisionResult> m_result;
    std::vector<TrackLabel> m_labels;
    QImage m_image;          ///< the frame converted once for painting (RGB32)
    QString m_message;
    Severity m_messageSeverity = Severity::Ok;
    std::uint64_t m_framesShown = 0;
};

} // namespace deltapick::ui
