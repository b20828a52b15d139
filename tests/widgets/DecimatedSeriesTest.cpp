// SPDX-License-Identifier: Apache-2.0
// DecimatedSeries: known answers for the min/max columns, the edges, the ring, the capacity, spikes, gaps and the
// cursor look-ups, and the pyramid against a brute-force scan.
#include "widgets/plot/DecimatedSeries.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace {

using rimu::widgets::DecimatedSeries;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Points {
    QVector<double> t;
    QVector<double> v;
};

Points decimate(const DecimatedSeries& s, double t0, double t1, int columns) {
    Points p;
    s.decimate(t0, t1, columns, p.t, p.v);
    return p;
}

DecimatedSeries fromValues(const std::vector<double>& values, qsizetype capacity = 1000) {
    DecimatedSeries s(capacity);
    for (std::size_t i = 0; i < values.size(); ++i) {
        s.append(static_cast<double>(i), values[i]);
    }
    return s;
}

/// Reference: columns between the given edges (first sample with t ≥ edge), min and max by a plain scan (older on
/// ties), a NaN point for a column of gaps only, the finite samples just outside.
Points bruteForceEdges(const std::vector<double>& t, const std::vector<double>& v, const std::vector<double>& edges) {
    Points p;
    const auto lower = [&](double x) {
        return static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), x) - t.begin());
    };
    const std::size_t a = lower(edges.front());
    const std::size_t end = lower(edges.back());
    if (a > 0 && std::isfinite(v[a - 1])) {
        p.t.push_back(t[a - 1]);
        p.v.push_back(v[a - 1]);
    }
    std::size_t i = a;
    for (std::size_t c = 0; c + 1 < edges.size() && i < end; ++c) {
        const std::size_t colEnd = std::clamp(lower(edges[c + 1]), i, end);
        std::ptrdiff_t mn = -1;
        std::ptrdiff_t mx = -1;
        for (std::size_t k = i; k < colEnd; ++k) {
            if (!std::isfinite(v[k])) {
                continue;
            }
            if (mn < 0 || v[k] < v[static_cast<std::size_t>(mn)]) {
                mn = static_cast<std::ptrdiff_t>(k);
            }
            if (mx < 0 || v[k] > v[static_cast<std::size_t>(mx)]) {
                mx = static_cast<std::ptrdiff_t>(k);
            }
        }
        if (mn < 0 && colEnd > i) {
            p.t.push_back(t[i]);
            p.v.push_back(kNaN);
        } else if (mn >= 0) {
            const auto first = static_cast<std::size_t>(std::min(mn, mx));
            const auto second = static_cast<std::size_t>(std::max(mn, mx));
            p.t.push_back(t[first]);
            p.v.push_back(v[first]);
            if (second != first) {
                p.t.push_back(t[second]);
                p.v.push_back(v[second]);
            }
        }
        i = colEnd;
    }
    if (end < t.size() && std::isfinite(v[end])) {
        p.t.push_back(t[end]);
        p.v.push_back(v[end]);
    }
    return p;
}

/// The edges decimate(t0, t1, columns) uses.
Points bruteForce(const std::vector<double>& t, const std::vector<double>& v, double t0, double t1, int columns) {
    std::vector<double> edges;
    const double dt = (t1 - t0) / columns;
    edges.push_back(t0);
    for (int c = 1; c < columns; ++c) {
        edges.push_back(t0 + c * dt);
    }
    edges.push_back(t1);
    return bruteForceEdges(t, v, edges);
}

::testing::AssertionResult samePoints(const Points& got, const Points& want) {
    if (got.t != want.t) {
        return ::testing::AssertionFailure() << "times differ (" << got.t.size() << " vs " << want.t.size() << ")";
    }
    if (got.v.size() != want.v.size()) {
        return ::testing::AssertionFailure() << "value counts differ";
    }
    for (qsizetype j = 0; j < got.v.size(); ++j) {
        if (!(got.v[j] == want.v[j] || (std::isnan(got.v[j]) && std::isnan(want.v[j])))) {
            return ::testing::AssertionFailure() << "value " << j << ": " << got.v[j] << " vs " << want.v[j];
        }
    }
    return ::testing::AssertionSuccess();
}

