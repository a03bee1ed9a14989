#include "core/vision/detector_params_io.h"

#include "core/files/atomic_file.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace deltapick::vision {

namespace {

const QLatin1String kFormat("deltapick-detector-params");
constexpr int kVersion = 1;

QJsonArray pair(int a, int b) { return QJsonArray{a, b}; }

bool readPair(const QJsonObject &o, const char *key, int &a, int &b, const QString &field, QStringList &errors)
{
    const QJsonValue v = o.value(QLatin1String(key));
    const QJsonArray arr = v.toArray();
    if (!v.isArray() || arr.size() != 2 || !arr[0].isDouble() || !arr[1].isDouble()) {
        errors << QStringLiteral("%1.%2 = %3: expected [min, max]")
                      .arg(field, QLatin1String(key),
                           QString::fromUtf8(QJsonDocument(QJsonArray{v}).toJson(QJsonDocument::Compact)));
        return false;
    }
    a = arr[0].toInt();
    b = arr[1].toInt();
    return true;
}

void readNumber(const QJsonObject &o, const char *key, double &value, QStringList &errors)
{
    if (!o.contains(QLatin1String(key)))
        return;
    const QJsonValue v = o.value(QLatin1String(key));
    if (!v.isDouble()) {
        errors << QStringLiteral("%1: not a number").arg(QLatin1String(key));
        return;
    }
    value = v.toDouble();
}

void readInt(const QJsonObject &o, const char *key, int &value, QStringList &errors)
{
    double d = value;
    readNumber(o, key, d, errors);
    value = int(d);
}

} // namespace

QByteArray paramsToJson(const DetectorParams &p)
{
    QJsonArray classes;
    for (const ColourClass &c : p.classes) {
        classes.append(QJsonObject{
            {QStringLiteral("name"), c.name},
            {QStringLiteral("hue"), pair(c.range.hueMin, c.range.hueMax)},
            {QStringLiteral("saturation"), pair(c.range.satMin, c.range.satMax)},
            {QStringLiteral("value"), pair(c.range.valMin, c.range.valMax)},
            {QStringLiteral("partHeight"), c.partHeight},
            {QStringLiteral("partLength"), c.partLength},
            {QStringLiteral("partWidth"), c.partWidth},
            {QStringLiteral("overlayColour"),
             QJsonArray{int(c.overlayColour[0]), int(c.overlayColour[1]), int(c.overlayColour[2])}},
        });
    }
    const QJsonObject top{
        {QStringLiteral("format"), kFormat},
        {QStringLiteral("version"), kVersion},
        {QStringLiteral("roi"), QJsonObject{{QStringLiteral("x"), p.roi.x},
                                            {QStringLiteral("y"), p.roi.y},
                                            {QStringLiteral("width"), p.roi.width},
                                            {QStringLiteral("height"), p.roi.height}}},
        {QStringLiteral("openSize"), p.openSize},
        {QStringLiteral("closeSize"), p.closeSize},
        {QStringLiteral("kernelShape"),
         p.kernelShape == KernelShape::Rect ? QStringLiteral("rect") : QStringLiteral("ellipse")},
        {QStringLiteral("minArea"), p.minArea},
        {QStringLiteral("maxArea"), p.maxArea},
        {QStringLiteral("sizeTolerance"), p.sizeTolerance},
        {QStringLiteral("minAspect"), p.minAspect},
        {QStringLiteral("maxAspect"), p.maxAspect},
        {QStringLiteral("blackLevel"), p.blackLevel},
        {QStringLiteral("saturatedFraction"), p.saturatedFraction},
        {QStringLiteral("classes"), classes},
    };
    return QJsonDocument(top).toJson(QJsonDocument::Indented);
}

