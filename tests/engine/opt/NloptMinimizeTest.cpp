// SPDX-License-Identifier: Apache-2.0
// NLopt wrapper: convergence on smooth functions with known minima, the evaluation budget, log scale, fixed
// parameters, divergent regions, determinism, cancellation, progress, exceptions and bad input.
#include "engine/Errors.hpp"
#include "engine/opt/NloptMinimize.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace {

using rimu::engine::CostFunction;
using rimu::engine::InputError;
using rimu::engine::NloptAlgorithm;
using rimu::engine::nloptMinimize;
using rimu::engine::NloptOptions;
using rimu::engine::OptimizationProgress;
using rimu::engine::OptimizationResult;
using rimu::engine::ParameterSpace;

ParameterSpace box3() { return {{"mahony.kp", "mahony.ki", "cf.crossover"}, {0.0, 0.0, 0.0}, {3.0, 1.0, 1.0}}; }

double quadratic3(const std::vector<double>& x) {
    return (x[0] - 2.63) * (x[0] - 2.63) + 4.0 * (x[1] - 0.1) * (x[1] - 0.1) + 9.0 * (x[2] - 0.9857) * (x[2] - 0.9857);
}

double rosenbrock2(const std::vector<double>& x) {
    return 100.0 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1.0 - x[0]) * (1.0 - x[0]);
}

TEST(Nlopt, AlgorithmNames) {
    EXPECT_EQ(rimu::engine::parseNloptAlgorithm("sbplx"), NloptAlgorithm::Sbplx);
    EXPECT_EQ(rimu::engine::parseNloptAlgorithm("LN_BOBYQA"), NloptAlgorithm::Bobyqa);
    EXPECT_EQ(rimu::engine::parseNloptAlgorithm("NLOPT_LN_NELDERMEAD"), NloptAlgorithm::NelderMead);
    EXPECT_EQ(rimu::engine::parseNloptAlgorithm(" Cobyla "), NloptAlgorithm::Cobyla);
    EXPECT_EQ(rimu::engine::nloptAlgorithmName(NloptAlgorithm::Praxis), "praxis");
    for (NloptAlgorithm a : {NloptAlgorithm::Sbplx, NloptAlgorithm::Bobyqa, NloptAlgorithm::NelderMead,
                             NloptAlgorithm::Cobyla, NloptAlgorithm::Praxis}) {
        EXPECT_EQ(rimu::engine::parseNloptAlgorithm(rimu::engine::nloptAlgorithmName(a)), a);
    }
    try {
        rimu::engine::parseNloptAlgorithm("LD_LBFGS", "--algorithm");
        ADD_FAILURE();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--algorithm"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("LD_LBFGS"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("sbplx"), std::string::npos);
    }
}

TEST(Nlopt, ConvergesOnASmoothFunctionWithEveryAlgorithm) {
    for (NloptAlgorithm a : {NloptAlgorithm::Sbplx, NloptAlgorithm::Bobyqa, NloptAlgorithm::NelderMead,
                             NloptAlgorithm::Cobyla, NloptAlgorithm::Praxis}) {
        NloptOptions o;
        o.algorithm = a;
        o.maxEvaluations = 2000;
        o.xtolRel = 1e-8;
        const OptimizationResult r = nloptMinimize(box3(), quadratic3, o);
        const std::string name = rimu::engine::nloptAlgorithmName(a);
        ASSERT_EQ(r.best.size(), 3u) << name;
        EXPECT_NEAR(r.best[0], 2.63, 1e-3) << name;
        EXPECT_NEAR(r.best[1], 0.1, 1e-3) << name;
        EXPECT_NEAR(r.best[2], 0.9857, 1e-3) << name;
        EXPECT_LT(r.bestCost, 1e-5) << name;
        EXPECT_LE(r.evaluations, 2000) << name;
        EXPECT_EQ(static_cast<int>(r.curve.size()), r.evaluations) << name;
        EXPECT_FALSE(r.cancelled);
        EXPECT_FALSE(r.stopReason.empty());
    }
}

