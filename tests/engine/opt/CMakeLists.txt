# SPDX-License-Identifier: Apache-2.0
rimu_add_test(NAME EngineOptTest GTEST
  SOURCES GridSearchTest.cpp GeneticAlgorithmTest.cpp NloptMinimizeTest.cpp ParallelEvaluatorTest.cpp
          OptimizationDefaultsTest.cpp
  LIBS rimu::engine LABELS unit)