TEST(DecimatedSeries, EmptySeriesHasNothing) {
    DecimatedSeries s(100);
    EXPECT_EQ(s.size(), 0);
    EXPECT_EQ(s.capacity(), 100);
    double a = 0.0;
    double b = 0.0;
    EXPECT_FALSE(s.timeRange(a, b));
    EXPECT_FALSE(s.valueAt(0.0, a));
    EXPECT_FALSE(s.nearestAt(0.0, a, b));
    const Points p = decimate(s, 0.0, 1.0, 10);
    EXPECT_TRUE(p.t.isEmpty());
    EXPECT_TRUE(p.v.isEmpty());
}

TEST(DecimatedSeries, MinAndMaxPerColumnInTimeOrder) {
    // Column [0, 5): 3 1 4 1 5 → min 1 (the first, t = 1), max 5 (t = 4). Column [5, 10): 9 2 6 5 3 → max 9 (t = 5)
    // before min 2 (t = 6).
    const DecimatedSeries s = fromValues({3, 1, 4, 1, 5, 9, 2, 6, 5, 3});
    const Points p = decimate(s, 0.0, 10.0, 2);
    EXPECT_EQ(p.t, (QVector<double>{1, 4, 5, 6}));
    EXPECT_EQ(p.v, (QVector<double>{1, 5, 9, 2}));
}

TEST(DecimatedSeries, AddsTheSamplesJustOutsideTheWindow) {
    const DecimatedSeries s = fromValues({3, 1, 4, 1, 5, 9, 2, 6, 5, 3});
    // Window [2.5, 6.5) holds t = 3…6 (1 5 9 2): min 1 at t = 3, max 9 at t = 5; edges t = 2 (4) and t = 7 (6).
    const Points p = decimate(s, 2.5, 6.5, 1);
    EXPECT_EQ(p.t, (QVector<double>{2, 3, 5, 7}));
    EXPECT_EQ(p.v, (QVector<double>{4, 1, 9, 6}));
}

TEST(DecimatedSeries, FewSamplesPerColumnComeOutUnchanged) {
    const std::vector<double> values{0.5, -1.25, 2.0, 7.0, 3.5};
    const DecimatedSeries s = fromValues(values);
    const Points p = decimate(s, 0.0, 5.0, 50);
    EXPECT_EQ(p.t, (QVector<double>{0, 1, 2, 3, 4}));
    EXPECT_EQ(p.v, (QVector<double>{0.5, -1.25, 2.0, 7.0, 3.5}));
}

TEST(DecimatedSeries, InvalidWindowOrColumnsGiveNothing) {
    const DecimatedSeries s = fromValues({1, 2, 3});
    EXPECT_TRUE(decimate(s, 0.0, 3.0, 0).t.isEmpty());
    EXPECT_TRUE(decimate(s, 3.0, 3.0, 10).t.isEmpty());
    EXPECT_TRUE(decimate(s, 3.0, 0.0, 10).t.isEmpty());
    EXPECT_TRUE(decimate(s, kNaN, 3.0, 10).t.isEmpty());
}

TEST(DecimatedSeries, RingKeepsTheNewestCapacitySamples) {
    DecimatedSeries s(5);
    for (int i = 0; i < 12; ++i) {
        s.append(i, 10.0 * i);
    }
    EXPECT_EQ(s.size(), 5);
    double first = 0.0;
    double last = 0.0;
    ASSERT_TRUE(s.timeRange(first, last));
    EXPECT_EQ(first, 7.0);
    EXPECT_EQ(last, 11.0);
    const Points p = decimate(s, 0.0, 100.0, 100);
    EXPECT_EQ(p.t, (QVector<double>{7, 8, 9, 10, 11}));
    EXPECT_EQ(p.v, (QVector<double>{70, 80, 90, 100, 110}));
    double v = 0.0;
    EXPECT_FALSE(s.valueAt(6.5, v)) << "overwritten samples must not answer";
    EXPECT_TRUE(s.valueAt(7.5, v));
    EXPECT_DOUBLE_EQ(v, 75.0);
}

