// SPDX-License-Identifier: Apache-2.0
// Exhaustive grid: MATLAB colon counting, the dissertation's 300-value grid and CF mapping, grid order, first
// minimum on ties, NaN handling, bit-identical results for any thread count, progress, cancellation, bad input.
#include "engine/Errors.hpp"
#include "engine/opt/GridSearch.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <vector>

namespace {

using rimu::engine::CostFunction;
using rimu::engine::GridAxis;
using rimu::engine::gridSearch;
using rimu::engine::InputError;
using rimu::engine::OptimizationProgress;
using rimu::engine::OptimizationResult;
using rimu::engine::ParameterSpace;

bool sameBits(double a, double b) {
    std::uint64_t ua = 0;
    std::uint64_t ub = 0;
    std::memcpy(&ua, &a, sizeof a);
    std::memcpy(&ub, &b, sizeof b);
    return ua == ub;
}

void expectIdentical(const OptimizationResult& a, const OptimizationResult& b) {
    ASSERT_EQ(a.best.size(), b.best.size());
    for (size_t k = 0; k < a.best.size(); ++k) {
        EXPECT_TRUE(sameBits(a.best[k], b.best[k]));
    }
    EXPECT_TRUE(sameBits(a.bestCost, b.bestCost));
    EXPECT_EQ(a.evaluations, b.evaluations);
    ASSERT_EQ(a.curve.size(), b.curve.size());
    for (size_t i = 0; i < a.curve.size(); ++i) {
        ASSERT_EQ(a.curve[i].first.size(), b.curve[i].first.size());
        for (size_t k = 0; k < a.curve[i].first.size(); ++k) {
            EXPECT_TRUE(sameBits(a.curve[i].first[k], b.curve[i].first[k])) << i;
        }
        EXPECT_TRUE(sameBits(a.curve[i].second, b.curve[i].second)) << i;
    }
}

// Something a filter-like cost does: enough arithmetic that two threads really interleave.
double busyCost(const std::vector<double>& x) {
    double s = 0.0;
    for (int k = 1; k <= 3000; ++k) {
        s += std::sin(x[0] * k) / k;
    }
    return s * s + std::cos(3.0 * x[0]);
}

TEST(MatlabColon, CountsAndEndsAsMatlab) {
    const std::vector<double> v = rimu::engine::matlabColon(0.01, 0.01, 3.0);
    ASSERT_EQ(v.size(), 300u);
    EXPECT_EQ(v.front(), 0.01);
    EXPECT_EQ(v.back(), 3.0);  // MATLAB snaps the last element onto the limit
    for (size_t k = 1; k < v.size(); ++k) {
        EXPECT_NEAR(v[k] - v[k - 1], 0.01, 1e-12);
    }
    EXPECT_EQ(rimu::engine::matlabColon(0.0, 0.1, 1.0).size(), 11u);  // naive floor(1/0.1) + 1 would give 10 or 11
    EXPECT_EQ(rimu::engine::matlabColon(1.0, -0.25, 0.0), (std::vector<double>{1.0, 0.75, 0.5, 0.25, 0.0}));
    EXPECT_TRUE(rimu::engine::matlabColon(3.0, 0.01, 1.0).empty());
    EXPECT_EQ(rimu::engine::matlabColon(1.0, 1.0, 1.0), std::vector<double>{1.0});
    EXPECT_EQ(rimu::engine::dissertationGridValues(), v);
}

TEST(MatlabColon, ParsesSpecifications) {
    EXPECT_EQ(rimu::engine::parseColonSpec("0.01:0.01:3").size(), 300u);
    EXPECT_EQ(rimu::engine::parseColonSpec(" 1 : 3 "), (std::vector<double>{1.0, 2.0, 3.0}));
    EXPECT_EQ(rimu::engine::parseColonSpec("0:0.5:1"), (std::vector<double>{0.0, 0.5, 1.0}));
    EXPECT_EQ(rimu::engine::parseColonSpec("1e-2:1e-2:2e-2"), (std::vector<double>{0.01, 0.02}));
    for (const char* bad :
         {"", "1", "1:2:3:4", "a:0.1:1", "0,01:0,01:3", "1:0:3", "3:0.01:1", "nan:1:2", "0:inf:1", "0:1e-9:1"}) {
        try {
            rimu::engine::parseColonSpec(bad, "--grid");
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--grid"), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(std::string("'") + bad + "'"), std::string::npos) << e.what();
        }
    }
}

TEST(DissertationGrid, CfCrossoverUsedAndRecorded) {
    // Table 5: CF best at grid value 2.96, used crossover 0.9857, recorded (steps_CF) 0.9767.
    EXPECT_NEAR(rimu::engine::dissertationCfCrossover(2.96), 0.9857, 5e-5);
    EXPECT_NEAR(rimu::engine::dissertationCfCrossoverRecorded(2.96), 0.9767, 5e-5);
    EXPECT_EQ(rimu::engine::dissertationCfCrossover(3.0), 1.0 - 0.001);
    EXPECT_EQ(rimu::engine::dissertationCfCrossover(0.03), 0.03 / 3.0 - 0.001);
    for (double i : rimu::engine::dissertationGridValues()) {
        EXPECT_NEAR(rimu::engine::dissertationCfCrossover(i) - rimu::engine::dissertationCfCrossoverRecorded(i), 0.009,
                    1e-15);
    }
}

TEST(GridSearch, FindsTheMinimumOnTheDissertationGrid) {
    const std::vector<double> values = rimu::engine::dissertationGridValues();
    const OptimizationResult r = gridSearch({GridAxis{"madgwick.beta", values}}, [](const std::vector<double>& x) {
        return (x[0] - 1.234) * (x[0] - 1.234);
    });
    EXPECT_EQ(r.evaluations, 300);
    ASSERT_EQ(r.curve.size(), 300u);
    ASSERT_EQ(r.best.size(), 1u);
    EXPECT_EQ(r.best[0], values[122]);  // 1.23 is the grid value nearest to 1.234
    EXPECT_NEAR(r.best[0], 1.23, 1e-12);
    EXPECT_DOUBLE_EQ(r.bestCost, (values[122] - 1.234) * (values[122] - 1.234));
    for (size_t k = 0; k < values.size(); ++k) {
        ASSERT_EQ(r.curve[k].first.size(), 1u);
        EXPECT_EQ(r.curve[k].first[0], values[k]);
        EXPECT_EQ(r.curve[k].second, (values[k] - 1.234) * (values[k] - 1.234));
    }
    EXPECT_FALSE(r.cancelled);
    EXPECT_GE(r.seconds, 0.0);
}

TEST(GridSearch, TiesKeepTheFirstPointAsMatlabMin) {
    const std::vector<double> values = rimu::engine::dissertationGridValues();
    const OptimizationResult r = gridSearch(
        {GridAxis{"x", values}}, [](const std::vector<double>& x) { return x[0] > 1.005 && x[0] < 2.005 ? 0.0 : 1.0; });
    EXPECT_EQ(r.best[0], values[100]);  // 1.01
    EXPECT_EQ(r.bestCost, 0.0);
}

TEST(GridSearch, TwoAxesInRowMajorOrder) {
    std::mutex m;
    const std::vector<GridAxis> axes = {{"a", {1.0, 2.0}}, {"b", {10.0, 20.0, 30.0}}};
    const OptimizationResult r = gridSearch(axes, [&](const std::vector<double>& x) {
        std::lock_guard<std::mutex> lock(m);
        return std::abs(x[0] - 2.0) + std::abs(x[1] - 20.0);
    });
    const std::vector<std::vector<double>> expected = {{1, 10}, {1, 20}, {1, 30}, {2, 10}, {2, 20}, {2, 30}};
    ASSERT_EQ(r.curve.size(), expected.size());
    for (size_t i = 0; i < expected.size(); ++i) {
        EXPECT_EQ(r.curve[i].first, expected[i]) << i;
    }
    EXPECT_EQ(r.best, (std::vector<double>{2.0, 20.0}));
    EXPECT_EQ(r.bestCost, 0.0);
}

TEST(GridSearch, ParameterSpaceWithSteps) {
    ParameterSpace space{{"mahony.kp", "mahony.ki"}, {0.0, 0.1}, {1.0, 0.3}};
    const OptimizationResult r =
        gridSearch(space, {0.25, 0.1}, [](const std::vector<double>& x) { return std::abs(x[0] - 0.7) + x[1]; });
    EXPECT_EQ(r.evaluations, 5 * 3);
    EXPECT_EQ(r.best[0], 0.75);
    EXPECT_EQ(r.best[1], 0.1);
    EXPECT_EQ(r.curve.back().first, (std::vector<double>{1.0, 0.3}));
}

TEST(GridSearch, NonFiniteCostsAreRecordedButNeverBest) {
    const OptimizationResult r = gridSearch({GridAxis{"x", {0.0, 1.0, 2.0, 3.0}}}, [](const std::vector<double>& x) {
        if (x[0] < 1.5) {
            return std::numeric_limits<double>::quiet_NaN();
        }
        return x[0] == 3.0 ? -std::numeric_limits<double>::infinity() : x[0];
    });
    EXPECT_EQ(r.best, std::vector<double>{2.0});
    EXPECT_EQ(r.bestCost, 2.0);
    ASSERT_EQ(r.curve.size(), 4u);
    EXPECT_TRUE(std::isnan(r.curve[0].second));
    EXPECT_TRUE(std::isinf(r.curve[3].second));
}

TEST(GridSearch, OneAndTwoThreadsGiveBitIdenticalResults) {
    const std::vector<GridAxis> axes = {{"x", rimu::engine::matlabColon(0.0, 0.01, 2.0)}};
    const OptimizationResult one = gridSearch(axes, busyCost, 1);
    const OptimizationResult two = gridSearch(axes, busyCost, 2);
    const OptimizationResult three = gridSearch(axes, busyCost, 3);
    expectIdentical(one, two);
    expectIdentical(one, three);
    EXPECT_EQ(one.evaluations, 201);
}

TEST(GridSearch, ProgressCountsEveryEvaluation) {
    const std::vector<GridAxis> axes = {{"x", rimu::engine::dissertationGridValues()}};
    for (int threads : {1, 2}) {
        std::vector<OptimizationProgress> reports;
        const OptimizationResult r =
            gridSearch(axes, busyCost, threads, [&](const OptimizationProgress& p) { reports.push_back(p); });
        ASSERT_FALSE(reports.empty());
        if (threads == 1) {
            ASSERT_EQ(reports.size(), 300u);  // one per evaluation on the calling thread
        }
        for (size_t i = 0; i < reports.size(); ++i) {
            EXPECT_EQ(reports[i].total, 300);
            if (i > 0) {
                EXPECT_GT(reports[i].evaluations, reports[i - 1].evaluations);
                EXPECT_LE(reports[i].bestCost, reports[i - 1].bestCost);
            }
        }
        EXPECT_EQ(reports.back().evaluations, 300);
        EXPECT_EQ(reports.back().bestCost, r.bestCost);
    }
}

TEST(GridSearch, CancellationReturnsTheBestSoFar) {
    const std::vector<GridAxis> axes = {{"x", rimu::engine::dissertationGridValues()}};
    for (int threads : {1, 2}) {
        std::atomic<bool> cancel{false};
        std::atomic<int> calls{0};
        // Cost decreasing along the grid: the best so far is the last point evaluated in grid order.
        const OptimizationResult r = gridSearch(
            axes,
            [&](const std::vector<double>& x) {
                if (++calls == 50) {
                    cancel = true;
                }
                return busyCost(x) * 1e-9 + 10.0 - x[0];
            },
            threads, {}, &cancel);
        EXPECT_TRUE(r.cancelled);
        EXPECT_EQ(r.stopReason, "cancelled");
        if (threads == 1) {
            EXPECT_EQ(r.evaluations, 50);
        }
        EXPECT_GE(r.evaluations, 50);
        EXPECT_LE(r.evaluations, 50 + threads);
        EXPECT_EQ(static_cast<int>(r.curve.size()), r.evaluations);
        double best = std::numeric_limits<double>::infinity();
        std::vector<double> bestX;
        for (const auto& [x, c] : r.curve) {
            if (c < best) {
                best = c;
                bestX = x;
            }
        }
        EXPECT_EQ(r.bestCost, best);
        EXPECT_EQ(r.best, bestX);
    }
}

TEST(GridSearch, CancelledBeforeStartReturnsNothing) {
    std::atomic<bool> cancel{true};
    const OptimizationResult r = gridSearch(
        {GridAxis{"x", {1.0, 2.0}}}, [](const std::vector<double>& x) { return x[0]; }, 2, {}, &cancel);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.evaluations, 0);
    EXPECT_TRUE(r.best.empty());
    EXPECT_TRUE(std::isinf(r.bestCost));
}

