#include "core/vision/calibration/calibration_json.h"

#include <QJsonArray>

#include <cmath>

namespace deltapick::vision {

namespace {

// ---- writing ----

QJsonArray numbers(const double *v, int n)
{
    QJsonArray a;
    for (int i = 0; i < n; ++i)
        a.append(v[i]);
    return a;
}

template<int R, int C>
QJsonArray matrix(const cv::Matx<double, R, C> &m)
{
    QJsonArray rows;
    for (int r = 0; r < R; ++r)
        rows.append(numbers(&m(r, 0), C));
    return rows;
}

template<int N>
QJsonArray vec(const cv::Vec<double, N> &v)
{
    return numbers(v.val, N);
}

QJsonArray vec(const Eigen::Vector3d &v) { return numbers(v.data(), 3); }

QJsonArray points(const std::vector<cv::Point2f> &pts)
{
    QJsonArray a;
    for (const cv::Point2f &p : pts)
        a.append(QJsonArray{double(p.x), double(p.y)});
    return a;
}

QJsonArray doubles(const std::vector<double> &v)
{
    QJsonArray a;
    for (double d : v)
        a.append(d);
    return a;
}

QJsonObject board(const ChessboardSpec &b)
{
    return {{QStringLiteral("cols"), b.innerCorners.width},
            {QStringLiteral("rows"), b.innerCorners.height},
            {QStringLiteral("squareSize"), b.squareSize}};
}

QJsonObject report(const ValidationReport &r)
{
    return {{QStringLiteral("count"), r.count},
            {QStringLiteral("rms"), r.rms},
            {QStringLiteral("mean"), r.mean},
            {QStringLiteral("max"), r.max},
            {QStringLiteral("errors"), doubles(r.errors)}};
}

QJsonArray pairs(const std::vector<PointPair> &pp)
{
    QJsonArray a;
    for (const PointPair &p : pp)
        a.append(QJsonObject{{QStringLiteral("belt"), vec(p.belt)}, {QStringLiteral("robot"), vec(p.robot)}});
    return a;
}

// ---- reading ----

constexpr int kMaxCorners = 1000;     ///< inner corners of a chessboard along one side
constexpr int kMaxImageSide = 32768;  ///< [px] keeps width × height within int (cv::Size::area)
constexpr int kMaxCount = 1000000;    ///< points in a validation report

class Reader
{
public:
    explicit Reader(QStringList &errors) : m_errors(errors) {}

    void fail(const QString &field, const QString &why) { m_errors << QStringLiteral("%1: %2").arg(field, why); }
    [[nodiscard]] bool ok() const { return m_errors.size() == m_start; }

    double number(const QJsonObject &o, const QString &prefix, const char *key, bool positive = false)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        const QString field = prefix + QLatin1Char('.') + QLatin1String(key);
        if (!v.isDouble()) {
            fail(field, v.isUndefined() ? QStringLiteral("missing") : QStringLiteral("not a number"));
            return 0.0;
        }
        const double d = v.toDouble();
        if (!std::isfinite(d) || (positive && !(d > 0))) {
            fail(field, QStringLiteral("= %1: must be %2").arg(d).arg(positive ? QStringLiteral("> 0") : QStringLiteral("finite")));
            return 0.0;
        }
        return d;
    }

    /// A whole number in [min, max]: a count, a board's corners, an image side. 0.5 must not pass as
    /// "> 0" and then be stored as 0, and a value beyond int must not reach a cast.
    int integer(const QJsonValue &v, const QString &field, int min, int max)
    {
        if (!v.isDouble()) {
            fail(field, v.isUndefined() ? QStringLiteral("missing") : QStringLiteral("not a number"));
            return 0;
        }
        const double d = v.toDouble();
        if (!(d >= min && d <= max) || d != std::floor(d)) {
            fail(field, QStringLiteral("= %1: must be a whole number from %2 to %3").arg(d).arg(min).arg(max));
            return 0;
        }
        return int(d);
    }

    int integer(const QJsonObject &o, const QString &prefix, const char *key, int min, int max)
    {
        return integer(o.value(QLatin1String(key)), prefix + QLatin1Char('.') + QLatin1String(key), min, max);
    }