TEST(DecimatedSeries, CapacityBelowOneIsOne) {
    DecimatedSeries s(0);
    EXPECT_EQ(s.capacity(), 1);
    s.append(1.0, 1.0);
    s.append(2.0, 2.0);
    EXPECT_EQ(s.size(), 1);
    double v = 0.0;
    EXPECT_TRUE(s.valueAt(2.0, v));
    EXPECT_EQ(v, 2.0);
}

TEST(DecimatedSeries, SetCapacityKeepsTheNewestSamples) {
    const std::vector<double> values{5, 4, 3, 2, 1, 0, 1, 2, 3, 4};
    DecimatedSeries s = fromValues(values, 10);
    s.setCapacity(4);
    EXPECT_EQ(s.capacity(), 4);
    EXPECT_EQ(s.size(), 4);
    double first = 0.0;
    double last = 0.0;
    ASSERT_TRUE(s.timeRange(first, last));
    EXPECT_EQ(first, 6.0);
    EXPECT_EQ(last, 9.0);
    s.setCapacity(100);
    EXPECT_EQ(s.size(), 4);
    s.append(10.0, -7.0);
    const Points p = decimate(s, 0.0, 11.0, 1);
    // One column over t = 6…10 (1 2 3 4 −7): max 4 at t = 9, then min −7 at t = 10.
    EXPECT_EQ(p.t, (QVector<double>{9, 10}));
    EXPECT_EQ(p.v, (QVector<double>{4, -7}));
}

TEST(DecimatedSeries, ClearEmptiesAndStartsAfresh) {
    DecimatedSeries s = fromValues({1, 2, 3, 4}, 3);
    s.clear();
    EXPECT_EQ(s.size(), 0);
    EXPECT_EQ(s.capacity(), 3);
    s.append(0.0, 9.0);  // an earlier time than before the clear is fine now
    EXPECT_EQ(s.size(), 1);
    EXPECT_EQ(s.droppedSamples(), 0u);
}

TEST(DecimatedSeries, DropsSamplesGoingBackInTimeOrWithoutTime) {
    DecimatedSeries s(10);
    s.append(1.0, 1.0);
    s.append(0.5, 2.0);
    s.append(kNaN, 3.0);
    s.append(std::numeric_limits<double>::infinity(), 3.0);
    s.append(1.0, 4.0);  // equal times are kept
    EXPECT_EQ(s.size(), 2);
    EXPECT_EQ(s.droppedSamples(), 3u);
}

TEST(DecimatedSeries, BulkAppendEqualsSingleAppends) {
    std::vector<double> t;
    std::vector<double> v;
    for (int i = 0; i < 1000; ++i) {
        t.push_back(0.001 * i);
        v.push_back(std::sin(0.05 * i));
    }
    DecimatedSeries bulk(700);
    bulk.append(t.data(), v.data(), static_cast<qsizetype>(t.size()));
    DecimatedSeries single(700);
    for (std::size_t i = 0; i < t.size(); ++i) {
        single.append(t[i], v[i]);
    }
    const Points a = decimate(bulk, 0.0, 1.0, 37);
    const Points b = decimate(single, 0.0, 1.0, 37);
    EXPECT_EQ(a.t, b.t);
    EXPECT_EQ(a.v, b.v);
    EXPECT_EQ(bulk.size(), 700);
}

TEST(DecimatedSeries, SpikesSurviveAnyZoomOut) {
    // One million samples of 0 at 1 kHz with one +100 and one −50 spike; 100 columns of 10 000 samples each.
    constexpr int kN = 1000000;
    DecimatedSeries s(kN);
    for (int i = 0; i < kN; ++i) {
        s.append(0.001 * i, i == 123457 ? 100.0 : (i == 876543 ? -50.0 : 0.0));
    }
    for (int columns : {1, 7, 100, 1000}) {
        const Points p = decimate(s, 0.0, 1000.0, columns);
        ASSERT_LE(p.t.size(), 2 * columns + 2);
        const auto maxIt = std::max_element(p.v.begin(), p.v.end());
        const auto minIt = std::min_element(p.v.begin(), p.v.end());
        EXPECT_EQ(*maxIt, 100.0) << columns << " columns";
        EXPECT_DOUBLE_EQ(p.t[maxIt - p.v.begin()], 123.457) << columns << " columns";
        EXPECT_EQ(*minIt, -50.0) << columns << " columns";
        EXPECT_DOUBLE_EQ(p.t[minIt - p.v.begin()], 876.543) << columns << " columns";
    }
}

