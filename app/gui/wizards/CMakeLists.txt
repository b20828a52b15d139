# SPDX-License-Identifier: Apache-2.0
# The wizards of the desktop application (issue 5): magnetometer and gyro calibration, alignment, time
# synchronisation and parameter optimisation, each on a recorded session or a live lab run. A library of their own so
# that the main window opens them through Wizards.hpp and the tests drive them without the main window.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets Concurrent PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)

add_library(rimu_wizards STATIC
  Wizards.hpp Wizards.cpp
  WizardSupport.hpp WizardSupport.cpp
  MagCalibrationWizard.hpp MagCalibrationWizard.cpp
  GyroCalibrationWizard.hpp GyroCalibrationWizard.cpp
  AlignmentWizard.hpp AlignmentWizard.cpp
  TimeSyncWizard.hpp TimeSyncWizard.cpp
  OptimisationWizard.hpp OptimisationWizard.cpp)
add_library(rimu::wizards ALIAS rimu_wizards)
rimu_project_target(rimu_wizards)
target_compile_features(rimu_wizards PUBLIC cxx_std_17)
set_target_properties(rimu_wizards PROPERTIES AUTOMOC ON)
# Include root: app/, so that "gui/wizards/Wizards.hpp" and "engine/..." resolve.
target_include_directories(rimu_wizards PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/../..)
target_link_libraries(rimu_wizards PUBLIC rimu::engine rimu::devices rimu::report Qt6::Widgets
                      QCustomPlotQt6::QCustomPlotQt6 PRIVATE Qt6::Concurrent)
