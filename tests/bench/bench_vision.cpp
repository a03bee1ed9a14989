// deltapick-bench vision: detection ms/frame at 640×480 and 1280×720 with 1, 10 and 50 parts, one
// thread, for (a) the paper's pipeline in C++, (b) the same pipeline in Python with OpenCV
// (tests/bench/paper_pipeline.py on the same frames saved as PNG), (c) DeltaPick's fast pipeline; the
// ratios; a check that (c) finds the same parts as (a) within 0.5 px and 1°; and the position [mm] and
// angle [°] error of (c) + the calibration chain against the virtual rig's ground truth.
#include "bench_commands.h"

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/calibration/virtual_calibration.h"
#include "core/vision/detector_fast.h"
#include "core/vision/detector_paper.h"
#include "core/vision/detector_params_io.h"
#include "core/vision/localiser.h"
#include "core/vision/scene_generator.h"
#include "core/vision/scene_renderer.h"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <algorithm>
#include <chrono>
#include <limits>
#include <cmath>
#include <numbers>
#include <optional>

namespace deltapick::bench {

using namespace deltapick::vision;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;
constexpr double kSameCentroid = 0.5; // [px] the equivalence tolerance of the issue
constexpr double kSameAngle = 1.0;    // [°]
constexpr double kTargetRatio = 4.0;  // fast vs paper at 1280×720 with 10 parts
constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

struct Config
{
    cv::Size size;
    int parts = 0;
    [[nodiscard]] QString name() const { return QStringLiteral("%1x%2_%3").arg(size.width).arg(size.height).arg(parts); }
};

struct Truth
{
    std::vector<GeneratedPart> parts;
};

struct Figures
{
    double paperMs = 0, fastMs = 0;
    double pythonMs = kNotMeasured; ///< NaN when Python was not run
    bool sameParts = true;
    double maxCentroidDiff = 0, maxAngleDiff = 0;
    std::optional<bool> pythonSameParts;
    double pythonMaxCentroidDiff = 0;
    int rendered = 0, detected = 0;
    double positionMean = 0, positionMax = 0, angleMean = 0, angleMax = 0;
};

double axisDifference(double a, double b)
{
    double d = std::fmod(a - b, std::numbers::pi);
    if (d > std::numbers::pi / 2)
        d -= std::numbers::pi;
    if (d < -std::numbers::pi / 2)
        d += std::numbers::pi;
    return std::abs(d);
}

double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

/// (a) and (c) on the same frames, their runs interleaved so that machine noise hits both alike.
void timeCpp(const std::vector<cv::Mat> &frames, PaperDetector &paper, FastDetector &fast, int repeats, Figures &f)
{
    std::vector<double> paperRuns, fastRuns;
    auto run = [&](auto &detector) {
        const auto t0 = std::chrono::steady_clock::now();
        for (const cv::Mat &frame : frames)
            keep(detector.detect(frame));
        return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count()
               / double(frames.size());
    };
    run(paper); // warm-up: first-touch allocations, caches
    run(fast);
    for (int r = 0; r < repeats; ++r) {
        paperRuns.push_back(run(paper));
        fastRuns.push_back(run(fast));
    }
    f.paperMs = median(paperRuns);
    f.fastMs = median(fastRuns);
}

void compareCpp(const std::vector<cv::Mat> &frames, PaperDetector &paper, FastDetector &fast, Figures &f)
{
    for (const cv::Mat &frame : frames) {
        const DetectionResult a = paper.detect(frame), b = fast.detect(frame);
        if (a.detections.size() != b.detections.size()) {
            f.sameParts = false;
            continue;
        }
        for (std::size_t i = 0; i < a.detections.size(); ++i) {
            const Detection &x = a.detections[i], &y = b.detections[i];
            const double dc = cv::norm(x.centroid - y.centroid), da = axisDifference(x.angle, y.angle) / kDegree;
            f.maxCentroidDiff = std::max(f.maxCentroidDiff, dc);
            f.maxAngleDiff = std::max(f.maxAngleDiff, da);
            if (x.classIndex != y.classIndex || dc > kSameCentroid || da > kSameAngle)
                f.sameParts = false;
        }
    }
}

/// Position and angle error of the fast detector + calibrated mapping against the rendered truth.
void groundTruth(const std::vector<cv::Mat> &frames, const std::vector<Truth> &truth, FastDetector &fast,
                 const BeltMapping &mapping, const cv::Point2d &origin, Figures &f)
{
    std::vector<double> position, angle;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        const DetectionResult r = fast.detect(frames[k]);
        const std::vector<PartObservation> seen = locateParts(mapping, r.detections, fast.params());
        for (const GeneratedPart &g : truth[k].parts) {
            ++f.rendered;
            const cv::Point2d expected(g.part.x - origin.x, g.part.y - origin.y);
            const PartObservation *best = nullptr;
            for (const PartObservation &o : seen)
                if (o.classIndex == g.kind && (!best || cv::norm(o.position - expected) < cv::norm(best->position - expected)))
                    best = &o;
            if (!best || cv::norm(best->position - expected) > 0.005)
                continue; // not found (e.g. cut by the ROI border)
            ++f.detected;
            position.push_back(cv::norm(best->position - expected) * 1e3);
            if (g.part.shape == PartShape::Rectangle)
                angle.push_back(axisDifference(best->angle, g.part.angle) / kDegree);
        }
    }
    auto stats = [](const std::vector<double> &v, double &mean, double &max) {
        mean = max = 0;
        for (double e : v) {
            mean += e / double(v.size());
            max = std::max(max, e);
        }
    };
    stats(position, f.positionMean, f.positionMax);
    stats(angle, f.angleMean, f.angleMax);
}

