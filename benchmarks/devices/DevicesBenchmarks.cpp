// SPDX-License-Identifier: Apache-2.0
// Decode + record throughput and memory of the RIMU's receive path, as the lab run uses it: raw chunks go into the
// session (SessionWriter, SQLite WAL in a temp dir), through the link's decoder stage (RimuWireDecoder: legacy
// slip-detecting decoder, or framed decoder + sample assembly), and the samples into the session.
//
// The streams come from the simulated RIMU (standing still, with its sensor noise), made before timing starts.
// Throughput counters: bytes/s, and the same as multiples of the RIMU's fastest line (230400 baud = 23 040 B/s at
// 8N1) and of 921600 baud (92 160 B/s). The writer has its own thread: pin the process to one core
// (`taskset -c 1`) so that the numbers are those of one core; the real time includes the final commit and close.
//
// BM_MemoryOneHour1kHz: one hour of a 1 kHz stream (0xA5 packets, 44 bytes, 1 ms apart in receive time) as fast as
// possible; the resident set is sampled every simulated minute. The producer waits for the writer when more than a
// second of rows is queued (in a real run the link delivers at line speed and the queue stays below 250 ms), so the
// figure is the memory of decoder + writer, not of a benchmark running ahead of the disk.
#include "devices/acquire/LabRun.hpp"
#include "devices/link/RimuWireDecoder.hpp"
#include "devices/session/SessionWriter.hpp"
#include "devices/sim/SimulatedRimu.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

namespace cp = rimu::core::protocol;
namespace dev = rimu::devices;
namespace sim = rimu::devices::sim;

constexpr double kBytesPerSecond230400 = 23040.0;
constexpr double kBytesPerSecond921600 = 92160.0;

struct Stream {
    std::vector<uint8_t> bytes;
    bool framed = false;
    size_t samples = 0;
};

/// `seconds` of action 0xA5 from the simulated RIMU (ideal link), legacy or framed; without the handshake reply.
Stream makeStream(bool framed, double seconds) {
    sim::SimRimuParams params;
    params.link = sim::SimLinkParams{};  // no line time: the bytes only
    params.framed = framed;
    sim::SimulatedRimu rimu(params, 7);
    Stream s;
    s.framed = framed;
    const auto duration = static_cast<uint16_t>(seconds);
    if (framed) {
        uint8_t hello[32];
        uint16_t nonce = 0;
        const uint16_t n = cp::encodeHelloFrame(1, hello, sizeof hello, nonce);
        rimu.write(QByteArray(reinterpret_cast<const char*>(hello), n));
        rimu.advanceTo(0.01);
        static_cast<void>(rimu.readAvailable());  // the HelloReply
        cp::StartMessage start;
        start.action = 0xA5;
        start.durationMs = uint32_t{duration} * 1000U;
        uint8_t frame[cp::kFramedMaxFrameBytes];
        cp::FramedSender sender(1);
        const uint16_t m = sender.encode(start, 0, frame, sizeof frame);
        rimu.write(QByteArray(reinterpret_cast<const char*>(frame), m));
    } else {
        uint8_t command[cp::kRimuCommandBytes];
        cp::encodeRimuCommand(cp::RimuCommand{0xA5, duration}, command);
        rimu.write(QByteArray(reinterpret_cast<const char*>(command), sizeof command));
    }
    // Step like a serving loop so the device runs its schedule; heartbeats are part of a framed stream.
    for (double t = 0.02; t < seconds + 1.0; t += 0.01) {
        rimu.advanceTo(t);
        const QByteArray out = rimu.readAvailable();
        s.bytes.insert(s.bytes.end(), out.begin(), out.end());
    }
    s.samples = static_cast<size_t>(duration) * 100U;
    return s;
}

const Stream& stream(bool framed) {
    static const Stream legacy = makeStream(false, 600.0);
    static const Stream framedStream = makeStream(true, 600.0);
    return framed ? framedStream : legacy;
}

std::filesystem::path tempDir() {
    const auto dir = std::filesystem::temp_directory_path() / ("rimu-devbench-" + std::to_string(getpid()));
    std::filesystem::create_directories(dir);
    return dir;
}

