#include "core/vision/detection_types.h"

#include <algorithm>
#include <tuple>
#include <utility>

namespace deltapick::vision {

namespace {

using Interval = std::pair<int, int>;

std::vector<Interval> hueIntervals(const HsvRange &r)
{
    if (r.wraps())
        return {{r.hueMin, 179}, {0, r.hueMax}};
    return {{r.hueMin, r.hueMax}};
}

bool intersects(Interval a, Interval b) { return a.first <= b.second && b.first <= a.second; }

bool overlaps(const HsvRange &a, const HsvRange &b)
{
    bool hue = false;
    for (const Interval &x : hueIntervals(a))
        for (const Interval &y : hueIntervals(b))
            hue = hue || intersects(x, y);
    return hue && intersects({a.satMin, a.satMax}, {b.satMin, b.satMax})
           && intersects({a.valMin, a.valMax}, {b.valMin, b.valMax});
}

QString rangeText(const HsvRange &r)
{
    return QStringLiteral("H %1..%2 S %3..%4 V %5..%6")
        .arg(r.hueMin).arg(r.hueMax).arg(r.satMin).arg(r.satMax).arg(r.valMin).arg(r.valMax);
}

void checkKernel(const char *field, int size, QStringList &errors)
{
    if (size < 0 || size > 31 || (size > 1 && size % 2 == 0))
        errors << QStringLiteral("%1 = %2: must be 0 (off) or an odd size 1..31 px").arg(QLatin1String(field)).arg(size);
}

} // namespace

const char *frameStatusName(FrameStatus status)
{
    switch (status) {
    case FrameStatus::Ok: return "ok";
    case FrameStatus::Empty: return "empty frame";
    case FrameStatus::WrongFormat: return "wrong format";
    case FrameStatus::RoiOutside: return "ROI outside the frame";
    case FrameStatus::Black: return "black frame";
    case FrameStatus::OverExposed: return "over-exposed frame";
    case FrameStatus::BadParameters: return "bad detector parameters";
    }
    return "unknown";
}

QStringList validateParams(const DetectorParams &p)
{
    QStringList errors;
    if (p.classes.empty())
        errors << QStringLiteral("classes: at least one colour class is needed");
    if (p.classes.size() > 15)
        errors << QStringLiteral("classes: %1 classes, at most 15 are supported").arg(p.classes.size());
    for (std::size_t i = 0; i < p.classes.size(); ++i) {
        const ColourClass &c = p.classes[i];
        const QString field = QStringLiteral("classes[%1] (%2)").arg(i).arg(c.name);
        const HsvRange &r = c.range;
        if (c.name.trimmed().isEmpty())
            errors << QStringLiteral("classes[%1].name: empty").arg(i);
        if (r.hueMin < 0 || r.hueMin > 179 || r.hueMax < 0 || r.hueMax > 179)
            errors << QStringLiteral("%1.hue = %2..%3: hue is 0..179 (degrees / 2)").arg(field).arg(r.hueMin).arg(r.hueMax);
        if (r.satMin < 0 || r.satMax > 255 || r.satMin > r.satMax)
            errors << QStringLiteral("%1.saturation = %2..%3: need 0 <= min <= max <= 255").arg(field).arg(r.satMin).arg(r.satMax);
        if (r.valMin < 0 || r.valMax > 255 || r.valMin > r.valMax)
            errors << QStringLiteral("%1.value = %2..%3: need 0 <= min <= max <= 255").arg(field).arg(r.valMin).arg(r.valMax);
        if (!(c.partHeight >= 0.0 && c.partHeight < 0.5))
            errors << QStringLiteral("%1.partHeight = %2 m: must be 0 .. 0.5 m").arg(field).arg(c.partHeight);
        if (!(c.partLength >= 0.0 && c.partLength <= 1.0) || !(c.partWidth >= 0.0 && c.partWidth <= c.partLength))
            errors << QStringLiteral("%1.partLength = %2 m, partWidth = %3 m: need 0 <= partWidth <= partLength <= 1 m (0 = not checked)")
                          .arg(field).arg(c.partLength).arg(c.partWidth);
        for (std::size_t j = 0; j < i; ++j) {
            if (p.classes[j].name == c.name)
                errors << QStringLiteral("%1.name: used twice").arg(field);
            if (overlaps(p.classes[j].range, r))
                errors << QStringLiteral("%1 (%2) overlaps classes[%3] (%4, %5): a pixel can belong to one class only")
                              .arg(field, rangeText(r))
                              .arg(j)
                              .arg(p.classes[j].name, rangeText(p.classes[j].range));
        }
    }
    checkKernel("openSize", p.openSize, errors);
    checkKernel("closeSize", p.closeSize, errors);
    if (p.morphologyRadius() > 15)
        errors << QStringLiteral("openSize + closeSize = %1 + %2: their half-sizes may add up to 15 px at most")
                      .arg(p.openSize).arg(p.closeSize);
    if (!(p.minArea >= 0.0) || !(p.maxArea > p.minArea))
        errors << QStringLiteral("minArea = %1, maxArea = %2 px²: need 0 <= minArea < maxArea").arg(p.minArea).arg(p.maxArea);
    if (!(p.sizeTolerance >= 1.0 && p.sizeTolerance <= 3.0))
        errors << QStringLiteral("sizeTolerance = %1: must be 1 .. 3").arg(p.sizeTolerance);
    if (!(p.minAspect >= 1.0) || !(p.maxAspect >= p.minAspect))
        errors << QStringLiteral("minAspect = %1, maxAspect = %2: need 1 <= minAspect <= maxAspect").arg(p.minAspect).arg(p.maxAspect);
    if (p.roi.width < 0 || p.roi.height < 0)
        errors << QStringLiteral("roi = %1,%2 %3×%4: negative size").arg(p.roi.x).arg(p.roi.y).arg(p.roi.width).arg(p.roi.height);
    if (!(p.blackLevel >= 0.0 && p.blackLevel < 255.0))
        errors << QStringLiteral("blackLevel = %1: must be 0..255").arg(p.blackLevel);
    if (!(p.saturatedFraction > 0.0 && p.saturatedFraction <= 1.0))
        errors << QStringLiteral("saturatedFraction = %1: must be in (0, 1]").arg(p.saturatedFraction);
    return errors;
}

DetectorParams defaultDetectorParams()
{
    DetectorParams p;
    // Saturation ≥ 90 separates the colours from the grey belt (S ≈ 20) and from anti-aliased edge pixels
    // that are more than about half belt; value ≥ 110 keeps the top face (V ≈ 200 ± 20 % lighting) and
    // rejects the shaded vertical faces (V ≈ 0.35 × top), which would pull the centroid off the top face.
    const int satMin = 90, valMin = 110;
    p.classes = {
        {QStringLiteral("red"), {170, 10, satMin, 255, valMin, 255}, 0.020, cv::Scalar(60, 60, 255)},
        {QStringLiteral("green"), {45, 75, satMin, 255, valMin, 255}, 0.030, cv::Scalar(60, 220, 60)},
        {QStringLiteral("blue"), {100, 125, satMin, 255, valMin, 255}, 0.015, cv::Scalar(255, 140, 40)},
        {QStringLiteral("yellow"), {20, 35, satMin, 255, valMin, 255}, 0.010, cv::Scalar(40, 230, 240)},
    };
    return p;
}

void sortDetections(std::vector<Detection> &detections)
{
    std::sort(detections.begin(), detections.end(), [](const Detection &a, const Detection &b) {
        return std::tie(a.classIndex, a.boundingBox.y, a.boundingBox.x, a.centroid.x)
               < std::tie(b.classIndex, b.boundingBox.y, b.boundingBox.x, b.centroid.x);
    });
}

} // namespace deltapick::vision
