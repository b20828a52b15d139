// SPDX-License-Identifier: Apache-2.0
// DeviceLink end to end over a pseudo-terminal: both directions, receive timestamps, a 1 MB burst in order, batching
// rules, the decoder stage and its counters, stalls, the far end closing mid-stream, reconnecting when the port
// comes back, open failures naming the port, and bounded shutdown.
#include "LinkTestSupport.hpp"
#include "devices/link/DeviceLink.hpp"
#include "devices/link/PseudoTerminal.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

namespace rimu::devices {
namespace {

using test::Collected;
using test::ensureApp;
using test::kSoonMs;
using test::serialFactory;
using test::spin;
using test::waitUntil;

/// The far end: a pseudo-terminal on the test's thread, collecting what the link writes to it.
struct FarEnd {
    PseudoTerminal pty;
    QByteArray received;
    FarEnd() {
        QObject::connect(&pty, &Transport::readyRead, [this] { received += pty.readAll(); });
        pty.open();
    }
    QString path() const { return pty.slavePath(); }
};

/// Records every state the link announces.
struct StateLog {
    std::vector<LinkState> states;
    std::vector<QString> messages;
    explicit StateLog(DeviceLink& link) {
        QObject::connect(&link, &DeviceLink::stateChanged, [this](LinkState s, const QString& m) {
            states.push_back(s);
            messages.push_back(m);
        });
    }
    int count(LinkState s) const { return static_cast<int>(std::count(states.begin(), states.end(), s)); }
};

/// Starts `link` on `far` and waits until both ends see each other.
void connectBoth(DeviceLink& link, FarEnd& far) {
    link.start();
    ASSERT_TRUE(link.waitForState({LinkState::Connected, LinkState::Failed}, kSoonMs));
    ASSERT_EQ(link.state(), LinkState::Connected) << link.message().toStdString();
    ASSERT_TRUE(waitUntil([&] { return far.pty.hasClient(); }));
}

/// Collects from `link` until `count` bytes have arrived.
bool collectBytes(DeviceLink& link, Collected& got, qsizetype count, int timeoutMs = kSoonMs) {
    return link.waitFor(
        [&] {
            got.take(link);
            return got.bytes.size() >= count;
        },
        timeoutMs);
}

TEST(DeviceLinkTest, LoopbackBothDirectionsWithStatistics) {
    ensureApp();
    FarEnd far;
    DeviceLink link(serialFactory(far.path()));
    StateLog log(link);
    EXPECT_EQ(link.state(), LinkState::Disconnected);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    EXPECT_EQ(link.portName(), far.path());
    EXPECT_TRUE(link.message().contains(far.path())) << link.message().toStdString();
    ASSERT_GE(log.states.size(), 2u);
    EXPECT_EQ(log.states.front(), LinkState::Connecting);

    const QByteArray up = test::pattern(3000, 7);
    const std::int64_t before = steadyClockNs();
    ASSERT_TRUE(far.pty.write(up));
    Collected got;
    ASSERT_TRUE(collectBytes(link, got, up.size()));
    const std::int64_t after = steadyClockNs();
    EXPECT_EQ(got.bytes, up);
    EXPECT_TRUE(got.offsetsContiguous);
    for (const std::int64_t t : got.chunkTimes) {
        EXPECT_GE(t, before);
        EXPECT_LE(t, after);
    }

    const QByteArray down = QByteArrayLiteral("\x53\xAC\xA5\x00\x4B");  // the RIMU start command, 75 s
    link.write(down);
    ASSERT_TRUE(waitUntil([&] { return far.received.size() >= down.size(); }));
    EXPECT_EQ(far.received, down);

    ASSERT_TRUE(link.waitFor([&] { return link.statistics().bytesOut == 5u; }, kSoonMs));
    const LinkStatistics stats = link.statistics();
    EXPECT_EQ(stats.bytesIn, 3000u);
    EXPECT_EQ(stats.bytesDelivered, 3000u);
    EXPECT_EQ(stats.chunks, got.chunkTimes.size());
    EXPECT_EQ(stats.batches, got.batches.size());
    EXPECT_EQ(stats.lastByteNs, got.chunkTimes.back());
    EXPECT_GT(stats.rateBytesPerSecond, 0.0);
    EXPECT_EQ(stats.connections, 1u);
    EXPECT_EQ(stats.losses, 0u);
    EXPECT_GT(stats.connectedSinceNs, 0);
    EXPECT_EQ(stats.writesDropped, 0u);

    link.stop();
    ASSERT_TRUE(link.waitForState({LinkState::Disconnected}, kSoonMs));
    EXPECT_TRUE(link.message().contains(far.path()));
    EXPECT_TRUE(waitUntil([&] { return !far.pty.hasClient(); }));
}

TEST(DeviceLinkTest, RateIsOverTheSlidingWindow) {
    ensureApp();
    FarEnd far;
    LinkOptions options;
    options.rateWindowMs = 300;
    DeviceLink link(serialFactory(far.path()), {}, options);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    ASSERT_TRUE(far.pty.write(test::pattern(3000)));
    ASSERT_TRUE(link.waitForBytes(3000, kSoonMs));
    // 3000 bytes within a window of at most 0.3 s (at least 0.1 s right after connecting): 10 to 30 kB/s, while
    // those bytes are still inside the window.
    const LinkStatistics fresh = link.statistics();
    if (steadyClockNs() - fresh.lastByteNs < 200000000) {
        EXPECT_GE(fresh.rateBytesPerSecond, 3000 / 0.3 - 1);
        EXPECT_LE(fresh.rateBytesPerSecond, 3000 / 0.1 + 1);
    }
    // Once the window has passed without bytes, the rate is zero.
    ASSERT_TRUE(link.waitFor([&] { return link.statistics().rateBytesPerSecond == 0.0; }, kSoonMs));
    EXPECT_EQ(link.statistics().bytesIn, 3000u);
}

TEST(DeviceLinkTest, MegabyteBurstArrivesCompleteInOrderWithMonotonicTimestamps) {
    ensureApp();
    FarEnd far;
    DeviceLink link(serialFactory(far.path()));
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    const QByteArray burst = test::pattern(1 << 20, 99);
    ASSERT_TRUE(far.pty.write(burst));
    Collected got;
    ASSERT_TRUE(collectBytes(link, got, burst.size(), 60000)) << got.bytes.size() << " bytes";
    spin(50);
    got.take(link);
    ASSERT_EQ(got.bytes.size(), burst.size());
    EXPECT_TRUE(got.bytes == burst) << "bytes lost, duplicated or reordered";
    EXPECT_TRUE(got.offsetsContiguous);
    EXPECT_TRUE(std::is_sorted(got.chunkTimes.begin(), got.chunkTimes.end()));
    EXPECT_GT(got.chunkTimes.size(), 1u);  // a burst larger than the tty buffer comes in several reads
    EXPECT_EQ(far.pty.droppedBytes(), 0u);
}

TEST(DeviceLinkTest, WritesBeforeStartAreDroppedAndCounted) {
    ensureApp();
    FarEnd far;
    DeviceLink link(serialFactory(far.path()));
    link.write(QByteArrayLiteral("early"));
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    ASSERT_TRUE(link.waitFor([&] { return link.statistics().writesDropped == 5u; }, kSoonMs));
    link.write(QByteArrayLiteral("ok"));
    ASSERT_TRUE(waitUntil([&] { return far.received.size() >= 2; }));
    EXPECT_EQ(far.received, QByteArrayLiteral("ok"));
}

TEST(DeviceLinkTest, BatchCutBySizeAndByTime) {
    ensureApp();
    FarEnd far;
    LinkOptions options;
    options.batchIntervalMs = 600000;  // effectively never by time
    options.batchMaxBytes = 16;
    DeviceLink link(serialFactory(far.path()), {}, options);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    ASSERT_TRUE(far.pty.write(QByteArray(10, 'a')));
    ASSERT_TRUE(link.waitFor([&] { return link.statistics().bytesIn == 10u; }, kSoonMs));
    spin(100);
    EXPECT_FALSE(link.hasBatches()) << "a batch was cut below batchMaxBytes";
    ASSERT_TRUE(far.pty.write(QByteArray(10, 'b')));
    ASSERT_TRUE(link.waitForBatches(kSoonMs));
    Collected got;
    got.take(link);
    EXPECT_EQ(got.bytes, QByteArray(10, 'a') + QByteArray(10, 'b'));
    ASSERT_EQ(got.batches.size(), 1u);
    EXPECT_EQ(got.batches[0].byteCount, 20u);
    EXPECT_EQ(got.batches[0].connection, 1u);
    link.stop();

    // Time: a few bytes are delivered after batchIntervalMs without any size limit reached.
    FarEnd far2;
    LinkOptions timed;
    timed.batchIntervalMs = 30;
    DeviceLink link2(serialFactory(far2.path()), {}, timed);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link2, far2));
    ASSERT_TRUE(far2.pty.write(QByteArrayLiteral("abc")));
    ASSERT_TRUE(link2.waitForBatches(kSoonMs));
    Collected got2;
    got2.take(link2);
    EXPECT_EQ(got2.bytes, QByteArrayLiteral("abc"));
}

