// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file DecimatedSeries.hpp
/// A bounded time series (ring buffer) with min/max decimation into pixel columns, for live plots.

#include <QVector>
#include <QtGlobal>

#include <cstdint>
#include <vector>

namespace rimu::widgets {

/// @brief A bounded store of (time, value) samples that decimates any time window into pixel columns.
///
/// The newest `capacity()` samples are kept; older ones are overwritten (ring buffer). Samples must come in
/// non-decreasing time; a sample older than the newest one, or with a non-finite time, is dropped and counted
/// (`droppedSamples()`), so a glitch in a stream never breaks the time order the look-ups rely on. Values may be NaN
/// (a gap): decimation and look-ups skip them.
///
/// Decimation keeps, for every pixel column, the sample with the minimum and the one with the maximum value, in
/// their time order, so a one-sample spike is never lost however far the view is zoomed out. A min/max pyramid
/// (blocks of 16, 256, 4096, … samples, updated as samples arrive) makes one column cost O(log n) instead of
/// O(samples per column): an hour at 1 kHz decimates into 1000 columns in about as much time as ten seconds.
///
/// Memory: values are stored as float (display precision, 24-bit mantissa), times as double; about 13.6 bytes per
/// sample with the pyramid, allocated as the series fills up (not at construction).
///
/// Not thread-safe: one thread (the GUI thread of the plot) owns it.
class DecimatedSeries {
public:
    /// @brief An empty series.
    /// @param capacity number of samples kept (the newest); values below 1 are taken as 1
    explicit DecimatedSeries(qsizetype capacity);

    /// @brief Appends one sample.
    /// @param t_s time in s; must not be older than the newest sample (else dropped)
    /// @param v value in the unit of the series; NaN marks a gap
    void append(double t_s, double v);

    /// @brief Appends `n` samples (same rules as the single append, sample by sample).
    /// @param t_s n times in s, non-decreasing
    /// @param v n values
    /// @param n number of samples; ≤ 0 appends nothing
    void append(const double* t_s, const double* v, qsizetype n);

    /// @brief Number of samples held (≤ capacity()).
    qsizetype size() const;

    /// @brief Maximum number of samples held.
    qsizetype capacity() const { return m_capacity; }

    /// @brief Changes the capacity, keeping the newest min(size(), capacity) samples.
    /// @param capacity new capacity in samples; values below 1 are taken as 1
    void setCapacity(qsizetype capacity);

    /// @brief Removes every sample (the capacity and the dropped count stay).
    void clear();

    /// @brief Number of samples dropped since construction because their time was not finite or went backwards.
    std::uint64_t droppedSamples() const { return m_dropped; }

    /// @brief Time range held.
    /// @param[out] first time of the oldest sample, in s
    /// @param[out] last time of the newest sample, in s
    /// @return false when the series is empty (outputs untouched)
    bool timeRange(double& first, double& last) const;

    /// @brief Decimates the samples with t0 ≤ t < t1 into `columns` equal time columns.
    ///
    /// For each column holding at least one finite value, the output has the sample of minimum and the sample of
    /// maximum value (one point when they coincide), in their time order, at their own times; a column holding only
    /// gaps gives one NaN point at its first sample's time (so a line plot breaks there). To let a line reach
    /// the edges of the view, the last sample before t0 and the first at or after t1 are added when they exist.
    /// The output therefore has at most 2·columns + 2 points, in non-decreasing time.
    /// @param t0 start of the window, in s
    /// @param t1 end of the window, in s (> t0, else the output is empty)
    /// @param columns number of columns (typically the plot width in pixels); < 1 gives an empty output
    /// @param[out] t times of the output points, in s (replaced)
    /// @param[out] v values of the output points (replaced)
    void decimate(double t0, double t1, int columns, QVector<double>& t, QVector<double>& v) const;

    /// @brief decimate() into columns fixed in time, for scrolling views: column k covers [k·dt, (k+1)·dt), and the
    /// window is columns k0 … k0 + columns − 1.
    ///
    /// Same output rules as decimate(). Columns that are complete (the series holds a sample at or after their end)
    /// are remembered, so when a view scrolls by whole columns only the new columns are decimated: the cost per frame
    /// then depends on the samples that arrived, not on the window. The memory is for one view; alternating between
    /// views with a different dt or going back in time starts it afresh (correct, just not faster).
    /// @param dt column width in s (> 0)
    /// @param k0 index of the first column (its start is k0·dt)
    /// @param columns number of columns
    /// @param[out] t times of the output points, in s (replaced)
    /// @param[out] v values of the output points (replaced)
    void decimateAligned(double dt, std::int64_t k0, int columns, QVector<double>& t, QVector<double>& v) const;