    bool array(const QJsonValue &v, const QString &field, qsizetype size, std::vector<double> &out)
    {
        const QJsonArray a = v.toArray();
        if (!v.isArray() || (size >= 0 && a.size() != size)) {
            fail(field, size >= 0 ? QStringLiteral("expected a list of %1 numbers").arg(size) : QStringLiteral("expected a list"));
            return false;
        }
        out.clear();
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!a[i].isDouble() || !std::isfinite(a[i].toDouble())) {
                fail(QStringLiteral("%1[%2]").arg(field).arg(i), QStringLiteral("not a finite number"));
                return false;
            }
            out.push_back(a[i].toDouble());
        }
        return true;
    }

    template<int R, int C>
    void matrix(const QJsonObject &o, const QString &prefix, const char *key, cv::Matx<double, R, C> &m)
    {
        const QString field = prefix + QLatin1Char('.') + QLatin1String(key);
        const QJsonArray rows = o.value(QLatin1String(key)).toArray();
        if (rows.size() != R) {
            fail(field, QStringLiteral("expected %1 rows of %2 numbers").arg(R).arg(C));
            return;
        }
        std::vector<double> row;
        for (int r = 0; r < R; ++r) {
            if (!array(rows[r], QStringLiteral("%1[%2]").arg(field).arg(r), C, row))
                return;
            for (int c = 0; c < C; ++c)
                m(r, c) = row[std::size_t(c)];
        }
    }

    template<int N>
    void vec(const QJsonObject &o, const QString &prefix, const char *key, cv::Vec<double, N> &v)
    {
        std::vector<double> a;
        if (array(o.value(QLatin1String(key)), prefix + QLatin1Char('.') + QLatin1String(key), N, a))
            for (int i = 0; i < N; ++i)
                v[i] = a[std::size_t(i)];
    }

    void vec(const QJsonValue &value, const QString &field, Eigen::Vector3d &v)
    {
        std::vector<double> a;
        if (array(value, field, 3, a))
            v = Eigen::Vector3d(a[0], a[1], a[2]);
    }

    void doubles(const QJsonObject &o, const QString &prefix, const char *key, std::vector<double> &v)
    {
        array(o.value(QLatin1String(key)), prefix + QLatin1Char('.') + QLatin1String(key), -1, v);
    }

    void points(const QJsonValue &value, const QString &field, std::vector<cv::Point2f> &pts)
    {
        pts.clear();
        if (!value.isArray()) {
            fail(field, QStringLiteral("expected a list of [x, y] points"));
            return;
        }
        const QJsonArray a = value.toArray();
        std::vector<double> p;
        for (qsizetype i = 0; i < a.size(); ++i) {
            if (!array(a[i], QStringLiteral("%1[%2]").arg(field).arg(i), 2, p))
                return;
            // Image points are stored as float: a value beyond any image would become infinite.
            constexpr double kMaxPixel = 1e6;
            if (!(std::abs(p[0]) <= kMaxPixel && std::abs(p[1]) <= kMaxPixel)) {
                fail(QStringLiteral("%1[%2]").arg(field).arg(i),
                     QStringLiteral("(%1, %2) px lies outside any image (|x|, |y| ≤ 1e6 px)").arg(p[0]).arg(p[1]));
                return;
            }
            pts.emplace_back(float(p[0]), float(p[1]));
        }
    }

    void board(const QJsonObject &o, const QString &prefix, ChessboardSpec &b)
    {
        const QJsonObject j = o.value(QLatin1String("board")).toObject();
        const QString field = prefix + QStringLiteral(".board");
        b.innerCorners.width = integer(j, field, "cols", 1, kMaxCorners);
        b.innerCorners.height = integer(j, field, "rows", 1, kMaxCorners);
        b.squareSize = number(j, field, "squareSize", true);
    }

    void report(const QJsonObject &o, const QString &prefix, const char *key, ValidationReport &r)
    {
        const QJsonObject j = o.value(QLatin1String(key)).toObject();
        const QString field = prefix + QLatin1Char('.') + QLatin1String(key);
        r.count = integer(j, field, "count", 0, kMaxCount);
        r.rms = number(j, field, "rms");
        r.mean = number(j, field, "mean");
        r.max = number(j, field, "max");
        doubles(j, field, "errors", r.errors);
    }

    void pairs(const QJsonObject &o, const QString &prefix, const char *key, std::vector<PointPair> &pp)
    {
        pp.clear();
        const QJsonArray a = o.value(QLatin1String(key)).toArray();
        for (qsizetype i = 0; i < a.size(); ++i) {
            const QJsonObject p = a[i].toObject();
            const QString field = QStringLiteral("%1.%2[%3]").arg(prefix, QLatin1String(key)).arg(i);
            PointPair pair;
            vec(p.value(QLatin1String("belt")), field + QStringLiteral(".belt"), pair.belt);
            vec(p.value(QLatin1String("robot")), field + QStringLiteral(".robot"), pair.robot);
            pp.push_back(pair);
        }
    }

    void rotation(const QString &field, const cv::Matx33d &r)
    {
        const cv::Matx33d e = r.t() * r - cv::Matx33d::eye();
        if (cv::norm(e) > 1e-6 || cv::determinant(r) < 0)
            fail(field, QStringLiteral("not a rotation matrix"));
    }

