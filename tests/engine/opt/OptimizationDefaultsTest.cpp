// SPDX-License-Identifier: Apache-2.0
// The defaults that `rimu optimize` and the optimisation wizard share.
#include "engine/opt/OptimizationDefaults.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace rimu::engine;

TEST(OptimizationDefaults, GridParameterOfTheDissertationFilters) {
    EXPECT_EQ(defaultGridParameter("madgwick"), "madgwick.beta");
    EXPECT_EQ(defaultGridParameter("mahony"), "mahony.kp");
    EXPECT_EQ(defaultGridParameter("cf"), "cf.crossover");
    EXPECT_TRUE(defaultGridParameter("mekf").empty());
}

TEST(OptimizationDefaults, SearchBoxes) {
    ASSERT_TRUE(defaultMultiParameterBox("vqf").has_value());
    EXPECT_EQ(defaultMultiParameterBox("vqf")->names, (std::vector<std::string>{"vqf.tau_acc", "vqf.tau_mag"}));
    EXPECT_TRUE(defaultMultiParameterBox("mekf").has_value());
    EXPECT_FALSE(defaultMultiParameterBox("madgwick").has_value());
    ASSERT_TRUE(defaultGridFilterBox("madgwick").has_value());
    EXPECT_EQ(defaultGridFilterBox("madgwick")->upper, std::vector<double>{3.0});
    EXPECT_TRUE(defaultGridFilterBox("cf").has_value());
    EXPECT_FALSE(defaultGridFilterBox("vqf").has_value());
}

TEST(OptimizationDefaults, CostOfNoRunsIsNaN) {
    EXPECT_TRUE(std::isnan(meanJigCost({}, "madgwick", {}, JigCost::Kte)));
}

}  // namespace
