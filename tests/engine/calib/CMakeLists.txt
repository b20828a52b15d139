# SPDX-License-Identifier: Apache-2.0
# Calibration: unit tests on synthetic data (always on), the lab's recordings through the test reader (skipped when
# the shared datasets are absent), and the `rimu calibrate` command on generated and on shared recordings.
rimu_add_test(NAME CalibTest GTEST
  SOURCES StatisticsTest.cpp SphereCoverageTest.cpp MagFitTest.cpp GyroFitTest.cpp GyroSim.hpp CalibrationJsonTest.cpp
  LIBS rimu::engine rimu_test_support LABELS unit)
rimu_add_test(NAME AlignmentTest GTEST SOURCES AlignmentTest.cpp TimeSyncTest.cpp OffsetTest.cpp OffsetSim.hpp
  LIBS rimu::engine rimu::sim rimu_test_support LABELS unit)
rimu_add_test(NAME AlignLabDataTest GTEST SOURCES AlignLabDataTest.cpp
  LIBS rimu::engine rimu_test_support LABELS integration)
rimu_add_test(NAME CalibLabDataTest GTEST SOURCES CalibLabDataTest.cpp LabData.hpp
  LIBS rimu::engine rimu_test_support LABELS integration)

# The tool on recordings the test generates (written with the engine's .mat export).
rimu_add_test(NAME CalibrateCliTest SOURCES CalibrateCliTest.cpp GyroSim.hpp
  LIBS rimu::engine rimu_tool_test_support GTest::gtest LABELS integration ARGS $<TARGET_FILE:rimu>)
add_dependencies(CalibrateCliTest rimu)
# `rimu align`: bad command lines and files always; the shared alignment runs when present (skipped otherwise).
rimu_add_test(NAME AlignCliTest SOURCES AlignCliTest.cpp OffsetSim.hpp
  LIBS rimu::engine rimu::sim rimu_test_support rimu_tool_test_support GTest::gtest LABELS integration ARGS $<TARGET_FILE:rimu>)
add_dependencies(AlignCliTest rimu)

# The tool on the shared datasets: skipped (SKIPPED: ...) when they are absent.
set(_rimu_data "${RIMU_SHARED_DATASETS}/rimu")
function(calib_cli_test name dataset rc)
  cmake_parse_arguments(C "" "OUT;ERR" "ARGS;KEYS" ${ARGN})
  # Lists travel as '|'-separated text: a ';' would split the add_test arguments.
  list(JOIN C_ARGS "|" args)
  list(JOIN C_KEYS "|" keys)
  set(defs -DRIMU=$<TARGET_FILE:rimu> -DDATASET=${_rimu_data}/${dataset} "-DARGS=${args}" -DEXPECT_RC=${rc}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR})
  if(C_OUT)
    list(APPEND defs "-DEXPECT_OUT=${C_OUT}")
  endif()
  if(C_ERR)
    list(APPEND defs "-DEXPECT_ERR=${C_ERR}")
  endif()
  if(C_KEYS)
    list(APPEND defs "-DJSON_KEYS=${keys}")
  endif()
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND} ${defs} -P ${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake)
  set_tests_properties(${name} PROPERTIES LABELS integration SKIP_REGULAR_EXPRESSION "SKIPPED: shared dataset")
endfunction()
calib_cli_test(rimu_calibrate_mag_shared mag_vs_trafo_calibration.mat 0
  ARGS calibrate mag %DATASET% --json %JSON%
  OUT "Residual.*Sphere coverage"
  KEYS Ca Cb residual coverage samples largest_gap_deg)
calib_cli_test(rimu_calibrate_gyro_shared giro_test_filt2.mat 0
  ARGS calibrate gyro %DATASET% --sensor bno055 --json %JSON%
  OUT "Gain .*Bias .*Jig ramp acceleration"
  KEYS bias gain gain_ci95 bias_source axis ramp_acceleration_dps2 windows)
calib_cli_test(rimu_calibrate_mag_no_magnetometer mag_vs_trafo_calibration.mat 1
  ARGS calibrate mag %DATASET% --sensor lsm6ds33 --json %JSON% ERR "no magnetometer")
calib_cli_test(rimu_calibrate_gyro_without_jig mag_vs_trafo_calibration.mat 1
  ARGS calibrate gyro %DATASET% --json %JSON% ERR "mag_vs_trafo_calibration.mat.*jig")
calib_cli_test(rimu_calibrate_mag_not_a_recording LIS_cal_mat.mat 1
  ARGS calibrate mag %DATASET% --json %JSON% ERR "LIS_cal_mat.mat")