/// The Python reference: an interpreter that has cv2, and the script beside this benchmark.
struct PythonSetup
{
    QString interpreter, script, reason;
    [[nodiscard]] bool ok() const { return reason.isEmpty(); }
};

PythonSetup findPython()
{
    PythonSetup s;
    const QString scriptName = QStringLiteral("tests/bench/paper_pipeline.py");
    QStringList scripts{qEnvironmentVariable("DELTAPICK_PAPER_SCRIPT")};
    if (qEnvironmentVariableIsSet("DELTAPICK_SOURCE_DIR"))
        scripts << qEnvironmentVariable("DELTAPICK_SOURCE_DIR") + QLatin1Char('/') + scriptName;
#ifdef DELTAPICK_BENCH_SOURCE_DIR
    scripts << QStringLiteral(DELTAPICK_BENCH_SOURCE_DIR "/paper_pipeline.py");
#endif
    for (const QString &candidate : scripts)
        if (!candidate.isEmpty() && QFileInfo(candidate).isFile()) {
            s.script = candidate;
            break;
        }
    if (s.script.isEmpty()) {
        s.reason = QStringLiteral("paper_pipeline.py not found (set DELTAPICK_PAPER_SCRIPT)");
        return s;
    }
    // The PATH's python3 first; a Python without cv2 (a virtualenv, pyenv) falls back to Debian's.
    QStringList interpreters{qEnvironmentVariable("DELTAPICK_PYTHON"), QStringLiteral("python3"),
                             QStringLiteral("/usr/bin/python3")};
    for (const QString &python : interpreters) {
        if (python.isEmpty())
            continue;
        QProcess probe;
        probe.start(python, {QStringLiteral("-c"), QStringLiteral("import cv2, numpy")});
        if (probe.waitForFinished(30000) && probe.exitStatus() == QProcess::NormalExit && probe.exitCode() == 0) {
            s.interpreter = python;
            return s;
        }
    }
    s.reason = QStringLiteral("no python3 with OpenCV (install python3-opencv)");
    return s;
}

std::optional<QJsonObject> runPython(const PythonSetup &py, const QString &paramsPath, const QStringList &dirs,
                                     int repeats, QString &error)
{
    QProcess process;
    QStringList args{py.script, QStringLiteral("--params"), paramsPath, QStringLiteral("--repeats"),
                     QString::number(repeats), QStringLiteral("--threads"), QStringLiteral("1")};
    args += dirs;
    process.start(py.interpreter, args);
    if (!process.waitForFinished(30 * 60 * 1000) || process.exitCode() != 0) {
        error = QStringLiteral("paper_pipeline.py failed: %1 %2")
                    .arg(process.errorString(), QString::fromUtf8(process.readAllStandardError()).trimmed());
        return std::nullopt;
    }
    const QList<QByteArray> lines = process.readAllStandardOutput().trimmed().split('\n');
    const QJsonDocument doc = QJsonDocument::fromJson(lines.isEmpty() ? QByteArray() : lines.back());
    if (!doc.isObject() || !doc.object().contains(QLatin1String("sets"))) {
        error = QStringLiteral("paper_pipeline.py printed no result");
        return std::nullopt;
    }
    return doc.object();
}