TEST(GridSearch, CostExceptionsReachTheCaller) {
    const std::vector<GridAxis> axes = {{"x", rimu::engine::dissertationGridValues()}};
    for (int threads : {1, 2}) {
        try {
            gridSearch(
                axes,
                [](const std::vector<double>& x) {
                    if (x[0] > 1.495 && x[0] < 1.505) {
                        throw std::runtime_error("filter diverged at 1.5");
                    }
                    return busyCost(x);
                },
                threads);
            ADD_FAILURE() << "no exception";
        } catch (const std::runtime_error& e) {
            EXPECT_STREQ(e.what(), "filter diverged at 1.5");
        }
    }
}

TEST(GridSearch, RejectsBadInput) {
    const CostFunction cost = [](const std::vector<double>& x) { return x[0]; };
    EXPECT_THROW(gridSearch(std::vector<GridAxis>{}, cost), InputError);
    EXPECT_THROW(gridSearch({GridAxis{"x", {}}}, cost), InputError);
    EXPECT_THROW(gridSearch({GridAxis{"x", {1.0, std::nan("")}}}, cost), InputError);
    EXPECT_THROW(gridSearch({GridAxis{"x", {1.0}}}, cost, -1), InputError);
    EXPECT_THROW(
        gridSearch({GridAxis{"x", std::vector<double>(1001, 1.0)}, GridAxis{"y", std::vector<double>(1001, 1.0)}},
                   cost),
        InputError);
    // NaN everywhere: nothing to return.
    EXPECT_THROW(gridSearch({GridAxis{"x", {1.0, 2.0}}}, [](const std::vector<double>&) { return std::nan(""); }),
                 InputError);
    EXPECT_THROW(gridSearch(ParameterSpace{{"a"}, {1.0}, {0.0}}, {0.1}, cost), InputError);  // lower > upper
    EXPECT_THROW(gridSearch(ParameterSpace{}, {}, cost), InputError);                        // empty space
    EXPECT_THROW(gridSearch(ParameterSpace{{"a"}, {0.0}, {1.0}}, {0.0}, cost), InputError);  // zero step
    EXPECT_THROW(gridSearch(ParameterSpace{{"a"}, {0.0}, {1.0}}, {0.1, 0.1}, cost), InputError);
    EXPECT_THROW(gridSearch(ParameterSpace{{"a"}, {0.0}, {1.0}}, {1e-9}, cost), InputError);  // too many points
    try {
        gridSearch(ParameterSpace{{"cf.crossover"}, {1.0}, {0.5}}, {0.1}, cost);
        ADD_FAILURE() << "no error for a lower bound above the upper one";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("cf.crossover"), std::string::npos) << e.what();
    }
}

// Not a pass/fail speed check: prints the pool's overhead on a cost that does nothing, for the closing notes.
TEST(GridSearch, ThreadPoolOverheadOnATrivialCost) {
    const std::vector<GridAxis> axes = {{"x", rimu::engine::matlabColon(1.0, 1.0, 200000.0)}};
    for (int threads : {1, 2}) {
        const auto t0 = std::chrono::steady_clock::now();
        const OptimizationResult r = gridSearch(
            axes, [](const std::vector<double>& x) { return -x[0]; }, threads);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        EXPECT_EQ(r.evaluations, 200000);
        EXPECT_EQ(r.best[0], 200000.0);
        std::cout << "[ bench    ] grid, trivial cost, " << threads << " thread(s): " << r.evaluations / s
                  << " evaluations/s (" << r.evaluations / r.seconds << " inside gridSearch)\n";
        RecordProperty("evaluations_per_second_threads_" + std::to_string(threads), std::to_string(r.evaluations / s));
    }
}

}  // namespace
