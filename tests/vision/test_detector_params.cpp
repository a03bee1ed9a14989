// Detector parameters are live-tunable and persisted: JSON round trip, every invalid field named, a
// corrupt file refused with the current parameters kept, atomic saving, and revisions for live tuning.
#include "core/vision/detector_params_io.h"
#include "core/vision/detector_settings.h"
#include "file_size_limit.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <thread>

using namespace deltapick::vision;

class TestDetectorParams : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void params_roundTripThroughJson()
    {
        DetectorParams p = defaultDetectorParams();
        p.roi = cv::Rect(10, 20, 600, 300);
        p.openSize = 5;
        p.kernelShape = KernelShape::Ellipse;
        p.minArea = 222.5;
        p.classes[2].range.valMin = 90;
        p.classes[2].partHeight = 0.012;
        const ParamsLoadResult r = paramsFromJson(paramsToJson(p));
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.params.roi, p.roi);
        QCOMPARE(r.params.openSize, 5);
        QCOMPARE(r.params.kernelShape, KernelShape::Ellipse);
        QCOMPARE(r.params.minArea, 222.5);
        QCOMPARE(r.params.classes.size(), p.classes.size());
        QCOMPARE(r.params.classes[2].range.valMin, 90);
        QCOMPARE(r.params.classes[2].partHeight, 0.012);
        QCOMPARE(r.params.classes[0].name, QStringLiteral("red"));
        QCOMPARE(r.params.classes[0].range.hueMin, 170);
    }

    void badFields_areNamedWithTheirValues()
    {
        QJsonObject o = QJsonDocument::fromJson(paramsToJson(defaultDetectorParams())).object();
        o.insert(QStringLiteral("closeSize"), 6);
        QJsonArray classes = o.value(QStringLiteral("classes")).toArray();
        QJsonObject c = classes[1].toObject();
        c.insert(QStringLiteral("saturation"), QJsonArray{200, 100});
        classes[1] = c;
        o.insert(QStringLiteral("classes"), classes);
        const ParamsLoadResult r = paramsFromJson(QJsonDocument(o).toJson());
        QVERIFY(!r.ok);
        const QString all = r.errors.join(QLatin1Char('\n'));
        QVERIFY2(all.contains(QStringLiteral("closeSize = 6")), qPrintable(all));
        QVERIFY2(all.contains(QStringLiteral("classes[1] (green).saturation = 200..100")), qPrintable(all));
    }

    void corruptFile_isRefused_andTheCurrentParametersStay()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("detector.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ \"format\": \"deltapick-detector-params\", \"version\": 1, \"classes\": [ {");
        f.close();
        DetectorSettings settings;
        const std::uint64_t revision = settings.revision();
        const QStringList errors = settings.load(path);
        QVERIFY(!errors.isEmpty());
        QVERIFY2(errors.front().contains(path), qPrintable(errors.front()));
        QCOMPARE(settings.revision(), revision);
        QCOMPARE(settings.snapshot().params->classes.size(), std::size_t(4));
        QVERIFY(!settings.load(dir.filePath(QStringLiteral("absent.json"))).isEmpty());
        QVERIFY(!paramsFromJson("{\"format\": \"something-else\", \"version\": 1}").ok);
        QVERIFY(paramsFromJson("{\"format\": \"deltapick-detector-params\", \"version\": 9}")
                    .errors.front()
                    .contains(QStringLiteral("reads version 1")));
    }

    void saving_isAtomic_andRefusesInvalidParameters()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("detector.json"));
        DetectorSettings settings;
        DetectorParams p = defaultDetectorParams();
        p.maxAspect = 6.0;
        QVERIFY(settings.set(p).isEmpty());
        QCOMPARE(settings.save(path), QString());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("detector.json")});
        DetectorSettings other;
        QVERIFY(other.load(path).isEmpty());
        QCOMPARE(other.snapshot().params->maxAspect, 6.0);
        p.maxAspect = 0.5;
        QVERIFY(!saveParams(p, path).isEmpty());
        QVERIFY(other.load(path).isEmpty()); // the good file is still there
        QCOMPARE(other.snapshot().params->maxAspect, 6.0);

        // A full disk after a partial write: refused, and the good file stays (QSaveFile's commit()
        // renamed the truncated file over it: the buffer's failed flush went unnoticed).
        p.maxAspect = 5.0;
        {
            deltapick::testsupport::FileSizeLimit limit(64);
            QVERIFY(limit.ok());
            QVERIFY2(!saveParams(p, path).isEmpty(), "a truncated save was reported as saved");
        }
        QVERIFY(other.load(path).isEmpty());
        QCOMPARE(other.snapshot().params->maxAspect, 6.0);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("detector.json")});
    }

    void liveTuning_publishesImmutableSnapshotsWithRevisions()
    {
        DetectorSettings settings;
        const ParamsSnapshot before = settings.snapshot();
        DetectorParams p = *before.params;
        p.minArea = 400;
        QVERIFY(settings.set(p).isEmpty());
        const ParamsSnapshot after = settings.snapshot();
        QVERIFY(after.revision > before.revision);
        QCOMPARE(before.params->minArea, 150.0); // a frame in progress keeps its snapshot
        QCOMPARE(after.params->minArea, 400.0);
        p.minAspect = 0.2;
        QVERIFY(!settings.set(p).isEmpty());
        QCOMPARE(settings.revision(), after.revision);
        // Tuning from one thread while another reads.
        std::thread tuner([&] {
            DetectorParams q = defaultDetectorParams();
            for (int i = 0; i < 200; ++i) {
                q.minArea = 100 + i;
                settings.set(q);
            }
        });
        std::uint64_t last = 0;
        for (int i = 0; i < 2000; ++i) {
            const ParamsSnapshot s = settings.snapshot();
            QVERIFY(s.revision >= last);
            QVERIFY(s.params->minArea >= 100);
            last = s.revision;
        }
        tuner.join();
        QCOMPARE(settings.snapshot().params->minArea, 299.0);
    }
};

QTEST_GUILESS_MAIN(TestDetectorParams)
#include "test_detector_params.moc"
