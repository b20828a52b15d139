// SPDX-License-Identifier: Apache-2.0
#include "widgets/plot/DecimatedSeries.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::widgets {
namespace {

/// Fan-out of the pyramid, as a shift: 16 keeps the scan per column short (≤ 15 items per level on each side) while
/// the pyramid costs 1/15 of the samples in blocks.
constexpr int kFanOutShift = 4;

std::int64_t nextPowerOfTwo(std::int64_t n) {
    std::int64_t p = 1;
    while (p < n) {
        p <<= 1;
    }
    return p;
}

bool isFinite(float v) { return std::isfinite(v); }

}  // namespace

void DecimatedSeries::Extremes::add(std::int64_t idx, float value) {
    if (!isFinite(value)) {
        return;
    }
    if (minIdx < 0) {
        minIdx = maxIdx = idx;
        minV = maxV = value;
        return;
    }
    // Strict comparisons keep the older of equal extremes, which makes the output independent of the block layout.
    if (value < minV) {
        minV = value;
        minIdx = idx;
    }
    if (value > maxV) {
        maxV = value;
        maxIdx = idx;
    }
}

void DecimatedSeries::Extremes::merge(const Extremes& o) {
    if (o.minIdx < 0) {
        return;
    }
    if (minIdx < 0) {
        *this = o;
        return;
    }
    // `o` always follows `*this` in time here, so ties keep the older sample as add() does.
    if (o.minV < minV) {
        minV = o.minV;
        minIdx = o.minIdx;
    }
    if (o.maxV > maxV) {
        maxV = o.maxV;
        maxIdx = o.maxIdx;
    }
}

DecimatedSeries::DecimatedSeries(qsizetype capacity) : m_capacity(std::max<qsizetype>(capacity, 1)) { buildLevels(); }

void DecimatedSeries::buildLevels() {
    m_levels.clear();
    const auto cap = static_cast<std::int64_t>(m_capacity);
    for (int shift = kFanOutShift; (std::int64_t{1} << shift) <= cap; shift += kFanOutShift) {
        Level level;
        level.shift = shift;
        // Blocks whose samples are all still held: at most cap/size + 1; one more keeps the newest safely apart.
        level.ringMask = nextPowerOfTwo((cap >> shift) + 2) - 1;
        m_levels.push_back(level);
    }
}

qsizetype DecimatedSeries::size() const { return static_cast<qsizetype>(m_end - m_begin); }

void DecimatedSeries::append(double t_s, double v) {
    if (!std::isfinite(t_s) || (m_end > m_begin && t_s < timeAt(m_end - 1))) {
        ++m_dropped;
        return;
    }
    pushSample(t_s, static_cast<float>(v));
}

void DecimatedSeries::append(const double* t_s, const double* v, qsizetype n) {
    if (t_s == nullptr || v == nullptr) {
        return;
    }
    for (qsizetype i = 0; i < n; ++i) {
        append(t_s[i], v[i]);
    }
}

void DecimatedSeries::pushSample(double t, float v) {
    const std::int64_t idx = m_end;
    if (m_t.size() < static_cast<std::size_t>(m_capacity)) {
        // Still filling up: nothing has wrapped since clear(), so the slot is the index.
        m_t.push_back(t);
        m_v.push_back(v);
    } else {
        m_t[slot(idx)] = t;
        m_v[slot(idx)] = v;
    }
    ++m_end;
    if (m_end - m_begin > static_cast<std::int64_t>(m_capacity)) {
        ++m_begin;
        if (++m_beginSlot == static_cast<std::int64_t>(m_capacity)) {
            m_beginSlot = 0;
        }
    }

    if (m_levels.empty()) {
        return;
    }
    m_levels.front().pending.add(idx, v);
    const std::int64_t n = idx + 1;
    for (std::size_t k = 0; k < m_levels.size(); ++k) {
        Level& level = m_levels[k];
        if ((n & ((std::int64_t{1} << level.shift) - 1)) != 0) {
            break;
        }
        const std::int64_t block = (n >> level.shift) - 1;
        if (level.blocks.size() <= static_cast<std::size_t>(level.ringMask)) {
            level.blocks.push_back(level.pending);  // block == blocks.size() while the ring fills
        } else {
            level.blocks[static_cast<std::size_t>(block & level.ringMask)] = level.pending;
        }
        if (k + 1 < m_levels.size()) {
            m_levels[k + 1].pending.merge(level.pending);
        }
        level.pending = Extremes{};
    }
}

