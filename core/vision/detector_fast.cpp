#include "core/vision/detector_fast.h"

#include "core/vision/frame_check.h"

#include <opencv2/core/hal/intrin.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>

namespace deltapick::vision {

FastDetector::FastDetector(const DetectorParams &params)
{
    const QStringList errors = setParams(params);
    if (!errors.isEmpty())
        m_paramError = errors.join(QStringLiteral("; "));
}

QStringList FastDetector::setParams(const DetectorParams &params)
{
    const QStringList errors = validateParams(params);
    if (!errors.isEmpty())
        return errors;
    m_params = params;
    m_kernels = MorphologyKernels::from(params);
    m_lut.build(params.classes);
    // Regions are the class's tiles grown by one tile, so every class pixel is at least a tile from a
    // region border (and the tiles just outside hold none). A tile of 2 × the morphology radius + 1 is
    // then enough for opening and closing inside the region to equal those of the whole frame: nothing
    // within reach of a border differs from its true value, which is 0 there.
    const int needed = 2 * params.morphologyRadius() + 1;
    m_tileShift = 3;
    while ((1 << m_tileShift) < needed)
        ++m_tileShift;
    // Background gates of the vector pass: below the smallest V min of all classes, or with S at least
    // 2 below the smallest S min (cvtColor rounds S = 255 (max − min) / max to the nearest integer), a
    // pixel belongs to no class. 0 = gate off.
    int valueMin = 255, saturationMin = 255;
    for (const ColourClass &c : params.classes) {
        valueMin = std::min(valueMin, c.range.valMin);
        saturationMin = std::min(saturationMin, c.range.satMin);
    }
    m_valueGate = valueMin;
    m_saturationGate = std::max(0, saturationMin - 2);
    m_paramError.clear();
    return errors;
}

void FastDetector::labelPixels(const cv::Mat &bgr, const cv::Rect &crop)
{
    m_labels.create(crop.size(), CV_8U);
    m_tilesX = (crop.width + (1 << m_tileShift) - 1) >> m_tileShift;
    m_tilesY = (crop.height + (1 << m_tileShift) - 1) >> m_tileShift;
    m_tileClasses.assign(std::size_t(m_tilesX) * std::size_t(m_tilesY), 0u);
    const std::uint8_t *coarse = m_lut.coarse();
    const std::uint16_t *block = m_lut.block();
    const std::uint8_t *fine = m_lut.fine();
    const int shift = m_tileShift;
    for (int y = 0; y < crop.height; ++y) {
        const std::uint8_t *src = bgr.ptr<std::uint8_t>(crop.y + y) + 3 * crop.x;
        std::uint8_t *dst = m_labels.ptr<std::uint8_t>(y);
        std::uint32_t *tiles = m_tileClasses.data() + std::size_t(y >> shift) * std::size_t(m_tilesX);
        auto classify = [&](int x) {
            const unsigned b = src[3 * x], g = src[3 * x + 1], r = src[3 * x + 2];
            const unsigned bin = ((b & 0xf8u) << 7) | ((g & 0xf8u) << 2) | (r >> 3);
            std::uint8_t label = coarse[bin];
            if (label == ColourLut::kMixed) [[unlikely]]
                label = fine[std::size_t(block[bin]) * 512u + (((b & 7u) << 6) | ((g & 7u) << 3) | (r & 7u))];
            dst[x] = label;
            if (label != 0)
                tiles[x >> shift] |= 1u << label;
        };
        int x = 0;
#if CV_SIMD128
        if (m_valueGate > 0 || m_saturationGate > 0) {
            // 16 pixels at a time: too dark (V = max < every class's V min) or too grey (S below every
            // class's S min, with a margin for cvtColor's rounding) means no class for certain, which
            // is most of the belt; only the others go through the table.
            const cv::v_uint8x16 valueGate = cv::v_setall_u8(std::uint8_t(m_valueGate));
            const cv::v_uint16x8 saturationGate = cv::v_setall_u16(std::uint16_t(m_saturationGate));
            const cv::v_uint16x8 full = cv::v_setall_u16(255);
            for (; x + 16 <= crop.width; x += 16) {
                // Cheapest first: all 48 bytes below the V gate means 16 dark pixels.
                const cv::v_uint8x16 bytes = cv::v_max(cv::v_load(src + 3 * x),
                                                       cv::v_max(cv::v_load(src + 3 * x + 16), cv::v_load(src + 3 * x + 32)));
                if (cv::v_check_all(bytes < valueGate)) {
                    cv::v_store(dst + x, cv::v_setzero_u8());
                    continue;
                }
                cv::v_uint8x16 b, g, r;
                cv::v_load_deinterleave(src + 3 * x, b, g, r);
                const cv::v_uint8x16 high = cv::v_max(b, cv::v_max(g, r)), low = cv::v_min(b, cv::v_min(g, r));
                cv::v_uint16x8 spread0, spread1, high0, high1;
                cv::v_expand(high - low, spread0, spread1);
                cv::v_expand(high, high0, high1);
                // 255 (max − min) < gate · max  ⇔  S < gate (both sides fit 16 bits)
                const cv::v_uint8x16 grey = cv::v_pack(spread0 * full < high0 * saturationGate,
                                                       spread1 * full < high1 * saturationGate);
                if (cv::v_check_all((high < valueGate) | grey)) {
                    cv::v_store(dst + x, cv::v_setzero_u8());
                    continue;
                }
                for (int k = x; k < x + 16; ++k)
                    classify(k);
            }
        }
#endif
        for (; x < crop.width; ++x)
            classify(x);
    }
}

std::vector<std::vector<cv::Rect>> FastDetector::classRegions(const cv::Size &cropSize)
{
    const std::size_t classCount = m_params.classes.size();
    // Occupied tiles per class, in raster order.
    std::vector<std::vector<int>> occupied(classCount);
    for (int t = 0; t < m_tilesX * m_tilesY; ++t) {
        const std::uint32_t bits = m_tileClasses[std::size_t(t)];
        if (bits == 0)
            continue;
        for (std::size_t c = 0; c < classCount; ++c)
            if (bits & (1u << (c + 1)))
                occupied[c].push_back(t);
    }
    // Regions = the class's tiles grown by one tile, grouped where the grown tiles touch (8-connected),
    // i.e. tiles at most 3 apart (Chebyshev) are in one group. Union-find over a 7 × 7 neighbourhood.
    m_tileOwner.assign(std::size_t(m_tilesX) * std::size_t(m_tilesY), -1);
    const int tile = 1 << m_tileShift;
    const cv::Rect whole(0, 0, cropSize.width, cropSize.height);
    std::vector<std::vector<cv::Rect>> regions(classCount);
    std::vector<int> parent;
    for (std::size_t c = 0; c < classCount; ++c) {
        const std::vector<int> &tiles = occupied[c];
        if (tiles.empty())
            continue;
        parent.resize(tiles.size());
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            parent[i] = int(i);
            m_tileOwner[std::size_t(tiles[i])] = int(i);
        }
        auto root = [&](int i) {
            while (parent[std::size_t(i)] != i)
                i = parent[std::size_t(i)] = parent[std::size_t(parent[std::size_t(i)])];
            return i;
        };
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            const int tx = tiles[i] % m_tilesX, ty = tiles[i] / m_tilesX;
            for (int y = std::max(0, ty - 3); y <= std::min(m_tilesY - 1, ty + 3); ++y)
                for (int x = std::max(0, tx - 3); x <= std::min(m_tilesX - 1, tx + 3); ++x) {
                    const int j = m_tileOwner[std::size_t(y * m_tilesX + x)];
                    if (j >= 0 && j < int(i)) {
                        const int a = root(int(i)), b = root(j);
                        if (a != b)
                            parent[std::size_t(std::max(a, b))] = std::min(a, b);
                    }
                }
        }
        std::vector<cv::Rect> boxes; // tile units, indexed by group root
        std::vector<int> boxOf(tiles.size(), -1);
        for (std::size_t i = 0; i < tiles.size(); ++i) {
            const int r = root(int(i));
            const cv::Rect t(tiles[i] % m_tilesX, tiles[i] / m_tilesX, 1, 1);
            if (boxOf[std::size_t(r)] < 0) {
                boxOf[std::size_t(r)] = int(boxes.size());
                boxes.push_back(t);
            } else {
                boxes[std::size_t(boxOf[std::size_t(r)])] |= t;
            }
            m_tileOwner[std::size_t(tiles[i])] = -1;
        }
        std::vector<cv::Rect> &out = regions[c];
        for (const cv::Rect &b : boxes)
            out.push_back(cv::Rect((b.x - 1) * tile, (b.y - 1) * tile, (b.width + 2) * tile, (b.height + 2) * tile) & whole);
        // Merge overlapping rectangles until disjoint, so that each blob lies wholly in exactly one region.
        for (bool merged = true; merged;) {
            merged = false;
            for (std::size_t a = 0; a < out.size() && !merged; ++a)
                for (std::size_t b = a + 1; b < out.size() && !merged; ++b)
                    if ((out[a] & out[b]).area() > 0) {
                        out[a] |= out[b];
                        out.erase(out.begin() + std::ptrdiff_t(b));
                        merged = true;
                    }
        }
    }
    return regions;
}