/// The receive path of one chunk: raw row, decoder, sample rows (one queue operation per batch), slip events.
class Recorder {
public:
    Recorder(bool framed, const std::string& path)
        : m_decoder(0xA5, dev::makeRimuWireModeSwitch(framed ? dev::RimuWireMode::Framed : dev::RimuWireMode::Legacy)),
          m_writer(path) {
        m_writer.setMeta("rimu_rate_hz", "100");
    }
    void chunk(const uint8_t* data, size_t n, int64_t rxNs) {
        m_writer.appendRaw("rimu", rxNs, data, n);
        m_decoder.feed(data, n, rxNs);
    }
    /// The batch of a link interval: the items decoded since the last call go into the session.
    void batch() {
        const std::unique_ptr<dev::DecodedItems> items = m_decoder.takeItems();
        const auto* v = dynamic_cast<const dev::DecodedVector<dev::RimuWireItem>*>(items.get());
        if (v == nullptr) {
            return;
        }
        m_samples.clear();
        for (const dev::RimuWireItem& it : v->items) {
            if (it.kind == dev::RimuWireItemKind::Sample) {
                m_samples.push_back(dev::toSessionSample(it, it.rxNs));
            } else if (it.kind != dev::RimuWireItemKind::Frame) {
                m_writer.appendEvent(it.rxNs, "rimu", "slip", "");
            }
        }
        m_decodedSamples += m_samples.size();
        m_writer.appendSamples("rimu", m_samples);
    }
    bool close() { return m_writer.close(); }
    dev::SessionWriter& writer() { return m_writer; }
    size_t decodedSamples() const { return m_decodedSamples; }

private:
    dev::RimuWireDecoder m_decoder;
    dev::SessionWriter m_writer;
    std::vector<dev::SessionSample> m_samples;
    size_t m_decodedSamples = 0;
};

/// Decode + record a 600 s stream (10 minutes: the file's creation and final checkpoint are a small part). range(0):
/// framed (1) or legacy (0); range(1): bytes per raw chunk (a serial read); a batch (one appendSamples) every 20 ms of
/// line time at 230400 baud, as the link's default batch interval.
void BM_DecodeAndRecord(benchmark::State& state) {
    const bool framed = state.range(0) != 0;
    const auto chunkBytes = static_cast<size_t>(state.range(1));
    const Stream& s = stream(framed);
    const std::filesystem::path dir = tempDir();
    const size_t batchBytes = 460;  // 20 ms at 23 040 B/s
    int run = 0;
    size_t samples = 0;
    for (auto _ : state) {
        state.PauseTiming();
        const std::string path = (dir / ("bench-" + std::to_string(run++) + ".rimu")).string();
        std::filesystem::remove(path);
        state.ResumeTiming();
        {
            Recorder r(framed, path);
            size_t sinceBatch = 0;
            for (size_t off = 0; off < s.bytes.size(); off += chunkBytes) {
                const size_t n = std::min(chunkBytes, s.bytes.size() - off);
                // Receive time: the bytes' time on a 230400-baud line.
                const auto rxNs = static_cast<int64_t>(static_cast<double>(off + n) / kBytesPerSecond230400 * 1e9);
                r.chunk(s.bytes.data() + off, n, rxNs);
                sinceBatch += n;
                if (sinceBatch >= batchBytes) {
                    r.batch();
                    sinceBatch = 0;
                }
            }
            r.batch();
            if (!r.close()) {
                state.SkipWithError("the session could not be closed");
            }
            samples = r.decodedSamples();
        }
        state.PauseTiming();
        std::filesystem::remove(path);
        std::filesystem::remove(path + "-wal");
        std::filesystem::remove(path + "-shm");
        state.ResumeTiming();
    }
    std::error_code ec;
    std::filesystem::remove(dir, ec);  // empty by now
    const auto bytes = static_cast<double>(s.bytes.size()) * static_cast<double>(state.iterations());
    state.SetBytesProcessed(static_cast<int64_t>(bytes));
    state.counters["x230400baud"] = benchmark::Counter(bytes / kBytesPerSecond230400, benchmark::Counter::kIsRate);
    state.counters["x921600baud"] = benchmark::Counter(bytes / kBytesPerSecond921600, benchmark::Counter::kIsRate);
    state.counters["samples/s"] = benchmark::Counter(
        static_cast<double>(samples) * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    state.counters["stream_bytes"] = static_cast<double>(s.bytes.size());
    state.counters["stream_samples"] = static_cast<double>(samples);
}
BENCHMARK(BM_DecodeAndRecord)
    ->ArgNames({"framed", "chunk"})
    ->Args({0, 64})
    ->Args({0, 512})
    ->Args({1, 64})
    ->Args({1, 512})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MeasureProcessCPUTime();

/// Decoding alone (no session), for the split of the cost.
void BM_DecodeOnly(benchmark::State& state) {
    const bool framed = state.range(0) != 0;
    const Stream& s = stream(framed);
    size_t items = 0;
    for (auto _ : state) {
        dev::RimuWireDecoder d(
            0xA5, dev::makeRimuWireModeSwitch(framed ? dev::RimuWireMode::Framed : dev::RimuWireMode::Legacy));
        for (size_t off = 0; off < s.bytes.size(); off += 512) {
            d.feed(s.bytes.data() + off, std::min<size_t>(512, s.bytes.size() - off), 0);
            const auto taken = d.takeItems();
            items += taken ? taken->size() : 0;
        }
    }
    benchmark::DoNotOptimize(items);
    const auto bytes = static_cast<double>(s.bytes.size()) * static_cast<double>(state.iterations());
    state.SetBytesProcessed(static_cast<int64_t>(bytes));
    state.counters["x230400baud"] = benchmark::Counter(bytes / kBytesPerSecond230400, benchmark::Counter::kIsRate);
    state.counters["x921600baud"] = benchmark::Counter(bytes / kBytesPerSecond921600, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodeOnly)->ArgName("framed")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// Resident set now, KiB (/proc/self/statm).
double residentKiB() {
    std::ifstream statm("/proc/self/statm");
    long pages = 0;
    long resident = 0;
    statm >> pages >> resident;
    return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1024.0;
}

/// Peak resident set so far, KiB (getrusage).
double peakKiB() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_maxrss);
}

