// SPDX-License-Identifier: Apache-2.0
// Throughput and CPU of a DeviceLink (SerialTransport on a pseudo-terminal, worker thread, a 44-byte packet
// counter as the decoder stage): (1) as fast as the pty goes, (2) paced at the fastest RIMU stream, 230400 baud
// 8N1 = 23 040 B/s. Prints the numbers; exits non-zero only if bytes are lost or reordered.
#include "LinkTestSupport.hpp"
#include "devices/link/DeviceLink.hpp"
#include "devices/link/PseudoTerminal.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>

#include <time.h>

#include <cstdio>

namespace {

using namespace rimu::devices;

/// Counts 44-byte packets (the 0xA5 layout's length) and sums the bytes, as a stand-in for a protocol decoder.
struct Packet {
    std::int64_t rxNs;
    std::uint32_t checksum;
};
class PacketCounter final : public BasicStreamDecoder<Packet> {
public:
    void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) override {
        mutableCounters().bytes += size;
        for (std::size_t i = 0; i < size; ++i) {
            m_sum += data[i];
            if (++m_fill == 44) {
                emitItem(Packet{rxNs, m_sum});
                ++mutableCounters().frames;
                m_fill = 0;
                m_sum = 0;
            }
        }
    }

private:
    std::size_t m_fill = 0;
    std::uint32_t m_sum = 0;
};

double processCpuSeconds() {
    timespec ts{};
    ::clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

struct Result {
    double seconds = 0;
    double bytes = 0;
    double processCpu = 0;
    double workerCpu = 0;
    bool intact = true;
};

/// Sends `total` bytes through the pty, `step` bytes every `periodMs` (0: as fast as the backlog allows).
Result run(qsizetype total, qsizetype step, int periodMs) {
    using namespace rimu::devices::test;
    PseudoTerminal far;
    far.open();
    DeviceLink link(serialFactory(far.slavePath()), [] { return std::make_unique<PacketCounter>(); });
    link.start();
    link.waitForState({LinkState::Connected, LinkState::Failed}, kSoonMs);
    waitUntil([&] { return far.hasClient(); });
    const QByteArray data = pattern(total, 3);
    QByteArray received;
    received.reserve(total);
    std::uint64_t packets = 0;
    QObject::connect(&link, &DeviceLink::batchesReady, [&] {
        for (LinkBatch& b : link.takeBatches()) {
            for (const RxChunk& c : b.chunks) {
                received += c.bytes;
            }
            if (const auto* items = b.itemsAs<Packet>()) {
                packets += items->size();
            }
        }
    });
    const double cpu0 = processCpuSeconds();
    const double worker0 = link.statistics().workerCpuSeconds;
    QElapsedTimer clock;
    clock.start();
    qsizetype sent = 0;
    QTimer pacer;
    QObject::connect(&pacer, &QTimer::timeout, [&] {
        if (periodMs > 0) {
            // Catch up to the schedule, so that timer jitter does not lower the mean rate.
            const qint64 due = std::min<qint64>(total, clock.elapsed() / periodMs * step + step);
            if (due > sent) {
                far.write(data.mid(sent, due - sent));
                sent = due;
            }
            return;
        }
        while (sent < total && far.bytesToWrite() < (qsizetype{4} << 20)) {
            const qsizetype n = std::min(step, total - sent);
            far.write(data.mid(sent, n));
            sent += n;
        }
    });
    pacer.start(periodMs > 0 ? periodMs : 1);
    waitUntil([&] { return received.size() >= total; }, 600000);
    const double seconds = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    Result r;
    r.seconds = seconds;
    r.bytes = static_cast<double>(received.size());
    r.processCpu = processCpuSeconds() - cpu0;
    r.workerCpu = link.statistics().workerCpuSeconds - worker0;
    r.intact = received == data && packets == static_cast<std::uint64_t>(total / 44);
    return r;
}

void print(const char* title, const Result& r) {
    std::printf("%s\n  %.1f MB in %.2f s = %.2f MB/s (%.0fx the 23040 B/s RIMU stream)\n", title, r.bytes / 1e6,
                r.seconds, r.bytes / 1e6 / r.seconds, r.bytes / r.seconds / 23040.0);
    std::printf("  CPU: worker thread %.1f%% of one core, whole process (incl. the pty writer) %.1f%%; %s\n",
                100.0 * r.workerCpu / r.seconds, 100.0 * r.processCpu / r.seconds,
                r.intact ? "all bytes in order" : "BYTES LOST OR REORDERED");
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    const Result fast = run(qsizetype{64} << 20, 256 * 1024, 0);
    print("Sustained, as fast as the pseudo-terminal goes (64 MiB):", fast);
    const Result rimu = run(23040 * 10, 230, 10);  // 10 s at 23 040 B/s in 10 ms steps
    print("Paced at the fastest RIMU stream, 230400 baud 8N1 (10 s):", rimu);
    return fast.intact && rimu.intact ? 0 : 1;
}
