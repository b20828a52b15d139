// SPDX-License-Identifier: Apache-2.0
// The evaluation pool: results by index whatever the thread count, every batch complete, the lowest-index exception
// re-thrown after the batch drains, cancellation between evaluations, thread-count validation.
#include "engine/Errors.hpp"
#include "engine/opt/detail/ParallelEvaluator.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace {

using rimu::engine::CostFunction;
using rimu::engine::InputError;
using rimu::engine::ProgressCallback;
using rimu::engine::detail::ParallelEvaluator;
using rimu::engine::detail::resolveThreads;

std::vector<std::vector<double>> points(size_t n) {
    std::vector<std::vector<double>> p(n);
    for (size_t i = 0; i < n; ++i) {
        p[i] = {static_cast<double>(i)};
    }
    return p;
}

TEST(ParallelEvaluator, ResultsLandByIndexOverManyBatches) {
    const CostFunction cost = [](const std::vector<double>& x) {
        double s = 0.0;
        for (int k = 1; k < 2000; ++k) {
            s += std::sin(x[0] * k) / k;
        }
        return x[0] * 10.0 + s * 0.0;
    };
    const ProgressCallback none;
    for (int threads : {1, 2, 4}) {
        ParallelEvaluator e(cost, threads, none, nullptr);
        int expected = 0;
        for (size_t n : {0u, 1u, 7u, 100u, 3u}) {
            std::vector<double> costs;
            std::vector<unsigned char> done;
            const auto p = points(n);
            EXPECT_TRUE(e.run(p, costs, done));
            ASSERT_EQ(costs.size(), n);
            for (size_t i = 0; i < n; ++i) {
                EXPECT_EQ(costs[i], static_cast<double>(i) * 10.0);
                EXPECT_EQ(done[i], 1);
            }
            expected += static_cast<int>(n);
            EXPECT_EQ(e.evaluations(), expected);
        }
    }
}

TEST(ParallelEvaluator, TwoThreadsEvaluateSideBySide) {
    // Each evaluation waits (up to 10 s) until the other one is running too: only a real pool gets both to 2.
    std::atomic<int> active{0};
    std::atomic<int> sawBoth{0};
    const CostFunction cost = [&](const std::vector<double>&) {
        ++active;
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
        while (active.load() < 2 && std::chrono::steady_clock::now() < deadline) {
            std::this_thread::yield();
        }
        sawBoth += active.load() >= 2 ? 1 : 0;
        return 0.0;
    };
    const ProgressCallback none;
    ParallelEvaluator e(cost, 2, none, nullptr);
    std::vector<double> costs;
    std::vector<unsigned char> done;
    EXPECT_TRUE(e.run(points(2), costs, done));
    EXPECT_EQ(sawBoth.load(), 2);
}

TEST(ParallelEvaluator, RethrowsTheLowestIndexExceptionAfterTheBatch) {
    std::atomic<int> calls{0};
    const CostFunction cost = [&](const std::vector<double>& x) {
        ++calls;
        if (x[0] == 3.0 || x[0] == 5.0) {
            throw std::runtime_error("bad " + std::to_string(static_cast<int>(x[0])));
        }
        return x[0];
    };
    const ProgressCallback none;
    ParallelEvaluator e(cost, 1, none, nullptr);
    std::vector<double> costs;
    std::vector<unsigned char> done;
    try {
        e.run(points(50), costs, done);
        ADD_FAILURE();
    } catch (const std::runtime_error& ex) {
        EXPECT_STREQ(ex.what(), "bad 3");
    }
    EXPECT_EQ(calls.load(), 4);  // points after the failure are skipped
    // The pool is still usable.
    ParallelEvaluator e2(cost, 2, none, nullptr);
    EXPECT_THROW(e2.run(points(50), costs, done), std::runtime_error);
    const std::vector<std::vector<double>> fine = {{1.0}, {2.0}};
    EXPECT_TRUE(e2.run(fine, costs, done));
    EXPECT_EQ(costs, (std::vector<double>{1.0, 2.0}));
}

TEST(ParallelEvaluator, StopsBetweenEvaluationsWhenCancelled) {
    std::atomic<bool> cancel{false};
    std::atomic<int> calls{0};
    const CostFunction cost = [&](const std::vector<double>& x) {
        if (++calls == 5) {
            cancel = true;
        }
        return x[0];
    };
    const ProgressCallback none;
    ParallelEvaluator e(cost, 1, none, &cancel);
    std::vector<double> costs;
    std::vector<unsigned char> done;
    EXPECT_FALSE(e.run(points(20), costs, done));
    EXPECT_TRUE(e.cancelled());
    EXPECT_EQ(e.evaluations(), 5);
    for (size_t i = 0; i < 20; ++i) {
        EXPECT_EQ(done[i], i < 5 ? 1 : 0);
        EXPECT_EQ(std::isnan(costs[i]), i >= 5);
    }
}

TEST(ParallelEvaluator, ThreadCounts) {
    EXPECT_EQ(resolveThreads(1, "--threads"), 1);
    EXPECT_EQ(resolveThreads(2, "--threads"), 2);
    EXPECT_GE(resolveThreads(0, "--threads"), 1);
    EXPECT_THROW(resolveThreads(-1, "--threads"), InputError);
    EXPECT_THROW(resolveThreads(257, "--threads"), InputError);
    try {
        resolveThreads(-3, "--threads");
        ADD_FAILURE() << "no error for -3 threads";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--threads"), std::string::npos);
    }
}

}  // namespace
