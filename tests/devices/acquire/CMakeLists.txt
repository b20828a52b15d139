# SPDX-License-Identifier: Apache-2.0
# The lab run against the simulated devices on pseudo-terminals, in real time (each run lasts a few seconds).
rimu_add_test(NAME LabRunTest GTEST SOURCES LabRunTest.cpp LIBS rimu::devices rimu::engine LABELS integration
              ENV QT_QPA_PLATFORM=offscreen TIMEOUT 120)
target_compile_features(LabRunTest PRIVATE cxx_std_17)

# The slow-range profile through the simulated lab in real time (~80 s): label slow, outside the default suite.
rimu_add_test(NAME SimulatedLabEvaluationTest GTEST SOURCES SimulatedLabEvaluationTest.cpp
              LIBS rimu::devices rimu::engine LABELS slow TIMEOUT 300)
target_compile_features(SimulatedLabEvaluationTest PRIVATE cxx_std_17)
target_compile_definitions(SimulatedLabEvaluationTest PRIVATE RIMU_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