TEST(DecimatedSeries, GapsAreSkipped) {
    const DecimatedSeries s = fromValues({kNaN, kNaN, 2.0, kNaN, 4.0, kNaN, kNaN, kNaN});
    // Columns of two samples: [NaN NaN] → a NaN break at t = 0, [2 NaN] → 2, [4 NaN] → 4, [NaN NaN] → a break at 6.
    const Points p = decimate(s, 0.0, 8.0, 4);
    EXPECT_EQ(p.t, (QVector<double>{0, 2, 4, 6}));
    ASSERT_EQ(p.v.size(), 4);
    EXPECT_TRUE(std::isnan(p.v[0]));
    EXPECT_EQ(p.v[1], 2.0);
    EXPECT_EQ(p.v[2], 4.0);
    EXPECT_TRUE(std::isnan(p.v[3]));
}

TEST(DecimatedSeries, PyramidMatchesABruteForceScan) {
    // Wrapped ring (capacity not a multiple of 16), irregular time steps, repeated times, gaps and ties.
    std::mt19937 rng(20261214u);
    std::uniform_real_distribution<double> step(0.0, 0.002);
    std::uniform_int_distribution<int> level(-20, 20);
    std::uniform_int_distribution<int> gap(0, 200);
    constexpr qsizetype kCapacity = 10007;
    DecimatedSeries s(kCapacity);
    std::vector<double> allT;
    std::vector<double> allV;
    double t = 0.0;
    for (int i = 0; i < 45000; ++i) {
        t += i % 97 == 0 ? 0.0 : step(rng);
        const double v = gap(rng) == 0 ? kNaN : 0.5 * level(rng);
        s.append(t, v);
        allT.push_back(t);
        allV.push_back(v);
    }
    ASSERT_EQ(s.size(), kCapacity);
    const std::vector<double> heldT(allT.end() - kCapacity, allT.end());
    const std::vector<double> heldV(allV.end() - kCapacity, allV.end());
    std::uniform_real_distribution<double> where(heldT.front() - 1.0, heldT.back() + 1.0);
    std::uniform_int_distribution<int> cols(1, 1500);
    for (int k = 0; k < 300; ++k) {
        double t0 = where(rng);
        double t1 = where(rng);
        if (t1 < t0) {
            std::swap(t0, t1);
        }
        if (k == 0) {
            t0 = heldT.front() - 1.0;
            t1 = heldT.back() + 1.0;
        }
        const int columns = cols(rng);
        const Points got = decimate(s, t0, t1, columns);
        const Points want = bruteForce(heldT, heldV, t0, t1, columns);
        ASSERT_TRUE(samePoints(got, want)) << "window " << t0 << "…" << t1 << ", " << columns << " columns";
        ASSERT_LE(got.t.size(), 2 * columns + 2);
    }
}

