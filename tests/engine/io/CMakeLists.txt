# SPDX-License-Identifier: Apache-2.0
# Importers, exporters and the BROAD evaluation (the io area).
add_library(rimu_io_test_support STATIC IoTestSupport.cpp IoTestSupport.hpp)
rimu_project_target(rimu_io_test_support)
target_include_directories(rimu_io_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rimu_io_test_support PUBLIC rimu::engine rimu_test_support)

rimu_add_test(NAME EngineIoTest GTEST
  SOURCES
    CsvParserTest.cpp
    CsvImportTest.cpp
    BroadImportTest.cpp
    DetectionTest.cpp
    ExportTest.cpp
    LabTemperatureTest.cpp
    MatRobustnessTest.cpp
  LIBS rimu_io_test_support
  LABELS unit)

rimu_add_test(NAME BroadEvaluationTest GTEST SOURCES BroadEvaluationTest.cpp LIBS rimu_io_test_support
  LABELS unit)

# The 4 BROAD trials of ../shared/datasets (skips when absent).
rimu_add_test(NAME BroadSharedDataTest GTEST SOURCES BroadSharedDataTest.cpp LIBS rimu_io_test_support
  LABELS integration)

# `rimu export` on an action 0xAA recording written by the test (temperature.csv, no BNO055 magnetometer).
rimu_add_test(NAME ExportCliTest SOURCES ExportCliTest.cpp LIBS rimu_io_test_support rimu_tool_test_support GTest::gtest
  LABELS integration ARGS $<TARGET_FILE:rimu>)
add_dependencies(ExportCliTest rimu)