/// A line decoder: items are lines; "!" lines count as errors, "~" lines as resyncs.
struct Line {
    QByteArray text;
    std::int64_t rxNs = 0;
};
class LineDecoder final : public BasicStreamDecoder<Line> {
public:
    explicit LineDecoder(std::atomic<int>* restarts) : m_restarts(restarts) {}
    void restart() override {
        ++*m_restarts;
        m_partial.clear();
    }
    void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) override {
        mutableCounters().bytes += size;
        for (std::size_t i = 0; i < size; ++i) {
            const char c = static_cast<char>(data[i]);
            if (c != '\n') {
                m_partial.append(c);
                continue;
            }
            ++mutableCounters().frames;
            if (m_partial.startsWith('!')) {
                ++mutableCounters().errors;
            }
            if (m_partial.startsWith('~')) {
                ++mutableCounters().resyncs;
            }
            emitItem(Line{m_partial, rxNs});
            m_partial.clear();
        }
    }

private:
    std::atomic<int>* m_restarts;
    QByteArray m_partial;
};

TEST(DeviceLinkTest, DecoderStageItemsBatchesAndCounters) {
    ensureApp();
    FarEnd far;
    LinkOptions options;
    options.batchIntervalMs = 600000;
    options.batchMaxBytes = 1 << 20;
    options.batchMaxItems = 3;
    std::atomic<int> restarts{0};  // restart() runs on the worker thread
    DeviceLink link(
        serialFactory(far.path()),
        [&]() -> std::unique_ptr<StreamDecoder> { return std::make_unique<LineDecoder>(&restarts); }, options);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    ASSERT_TRUE(far.pty.write(QByteArrayLiteral("one\n!two\n")));
    ASSERT_TRUE(link.waitFor([&] { return link.statistics().decoder.frames == 2u; }, kSoonMs));
    spin(100);
    EXPECT_FALSE(link.hasBatches()) << "a batch was cut below batchMaxItems";
    ASSERT_TRUE(far.pty.write(QByteArrayLiteral("thr")));
    ASSERT_TRUE(far.pty.write(QByteArrayLiteral("ee\n~four\n")));
    ASSERT_TRUE(link.waitForBatches(kSoonMs));
    link.stop();  // delivers the rest
    ASSERT_TRUE(link.waitForState({LinkState::Disconnected}, kSoonMs));
    Collected got;
    got.take(link);

    std::vector<QByteArray> lines;
    std::vector<std::int64_t> chunkTimes = got.chunkTimes;
    for (const LinkBatch& b : got.batches) {
        EXPECT_EQ(b.itemsAs<int>(), nullptr);  // wrong type: null, not a crash
        if (const std::vector<Line>* items = b.itemsAs<Line>()) {
            for (const Line& l : *items) {
                lines.push_back(l.text);
                // Each item carries the receive time of the chunk that completed it.
                EXPECT_NE(std::find(chunkTimes.begin(), chunkTimes.end(), l.rxNs), chunkTimes.end());
            }
        }
    }
    EXPECT_EQ(lines, (std::vector<QByteArray>{"one", "!two", "three", "~four"}));
    const LinkStatistics stats = link.statistics();
    EXPECT_EQ(stats.decoder.bytes, 21u);
    EXPECT_EQ(stats.decoder.frames, 4u);
    EXPECT_EQ(stats.decoder.errors, 1u);
    EXPECT_EQ(stats.decoder.resyncs, 1u);
    EXPECT_EQ(restarts.load(), 1);  // once, before the first open
}