TEST(DecimatedSeries, AlignedColumnsMatchABruteForceScanWhileScrolling) {
    // A scrolling view: data arrive in chunks (with gaps, ring wrap), the window follows the newest sample in whole
    // columns; now and then the view jumps back, changes its column width or its column count.
    std::mt19937 rng(5u);
    std::uniform_real_distribution<double> step(0.0005, 0.0015);
    std::uniform_int_distribution<int> level(-50, 50);
    std::uniform_int_distribution<int> chunk(0, 40);
    std::uniform_int_distribution<int> gap(0, 100);
    constexpr qsizetype kCapacity = 3001;
    DecimatedSeries s(kCapacity);
    std::vector<double> allT;
    std::vector<double> allV;
    double t = 0.0;
    double dt = 0.004;
    int columns = 500;
    for (int frame = 0; frame < 400; ++frame) {
        for (int k = chunk(rng); k > 0; --k) {
            t += step(rng);
            const double v = gap(rng) == 0 ? kNaN : 0.25 * level(rng);
            s.append(t, v);
            allT.push_back(t);
            allV.push_back(v);
        }
        if (frame == 150) {
            dt = 0.0031;
        }
        if (frame == 250) {
            columns = 320;
        }
        if (frame == 320) {
            dt = 0.0125;  // 4 s of window over 3 s of history: the oldest columns lose samples as the ring wraps
        }
        if (allT.empty()) {
            continue;
        }
        std::int64_t k1 = static_cast<std::int64_t>(std::ceil(allT.back() / dt));
        if (frame % 97 == 96) {
            k1 -= 200;  // looking back
        }
        const std::int64_t k0 = k1 - columns;
        const std::size_t held = std::min<std::size_t>(allT.size(), static_cast<std::size_t>(kCapacity));
        const std::vector<double> heldT(allT.end() - static_cast<std::ptrdiff_t>(held), allT.end());
        const std::vector<double> heldV(allV.end() - static_cast<std::ptrdiff_t>(held), allV.end());
        std::vector<double> edges;
        for (int c = 0; c <= columns; ++c) {
            edges.push_back(static_cast<double>(k0 + c) * dt);
        }
        Points got;
        s.decimateAligned(dt, k0, columns, got.t, got.v);
        ASSERT_TRUE(samePoints(got, bruteForceEdges(heldT, heldV, edges))) << "frame " << frame;
        ASSERT_LE(got.t.size(), 2 * columns + 2);
    }
}

TEST(DecimatedSeries, ValueAtInterpolatesLinearly) {
    DecimatedSeries s(10);
    s.append(0.0, 0.0);
    s.append(1.0, 10.0);
    s.append(2.0, 20.0);
    s.append(4.0, -20.0);
    double v = 0.0;
    ASSERT_TRUE(s.valueAt(0.25, v));
    EXPECT_DOUBLE_EQ(v, 2.5);
    ASSERT_TRUE(s.valueAt(1.0, v));
    EXPECT_DOUBLE_EQ(v, 10.0);
    ASSERT_TRUE(s.valueAt(3.0, v));
    EXPECT_DOUBLE_EQ(v, 0.0);
    ASSERT_TRUE(s.valueAt(4.0, v));
    EXPECT_DOUBLE_EQ(v, -20.0);
    EXPECT_FALSE(s.valueAt(-0.001, v));
    EXPECT_FALSE(s.valueAt(4.001, v));
    EXPECT_FALSE(s.valueAt(kNaN, v));
}

TEST(DecimatedSeries, ValueAtNextToAGapTakesTheNearerFiniteSample) {
    DecimatedSeries s(10);
    s.append(0.0, 5.0);
    s.append(1.0, kNaN);
    s.append(2.0, 20.0);
    double v = 0.0;
    ASSERT_TRUE(s.valueAt(0.5, v));
    EXPECT_EQ(v, 5.0);
    ASSERT_TRUE(s.valueAt(1.5, v));
    EXPECT_EQ(v, 20.0);
    EXPECT_FALSE(s.valueAt(1.0, v)) << "exactly on a gap";
}

TEST(DecimatedSeries, NearestAtSkipsGapsAndClampsToTheEnds) {
    DecimatedSeries s(10);
    s.append(0.0, 0.0);
    s.append(1.0, kNaN);
    s.append(2.0, 20.0);
    s.append(3.0, 30.0);
    double ts = 0.0;
    double v = 0.0;
    ASSERT_TRUE(s.nearestAt(0.9, ts, v));
    EXPECT_EQ(ts, 0.0);
    EXPECT_EQ(v, 0.0);
    ASSERT_TRUE(s.nearestAt(1.6, ts, v));
    EXPECT_EQ(ts, 2.0);
    EXPECT_EQ(v, 20.0);
    ASSERT_TRUE(s.nearestAt(2.5, ts, v));
    EXPECT_EQ(ts, 2.0) << "ties go to the older sample";
    ASSERT_TRUE(s.nearestAt(100.0, ts, v));
    EXPECT_EQ(ts, 3.0);
    EXPECT_EQ(v, 30.0);
    ASSERT_TRUE(s.nearestAt(-5.0, ts, v));
    EXPECT_EQ(ts, 0.0);
    DecimatedSeries gaps(4);
    gaps.append(0.0, kNaN);
    EXPECT_FALSE(gaps.nearestAt(0.0, ts, v));
}

}  // namespace
