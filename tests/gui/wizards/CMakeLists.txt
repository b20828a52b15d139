# SPDX-License-Identifier: Apache-2.0
# The wizards driven as a user does (Qt Test, offscreen): inputs from the engine tests' synthetic generators written
# with the engine's .mat export; the tests on the shared datasets skip when they are absent.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

function(rimu_wizard_test name)
  rimu_add_test(NAME ${name} SOURCES ${name}.cpp WizardTestSupport.hpp
    LIBS rimu::wizards rimu::sim rimu_test_support Qt6::Test QCustomPlotQt6::QCustomPlotQt6
    LABELS gui ENV QT_QPA_PLATFORM=offscreen ${ARGN})
  target_compile_features(${name} PRIVATE cxx_std_17)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  # The synthetic generators of the engine tests (GyroSim.hpp, OffsetSim.hpp, EvalTestSupport.hpp).
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/calib ${PROJECT_SOURCE_DIR}/tests/engine/eval)
endfunction()

rimu_wizard_test(MagCalibrationWizardTest)
rimu_wizard_test(GyroCalibrationWizardTest)
rimu_wizard_test(AlignmentWizardTest)
rimu_wizard_test(TimeSyncWizardTest)
rimu_wizard_test(OptimisationWizardTest)
