#include <QTest>

#include "decimatedhistory.h"
#include "ringbuffer.h"

// The bounded histories behind every view: memory stays flat however long a run lasts.
class TestHistories : public QObject
{
    Q_OBJECT

private slots:
    void ringBufferKeepsTheNewest_data();
    void ringBufferKeepsTheNewest();
    void decimatedHistoryStaysBoundedOverTenMillionSamples();
    void decimatedHistoryKeepsEvenlySpacedSamples();
};

void TestHistories::ringBufferKeepsTheNewest_data()
{
    QTest::addColumn<int>("capacity");
    QTest::addColumn<int>("pushed");
    QTest::newRow("partly filled") << 8 << 5;
    QTest::newRow("exactly full") << 8 << 8;
    QTest::newRow("wrapped") << 8 << 29;
    QTest::newRow("capacity one") << 1 << 3;
}

void TestHistories::ringBufferKeepsTheNewest()
{
    QFETCH(int, capacity);
    QFETCH(int, pushed);
    RingBuffer<int> ring(capacity);
    for (int i = 0; i < pushed; ++i)
        ring.push(i);
    const int kept = std::min(capacity, pushed);
    QCOMPARE(int(ring.size()), kept);
    for (int i = 0; i < kept; ++i)
        QCOMPARE(ring.at(i), pushed - kept + i);
    QCOMPARE(ring.back(), pushed - 1);
    ring.clear();
    QVERIFY(ring.isEmpty());
}

void TestHistories::decimatedHistoryStaysBoundedOverTenMillionSamples()
{
    DecimatedHistory<double> history(1024);
    std::size_t largest = 0;
    for (std::int64_t i = 0; i < 10'000'000; ++i) {
        history.offer(double(i));
        largest = std::max(largest, history.size());
    }
    QVERIFY(largest <= history.capacity());
    QVERIFY(history.size() >= history.capacity() / 2);
    QCOMPARE(history.at(0), 0.0);
    // The newest kept sample is within one stride of the end.
    QVERIFY(history.back() >= 10'000'000.0 - 1.0 - double(history.stride()));
}

void TestHistories::decimatedHistoryKeepsEvenlySpacedSamples()
{
    DecimatedHistory<int> history(16);
    for (int i = 0; i < 1000; ++i)
        history.offer(i);
    const std::int64_t stride = history.stride();
    QVERIFY(stride > 1);
    for (std::size_t i = 0; i < history.size(); ++i)
        QCOMPARE(history.at(i), int(i * stride));
}

QTEST_APPLESS_MAIN(TestHistories)
#include "tst_histories.moc"
