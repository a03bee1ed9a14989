#pragma once
/// Inputs and outputs of part detection: colour classes (HSV ranges as OpenCV defines HSV for 8-bit
/// images: H 0..179 = degrees / 2, S and V 0..255), detector parameters, and one Detection per part.
/// Image units: pixels, image origin top-left, x right, y down; angles in radians from image +x towards
/// image +y. Part heights are metres (they feed the height-aware belt mapping).

#include <opencv2/core.hpp>

#include <QString>
#include <QStringList>

#include <algorithm>
#include <vector>

namespace deltapick::vision {

/// An inclusive HSV box. hueMin > hueMax wraps through 0 (red: 170..10 = 170..179 ∪ 0..10).
struct HsvRange
{
    int hueMin = 0, hueMax = 179;
    int satMin = 0, satMax = 255;
    int valMin = 0, valMax = 255;

    [[nodiscard]] bool wraps() const { return hueMin > hueMax; }
    [[nodiscard]] bool contains(int h, int s, int v) const
    {
        const bool hueOk = wraps() ? (h >= hueMin || h <= hueMax) : (h >= hueMin && h <= hueMax);
        return hueOk && s >= satMin && s <= satMax && v >= valMin && v <= valMax;
    }
};

struct ColourClass
{
    QString name;                      ///< shown to the operator and stored in the parameter file
    HsvRange range;
    double partHeight = 0.0;           ///< [m] height of the top face above the belt (for the belt mapping)
    cv::Scalar overlayColour{0, 255, 0}; ///< BGR used to draw this class
    /// [m] nominal top face: long and short side (a disc: its diameter, both). A blob whose rectangle on
    /// the belt is larger than DetectorParams::sizeTolerance times this is not one part (two of a colour
    /// touching) and is not located: its centroid lies between them. 0 = not checked.
    double partLength = 0.0;
    double partWidth = 0.0;
};

enum class KernelShape { Rect, Ellipse };

struct DetectorParams
{
    std::vector<ColourClass> classes;
    /// Belt region of interest [px]; parts not wholly inside it are ignored. Empty = the whole frame.
    cv::Rect roi;
    /// Opening removes specks smaller than the kernel (sensor noise, dust): 3 px clears single-pixel
    /// noise without eating the corners of a 20 px part. 0 or 1 = off.
    int openSize = 3;
    /// Closing fills gaps and pin-holes up to the kernel size (specular glints, print on the part): 5 px.
    int closeSize = 5;
    KernelShape kernelShape = KernelShape::Rect;
    /// Contour area limits [px²]: below minArea is noise or a part mostly outside the view; above maxArea
    /// is two touching parts or a lighting change flooding the belt with a class colour.
    double minArea = 150.0;
    double maxArea = 50000.0;
    /// A located blob may be this much larger than its class's partLength / partWidth (edge blur,
    /// perspective of the sides); two parts touching are at least twice one side.
    double sizeTolerance = 1.3;
    /// Long / short side of the minimum-area rectangle: rejects slivers (belt edges, reflections).
    double minAspect = 1.0;
    double maxAspect = 4.0;
    /// A frame whose mean level [0..255] is below this is reported black (lens cap, light off).
    double blackLevel = 12.0;
    /// A frame with more than this fraction of saturated samples is reported over-exposed.
    double saturatedFraction = 0.5;

    [[nodiscard]] int morphologyRadius() const { return std::max(openSize, 1) / 2 + std::max(closeSize, 1) / 2; }
};

/// One detected part. Both detectors produce exactly these fields from the part's outer contour.
struct Detection
{
    int classIndex = -1;               ///< index into DetectorParams::classes
    cv::Point2d centroid;              ///< [px] contour centroid (moments m10/m00, m01/m00), full-frame, distorted
    double area = 0.0;                 ///< [px²] contour area
    double angle = 0.0;                ///< [rad] long axis of the min-area rectangle, in (−π/2, π/2]
    double longSide = 0.0;             ///< [px] min-area rectangle sides
    double shortSide = 0.0;
    cv::RotatedRect box;               ///< the min-area rectangle as OpenCV returns it
    cv::Rect boundingBox;              ///< [px] upright bounding box
    std::vector<cv::Point> contour;    ///< [px] outer contour (CHAIN_APPROX_SIMPLE)

    [[nodiscard]] double aspect() const { return shortSide > 0 ? longSide / shortSide : 0.0; }
};

enum class FrameStatus { Ok, Empty, WrongFormat, RoiOutside, Black, OverExposed, BadParameters };

[[nodiscard]] const char *frameStatusName(FrameStatus status);

struct DetectionResult
{
    FrameStatus status = FrameStatus::Ok;
    QString message;                   ///< what is wrong with the frame, for the operator; empty when Ok
    std::vector<Detection> detections; ///< sorted by class, then top-left of the bounding box

    [[nodiscard]] bool ok() const { return status == FrameStatus::Ok; }
};

/// Every problem with the parameters, each naming the field and the value; empty when valid. Classes
/// must not overlap in HSV: one pixel has one colour.
[[nodiscard]] QStringList validateParams(const DetectorParams &params);

/// The virtual rig's four classes (red, green, blue, yellow; see referencePartKinds()) with the default
/// limits, ROI = whole frame.
[[nodiscard]] DetectorParams defaultDetectorParams();

/// The canonical order of a detection list (class, bounding-box top, left, centroid x).
void sortDetections(std::vector<Detection> &detections);

} // namespace deltapick::vision
