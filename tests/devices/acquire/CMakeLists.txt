# SPDX-License-Identifier: Apache-2.0
# The lab run against the simulated devices on pseudo-terminals, in real time (each run lasts a few seconds).
rimu_add_test(NAME LabRunTest GTEST SOURCES LabRunTest.cpp LIBS rimu::devices rimu::engine LABELS integration
              ENV QT_QPA_PLATFORM=offscreen TIMEOUT 120)
target_compile_features(LabRunTest PRIVATE cxx_std_17)
