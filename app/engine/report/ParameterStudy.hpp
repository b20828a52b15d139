// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ParameterStudy.hpp
/// The dissertation's per-scenario brute-force study (Table 5, `BruteALL.m` → `BruteFit.m`, reference-method.md
/// §6.6): for each sensor scenario 1–8 and each one-parameter filter (Madgwick β, Mahony Kp, CF crossover), the
/// exhaustive grid i ∈ 0.01:0.01:3 (CF crossover i/3 − 0.001) on jig runs, the best value and its KTE/RMSE, and the
/// whole cost-vs-parameter curve. 8 × 3 × 300 = 7200 evaluations per recording, on the optimiser's grid search.

#include "engine/Recording.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <functional>
#include <string>
#include <vector>

namespace rimu::engine {

/// @brief One filter in one scenario: the best grid point and the curve.
struct StudyCell {
    std::string filter;          ///< madgwick, mahony or cf
    std::string parameter;       ///< madgwick.beta, mahony.kp or cf.crossover
    double best = 0.0;           ///< best parameter value as run (CF: the crossover used, i/3 − 0.001)
    double bestRecorded = 0.0;   ///< the value BruteFit.m recorded (CF: i/3 − 0.01; the others: `best`)
    double kteDeg = 0.0;         ///< mean KTE of the three axes at `best`, averaged over the recordings, °
    double rmseDeg = 0.0;        ///< mean RMSE of the three axes at `best`, averaged over the recordings, °
    std::vector<double> values;  ///< parameter values of the curve, as run
    std::vector<double> costs;   ///< mean KTE at each value, ° (NaN where the filter failed)
};

/// @brief One scenario of the study.
struct StudyScenario {
    uint8_t scenario = 8;          ///< 1…8
    std::vector<StudyCell> cells;  ///< madgwick, mahony, cf (empty when skipped)
    std::string skipped;           ///< why the scenario could not be evaluated (e.g. no LIS3MDL calibration), or empty
};

/// @brief The whole study.
struct ParameterStudy {
    EvalProfile profile = EvalProfile::Dissertation;
    std::vector<std::string> recordings;   ///< paths
    std::vector<double> grid;              ///< the i values
    std::vector<StudyScenario> scenarios;  ///< 1…8
    int evaluations = 0;                   ///< cost evaluations made
    double seconds = 0.0;                  ///< wall-clock time, s
};

/// @brief Progress of the study: scenarios done of the total.
using StudyProgress = std::function<void(int done, int total)>;

/// @brief Runs the study: per scenario every recording is prepared with `options` (its scenario replaced), then each
/// filter's grid is searched with the mean KTE over the recordings as the cost (first minimum in grid order wins, as
/// MATLAB `min`), and the best point is scored again for its RMSE.
/// @param recordings jig runs (at least one)
/// @param options profile, calibration and alignment files; `scenario` is ignored
/// @param grid the i values (default: 0.01:0.01:3); Madgwick β = i, Mahony Kp = i, CF crossover = i/3 − 0.001
/// @param threads worker threads (0: all hardware threads)
/// @param progress called after each scenario (may be empty)
/// @throws InputError for no recording or an empty grid; a scenario whose preparation fails is skipped with the reason
ParameterStudy runParameterStudy(const std::vector<const Recording*>& recordings, const JigEvalOptions& options,
                                 const std::vector<double>& grid, int threads = 0, const StudyProgress& progress = {});

}  // namespace rimu::engine