TEST(Nlopt, RosenbrockWithBobyqa) {
    ParameterSpace s{{"x", "y"}, {-2.0, -2.0}, {2.0, 2.0}};
    NloptOptions o;
    o.algorithm = NloptAlgorithm::Bobyqa;
    o.maxEvaluations = 3000;
    o.xtolRel = 1e-10;
    o.start = {-1.2, 1.0};
    const OptimizationResult r = nloptMinimize(s, rosenbrock2, o);
    EXPECT_NEAR(r.best[0], 1.0, 1e-4);
    EXPECT_NEAR(r.best[1], 1.0, 1e-4);
    EXPECT_EQ(r.curve.front().first, (std::vector<double>{-1.2, 1.0}));  // starts where asked
}

TEST(Nlopt, NeverExceedsTheEvaluationBudget) {
    for (NloptAlgorithm a : {NloptAlgorithm::Sbplx, NloptAlgorithm::Bobyqa}) {
        NloptOptions o;
        o.algorithm = a;
        o.maxEvaluations = 17;
        o.xtolRel = 0.0;
        int calls = 0;
        const OptimizationResult r = nloptMinimize(
            box3(),
            [&](const std::vector<double>& x) {
                ++calls;
                return quadratic3(x);
            },
            o);
        EXPECT_EQ(calls, 17);
        EXPECT_EQ(r.evaluations, 17);
        EXPECT_EQ(r.stopReason, "MAXEVAL_REACHED");
    }
}

TEST(Nlopt, LogScaleOnTheMekfDecades) {
    // Targets a few decades apart, as the MEKF's variances; the cost is smooth in log10(x).
    ParameterSpace s{{"mekf.r_acc", "mekf.ng", "mekf.ngb"}, {5e-3, 5e-5, 5e-8}, {1.0, 0.01, 1e-5}};
    const std::vector<double> target = {0.0481782, 0.0068191, 1.00745e-06};
    const CostFunction cost = [&](const std::vector<double>& x) {
        double f = 0.0;
        for (size_t k = 0; k < x.size(); ++k) {
            const double d = std::log10(x[k]) - std::log10(target[k]);
            f += d * d;
        }
        return f;
    };
    NloptOptions o;
    o.logScale = true;
    o.maxEvaluations = 1000;
    o.xtolRel = 1e-9;
    const OptimizationResult r = nloptMinimize(s, cost, o);
    for (size_t k = 0; k < target.size(); ++k) {
        EXPECT_NEAR(r.best[k] / target[k], 1.0, 1e-3) << k;
    }
    // The first point is the geometric centre of the box.
    EXPECT_NEAR(r.curve.front().first[2], std::sqrt(5e-8 * 1e-5), 1e-15);
    o.logScale = false;
    ParameterSpace withZero = s;
    withZero.lower[0] = 0.0;
    o.logScale = true;
    EXPECT_THROW(nloptMinimize(withZero, cost, o), InputError);
}

TEST(Nlopt, FixedParametersStayFixed) {
    ParameterSpace s{{"a", "b", "c"}, {0.0, 0.25, 0.0}, {3.0, 0.25, 1.0}};
    bool sawOther = false;
    const OptimizationResult r = nloptMinimize(s, [&](const std::vector<double>& x) {
        sawOther = sawOther || x[1] != 0.25;
        return quadratic3(x);
    });
    EXPECT_FALSE(sawOther);
    EXPECT_NEAR(r.best[0], 2.63, 1e-3);
    EXPECT_EQ(r.best[1], 0.25);
    EXPECT_NEAR(r.best[2], 0.9857, 1e-3);
    // Every parameter fixed: one evaluation, the point itself.
    const OptimizationResult single = nloptMinimize(
        ParameterSpace{{"a"}, {0.5}, {0.5}}, [](const std::vector<double>& x) { return (x[0] - 0.2) * (x[0] - 0.2); });
    EXPECT_EQ(single.evaluations, 1);
    EXPECT_EQ(single.best, std::vector<double>{0.5});
}

TEST(Nlopt, SurvivesADivergentRegion) {
    ParameterSpace s{{"x", "y"}, {0.0, 0.0}, {3.0, 3.0}};
    NloptOptions o;
    o.maxEvaluations = 2000;
    o.xtolRel = 1e-8;
    o.start = {2.0, 2.0};
    int divergent = 0;
    const OptimizationResult r = nloptMinimize(
        s,
        [&](const std::vector<double>& x) {
            if (x[0] + x[1] > 4.5) {
                ++divergent;
                return std::numeric_limits<double>::quiet_NaN();
            }
            return (x[0] - 1.0) * (x[0] - 1.0) + (x[1] - 0.5) * (x[1] - 0.5);
        },
        o);
    EXPECT_GT(divergent, 0);
    EXPECT_NEAR(r.best[0], 1.0, 1e-3);
    EXPECT_NEAR(r.best[1], 0.5, 1e-3);
    EXPECT_TRUE(std::isfinite(r.bestCost));
    EXPECT_THROW(nloptMinimize(
                     s, [](const std::vector<double>&) { return std::nan(""); }, o),
                 InputError);
}

