// The telemetry ring: readers get complete samples in order, never torn ones, while a writer thread
// pushes as fast as it can; old samples are overwritten, the writer never waits.
#include "core/control/telemetry_ring.h"

#include <QTest>

#include <atomic>
#include <thread>

using namespace deltapick::control;

namespace {
struct Sample
{
    std::uint64_t index;
    double a, b, c; // all equal to index: a torn read would show different values
};
} // namespace

class TestTelemetryRing : public QObject
{
    Q_OBJECT

private slots:
    void readSince_returnsSamplesInOrder()
    {
        TelemetryRing<Sample, 16> ring;
        for (std::uint64_t i = 0; i < 10; ++i)
            ring.push({i, double(i), double(i), double(i)});
        std::vector<Sample> out;
        const auto next = ring.readSince(3, out);
        QCOMPARE(next, std::uint64_t(10));
        QCOMPARE(out.size(), std::size_t(7));
        QCOMPARE(out.front().index, std::uint64_t(3));
        QCOMPARE(out.back().index, std::uint64_t(9));
    }

    void overwrittenSamples_areSkipped()
    {
        TelemetryRing<Sample, 8> ring;
        for (std::uint64_t i = 0; i < 20; ++i)
            ring.push({i, double(i), double(i), double(i)});
        std::vector<Sample> out;
        ring.readSince(0, out);
        QCOMPARE(out.size(), std::size_t(8));
        QCOMPARE(out.front().index, std::uint64_t(12));
        Sample last{};
        QVERIFY(ring.latest(last));
        QCOMPARE(last.index, std::uint64_t(19));
    }

    void concurrentReader_neverSeesTornSamples()
    {
        TelemetryRing<Sample, 64> ring;
        std::atomic<bool> stop{false};
        std::thread writer([&] {
            for (std::uint64_t i = 0; i < 2'000'000 && !stop.load(); ++i)
                ring.push({i, double(i), double(i), double(i)});
            stop = true;
        });
        std::uint64_t from = 0, seen = 0, lastIndex = 0;
        bool ordered = true, intact = true;
        std::vector<Sample> out;
        while (!stop.load()) {
            out.clear();
            from = ring.readSince(from, out);
            for (const Sample &s : out) {
                intact = intact && s.a == double(s.index) && s.b == double(s.index) && s.c == double(s.index);
                ordered = ordered && (seen == 0 || s.index > lastIndex);
                lastIndex = s.index;
                ++seen;
            }
        }
        writer.join();
        QVERIFY(intact);
        QVERIFY(ordered);
        QVERIFY(seen > 0);
    }
};

QTEST_APPLESS_MAIN(TestTelemetryRing)
#include "test_telemetry_ring.moc"
