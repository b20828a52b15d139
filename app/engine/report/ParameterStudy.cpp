// SPDX-License-Identifier: Apache-2.0
#include "engine/report/ParameterStudy.hpp"

#include "engine/Errors.hpp"
#include "engine/opt/GridSearch.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QString>

#include <cmath>
#include <limits>
#include <memory>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

struct Tuned {
    const char* filter;
    const char* parameter;
};
constexpr Tuned kTuned[] = {{"madgwick", "madgwick.beta"}, {"mahony", "mahony.kp"}, {"cf", "cf.crossover"}};

double parameterOf(const std::string& filter, double i) { return filter == "cf" ? dissertationCfCrossover(i) : i; }

}  // namespace

ParameterStudy runParameterStudy(const std::vector<const Recording*>& recordings, const JigEvalOptions& options,
                                 const std::vector<double>& grid, int threads, const StudyProgress& progress) {
    if (recordings.empty()) {
        throw InputError(tr("parameter study: no jig run given").toStdString());
    }
    if (grid.empty()) {
        throw InputError(tr("parameter study: the grid is empty").toStdString());
    }
    QElapsedTimer timer;
    timer.start();
    ParameterStudy study;
    study.profile = options.profile;
    study.grid = grid;
    for (const Recording* r : recordings) {
        study.recordings.push_back(r->path);
    }
    for (uint8_t s = 1; s <= 8; ++s) {
        StudyScenario sc;
        sc.scenario = s;
        std::vector<std::unique_ptr<JigEvaluation>> evals;
        try {
            JigEvalOptions o = options;
            o.scenario = s;
            for (const Recording* r : recordings) {
                evals.push_back(std::make_unique<JigEvaluation>(*r, o));
            }
        } catch (const InputError& e) {
            sc.skipped = e.what();
            study.scenarios.push_back(std::move(sc));
            if (progress) {
                progress(s, 8);
            }
            continue;
        }
        for (const Tuned& t : kTuned) {
            const std::string filter = t.filter;
            const std::string name = t.parameter;
            const auto score = [&](double value, bool rmse) {
                double sum = 0.0;
                for (const auto& ev : evals) {
                    try {
                        const FilterEvaluation e = ev->evaluate(filter, {{name, value}});
                        sum += rmse ? e.metrics.meanRmse : e.metrics.meanKte;
                    } catch (const InputError&) {
                        return std::numeric_limits<double>::quiet_NaN();  // out of range: no score
                    }
                }
                return sum / static_cast<double>(evals.size());
            };
            const CostFunction cost = [&](const std::vector<double>& x) {
                return score(parameterOf(filter, x[0]), false);
            };
            StudyCell cell;
            cell.filter = filter;
            cell.parameter = name;
            try {
                const OptimizationResult res = gridSearch({GridAxis{name, grid}}, cost, threads);
                study.evaluations += res.evaluations * static_cast<int>(evals.size());
                for (const auto& [x, c] : res.curve) {
                    cell.values.push_back(parameterOf(filter, x[0]));
                    cell.costs.push_back(c);
                }
                const double i = res.best[0];
                cell.best = parameterOf(filter, i);
                cell.bestRecorded = filter == "cf" ? dissertationCfCrossoverRecorded(i) : i;
                cell.kteDeg = res.bestCost;
                cell.rmseDeg = score(cell.best, true);
                study.evaluations += static_cast<int>(evals.size());
            } catch (const InputError& e) {
                // no finite cost anywhere on the grid
                cell.best = cell.bestRecorded = cell.kteDeg = cell.rmseDeg = std::numeric_limits<double>::quiet_NaN();
                sc.skipped = e.what();
            }
            sc.cells.push_back(std::move(cell));
        }
        study.scenarios.push_back(std::move(sc));
        if (progress) {
            progress(s, 8);
        }
    }
    study.seconds = static_cast<double>(timer.elapsed()) / 1000.0;
    return study;
}

}  // namespace rimu::engine