DetectionResult FastDetector::detect(const cv::Mat &bgr)
{
    DetectionResult result;
    FrameCheck check;
    if (!admitFrame(m_paramError, bgr, m_params, result, check))
        return result;
    try {
        const int margin = 2 * m_params.morphologyRadius() + 1;
        const cv::Rect crop = cv::Rect(check.roi.x - margin, check.roi.y - margin, check.roi.width + 2 * margin,
                                       check.roi.height + 2 * margin)
                              & cv::Rect(0, 0, bgr.cols, bgr.rows);
        labelPixels(bgr, crop);
        std::vector<std::vector<cv::Point>> contours;
        const std::vector<std::vector<cv::Rect>> allRegions = classRegions(crop.size());
        for (std::size_t i = 0; i < m_params.classes.size(); ++i) {
            const int label = int(i) + 1;
            const std::vector<cv::Rect> &regions = allRegions[i];
            if (regions.empty())
                continue;
            // Regions inside the crop are stacked in one atlas image, so that opening, closing and
            // findContours run once per class however many parts there are; empty rows of twice the
            // morphology radius separate them, so they cannot interact. A region touching the crop border
            // (the frame border when the ROI reaches it) is processed on its own: there the image border
            // itself takes part in the morphology, as it does in the full-frame pipeline.
            const cv::Rect whole(0, 0, crop.width, crop.height);
            auto atBorder = [&](const cv::Rect &r) {
                return r.x == 0 || r.y == 0 || r.x + r.width == whole.width || r.y + r.height == whole.height;
            };
            const int gap = 2 * m_params.morphologyRadius() + 2;
            std::vector<cv::Rect> stacked;
            for (const cv::Rect &r : regions) {
                if (!atBorder(r)) {
                    stacked.push_back(r);
                    continue;
                }
                cv::compare(m_labels(r), cv::Scalar(label), m_mask, cv::CMP_EQ);
                cleanMask(m_mask, m_kernels);
                contours.clear();
                cv::findContours(m_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, crop.tl() + r.tl());
                for (std::vector<cv::Point> &c : contours)
                    if (auto d = measureContour(std::move(c), int(i), m_params, check.roi))
                        result.detections.push_back(std::move(*d));
            }
            if (stacked.empty())
                continue;
            int atlasWidth = 0, atlasHeight = gap;
            for (const cv::Rect &r : stacked) {
                atlasWidth = std::max(atlasWidth, r.width);
                atlasHeight += r.height + gap;
            }
            m_mask.create(atlasHeight, atlasWidth, CV_8U);
            m_mask.setTo(cv::Scalar(0));
            std::vector<int> slotTop;
            int top = gap;
            for (const cv::Rect &r : stacked) {
                cv::Mat slot = m_mask(cv::Rect(0, top, r.width, r.height));
                cv::compare(m_labels(r), cv::Scalar(label), slot, cv::CMP_EQ);
                slotTop.push_back(top);
                top += r.height + gap;
            }
            cleanMask(m_mask, m_kernels);
            contours.clear();
            cv::findContours(m_mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
            for (std::vector<cv::Point> &c : contours) {
                // Back from the atlas to the frame: the slot holding the contour's first point.
                const auto slot = std::size_t(std::upper_bound(slotTop.begin(), slotTop.end(), c.front().y) - slotTop.begin() - 1);
                const cv::Point shift = crop.tl() + stacked[slot].tl() - cv::Point(0, slotTop[slot]);
                for (cv::Point &p : c)
                    p += shift;
                if (auto d = measureContour(std::move(c), int(i), m_params, check.roi))
                    result.detections.push_back(std::move(*d));
            }
        }
    } catch (const cv::Exception &e) {
        result.detections.clear();
        result.status = FrameStatus::WrongFormat;
        result.message = QStringLiteral("OpenCV error during detection: %1").arg(QString::fromStdString(e.what()));
        return result;
    }
    sortDetections(result.detections);
    return result;
}

} // namespace deltapick::vision
