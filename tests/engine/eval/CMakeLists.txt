# SPDX-License-Identifier: Apache-2.0
# The jig evaluation (dissertation and default profiles), the lab MATLAB importer and `rimu bench`.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

rimu_add_test(NAME JigPipelineTest GTEST SOURCES JigPipelineTest.cpp LIBS rimu::engine LABELS unit)
rimu_add_test(NAME JigEvaluationTest GTEST SOURCES JigEvaluationTest.cpp EvalTestSupport.hpp
              LIBS rimu::engine rimu::sim PkgConfig::MATIO LABELS unit)
rimu_add_test(NAME LabMatImporterTest GTEST SOURCES LabMatImporterTest.cpp EvalTestSupport.hpp
              LIBS rimu::engine rimu::sim rimu_test_support PkgConfig::MATIO LABELS unit)
# reference-method.md §11 on the shared slow-range recording (skips when absent)
rimu_add_test(NAME DissertationRegressionTest GTEST SOURCES DissertationRegressionTest.cpp
              LIBS rimu::engine rimu_test_support LABELS integration)

# `rimu bench` as a user runs it, on a synthetic jig run written by a fixture.
add_executable(WriteSyntheticJigRun WriteSyntheticJigRun.cpp EvalTestSupport.hpp)
rimu_project_target(WriteSyntheticJigRun)
target_link_libraries(WriteSyntheticJigRun PRIVATE rimu::engine rimu::sim PkgConfig::MATIO)
set(_synth_dir "${CMAKE_CURRENT_BINARY_DIR}/bench_synthetic")
set(_synth "${_synth_dir}/synthetic_run.mat")
add_test(NAME rimu_bench_fixture COMMAND WriteSyntheticJigRun "${_synth_dir}")
set_tests_properties(rimu_bench_fixture PROPERTIES FIXTURES_SETUP rimu_bench_synthetic LABELS integration)

# Output checks run through ExpectOutput.cmake: ctest's PASS_REGULAR_EXPRESSION alone ignores the exit status.
set(_out "${CMAKE_CURRENT_SOURCE_DIR}/ExpectOutput.cmake")
add_test(NAME rimu_bench_list_filters
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench;--list-filters"
                 "-DEXPECT=^bno\nmadgwick\nmahony\ncf\nmekf\nvqf\n" -P ${_out})
set_tests_properties(rimu_bench_list_filters PROPERTIES LABELS integration)

set(_check "${CMAKE_CURRENT_SOURCE_DIR}/CheckBenchJson.cmake")
set(_fail "${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailure.cmake")
add_test(NAME rimu_bench_json_keys
         COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu> -DFILE=${_synth} -DPROFILE=dissertation -P ${_check})
add_test(NAME rimu_bench_json_file_default_profile
         COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu> -DFILE=${_synth} -DPROFILE=default
                 "-DARGS=--profile;default;--scenario;iv;--filters;madgwick,mekf;--set;madgwick.beta=0.1"
                 -DOUT=${_synth_dir}/bench.json -P ${_check})
add_test(NAME rimu_bench_table
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench;${_synth};--filters;bno,madgwick;--scenario;1"
                 "-DEXPECT=filter +KTE yaw° +roll° +pitch° +mean KTE° +mean RMSE° +lag\nbno +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +[0-9.]+ +-4\nmadgwick "
                 -P ${_out})
