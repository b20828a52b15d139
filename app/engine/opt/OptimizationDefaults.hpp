// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file OptimizationDefaults.hpp
/// What `rimu optimize` and the optimisation wizard share: the parameter a grid tunes and the search boxes of the GA
/// and NLopt when none is given, and the cost of a parameter set over a set of jig runs.

#include "engine/eval/JigEvaluation.hpp"
#include "engine/opt/Optimization.hpp"

#include <optional>
#include <string>
#include <vector>

namespace rimu::engine {

/// @brief The one parameter of the dissertation's brute-force grid for `filter`: "madgwick.beta", "mahony.kp" or
/// "cf.crossover".
/// @return empty when the filter has no one-parameter grid
std::string defaultGridParameter(const std::string& filter);

/// @brief The default search box of the multi-parameter filters: mekf (the dissertation's GA space), vqf
/// (tau_acc, tau_mag) and mahony (kp, ki).
/// @return nothing for any other filter
std::optional<ParameterSpace> defaultMultiParameterBox(const std::string& filter);

/// @brief The search box of a one-parameter grid filter over its grid's range: madgwick (beta 0.01…3) and cf (the
/// crossover of grid values 0.01…3).
/// @return nothing for any other filter
std::optional<ParameterSpace> defaultGridFilterBox(const std::string& filter);

/// @brief Which metric the optimisation minimises.
enum class JigCost {
    Kte,   ///< mean KTE of the axes (the dissertation's cost)
    Rmse,  ///< mean RMSE of the axes
};

/// @brief The cost of one parameter set: the mean over `runs` of the chosen metric of `filter` run with `overrides`.
/// @param runs prepared jig evaluations (not null); an empty set gives NaN
/// @param filter the filter name
/// @param overrides the parameters to set
/// @param cost the metric
/// @return NaN when the filter rejects a value (a divergent point, reported by the evaluation as InputError)
double meanJigCost(const std::vector<const JigEvaluation*>& runs, const std::string& filter,
                   const ParameterSet& overrides, JigCost cost);

}  // namespace rimu::engine