    /// @brief Value at time t, linearly interpolated between the two samples around t, for cursors.
    ///
    /// When one of the two samples is a gap (NaN), the nearer finite one of them is returned; when both are gaps,
    /// false.
    /// @param t time in s, within timeRange() (else false)
    /// @param[out] v value at t
    /// @return false when t is outside the held range or falls into a gap
    bool valueAt(double t, double& v) const;

    /// @brief The sample nearest to time t with a finite value (ties: the older one).
    /// @param t time in s (any; outside the held range gives the first or last finite sample)
    /// @param[out] tSample time of that sample, in s
    /// @param[out] v its value
    /// @return false when the series holds no finite value
    bool nearestAt(double t, double& tSample, double& v) const;

private:
    /// Min/max summary of a run of samples; indices are absolute (count of samples appended since clear()).
    struct Extremes {
        std::int64_t minIdx{-1};  ///< -1: no finite value in the run
        std::int64_t maxIdx{-1};
        float minV{0.0f};
        float maxV{0.0f};
        void add(std::int64_t idx, float value);
        void merge(const Extremes& o);
    };
    /// One pyramid level: ring of the completed blocks of 16^k samples plus the block being filled.
    struct Level {
        int shift{0};                  ///< log2 of the block size (4k)
        std::int64_t ringMask{0};      ///< ring size − 1 (the ring size is a power of two)
        std::vector<Extremes> blocks;  ///< block number b at b & ringMask (grown lazily up to the ring size)
        Extremes pending;              ///< the block being filled
    };

    void buildLevels();
    void pushSample(double t, float v);
    // Absolute indices: the oldest held sample is m_begin, the next to come m_end; m_begin sits in slot m_beginSlot.
    // slot() is valid for m_begin ≤ idx ≤ m_begin + capacity and avoids a division on the hot paths.
    std::size_t slot(std::int64_t idx) const {
        std::int64_t p = m_beginSlot + (idx - m_begin);
        if (p >= static_cast<std::int64_t>(m_capacity)) {
            p -= static_cast<std::int64_t>(m_capacity);
        }
        return static_cast<std::size_t>(p);
    }
    double timeAt(std::int64_t idx) const { return m_t[slot(idx)]; }
    float valueAtIdx(std::int64_t idx) const { return m_v[slot(idx)]; }
    /// First absolute index with time ≥ t (m_end when none).
    std::int64_t lowerBound(double t) const;
    /// First index in [lo, hi) with time ≥ t (hi when none), searched outwards from `guess` (cheap when close).
    std::int64_t lowerBoundNear(double t, std::int64_t lo, std::int64_t hi, std::int64_t guess) const;
    /// First index in [lo, hi) with time ≥ t (hi when none), by bisection.
    std::int64_t bisect(double t, std::int64_t lo, std::int64_t hi) const;
    /// Extremes of the samples [a, b) (absolute, within [m_begin, m_end)).
    Extremes rangeExtremes(std::int64_t a, std::int64_t b) const;

    /// A decimated column of decimateAligned(): its samples [begin, end) and the output indices (first == −1: no
    /// samples; −2: only gaps, a NaN point at begin).
    struct Column {
        std::int64_t begin;
        std::int64_t end;
        std::int64_t first;
        std::int64_t second;
    };
    Column decimateColumn(std::int64_t begin, std::int64_t end) const;
    void resetColumnCache() const;

    qsizetype m_capacity;
    std::vector<double> m_t;  ///< sample times, ring (grown lazily up to m_capacity)
    std::vector<float> m_v;   ///< sample values, same slots
    std::vector<Level> m_levels;
    std::int64_t m_begin{0};
    std::int64_t m_end{0};
    std::int64_t m_beginSlot{0};
    std::uint64_t m_dropped{0};
    // decimateAligned()'s memory of complete columns m_cacheK0 … m_cacheK0 + size − 1 at width m_cacheDt.
    mutable std::vector<Column> m_cache;  ///< ring: column m_cacheK0 + j at (m_cacheHead + j) % size of the ring
    mutable std::size_t m_cacheHead{0};
    mutable std::size_t m_cacheCount{0};
    mutable double m_cacheDt{0.0};
    mutable std::int64_t m_cacheK0{0};
};

}  // namespace rimu::widgets
