// SPDX-License-Identifier: Apache-2.0
// The per-scenario study (Table 5) on the shared slow-range recording, on a grid of four i values that contains the
// dissertation's scenario-8 optima (β 0.21, Kp 2.63, CF i = 2.96 → crossover 0.9857): scenario 8 must give the
// published best values (reference-method.md §6.6 / §11), and every scenario's minimum over this subset of the grid
// can only be at or above the published minimum over the full grid. Skips when the shared datasets are absent.
#include "Datasets.hpp"
#include "engine/io/Import.hpp"
#include "engine/report/ParameterStudy.hpp"

#include <gtest/gtest.h>

namespace rimu::engine {
namespace {

TEST(ParameterStudyDataset, SlowRangeScenario8ReproducesTable5) {
    RIMU_REQUIRE_DATASET(path, "rimu/slow_range_data.mat");
    const Recording rec = loadRecording(path);
    const ParameterStudy st = runParameterStudy({&rec}, JigEvalOptions{}, {0.21, 0.62, 2.63, 2.96}, 0);
    ASSERT_EQ(st.scenarios.size(), 8U);
    const StudyScenario& s8 = st.scenarios[7];
    ASSERT_EQ(s8.cells.size(), 3U);
    EXPECT_DOUBLE_EQ(s8.cells[0].best, 0.21);
    EXPECT_NEAR(s8.cells[0].kteDeg, 1.3911, 0.5e-4);
    EXPECT_NEAR(s8.cells[0].rmseDeg, 1.1685, 0.5e-4);
    EXPECT_DOUBLE_EQ(s8.cells[1].best, 2.63);
    EXPECT_NEAR(s8.cells[1].kteDeg, 1.5069, 0.5e-4);
    EXPECT_NEAR(s8.cells[2].best, 2.96 / 3.0 - 0.001, 1e-12);
    EXPECT_NEAR(s8.cells[2].bestRecorded, 0.9767, 0.5e-4);  // what BruteFit.m recorded
    EXPECT_NEAR(s8.cells[2].kteDeg, 1.5319, 0.003);         // the CF is chaotic (§6.3)
    // Published best KTE per scenario 1–7 (Madgwick, Mahony, CF) over the full grid: a subset cannot do better.
    const double published[7][3] = {{2.484, 2.419, 2.626}, {2.817, 2.455, 2.701}, {3.133, 2.841, 2.837},
                                    {2.784, 2.408, 2.590}, {3.050, 3.024, 2.882}, {2.208, 2.055, 2.540},
                                    {2.355, 2.257, 2.159}};
    for (size_t s = 0; s < 7; ++s) {
        ASSERT_EQ(st.scenarios[s].cells.size(), 3U) << st.scenarios[s].skipped;
        for (size_t f = 0; f < 3; ++f) {
            EXPECT_GE(st.scenarios[s].cells[f].kteDeg, published[s][f] - 0.005) << "scenario " << s + 1 << " " << f;
        }
    }
}

}  // namespace
}  // namespace rimu::engine