TEST(Nlopt, DeterministicForTheSameSettings) {
    NloptOptions o;
    o.algorithm = NloptAlgorithm::Praxis;  // the one that draws random numbers
    o.seed = 4;
    const OptimizationResult a = nloptMinimize(box3(), quadratic3, o);
    const OptimizationResult b = nloptMinimize(box3(), quadratic3, o);
    // Two empty runs would be "identical" too: the run must have done its work.
    ASSERT_GT(a.curve.size(), 10u);
    EXPECT_EQ(static_cast<int>(a.curve.size()), a.evaluations);
    EXPECT_LT(a.bestCost, a.curve.front().second);  // it moved downhill from its start
    ASSERT_EQ(a.curve.size(), b.curve.size());
    for (size_t i = 0; i < a.curve.size(); ++i) {
        EXPECT_EQ(a.curve[i].first, b.curve[i].first);
        EXPECT_EQ(a.curve[i].second, b.curve[i].second);
    }
}

TEST(Nlopt, CancellationAndProgress) {
    std::atomic<bool> cancel{false};
    std::vector<OptimizationProgress> reports;
    NloptOptions o;
    o.maxEvaluations = 400;
    o.xtolRel = 0.0;
    const OptimizationResult r = nloptMinimize(
        box3(), quadratic3, o,
        [&](const OptimizationProgress& p) {
            reports.push_back(p);
            if (p.evaluations == 10) {
                cancel = true;
            }
        },
        &cancel);
    EXPECT_TRUE(r.cancelled);
    EXPECT_EQ(r.stopReason, "cancelled");
    EXPECT_EQ(r.evaluations, 10);
    ASSERT_EQ(reports.size(), 10u);
    for (size_t i = 0; i < reports.size(); ++i) {
        EXPECT_EQ(reports[i].evaluations, static_cast<int>(i) + 1);
        EXPECT_EQ(reports[i].total, 400);
    }
    double best = std::numeric_limits<double>::infinity();
    for (const auto& point : r.curve) {
        best = std::min(best, point.second);
    }
    EXPECT_EQ(r.bestCost, best);
    EXPECT_EQ(reports.back().bestCost, best);
}

TEST(Nlopt, CostExceptionsReachTheCaller) {
    int calls = 0;
    EXPECT_THROW(nloptMinimize(box3(),
                               [&](const std::vector<double>& x) {
                                   if (++calls == 5) {
                                       throw std::runtime_error("boom");
                                   }
                                   return quadratic3(x);
                               }),
                 std::runtime_error);
    EXPECT_EQ(calls, 5);
}

TEST(Nlopt, RejectsBadInput) {
    const auto withOption = [](auto set) {
        NloptOptions o;
        set(o);
        return o;
    };
    EXPECT_THROW(nloptMinimize(box3(), quadratic3, withOption([](NloptOptions& o) { o.maxEvaluations = 0; })),
                 InputError);
    EXPECT_THROW(nloptMinimize(box3(), quadratic3, withOption([](NloptOptions& o) { o.xtolRel = -1.0; })), InputError);
    EXPECT_THROW(nloptMinimize(box3(), quadratic3, withOption([](NloptOptions& o) {
                                   o.start = {1.0, 0.5};
                               })),
                 InputError);
    EXPECT_THROW(nloptMinimize(box3(), quadratic3, withOption([](NloptOptions& o) {
                                   o.start = {4.0, 0.5, 0.5};
                               })),
                 InputError);
    EXPECT_THROW(nloptMinimize(ParameterSpace{}, quadratic3), InputError);
    EXPECT_THROW(nloptMinimize(ParameterSpace{{"a", "b", "c"}, {0.0, 1.0, 0.0}, {1.0, 0.0, 1.0}}, quadratic3),
                 InputError);
}

}  // namespace
