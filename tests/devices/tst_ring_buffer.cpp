#include <QtTest>
#include <thread>

#include "swaylab/devices/ring_buffer.h"

using namespace swaylab;

namespace {
SampleBlock block(std::uint64_t seq, std::size_t samples) {
    SampleBlock b;
    b.sequence = seq;
    b.data.fs = 100;
    b.data.cop_ap.assign(samples, 0.0);
    b.data.cop_ml.assign(samples, 0.0);
    return b;
}
}  // namespace

class TestRingBuffer : public QObject {
    Q_OBJECT
  private slots:
    void dropsOldestAndCounts() {
        BlockRingBuffer rb(3);
        for (std::uint64_t i = 0; i < 5; ++i) rb.push(block(i, 10));
        QCOMPARE(rb.droppedBlocks(), std::uint64_t{2});
        QCOMPARE(rb.droppedSamples(), std::uint64_t{20});
        const auto got = rb.pullAll();
        QCOMPARE(got.size(), std::size_t{3});
        QCOMPARE(got.front().sequence, std::uint64_t{2});
        QCOMPARE(got.back().sequence, std::uint64_t{4});
        QVERIFY(rb.pullAll().empty());  // non-blocking, nothing there
    }
    void producerAndConsumerThreadsAccountForEveryBlock() {
        // Whatever the scheduling: blocks arrive in order, and received + dropped = pushed.
        BlockRingBuffer rb(64);
        const std::uint64_t total = 50000;
        std::atomic<bool> done{false};
        std::thread producer([&] {
            for (std::uint64_t i = 0; i < total; ++i) rb.push(block(i, 1));
            done.store(true);
        });
        std::uint64_t received = 0;
        std::int64_t last = -1;
        while (true) {
            const bool finished = done.load();
            for (auto& b : rb.pullAll()) {
                QVERIFY(static_cast<std::int64_t>(b.sequence) > last);
                last = static_cast<std::int64_t>(b.sequence);
                ++received;
            }
            if (finished && rb.size() == 0) break;
        }
        producer.join();
        QCOMPARE(received + rb.droppedBlocks(), total);
        QCOMPARE(rb.droppedSamples(), rb.droppedBlocks());
        QCOMPARE(last, static_cast<std::int64_t>(total - 1));  // the newest block is never dropped
    }
};

QTEST_APPLESS_MAIN(TestRingBuffer)
#include "tst_ring_buffer.moc"
