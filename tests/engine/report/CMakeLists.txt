# SPDX-License-Identifier: Apache-2.0
# `rimu report` on a synthetic jig run written by the eval tests' WriteSyntheticJigRun (no shared dataset needed).
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
set(_report_dir "${CMAKE_CURRENT_BINARY_DIR}/report_synthetic")
add_test(NAME rimu_report_fixture COMMAND WriteSyntheticJigRun "${_report_dir}")
set_tests_properties(rimu_report_fixture PROPERTIES FIXTURES_SETUP rimu_report_synthetic LABELS integration)

rimu_add_test(NAME ReportTest GTEST SOURCES ReportTest.cpp LIBS rimu::report rimu::engine rimu_io_test_support rimu_tool_test_support Qt6::Widgets
              LABELS integration
              ENV QT_QPA_PLATFORM=offscreen "RIMU_EXE=$<TARGET_FILE:rimu>" "RIMU_REPORT_DIR=${_report_dir}")
add_dependencies(ReportTest rimu WriteSyntheticJigRun)
set_tests_properties(ReportTest PROPERTIES FIXTURES_REQUIRED rimu_report_synthetic)

# The report's parameter study and static/long-term/disturbance sections, on the synthetic jig run and on the
# static recordings of the eval tests' WriteStaticRecordings.
add_test(NAME rimu_report_static_fixture COMMAND WriteStaticRecordings "${_report_dir}/static")
set_tests_properties(rimu_report_static_fixture PROPERTIES FIXTURES_SETUP rimu_report_static LABELS integration)
rimu_add_test(NAME ReportExtrasTest GTEST SOURCES ReportExtrasTest.cpp LIBS rimu::report rimu::engine rimu_tool_test_support Qt6::Widgets
              LABELS integration
              ENV QT_QPA_PLATFORM=offscreen "RIMU_EXE=$<TARGET_FILE:rimu>" "RIMU_REPORT_DIR=${_report_dir}")
add_dependencies(ReportExtrasTest rimu WriteSyntheticJigRun WriteStaticRecordings)
set_tests_properties(ReportExtrasTest PROPERTIES FIXTURES_REQUIRED "rimu_report_synthetic;rimu_report_static")
# Table 5 on the shared slow-range recording (skips when absent).
rimu_add_test(NAME ParameterStudyDatasetTest GTEST SOURCES ParameterStudyDatasetTest.cpp
              LIBS rimu::engine rimu_test_support LABELS integration)