void BM_MemoryOneHour1kHz(benchmark::State& state) {
    const Stream& ten = stream(false);  // 600 s of 0xA5 packets, replayed as a 1 kHz stream
    const size_t packet = 44;
    const size_t usable = ten.bytes.size() / packet * packet;
    const std::filesystem::path dir = tempDir();
    constexpr int kMinutes = 60;
    constexpr size_t kPacketsPerSecond = 1000;
    std::vector<double> rss(kMinutes + 1, 0.0);
    std::vector<double> peak(kMinutes + 1, 0.0);
    double fileMiB = 0.0;
    size_t samples = 0;
    for (auto _ : state) {
        const std::string path = (dir / "hour.rimu").string();
        std::filesystem::remove(path);
        {
            Recorder r(false, path);
            size_t off = 0;
            int64_t packetIndex = 0;
            rss[0] = residentKiB();
            peak[0] = peakKiB();
            for (int minute = 1; minute <= kMinutes; ++minute) {
                for (int second = 0; second < 60; ++second) {
                    // One second of packets in 20-ms batches of 20 packets, 2 packets (88 bytes) per read.
                    for (size_t b = 0; b < kPacketsPerSecond / 20; ++b) {
                        for (size_t c = 0; c < 10; ++c) {
                            if (off + 2 * packet > usable) {
                                off = 0;
                            }
                            packetIndex += 2;
                            r.chunk(ten.bytes.data() + off, 2 * packet, packetIndex * 1'000'000);
                            off += 2 * packet;
                        }
                        r.batch();
                    }
                    if (r.writer().stats().queued > kPacketsPerSecond * 2) {
                        r.writer().flush();  // the line would not have delivered faster than the disk writes
                    }
                }
                rss[static_cast<size_t>(minute)] = residentKiB();
                peak[static_cast<size_t>(minute)] = peakKiB();
            }
            samples = r.decodedSamples();
            if (!r.close()) {
                state.SkipWithError("the session could not be closed");
            }
        }
        fileMiB = static_cast<double>(std::filesystem::file_size(path)) / (1024.0 * 1024.0);
        std::filesystem::remove(path);
        std::filesystem::remove(path + "-wal");
        std::filesystem::remove(path + "-shm");
    }
    std::error_code ec;
    std::filesystem::remove(dir, ec);
    std::fprintf(stderr, "minute  rss_KiB  peak_rss_KiB\n");
    for (int m = 0; m <= kMinutes; m += 5) {
        std::fprintf(stderr, "%6d  %7.0f  %12.0f\n", m, rss[static_cast<size_t>(m)], peak[static_cast<size_t>(m)]);
    }
    state.counters["samples"] = static_cast<double>(samples);
    state.counters["rss_1min_MiB"] = rss[1] / 1024.0;
    state.counters["rss_10min_MiB"] = rss[10] / 1024.0;
    state.counters["rss_60min_MiB"] = rss[kMinutes] / 1024.0;
    state.counters["peak_10min_MiB"] = peak[10] / 1024.0;
    state.counters["peak_60min_MiB"] = peak[kMinutes] / 1024.0;
    state.counters["file_MiB"] = fileMiB;
}
BENCHMARK(BM_MemoryOneHour1kHz)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