set(_cli_tests rimu_bench_json_keys rimu_bench_json_file_default_profile rimu_bench_table)
# A bad option or value: non-zero exit and a message that names it.
function(rimu_bench_rejects name expect)
  add_test(NAME rimu_bench_rejects_${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench;${_synth};${ARGN}" "-DEXPECT=${expect}" -P ${_fail})
  set(_cli_tests ${_cli_tests} rimu_bench_rejects_${name} PARENT_SCOPE)
endfunction()
rimu_bench_rejects(unknown_filter "unknown filter 'nope'" --filters nope)
rimu_bench_rejects(unknown_parameter "madgwick.gamma" --set madgwick.gamma=1)
rimu_bench_rejects(parameter_of_a_filter_not_run "no filter 'madgwick'" --filters mahony --set madgwick.beta=0.1)
rimu_bench_rejects(bad_value "NAME=VALUE" --set madgwick.beta=fast)
rimu_bench_rejects(out_of_range "out of range" --set madgwick.beta=-1)
rimu_bench_rejects(bad_scenario "--scenario" --scenario 9)
rimu_bench_rejects(bad_profile "--profile" --profile fast)
rimu_bench_rejects(unknown_option "frobnicate" --frobnicate)
add_test(NAME rimu_bench_rejects_missing_file
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench;${_synth_dir}/absent.mat" "-DEXPECT=absent.mat"
                 -P ${_fail})
add_test(NAME rimu_bench_rejects_no_file
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench" "-DEXPECT=no recording" -P ${_fail})
list(APPEND _cli_tests rimu_bench_rejects_missing_file rimu_bench_rejects_no_file)
set_tests_properties(${_cli_tests} PROPERTIES FIXTURES_REQUIRED rimu_bench_synthetic LABELS integration)

# The same on the shared slow-range recording when it is there: §11 in the table (Madgwick, exact to 4 decimals).
if(EXISTS "${RIMU_SHARED_DATASETS}/rimu/slow_range_data.mat")
  add_test(NAME rimu_bench_slow_range_table
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;bench;${RIMU_SHARED_DATASETS}/rimu/slow_range_data.mat"
                   "-DEXPECT=madgwick +1\\.8518 +0\\.8335 +1\\.4882 +1\\.3911 +1\\.1685 +-47\n" -P ${_out})
  set_tests_properties(rimu_bench_slow_range_table PROPERTIES LABELS integration)
  add_test(NAME rimu_bench_slow_range_json
           COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu> -DFILE=${RIMU_SHARED_DATASETS}/rimu/slow_range_data.mat
                   -DPROFILE=dissertation -P ${_check})
  set_tests_properties(rimu_bench_slow_range_json PROPERTIES LABELS integration)
endif()

# The static analyses (quasi-static, long-term, disturbance) on synthetic recordings with known answers.
rimu_add_test(NAME StaticAnalysesTest GTEST SOURCES StaticAnalysesTest.cpp StaticTestSupport.hpp
              LIBS rimu::engine rimu::sim LABELS unit)

# `rimu analyze` on synthetic recordings written by a fixture.
add_executable(WriteStaticRecordings WriteStaticRecordings.cpp StaticTestSupport.hpp)
rimu_project_target(WriteStaticRecordings)
target_link_libraries(WriteStaticRecordings PRIVATE rimu::engine rimu::sim)
set(_an_dir "${CMAKE_CURRENT_BINARY_DIR}/analyze_synthetic")
add_test(NAME rimu_analyze_fixture COMMAND WriteStaticRecordings "${_an_dir}")
set_tests_properties(rimu_analyze_fixture PROPERTIES FIXTURES_SETUP rimu_analyze_synthetic LABELS integration)
set(_an_check "${CMAKE_CURRENT_SOURCE_DIR}/CheckAnalyzeJson.cmake")
set(_an_cal "--mag-cal;${_an_dir}/unit_cal.csv")
add_test(NAME rimu_analyze_static_json
         COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu>
                 "-DARGS=static;${_an_dir}/static_rests.mat;--profile;default;${_an_cal};--count-seconds;5;--filters;bno,madgwick,mahony"
                 "-DKEYS=recordings/0/filters/madgwick/kte_deg;recordings/0/filters/madgwick/rmse_deg;recordings/0/filters/madgwick/std_deg;recordings/0/filters/bno/samples;recordings/0/steps/9/nominal_deg;recordings/0/filters/mahony/params/mahony.kp"
                 "-DSTRINGS=analysis=static;profile=default;parameter_set=mid;recordings/0/step_source=rest detection"
                 -P ${_an_check})
# The BNO055 is the truth and nine of the ten rests stop 1° short: |e| is 1° on 90 % of the counted samples and 0
# on the rest, so KTE = √(0.9² + 0.09) = RMSE = √0.9 = 0.9487° and σ = √(0.9·0.1) = 0.3000° (the rest detection may
# count a step one sample short or long: ±0.0002°).
add_test(NAME rimu_analyze_static_table
         COMMAND ${CMAKE_COMMAND}
                 "-DCMD=$<TARGET_FILE:rimu>;analyze;static;${_an_dir}/static_rests.mat;--profile;default;--mag-cal;${_an_dir}/unit_cal.csv;--count-seconds;5;--filters;bno,madgwick"
                 "-DEXPECT=filter +yaw KTE° +RMSE° +σ° +samples\nbno +0\\.948[5-8] +0\\.948[5-8] +0\\.(299|300)[0-9] +[0-9]+\nmadgwick "
                 -P ${_out})
add_test(NAME rimu_analyze_longterm_json
         COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu>
                 "-DARGS=longterm;${_an_dir}/longterm.mat;--profile;default;${_an_cal};--short-window;2;--long-window;20;--drift-first;20:40;--drift-second;80:100;--params;slow;--filters;bno,madgwick"
                 "-DKEYS=recordings/0/filters/bno/noise_energy_deg2/short/yaw;recordings/0/filters/madgwick/noise_energy_deg2/long/pitch;recordings/0/filters/madgwick/drift_deg/yaw;recordings/0/filters/bno/temperature_correlation/yaw;recordings/0/temperature/max_degc;recordings/0/duration_s"
                 "-DSTRINGS=analysis=longterm;parameter_set=slow"
                 -P ${_an_check})
add_test(NAME rimu_analyze_disturbance_json
         COMMAND ${CMAKE_COMMAND} -DRIMU=$<TARGET_FILE:rimu>
                 "-DARGS=disturbance;${_an_dir}/disturbance.mat;${_an_cal};--filters;bno,madgwick,mahony;--set;mahony.kp=1"
                 "-DKEYS=recordings/0/parameter_sets/slow/filters/madgwick/peak_deviation_deg/total;recordings/0/parameter_sets/mid/filters/madgwick/peak_deviation_deg/yaw;recordings/0/parameter_sets/mid/filters/mahony/peak_time_s/total;recordings/0/parameter_sets/slow/filters/mahony/params/mahony.kp"
                 "-DSTRINGS=analysis=disturbance;profile=dissertation"
                 -P ${_an_check})
set(_an_tests rimu_analyze_static_json rimu_analyze_static_table rimu_analyze_longterm_json
    rimu_analyze_disturbance_json)
function(rimu_analyze_rejects name expect)
  add_test(NAME rimu_analyze_rejects_${name}
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;analyze;${ARGN}" "-DEXPECT=${expect}" -P ${_fail})
  set(_an_tests ${_an_tests} rimu_analyze_rejects_${name} PARENT_SCOPE)
endfunction()
rimu_analyze_rejects(unknown_option "frobnicate" static ${_an_dir}/static_rests.mat --frobnicate)
rimu_analyze_rejects(unknown_analysis "wobble" wobble ${_an_dir}/static_rests.mat)
rimu_analyze_rejects(bad_params "--params" disturbance ${_an_dir}/disturbance.mat ${_an_cal} --params fast)
rimu_analyze_rejects(foreign_option "--short-window" static ${_an_dir}/static_rests.mat --short-window 5)
rimu_analyze_rejects(missing_file "absent\\.mat" static ${_an_dir}/absent.mat)
rimu_analyze_rejects(no_file "no recording" longterm)
rimu_analyze_rejects(window_outside "--drift-second" longterm ${_an_dir}/longterm.mat ${_an_cal} --drift-second 100:200)
rimu_analyze_rejects(unknown_parameter "madgwick\\.gamma" disturbance ${_an_dir}/disturbance.mat ${_an_cal}
                     --set madgwick.gamma=1)
rimu_analyze_rejects(too_short "399" static ${_an_dir}/disturbance.mat ${_an_cal})
rimu_analyze_rejects(no_calibration "Open_space_cal_mat" static ${_an_dir}/static_rests.mat --profile default)
set_tests_properties(${_an_tests} PROPERTIES FIXTURES_REQUIRED rimu_analyze_synthetic LABELS integration)