/// Python's detections against the C++ paper pipeline's: same count per frame and class, centroids.
void comparePython(const QJsonArray &pythonFrames, const std::vector<cv::Mat> &frames, PaperDetector &paper, Figures &f)
{
    bool same = pythonFrames.size() == qsizetype(frames.size());
    for (std::size_t k = 0; k < frames.size() && same; ++k) {
        const DetectionResult a = paper.detect(frames[k]);
        const QJsonArray py = pythonFrames[qsizetype(k)].toArray();
        if (py.size() != qsizetype(a.detections.size())) {
            same = false;
            break;
        }
        for (const Detection &d : a.detections) {
            double nearest = 1e9;
            for (const QJsonValue &v : py) {
                const QJsonArray e = v.toArray();
                if (e[0].toInt() == d.classIndex)
                    nearest = std::min(nearest, std::hypot(e[1].toDouble() - d.centroid.x, e[2].toDouble() - d.centroid.y));
            }
            f.pythonMaxCentroidDiff = std::max(f.pythonMaxCentroidDiff, nearest);
            same = same && nearest <= kSameCentroid;
        }
    }
    f.pythonSameParts = same;
}

QJsonValue optionalNumber(double v) { return std::isnan(v) ? QJsonValue(QJsonValue::Null) : QJsonValue(v); }

std::string optionalText(double v, int decimals) { return std::isnan(v) ? std::string("n/m") : fmt(v, decimals); }

} // namespace