TEST(DeviceLinkTest, StallWhenStreamingStopsAndRecovery) {
    ensureApp();
    FarEnd far;
    LinkOptions options;
    options.stallTimeoutMs = 150;
    options.expectStreaming = true;
    DeviceLink link(serialFactory(far.path()), {}, options);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    ASSERT_TRUE(far.pty.write(QByteArrayLiteral("data")));
    ASSERT_TRUE(link.waitForState({LinkState::Stalled}, kSoonMs));
    EXPECT_TRUE(link.message().contains(far.path())) << link.message().toStdString();
    ASSERT_TRUE(far.pty.write(QByteArrayLiteral("more")));
    ASSERT_TRUE(link.waitForState({LinkState::Connected}, kSoonMs));
    Collected got;
    ASSERT_TRUE(collectBytes(link, got, 8));
    EXPECT_EQ(got.bytes, QByteArrayLiteral("datamore"));

    // Not expecting a stream: silence is not a stall.
    link.setStreamingExpected(false);
    ASSERT_TRUE(link.waitForState({LinkState::Connected}, kSoonMs));
    spin(600);
    EXPECT_EQ(link.state(), LinkState::Connected);
}

TEST(DeviceLinkTest, FarEndClosingMidStreamDeliversEverythingRead) {
    ensureApp();
    auto far = std::make_unique<FarEnd>();
    const QString path = far->path();
    LinkOptions options;
    options.batchIntervalMs = 600000;  // hold everything in the pending batch until the loss
    options.batchMaxBytes = std::size_t{1} << 30;
    DeviceLink link(serialFactory(path), {}, options);
    StateLog log(link);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, *far));
    const QByteArray data = test::pattern(200000, 5);
    ASSERT_TRUE(far->pty.write(data));
    ASSERT_TRUE(link.waitFor([&] { return link.statistics().bytesIn == 200000u; }, kSoonMs));
    EXPECT_FALSE(link.hasBatches());
    far.reset();  // the far end closes: the tty hangs up and disappears

    ASSERT_TRUE(link.waitForState({LinkState::Disconnected, LinkState::Failed}, kSoonMs));
    EXPECT_EQ(link.state(), LinkState::Disconnected);
    EXPECT_TRUE(link.message().contains(path)) << link.message().toStdString();
    Collected got;
    got.take(link);  // already queued: batches come before the state change
    EXPECT_EQ(got.bytes.size(), data.size());
    EXPECT_TRUE(got.bytes == data);
    const LinkStatistics stats = link.statistics();
    EXPECT_EQ(stats.losses, 1u);
    EXPECT_EQ(stats.bytesDelivered, 200000u);
    EXPECT_EQ(log.count(LinkState::Reconnecting), 0);
    // Writing to a lost link is counted, not a crash.
    link.write(QByteArrayLiteral("late"));
    EXPECT_TRUE(link.waitFor([&] { return link.statistics().writesDropped == 4u; }, kSoonMs));
}