void DecimatedSeries::setCapacity(qsizetype capacity) {
    capacity = std::max<qsizetype>(capacity, 1);
    if (capacity == m_capacity) {
        return;
    }
    const std::int64_t keep = std::min<std::int64_t>(m_end - m_begin, static_cast<std::int64_t>(capacity));
    std::vector<double> t;
    std::vector<float> v;
    t.reserve(static_cast<std::size_t>(keep));
    v.reserve(static_cast<std::size_t>(keep));
    for (std::int64_t i = m_end - keep; i < m_end; ++i) {
        t.push_back(timeAt(i));
        v.push_back(valueAtIdx(i));
    }
    const std::uint64_t dropped = m_dropped;
    clear();
    m_capacity = capacity;
    buildLevels();
    for (std::size_t i = 0; i < t.size(); ++i) {
        pushSample(t[i], v[i]);
    }
    m_dropped = dropped;
}

void DecimatedSeries::clear() {
    // Release the memory too: a cleared hour of 1 kHz data is 50 MB per channel.
    std::vector<double>().swap(m_t);
    std::vector<float>().swap(m_v);
    for (Level& level : m_levels) {
        std::vector<Extremes>().swap(level.blocks);
        level.pending = Extremes{};
    }
    m_begin = m_end = m_beginSlot = 0;
    resetColumnCache();
}

void DecimatedSeries::resetColumnCache() const {
    m_cacheHead = 0;
    m_cacheCount = 0;
    m_cacheDt = 0.0;
    m_cacheK0 = 0;
}

bool DecimatedSeries::timeRange(double& first, double& last) const {
    if (m_end == m_begin) {
        return false;
    }
    first = timeAt(m_begin);
    last = timeAt(m_end - 1);
    return true;
}