int runVision(const BenchOptions &o)
{
    cv::setNumThreads(1);
    const int framesPerConfig = o.quick ? 2 : 8;
    const std::vector<Config> configs{{{640, 480}, 1},  {{640, 480}, 10},  {{640, 480}, 50},
                                      {{1280, 720}, 1}, {{1280, 720}, 10}, {{1280, 720}, 50}};
    QTemporaryDir temp;
    if (!temp.isValid()) {
        std::fprintf(stderr, "cannot create a temporary directory\n");
        return 1;
    }

    std::vector<Figures> figures(configs.size());
    std::vector<std::vector<cv::Mat>> frames(configs.size());
    QJsonObject calibrationJson;
    QStringList dirs;
    QString paramsPath;
    std::vector<DetectorParams> paramsPerConfig(configs.size());
    std::optional<BeltMapping> mapping;
    cv::Point2d origin;
    for (std::size_t c = 0; c < configs.size(); ++c) {
        const Config &cfg = configs[c];
        const CameraModel camera = CameraModel::rigDefault(cfg.size);
        const SceneRenderer renderer(camera);
        if (c == 0 || configs[c - 1].size != cfg.size) {
            const VirtualCalibration cal = calibrateVirtualRig(renderer, o.seed + std::uint64_t(cfg.size.width));
            if (!cal.ok()) {
                std::fprintf(stderr, "calibration of the virtual rig failed: %s\n", qPrintable(cal.error()));
                return 1;
            }
            mapping.emplace(cal.intrinsics.calibration, cal.plane.calibration, cal.motion.calibration);
            origin = cal.boardCentre;
            const double scaleError = 100.0 * (cal.motion.calibration.scale / VirtualCalibrationSettings{}.scale - 1.0);
            calibrationJson.insert(QStringLiteral("%1x%2").arg(cfg.size.width).arg(cfg.size.height),
                                   QJsonObject{{QStringLiteral("views"), int(cal.intrinsics.calibration.imagePoints.size())},
                                               {QStringLiteral("rms_px"), cal.intrinsics.calibration.rms},
                                               {QStringLiteral("fx_error_pct"),
                                                100.0 * (cal.intrinsics.calibration.cameraMatrix(0, 0) / camera.cameraMatrix(0, 0) - 1.0)},
                                               {QStringLiteral("belt_plane_heldout_rms_mm"), cal.plane.calibration.heldOut.rms * 1e3},
                                               {QStringLiteral("scale_error_pct"), scaleError}});
        }
        DetectorParams params = defaultDetectorParams();
        params.roi = beltRoiPixels(camera, 0.44, 4);
        paramsPerConfig[c] = params;
        std::vector<Truth> truth;
        const QString dir = temp.filePath(cfg.name());
        QDir().mkpath(dir);
        for (int k = 0; k < framesPerConfig; ++k) {
            const std::uint64_t seed = o.seed * 1000 + std::uint64_t(c * 100 + std::size_t(k));
            Truth t;
            t.parts = generateParts(referencePartKinds(), cfg.parts, visibleBeltArea(camera, 0.4, 10), 0.008, seed);
            frames[c].push_back(renderer.render(makeScene(t.parts, seed), seed));
            truth.push_back(t);
            cv::imwrite(QStringLiteral("%1/frame_%2.png").arg(dir).arg(k, 3, 10, QLatin1Char('0')).toStdString(),
                        frames[c].back());
        }
        dirs << dir;
        PaperDetector paper(params);
        FastDetector fast(params);
        timeCpp(frames[c], paper, fast, o.repeats, figures[c]);
        compareCpp(frames[c], paper, fast, figures[c]);
        groundTruth(frames[c], truth, fast, *mapping, origin, figures[c]);
    }
    // Every configuration uses the same detector parameters except the ROI; Python gets them per set.
    const PythonSetup python = findPython();
    QString pythonError = python.reason;
    QJsonObject pythonInfo;
    if (python.ok()) {
        for (std::size_t c = 0; c < configs.size() && pythonError.isEmpty(); ++c) {
            paramsPath = temp.filePath(configs[c].name() + QStringLiteral(".json"));
            QFile file(paramsPath);
            if (!file.open(QIODevice::WriteOnly)) {
                pythonError = QStringLiteral("cannot write %1").arg(paramsPath);
                break;
            }
            file.write(paramsToJson(paramsPerConfig[c]));
            file.close();
            const auto result = runPython(python, paramsPath, {dirs[qsizetype(c)]}, o.repeats, pythonError);
            if (!result)
                break;
            pythonInfo = QJsonObject{{QStringLiteral("interpreter"), python.interpreter},
                                     {QStringLiteral("opencv"), result->value(QLatin1String("opencv"))},
                                     {QStringLiteral("numpy"), result->value(QLatin1String("numpy"))},
                                     {QStringLiteral("python"), result->value(QLatin1String("python"))},
                                     {QStringLiteral("threads"), result->value(QLatin1String("threads"))}};
            const QJsonObject set = result->value(QLatin1String("sets")).toObject().value(configs[c].name()).toObject();
            figures[c].pythonMs = set.value(QLatin1String("ms_per_frame")).toDouble();
            PaperDetector paper(paramsPerConfig[c]);
            comparePython(set.value(QLatin1String("detections")).toArray(), frames[c], paper, figures[c]);
        }
    }
    if (!pythonError.isEmpty())
        for (Figures &f : figures)
            f.pythonMs = kNotMeasured;

    Table table({"frame", "parts", "(a) paper C++ [ms]", "(b) paper Python [ms]", "(c) fast [ms]", "a/c", "b/a", "b/c",
                 "c = a", "max d [px]", "b = a", "pos err mean/max [mm]", "angle err mean/max [deg]"});
    QJsonArray configJson;
    double targetRatio = 0;
    bool allSame = true;
    for (std::size_t c = 0; c < configs.size(); ++c) {
        const Config &cfg = configs[c];
        const Figures &f = figures[c];
        const double ratio = f.paperMs / f.fastMs;
        if (cfg.size == cv::Size(1280, 720) && cfg.parts == 10)
            targetRatio = ratio;
        allSame = allSame && f.sameParts;
        const double pythonOverPaper = f.pythonMs / f.paperMs, pythonOverFast = f.pythonMs / f.fastMs; // NaN stays NaN
        table.add({std::to_string(cfg.size.width) + "x" + std::to_string(cfg.size.height), std::to_string(cfg.parts),
                   fmt(f.paperMs, 3), optionalText(f.pythonMs, 3), fmt(f.fastMs, 3), fmt(ratio, 2),
                   optionalText(pythonOverPaper, 2), optionalText(pythonOverFast, 2), f.sameParts ? "yes" : "NO", fmt(f.maxCentroidDiff, 3),
                   f.pythonSameParts ? (*f.pythonSameParts ? "yes" : "NO") : "n/m",
                   fmt(f.positionMean, 2) + " / " + fmt(f.positionMax, 2), fmt(f.angleMean, 2) + " / " + fmt(f.angleMax, 2)});
        configJson.append(QJsonObject{
            {QStringLiteral("resolution"), QStringLiteral("%1x%2").arg(cfg.size.width).arg(cfg.size.height)},
            {QStringLiteral("parts"), cfg.parts},
            {QStringLiteral("frames"), framesPerConfig},
            {QStringLiteral("paper_cpp_ms"), f.paperMs},
            {QStringLiteral("paper_python_ms"), optionalNumber(f.pythonMs)},
            {QStringLiteral("fast_ms"), f.fastMs},
            {QStringLiteral("paper_over_fast"), ratio},
            {QStringLiteral("python_over_paper"), optionalNumber(pythonOverPaper)},
            {QStringLiteral("python_over_fast"), optionalNumber(pythonOverFast)},
            {QStringLiteral("fast_same_parts_as_paper"), f.sameParts},
            {QStringLiteral("max_centroid_diff_px"), f.maxCentroidDiff},
            {QStringLiteral("max_angle_diff_deg"), f.maxAngleDiff},
            {QStringLiteral("python_same_parts_as_paper"),
             f.pythonSameParts ? QJsonValue(*f.pythonSameParts) : QJsonValue(QJsonValue::Null)},
            {QStringLiteral("python_max_centroid_diff_px"), f.pythonSameParts ? QJsonValue(f.pythonMaxCentroidDiff) : QJsonValue(QJsonValue::Null)},
            {QStringLiteral("parts_rendered"), f.rendered},
            {QStringLiteral("parts_located"), f.detected},
            {QStringLiteral("position_error_mean_mm"), f.positionMean},
            {QStringLiteral("position_error_max_mm"), f.positionMax},
            {QStringLiteral("angle_error_mean_deg"), f.angleMean},
            {QStringLiteral("angle_error_max_deg"), f.angleMax},
        });
    }
    table.print();
    std::printf("one thread (cv::setNumThreads(1)); median of %d runs over %d rendered frames per row; n/m = not measured%s\n",
                o.repeats, framesPerConfig, pythonError.isEmpty() ? "" : qPrintable(QStringLiteral(" (%1)").arg(pythonError)));
    std::printf("c = a: fast finds the paper's parts within %.1f px and %.0f deg; errors: fast pipeline + calibration "
                "chain on rendered boards vs the rig's ground truth\n",
                kSameCentroid, kSameAngle);
    std::printf("target: (c) >= %.0fx faster than (a) at 1280x720 with 10 parts: %.2fx, %s\n", kTargetRatio, targetRatio,
                targetRatio >= kTargetRatio ? "met" : "NOT met");
    QJsonObject pythonJson = python.ok() && pythonError.isEmpty()
                                 ? pythonInfo
                                 : QJsonObject{{QStringLiteral("reason"), pythonError}};
    pythonJson.insert(QStringLiteral("measured"), pythonError.isEmpty());
    printJsonLine(QJsonObject{
        {QStringLiteral("benchmark"), QStringLiteral("vision")},
        {QStringLiteral("threads"), 1},
        {QStringLiteral("repeats"), o.repeats},
        {QStringLiteral("seed"), double(o.seed)},
        {QStringLiteral("python"), pythonJson},
        {QStringLiteral("calibration"), calibrationJson},
        {QStringLiteral("configs"), configJson},
        {QStringLiteral("fast_same_parts_as_paper"), allSame},
        {QStringLiteral("target"), QJsonObject{{QStringLiteral("config"), QStringLiteral("1280x720_10")},
                                               {QStringLiteral("required_paper_over_fast"), kTargetRatio},
                                               {QStringLiteral("paper_over_fast"), targetRatio},
                                               {QStringLiteral("met"), targetRatio >= kTargetRatio}}},
    });
    return 0;
}

} // namespace deltapick::bench