ParamsLoadResult paramsFromJson(const QByteArray &json)
{
    ParamsLoadResult result;
    result.params = defaultDetectorParams();
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (doc.isNull() || !doc.isObject()) {
        result.errors << QStringLiteral("not a JSON object: %1 at offset %2")
                             .arg(parseError.errorString())
                             .arg(parseError.offset);
        return result;
    }
    const QJsonObject o = doc.object();
    if (o.value(QLatin1String("format")).toString() != kFormat) {
        result.errors << QStringLiteral("format = \"%1\": expected \"%2\"")
                             .arg(o.value(QLatin1String("format")).toString(), kFormat);
        return result;
    }
    if (o.value(QLatin1String("version")).toInt() != kVersion) {
        result.errors << QStringLiteral("version = %1: this DeltaPick reads version %2")
                             .arg(o.value(QLatin1String("version")).toInt())
                             .arg(kVersion);
        return result;
    }
    DetectorParams p = defaultDetectorParams();
    QStringList errors;
    const QJsonObject roi = o.value(QLatin1String("roi")).toObject();
    readInt(roi, "x", p.roi.x, errors);
    readInt(roi, "y", p.roi.y, errors);
    readInt(roi, "width", p.roi.width, errors);
    readInt(roi, "height", p.roi.height, errors);
    readInt(o, "openSize", p.openSize, errors);
    readInt(o, "closeSize", p.closeSize, errors);
    const QString shape = o.value(QLatin1String("kernelShape")).toString(QStringLiteral("rect"));
    if (shape == QLatin1String("rect"))
        p.kernelShape = KernelShape::Rect;
    else if (shape == QLatin1String("ellipse"))
        p.kernelShape = KernelShape::Ellipse;
    else
        errors << QStringLiteral("kernelShape = \"%1\": expected \"rect\" or \"ellipse\"").arg(shape);
    readNumber(o, "minArea", p.minArea, errors);
    readNumber(o, "sizeTolerance", p.sizeTolerance, errors);
    readNumber(o, "maxArea", p.maxArea, errors);
    readNumber(o, "minAspect", p.minAspect, errors);
    readNumber(o, "maxAspect", p.maxAspect, errors);
    readNumber(o, "blackLevel", p.blackLevel, errors);
    readNumber(o, "saturatedFraction", p.saturatedFraction, errors);

    if (!o.value(QLatin1String("classes")).isArray()) {
        errors << QStringLiteral("classes: missing or not a list");
    } else {
        p.classes.clear();
        const QJsonArray classes = o.value(QLatin1String("classes")).toArray();
        for (qsizetype i = 0; i < classes.size(); ++i) {
            const QJsonObject c = classes[i].toObject();
            const QString field = QStringLiteral("classes[%1]").arg(i);
            ColourClass cls;
            cls.name = c.value(QLatin1String("name")).toString();
            readPair(c, "hue", cls.range.hueMin, cls.range.hueMax, field, errors);
            readPair(c, "saturation", cls.range.satMin, cls.range.satMax, field, errors);
            readPair(c, "value", cls.range.valMin, cls.range.valMax, field, errors);
            readNumber(c, "partHeight", cls.partHeight, errors);
            readNumber(c, "partLength", cls.partLength, errors);
            readNumber(c, "partWidth", cls.partWidth, errors);
            const QJsonArray colour = c.value(QLatin1String("overlayColour")).toArray();
            if (colour.size() == 3)
                cls.overlayColour = cv::Scalar(colour[0].toInt(), colour[1].toInt(), colour[2].toInt());
            p.classes.push_back(cls);
        }
    }
    errors += validateParams(p);
    if (!errors.isEmpty()) {
        result.errors = errors;
        return result;
    }
    result.ok = true;
    result.params = p;
    return result;
}

ParamsLoadResult loadParams(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        ParamsLoadResult r;
        r.params = defaultDetectorParams();
        r.errors << QStringLiteral("cannot read detector parameters %1: %2").arg(path, file.errorString());
        return r;
    }
    ParamsLoadResult r = paramsFromJson(file.readAll());
    for (QString &e : r.errors)
        e = QStringLiteral("%1: %2").arg(path, e);
    return r;
}

QString saveParams(const DetectorParams &params, const QString &path)
{
    const QStringList errors = validateParams(params);
    if (!errors.isEmpty())
        return QStringLiteral("not saved, invalid parameters: %1").arg(errors.join(QStringLiteral("; ")));
    return files::writeFileAtomically(path, paramsToJson(params));
}

} // namespace deltapick::vision