std::int64_t DecimatedSeries::bisect(double t, std::int64_t lo, std::int64_t hi) const {
    while (lo < hi) {
        const std::int64_t mid = lo + (hi - lo) / 2;
        if (timeAt(mid) < t) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

std::int64_t DecimatedSeries::lowerBound(double t) const { return bisect(t, m_begin, m_end); }

std::int64_t DecimatedSeries::lowerBoundNear(double t, std::int64_t lo, std::int64_t hi, std::int64_t guess) const {
    // Galloping from the guess: O(log distance) probes, all near each other in memory. For evenly sampled data the
    // guess is within a sample or two, which is what makes the column edges cheap over millions of samples.
    const std::int64_t g = std::clamp(guess, lo, hi);
    if (g < hi && timeAt(g) < t) {
        std::int64_t left = g + 1;  // all before `left` are < t
        std::int64_t step = 1;
        while (true) {
            const std::int64_t probe = g + step;
            if (probe >= hi) {
                return bisect(t, left, hi);
            }
            if (!(timeAt(probe) < t)) {
                return bisect(t, left, probe);
            }
            left = probe + 1;
            step *= 2;
        }
    }
    std::int64_t right = g;  // all from `right` on are ≥ t (or right == hi)
    std::int64_t step = 1;
    while (true) {
        const std::int64_t probe = g - step;
        if (probe < lo) {
            return bisect(t, lo, right);
        }
        if (timeAt(probe) < t) {
            return bisect(t, probe + 1, right);
        }
        right = probe;
        step *= 2;
    }
}

DecimatedSeries::Extremes DecimatedSeries::rangeExtremes(std::int64_t a, std::int64_t b) const {
    // Unit of level k: 16^k samples (k = 0: one raw sample, k ≥ 1: a block of m_levels[k − 1]). Climb while the
    // position is not aligned for the next level, then descend taking the largest units that fit.
    Extremes r;
    std::int64_t i = a;
    const int top = static_cast<int>(m_levels.size());
    const auto take = [&](int k) {
        if (k == 0) {
            r.add(i, valueAtIdx(i));
            i += 1;
        } else {
            const Level& level = m_levels[static_cast<std::size_t>(k - 1)];
            r.merge(level.blocks[static_cast<std::size_t>((i >> level.shift) & level.ringMask)]);
            i += std::int64_t{1} << level.shift;
        }
    };
    int k = 0;
    while (k < top) {
        const std::int64_t unit = std::int64_t{1} << (kFanOutShift * k);
        const std::int64_t nextMask = (unit << kFanOutShift) - 1;
        while ((i & nextMask) != 0 && i + unit <= b) {
            take(k);
        }
        if ((i & nextMask) != 0 || i + nextMask + 1 > b) {
            break;
        }
        ++k;
    }
    for (; k >= 0; --k) {
        const std::int64_t unit = std::int64_t{1} << (kFanOutShift * k);
        while (i + unit <= b) {
            take(k);
        }
    }
    return r;
}

void DecimatedSeries::decimate(double t0, double t1, int columns, QVector<double>& t, QVector<double>& v) const {
    t.clear();
    v.clear();
    if (columns < 1 || !(t1 > t0) || m_end == m_begin) {
        return;
    }
    t.reserve(2 * static_cast<qsizetype>(columns) + 2);
    v.reserve(2 * static_cast<qsizetype>(columns) + 2);
    const auto put = [&](std::int64_t idx) {
        t.push_back(timeAt(idx));
        v.push_back(static_cast<double>(valueAtIdx(idx)));
    };

    const std::int64_t a = lowerBound(t0);
    const std::int64_t end = lowerBound(t1);
    if (a > m_begin && isFinite(valueAtIdx(a - 1))) {
        put(a - 1);
    }
    const double dt = (t1 - t0) / columns;
    // Samples per second in the window, to guess where each column edge falls.
    const double tA = a < end ? timeAt(a) : t0;
    const double tLast = a < end ? timeAt(end - 1) : t0;
    const double density = tLast > tA ? static_cast<double>(end - 1 - a) / (tLast - tA) : 0.0;
    std::int64_t i = a;
    for (int c = 0; c < columns && i < end; ++c) {
        std::int64_t colEnd = end;
        if (c + 1 < columns) {
            const double edge = t0 + (c + 1) * dt;
            const double guess = static_cast<double>(a) + (edge - tA) * density;
            const std::int64_t g = guess <= static_cast<double>(i)     ? i
                                   : guess >= static_cast<double>(end) ? end
                                                                       : static_cast<std::int64_t>(guess);
            colEnd = lowerBoundNear(edge, i, end, g);
        }
        if (colEnd > i) {
            const Extremes e = rangeExtremes(i, colEnd);
            if (e.minIdx < 0) {
                // Samples but only gaps: a NaN point, so a line plot breaks here instead of bridging the gap.
                t.push_back(timeAt(i));
                v.push_back(std::numeric_limits<double>::quiet_NaN());
            } else {
                const std::int64_t first = std::min(e.minIdx, e.maxIdx);
                const std::int64_t second = std::max(e.minIdx, e.maxIdx);
                put(first);
                if (second != first) {
                    put(second);
                }
            }
        }
        i = colEnd;
    }
    if (end < m_end && isFinite(valueAtIdx(end))) {
        put(end);
    }
}

DecimatedSeries::Column DecimatedSeries::decimateColumn(std::int64_t begin, std::int64_t end) const {
    Column col{begin, end, -1, -1};
    if (end > begin) {
        const Extremes e = rangeExtremes(begin, end);
        if (e.minIdx < 0) {
            col.first = -2;
        } else {
            col.first = std::min(e.minIdx, e.maxIdx);
            col.second = std::max(e.minIdx, e.maxIdx);
        }
    }
    return col;
}

void DecimatedSeries::decimateAligned(double dt, std::int64_t k0, int columns, QVector<double>& t,
                                      QVector<double>& v) const {
    t.clear();
    v.clear();
    if (columns < 1 || !(dt > 0.0) || !std::isfinite(dt) || m_end == m_begin) {
        return;
    }
    t.reserve(2 * static_cast<qsizetype>(columns) + 2);
    v.reserve(2 * static_cast<qsizetype>(columns) + 2);
    const auto put = [&](std::int64_t idx) {
        t.push_back(timeAt(idx));
        v.push_back(static_cast<double>(valueAtIdx(idx)));
    };
    const auto putColumn = [&](const Column& c) {
        if (c.first == -2) {
            t.push_back(timeAt(c.begin));
            v.push_back(std::numeric_limits<double>::quiet_NaN());
        } else if (c.first >= 0) {
            put(c.first);
            if (c.second != c.first) {
                put(c.second);
            }
        }
    };

    // Keep the remembered columns that are still in the window and whose samples are all still held.
    const std::size_t ringSize = static_cast<std::size_t>(columns) + 1;
    if (dt != m_cacheDt || k0 < m_cacheK0 || k0 > m_cacheK0 + static_cast<std::int64_t>(m_cacheCount) ||
        m_cache.size() != ringSize) {
        m_cache.assign(ringSize, Column{0, 0, -1, -1});
        m_cacheHead = 0;
        m_cacheCount = 0;
        m_cacheDt = dt;
        m_cacheK0 = k0;
    }
    while (m_cacheK0 < k0) {
        m_cacheHead = (m_cacheHead + 1) % ringSize;
        --m_cacheCount;
        ++m_cacheK0;
    }
    if (m_cacheCount > 0 && m_cache[m_cacheHead].begin < m_begin) {
        m_cacheCount = 0;  // the oldest columns lost samples to the ring: decimate them again
    }
    m_cacheCount = std::min(m_cacheCount, static_cast<std::size_t>(columns));

    const double tFirst = timeAt(m_begin);
    const double tLast = timeAt(m_end - 1);
    const double density = tLast > tFirst ? static_cast<double>(m_end - 1 - m_begin) / (tLast - tFirst) : 0.0;
    const auto edgeIndex = [&](double edge, std::int64_t from) {
        const double guess = static_cast<double>(from) + (edge - timeAt(std::min(from, m_end - 1))) * density;
        const std::int64_t g = guess <= static_cast<double>(from)    ? from
                               : guess >= static_cast<double>(m_end) ? m_end
                                                                     : static_cast<std::int64_t>(guess);
        return lowerBoundNear(edge, from, m_end, g);
    };

    std::int64_t i = m_cacheCount > 0 ? m_cache[m_cacheHead].begin : lowerBound(static_cast<double>(k0) * dt);
    if (i > m_begin && isFinite(valueAtIdx(i - 1))) {
        put(i - 1);
    }
    for (int c = 0; c < columns; ++c) {
        const auto cu = static_cast<std::size_t>(c);
        if (cu < m_cacheCount) {
            const Column& col = m_cache[(m_cacheHead + cu) % ringSize];
            putColumn(col);
            i = col.end;
            continue;
        }
        const double edge = static_cast<double>(k0 + c + 1) * dt;
        const Column col = decimateColumn(i, edgeIndex(edge, i));
        putColumn(col);
        i = col.end;
        // Complete columns are final: samples only ever arrive at or after the newest time.
        if (cu == m_cacheCount && tLast >= edge) {
            m_cache[(m_cacheHead + cu) % ringSize] = col;
            ++m_cacheCount;
        }
    }
    if (i < m_end && isFinite(valueAtIdx(i))) {
        put(i);
    }
}

bool DecimatedSeries::valueAt(double t, double& v) const {
    if (m_end == m_begin || !(t >= timeAt(m_begin)) || !(t <= timeAt(m_end - 1))) {
        return false;
    }
    const std::int64_t j = lowerBound(t);
    const float vj = valueAtIdx(j);
    if (timeAt(j) == t || j == m_begin) {
        if (!isFinite(vj)) {
            return false;
        }
        v = static_cast<double>(vj);
        return true;
    }
    const std::int64_t i = j - 1;
    const double ti = timeAt(i);
    const double tj = timeAt(j);
    const float vi = valueAtIdx(i);
    if (isFinite(vi) && isFinite(vj)) {
        const double f = (t - ti) / (tj - ti);
        v = static_cast<double>(vi) + f * (static_cast<double>(vj) - static_cast<double>(vi));
        return true;
    }
    if (!isFinite(vi) && !isFinite(vj)) {
        return false;
    }
    v = static_cast<double>(isFinite(vi) ? vi : vj);
    return true;
}

bool DecimatedSeries::nearestAt(double t, double& tSample, double& v) const {
    if (m_end == m_begin || std::isnan(t)) {
        return false;
    }
    const std::int64_t j = lowerBound(t);
    std::int64_t before = j - 1;
    while (before >= m_begin && !isFinite(valueAtIdx(before))) {
        --before;
    }
    std::int64_t after = j;
    while (after < m_end && !isFinite(valueAtIdx(after))) {
        ++after;
    }
    std::int64_t pick = -1;
    if (before >= m_begin && after < m_end) {
        pick = (t - timeAt(before) <= timeAt(after) - t) ? before : after;
    } else if (before >= m_begin) {
        pick = before;
    } else if (after < m_end) {
        pick = after;
    }
    if (pick < 0) {
        return false;
    }
    tSample = timeAt(pick);
    v = static_cast<double>(valueAtIdx(pick));
    return true;
}

}  // namespace rimu::widgets