private:
    QStringList &m_errors;
    qsizetype m_start = m_errors.size();
};

const QString kInputs = QStringLiteral("inputs");
const QString kResult = QStringLiteral("result");
const QString kResiduals = QStringLiteral("residuals");

} // namespace

StepJson toJson(const IntrinsicsCalibration &c)
{
    QJsonArray views;
    for (const auto &v : c.imagePoints)
        views.append(points(v));
    StepJson j;
    j.inputs = {{QStringLiteral("board"), board(c.board)},
                {QStringLiteral("imageSize"), QJsonArray{c.imageSize.width, c.imageSize.height}},
                {QStringLiteral("views"), views}};
    j.result = {{QStringLiteral("cameraMatrix"), matrix(c.cameraMatrix)}, {QStringLiteral("distortion"), vec(c.distortion)}};
    j.residuals = {{QStringLiteral("rms"), c.rms},
                   {QStringLiteral("perViewRms"), doubles(c.perViewRms)},
                   {QStringLiteral("coverage"), c.coverage}};
    return j;
}

bool fromJson(const StepJson &j, IntrinsicsCalibration &c, QStringList &errors)
{
    Reader r(errors);
    r.board(j.inputs, kInputs, c.board);
    const QString sizeField = QStringLiteral("inputs.imageSize");
    const QJsonArray size = j.inputs.value(QLatin1String("imageSize")).toArray();
    if (size.size() == 2)
        c.imageSize = cv::Size(r.integer(size[0], sizeField + QStringLiteral("[0]"), 1, kMaxImageSide),
                               r.integer(size[1], sizeField + QStringLiteral("[1]"), 1, kMaxImageSide));
    else
        r.fail(sizeField, QStringLiteral("expected [width, height] in pixels"));
    c.imagePoints.clear();
    const QJsonArray views = j.inputs.value(QLatin1String("views")).toArray();
    for (qsizetype i = 0; i < views.size(); ++i) {
        std::vector<cv::Point2f> v;
        r.points(views[i], QStringLiteral("inputs.views[%1]").arg(i), v);
        c.imagePoints.push_back(v);
    }
    r.matrix(j.result, kResult, "cameraMatrix", c.cameraMatrix);
    if (!(c.cameraMatrix(0, 0) > 0) || !(c.cameraMatrix(1, 1) > 0) || c.cameraMatrix(2, 2) != 1.0)
        r.fail(QStringLiteral("result.cameraMatrix"), QStringLiteral("fx, fy must be > 0 and K[2][2] = 1"));
    r.vec(j.result, kResult, "distortion", c.distortion);
    c.rms = r.number(j.residuals, kResiduals, "rms");
    r.doubles(j.residuals, kResiduals, "perViewRms", c.perViewRms);
    c.coverage = r.number(j.residuals, kResiduals, "coverage");
    return r.ok();
}

StepJson toJson(const BeltPlaneCalibration &c)
{
    StepJson j;
    j.inputs = {{QStringLiteral("board"), board(c.board)},
                {QStringLiteral("imagePoints"), points(c.imagePoints)},
                {QStringLiteral("boardThickness"), c.boardThickness}};
    j.result = {{QStringLiteral("rotation"), matrix(c.rotation)},
                {QStringLiteral("translation"), vec(c.translation)},
                {QStringLiteral("upNormal"), vec(c.upNormal)}};
    j.residuals = {{QStringLiteral("reprojectionRms"), c.reprojectionRms},
                   {QStringLiteral("residual"), report(c.residual)},
                   {QStringLiteral("heldOut"), report(c.heldOut)}};
    return j;
}