TEST(DeviceLinkTest, ReconnectsWhenThePortComesBack) {
    ensureApp();
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    // A stable name for a changing tty, as udev's /dev/serial/by-id links are for a re-plugged adapter.
    const QString alias = dir.filePath(QStringLiteral("ttyRIMU%1").arg(QCoreApplication::applicationPid()));
    auto far = std::make_unique<FarEnd>();
    ASSERT_TRUE(QFile::link(far->path(), alias));

    LinkOptions options;
    options.reconnect.maxAttempts = -1;
    options.reconnect.initialDelayMs = 20;
    options.reconnect.maxDelayMs = 100;
    DeviceLink link(serialFactory(alias), {}, options);
    StateLog log(link);
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, *far));
    ASSERT_TRUE(far->pty.write(QByteArrayLiteral("first")));
    Collected got;
    ASSERT_TRUE(collectBytes(link, got, 5));

    far.reset();
    QFile::remove(alias);
    ASSERT_TRUE(link.waitForState({LinkState::Reconnecting}, kSoonMs));
    EXPECT_TRUE(link.message().contains(alias)) << link.message().toStdString();
    // Let a few attempts fail on the missing port.
    ASSERT_TRUE(link.waitFor([&] { return log.count(LinkState::Reconnecting) >= 3; }, kSoonMs));
    EXPECT_EQ(link.state(), LinkState::Reconnecting);

    auto far2 = std::make_unique<FarEnd>();
    ASSERT_TRUE(QFile::link(far2->path(), alias));
    ASSERT_TRUE(link.waitForState({LinkState::Connected}, kSoonMs)) << link.message().toStdString();
    ASSERT_TRUE(waitUntil([&] { return far2->pty.hasClient(); }));
    ASSERT_TRUE(far2->pty.write(QByteArrayLiteral("second")));
    ASSERT_TRUE(collectBytes(link, got, 11));
    EXPECT_EQ(got.bytes, QByteArrayLiteral("firstsecond"));
    EXPECT_EQ(got.byteConnection.front(), 1u);
    EXPECT_EQ(got.byteConnection.back(), 2u);
    const LinkStatistics stats = link.statistics();
    EXPECT_EQ(stats.connections, 2u);
    EXPECT_EQ(stats.losses, 1u);
    link.write(QByteArrayLiteral("hi"));
    ASSERT_TRUE(waitUntil([&] { return far2->received == QByteArrayLiteral("hi"); }));
}

