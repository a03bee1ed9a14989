#pragma once
/// DeltaPick's detector: the same answers as PaperDetector (same parts, same contours, same centroids,
/// areas and angles; see tests/vision/test_detector_fast.cpp), several times faster:
/// 1. only the belt ROI, plus a margin of 2 × morphology radius + 1 px so that every pixel inside the ROI
///    sees exactly the neighbourhood the full-frame pipeline sees;
/// 2. one pass of an exact BGR → class table (ColourLut) instead of cvtColor and one inRange per class,
///    recording on a tile grid which classes occur where; a vector pre-pass skips 16 pixels at a time
///    that are certainly too dark or too grey for every class (the belt);
/// 3. morphology and findContours per class only on rectangles around the tiles holding that class,
///    grown by one tile (≥ 2 × morphology radius + 1, so the rectangles' borders cannot change the result)
///    and merged until disjoint, stacked into one atlas image per class so that each OpenCV call runs
///    once per class, not once per part;
/// 4. the shared contour measurement (contour_measure.h) for the parts found.

#include "core/vision/colour_lut.h"
#include "core/vision/contour_measure.h"
#include "core/vision/detection_types.h"

#include <opencv2/core.hpp>

#include <cstdint>
#include <vector>

namespace deltapick::vision {

class FastDetector
{
public:
    explicit FastDetector(const DetectorParams &params = defaultDetectorParams());

    /// Validates and applies new parameters, rebuilding the colour table (≈ 0.1-0.3 s). On errors the
    /// old parameters stay in force and the problems are returned.
    QStringList setParams(const DetectorParams &params);
    [[nodiscard]] const DetectorParams &params() const { return m_params; }
    [[nodiscard]] const ColourLut &lut() const { return m_lut; }

    /// As PaperDetector::detect(). Not thread-safe (reuses its buffers); one detector per thread.
    [[nodiscard]] DetectionResult detect(const cv::Mat &bgr);

private:
    void labelPixels(const cv::Mat &bgr, const cv::Rect &crop);
    /// Per class, the disjoint crop rectangles holding all its pixels (see 3. above).
    [[nodiscard]] std::vector<std::vector<cv::Rect>> classRegions(const cv::Size &cropSize);

    DetectorParams m_params;
    MorphologyKernels m_kernels;
    ColourLut m_lut;
    QString m_paramError;
    int m_tileShift = 3;              ///< tile size = 1 << m_tileShift [px]
    int m_valueGate = 0;              ///< V below this: no class (vector pre-pass)
    int m_saturationGate = 0;         ///< S below this: no class
    int m_tilesX = 0, m_tilesY = 0;
    cv::Mat m_labels;                 ///< CV_8U class label per crop pixel (0 = none)
    std::vector<std::uint32_t> m_tileClasses; ///< bit l set: tile holds pixels of label l
    std::vector<int> m_tileOwner;     ///< scratch for classRegions(): tile → index in a class's tile list
    cv::Mat m_mask;
};

} // namespace deltapick::vision
