// SPDX-License-Identifier: Apache-2.0
#include "engine/opt/OptimizationDefaults.hpp"

#include "engine/Errors.hpp"
#include "engine/opt/GeneticAlgorithm.hpp"
#include "engine/opt/GridSearch.hpp"

#include <limits>

namespace rimu::engine {

std::string defaultGridParameter(const std::string& filter) {
    if (filter == "madgwick") {
        return "madgwick.beta";
    }
    if (filter == "mahony") {
        return "mahony.kp";
    }
    if (filter == "cf") {
        return "cf.crossover";
    }
    return {};
}

std::optional<ParameterSpace> defaultMultiParameterBox(const std::string& filter) {
    if (filter == "mekf") {
        return dissertationMekfSpace();
    }
    if (filter == "vqf") {
        return ParameterSpace{{"vqf.tau_acc", "vqf.tau_mag"}, {0.3, 1.0}, {30.0, 100.0}};
    }
    if (filter == "mahony") {
        return ParameterSpace{{"mahony.kp", "mahony.ki"}, {0.01, 0.0}, {5.0, 0.5}};
    }
    return std::nullopt;
}

std::optional<ParameterSpace> defaultGridFilterBox(const std::string& filter) {
    if (filter == "madgwick") {
        return ParameterSpace{{"madgwick.beta"}, {0.01}, {3.0}};
    }
    if (filter == "cf") {
        return ParameterSpace{{"cf.crossover"}, {dissertationCfCrossover(0.01)}, {dissertationCfCrossover(3.0)}};
    }
    return std::nullopt;
}

double meanJigCost(const std::vector<const JigEvaluation*>& runs, const std::string& filter,
                   const ParameterSet& overrides, JigCost cost) {
    double sum = 0.0;
    for (const JigEvaluation* run : runs) {
        try {
            const FilterEvaluation e = run->evaluate(filter, overrides);
            sum += cost == JigCost::Kte ? e.metrics.meanKte : e.metrics.meanRmse;
        } catch (const InputError&) {
            return std::numeric_limits<double>::quiet_NaN();  // out of range: a divergent point
        }
    }
    return sum / static_cast<double>(runs.size());
}

}  // namespace rimu::engine