bool fromJson(const StepJson &j, BeltPlaneCalibration &c, QStringList &errors)
{
    Reader r(errors);
    r.board(j.inputs, kInputs, c.board);
    r.points(j.inputs.value(QLatin1String("imagePoints")), QStringLiteral("inputs.imagePoints"), c.imagePoints);
    c.boardThickness = r.number(j.inputs, kInputs, "boardThickness");
    r.matrix(j.result, kResult, "rotation", c.rotation);
    r.rotation(QStringLiteral("result.rotation"), c.rotation);
    r.vec(j.result, kResult, "translation", c.translation);
    r.vec(j.result, kResult, "upNormal", c.upNormal);
    if (std::abs(cv::norm(c.upNormal) - 1.0) > 1e-6)
        r.fail(QStringLiteral("result.upNormal"), QStringLiteral("not a unit vector"));
    c.reprojectionRms = r.number(j.residuals, kResiduals, "reprojectionRms");
    r.report(j.residuals, kResiduals, "residual", c.residual);
    r.report(j.residuals, kResiduals, "heldOut", c.heldOut);
    return r.ok();
}

StepJson toJson(const BeltMotionCalibration &c)
{
    QJsonArray shots;
    for (const BeltShot &s : c.shots)
        shots.append(QJsonObject{{QStringLiteral("counts"), s.counts}, {QStringLiteral("corners"), points(s.corners)}});
    StepJson j;
    j.inputs = {{QStringLiteral("shots"), shots}};
    j.result = {{QStringLiteral("direction"), vec(c.direction)}, {QStringLiteral("scale"), c.scale}};
    j.residuals = {{QStringLiteral("scaleSpread"), c.scaleSpread},
                   {QStringLiteral("residual"), c.residual},
                   {QStringLiteral("rotation"), c.rotation},
                   {QStringLiteral("pairScales"), doubles(c.pairScales)}};
    return j;
}

bool fromJson(const StepJson &j, BeltMotionCalibration &c, QStringList &errors)
{
    Reader r(errors);
    c.shots.clear();
    const QJsonArray shots = j.inputs.value(QLatin1String("shots")).toArray();
    for (qsizetype i = 0; i < shots.size(); ++i) {
        const QJsonObject s = shots[i].toObject();
        BeltShot shot;
        const QString field = QStringLiteral("inputs.shots[%1]").arg(i);
        shot.counts = r.number(s, field, "counts");
        r.points(s.value(QLatin1String("corners")), field + QStringLiteral(".corners"), shot.corners);
        c.shots.push_back(shot);
    }
    r.vec(j.result, kResult, "direction", c.direction);
    if (std::abs(cv::norm(c.direction) - 1.0) > 1e-6)
        r.fail(QStringLiteral("result.direction"), QStringLiteral("not a unit vector"));
    c.scale = r.number(j.result, kResult, "scale", true);
    c.scaleSpread = r.number(j.residuals, kResiduals, "scaleSpread");
    c.residual = r.number(j.residuals, kResiduals, "residual");
    c.rotation = r.number(j.residuals, kResiduals, "rotation");
    r.doubles(j.residuals, kResiduals, "pairScales", c.pairScales);
    return r.ok();
}

StepJson toJson(const RegistrationCalibration &c)
{
    StepJson j;
    j.inputs = {{QStringLiteral("fitPoints"), pairs(c.fitPoints)},
                {QStringLiteral("validationPoints"), pairs(c.validationPoints)}};
    QJsonArray rows;
    const Eigen::Matrix4d m = c.robotFromBelt.matrix();
    for (int r = 0; r < 4; ++r)
        rows.append(QJsonArray{m(r, 0), m(r, 1), m(r, 2), m(r, 3)});
    j.result = {{QStringLiteral("robotFromBelt"), rows}};
    j.residuals = {{QStringLiteral("residual"), report(c.residual)},
                   {QStringLiteral("leaveOneOut"), report(c.leaveOneOut)},
                   {QStringLiteral("validation"), report(c.validation)}};
    return j;
}

bool fromJson(const StepJson &j, RegistrationCalibration &c, QStringList &errors)
{
    Reader r(errors);
    r.pairs(j.inputs, kInputs, "fitPoints", c.fitPoints);
    r.pairs(j.inputs, kInputs, "validationPoints", c.validationPoints);
    cv::Matx44d m;
    r.matrix(j.result, kResult, "robotFromBelt", m);
    cv::Matx33d rot;
    for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
            rot(a, b) = m(a, b);
    r.rotation(QStringLiteral("result.robotFromBelt"), rot);
    Eigen::Matrix4d e;
    for (int a = 0; a < 4; ++a)
        for (int b = 0; b < 4; ++b)
            e(a, b) = m(a, b);
    c.robotFromBelt.matrix() = e;
    r.report(j.residuals, kResiduals, "residual", c.residual);
    r.report(j.residuals, kResiduals, "leaveOneOut", c.leaveOneOut);
    r.report(j.residuals, kResiduals, "validation", c.validation);
    return r.ok();
}

} // namespace deltapick::vision
