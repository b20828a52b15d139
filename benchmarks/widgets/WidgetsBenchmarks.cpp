// SPDX-License-Identifier: Apache-2.0
// The live-plot budget of issue 5: 20 channels at 1 kHz with one hour of history each (3.6 M samples per channel,
// the LivePlot default capacity), redrawn at 60 fps. Each frame decimates every channel into the pixel columns and
// replots (QCustomPlot, immediate, offscreen raster). The counter `core_at_60fps` is the process CPU time of one
// frame × 60, i.e. the fraction of one core the plot takes at 60 fps (target < 0.25):
//   QT_QPA_PLATFORM=offscreen widgets_benchmarks --benchmark_counters_tabular=true
#include "widgets/plot/DecimatedSeries.hpp"
#include "widgets/plot/LivePlot.hpp"

#include <QApplication>

#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <memory>
#include <vector>

namespace {

using rimu::widgets::DecimatedSeries;
using rimu::widgets::LivePlot;

constexpr double kRate = 1000.0;          // Hz
constexpr qsizetype kHour = 3600 * 1000;  // samples per channel
constexpr int kChannels = 20;
constexpr int kSamplesPerFrame = 17;  // ≈ 1 kHz / 60 fps

double processCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Sensor-like signal: a slow sine per channel, noise and a rare spike.
double signal(int channel, qsizetype i) {
    const double t = static_cast<double>(i) / kRate;
    const double noise = static_cast<double>((i * 2654435761LL + channel * 97) % 1000) / 1000.0 - 0.5;
    const double spike = i % 123457 == 0 ? 8.0 : 0.0;
    return std::sin(2.0 * M_PI * (0.05 + 0.01 * channel) * t) + 0.05 * noise + spike;
}

void fillSeries(DecimatedSeries& s, int channel, qsizetype n) {
    std::vector<double> t(4096);
    std::vector<double> v(4096);
    for (qsizetype i0 = 0; i0 < n; i0 += 4096) {
        const qsizetype m = std::min<qsizetype>(4096, n - i0);
        for (qsizetype k = 0; k < m; ++k) {
            t[static_cast<std::size_t>(k)] = static_cast<double>(i0 + k) / kRate;
            v[static_cast<std::size_t>(k)] = signal(channel, i0 + k);
        }
        s.append(t.data(), v.data(), m);
    }
}

const DecimatedSeries& hourSeries() {
    static const std::unique_ptr<DecimatedSeries> s = [] {
        auto p = std::make_unique<DecimatedSeries>(kHour);
        fillSeries(*p, 0, kHour);
        return p;
    }();
    return *s;
}

/// One channel, decimation only: the window in seconds is the argument (10 s scrolling view … the whole hour).
void BM_Decimate(benchmark::State& state) {
    const DecimatedSeries& s = hourSeries();
    const double span = static_cast<double>(state.range(0));
    const double t1 = static_cast<double>(kHour) / kRate;
    QVector<double> t;
    QVector<double> v;
    for (auto _ : state) {
        s.decimate(t1 - span, t1, 1200, t, v);
        benchmark::DoNotOptimize(t.data());
        benchmark::DoNotOptimize(v.data());
    }
    state.counters["points"] = static_cast<double>(t.size());
}
BENCHMARK(BM_Decimate)->Arg(10)->Arg(60)->Arg(600)->Arg(3600)->Unit(benchmark::kMicrosecond);

/// Appending, per sample (pyramid upkeep included), in batches as the GUI drains its queue.
void BM_Append(benchmark::State& state) {
    DecimatedSeries s(kHour);
    std::vector<double> t(1000);
    std::vector<double> v(1000);
    qsizetype i = 0;
    for (auto _ : state) {
        for (int k = 0; k < 1000; ++k, ++i) {
            t[static_cast<std::size_t>(k)] = static_cast<double>(i) / kRate;
            v[static_cast<std::size_t>(k)] = signal(0, i);
        }
        s.append(t.data(), v.data(), 1000);
    }
    state.SetItemsProcessed(state.iterations() * 1000);
}
BENCHMARK(BM_Append)->Unit(benchmark::kMicrosecond);

/// The live plot with 20 full channels: the argument is the time span shown (10 s scrolling while running, or the
/// whole hour paused). Each iteration appends one frame's worth of samples and draws one frame.
void BM_LivePlotFrame(benchmark::State& state) {
    static LivePlot* plot = [] {
        auto* p = new LivePlot();
        p->resize(1280, 720);
        for (int c = 0; c < kChannels; ++c) {
            p->addChannel(QStringLiteral("ch %1").arg(c), QStringLiteral("u"));
        }
        // Fill the histories directly through the public append path, one hour per channel.
        std::vector<double> t(4096);
        std::vector<double> v(4096);
        for (int c = 0; c < kChannels; ++c) {
            for (qsizetype i0 = 0; i0 < kHour; i0 += 4096) {
                const qsizetype m = std::min<qsizetype>(4096, kHour - i0);
                for (qsizetype k = 0; k < m; ++k) {
                    t[static_cast<std::size_t>(k)] = static_cast<double>(i0 + k) / kRate;
                    v[static_cast<std::size_t>(k)] = signal(c, i0 + k);
                }
                p->appendSamples(c, t.data(), v.data(), m);
            }
        }
        p->show();
        QApplication::processEvents();
        return p;
    }();
    const double span = static_cast<double>(state.range(0));
    const bool paused = span >= 3600.0;
    plot->setAntialiasedLines(state.range(1) != 0);
    plot->setPaused(false);
    plot->setTimeSpan(span);
    plot->refreshNow();
    plot->setPaused(paused);
    if (paused) {
        plot->resetView();  // the whole history
    }
    static qsizetype next = kHour;
    double t[kSamplesPerFrame];
    double v[kSamplesPerFrame];
    double cpu = 0.0;
    for (auto _ : state) {
        const double c0 = processCpuSeconds();
        for (int c = 0; c < kChannels; ++c) {
            for (int k = 0; k < kSamplesPerFrame; ++k) {
                t[k] = static_cast<double>(next + k) / kRate;
                v[k] = signal(c, next + k);
            }
            plot->appendSamples(c, t, v, kSamplesPerFrame);
        }
        next += kSamplesPerFrame;
        plot->refreshNow();
        cpu += processCpuSeconds() - c0;
    }
    const double perFrame = cpu / static_cast<double>(state.iterations());
    state.counters["cpu_ms_per_frame"] = 1e3 * perFrame;
    state.counters["core_at_60fps"] = 60.0 * perFrame;
    state.counters["points_ch0"] = static_cast<double>(plot->graph(0)->data()->size());
    state.counters["columns"] = static_cast<double>(plot->plot()->axisRect()->width());
}
BENCHMARK(BM_LivePlotFrame)
    ->ArgNames({"span_s", "antialiased"})
    ->ArgsProduct({{10, 60, 3600}, {0, 1}})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0);

/// The fixed cost of a frame: the same plot size and legend, no data (axes, grid, legend, buffer, blit).
void BM_LivePlotEmptyFrame(benchmark::State& state) {
    LivePlot plot;
    plot.resize(1280, 720);
    for (int c = 0; c < kChannels; ++c) {
        plot.addChannel(QStringLiteral("ch %1").arg(c), QStringLiteral("u"));
    }
    plot.show();
    QApplication::processEvents();
    double cpu = 0.0;
    for (auto _ : state) {
        const double c0 = processCpuSeconds();
        plot.refreshNow();
        cpu += processCpuSeconds() - c0;
    }
    state.counters["cpu_ms_per_frame"] = 1e3 * cpu / static_cast<double>(state.iterations());
}
BENCHMARK(BM_LivePlotEmptyFrame)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) {
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