TEST(DeviceLinkTest, MissingPortFailsAtOnceNamingIt) {
    ensureApp();
    const QString path = QStringLiteral("/dev/ttyRIMU_missing_%1").arg(QCoreApplication::applicationPid());
    DeviceLink link(serialFactory(path));
    StateLog log(link);
    link.start();
    ASSERT_TRUE(link.waitForState({LinkState::Failed}, kSoonMs));
    EXPECT_TRUE(link.message().contains(path)) << link.message().toStdString();
    EXPECT_EQ(log.count(LinkState::Reconnecting), 0);
}

TEST(DeviceLinkTest, RetriesAMissingPortThenGivesUp) {
    ensureApp();
    const QString path = QStringLiteral("/dev/ttyRIMU_missing_%1").arg(QCoreApplication::applicationPid());
    LinkOptions options;
    options.reconnect.maxAttempts = 2;
    options.reconnect.initialDelayMs = 10;
    options.reconnect.retryInitialOpen = true;
    DeviceLink link(serialFactory(path), {}, options);
    StateLog log(link);
    link.start();
    ASSERT_TRUE(link.waitForState({LinkState::Failed}, kSoonMs));
    EXPECT_EQ(log.count(LinkState::Reconnecting), 2);
    EXPECT_TRUE(link.message().contains(path)) << link.message().toStdString();
    EXPECT_TRUE(link.message().contains(QStringLiteral("2 attempts"))) << link.message().toStdString();
    // A failed link can be started again.
    link.start();
    ASSERT_TRUE(link.waitFor([&] { return log.count(LinkState::Failed) == 2; }, kSoonMs));
}

TEST(DeviceLinkTest, DestructionIsBoundedInEveryState) {
    ensureApp();
    QElapsedTimer clock;
    clock.start();
    {
        FarEnd far;
        DeviceLink connected(serialFactory(far.path()));
        ASSERT_NO_FATAL_FAILURE(connectBoth(connected, far));
        ASSERT_TRUE(far.pty.write(test::pattern(100000)));  // still streaming while destroyed
    }
    {
        LinkOptions options;
        options.reconnect.maxAttempts = -1;
        options.reconnect.retryInitialOpen = true;
        options.reconnect.initialDelayMs = 60000;
        DeviceLink waiting(serialFactory(QStringLiteral("/dev/ttyRIMU_missing")), {}, options);
        waiting.start();
        ASSERT_TRUE(waiting.waitForState({LinkState::Reconnecting}, kSoonMs));
    }
    { DeviceLink neverStarted(serialFactory(QStringLiteral("/dev/null"))); }
    {
        DeviceLink noTransport([] { return std::unique_ptr<Transport>(); });
        noTransport.start();
        ASSERT_TRUE(noTransport.waitForState({LinkState::Failed}, kSoonMs));
    }
    EXPECT_LT(clock.elapsed(), 30000);
}

TEST(DeviceLinkTest, WaitHelpersTimeOutWithoutBlocking) {
    ensureApp();
    FarEnd far;
    DeviceLink link(serialFactory(far.path()));
    ASSERT_NO_FATAL_FAILURE(connectBoth(link, far));
    int ticks = 0;
    QTimer timer;
    QObject::connect(&timer, &QTimer::timeout, [&] { ++ticks; });
    timer.start(5);
    QElapsedTimer clock;
    clock.start();
    EXPECT_FALSE(link.waitForBytes(1, 200));  // nothing sent
    EXPECT_FALSE(link.waitForBatches(50));
    EXPECT_GE(clock.elapsed(), 200);
    EXPECT_GT(ticks, 0);  // the caller's event loop kept running
}

}  // namespace
}  // namespace rimu::devices
