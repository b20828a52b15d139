# SPDX-License-Identifier: Apache-2.0
# Simulated devices: sensor models, the jig and the RIMU in simulated time, the lab, the pseudo-terminal server and
# `rimu sim`.
rimu_add_test(NAME SimSensorModelTest GTEST SOURCES SensorModelTest.cpp LIBS rimu::devices LABELS unit)
target_compile_features(SimSensorModelTest PRIVATE cxx_std_17)
rimu_add_test(NAME SimJigTest GTEST SOURCES SimulatedJigTest.cpp LIBS rimu::devices LABELS unit)
target_compile_features(SimJigTest PRIVATE cxx_std_17)
rimu_add_test(NAME SimRimuTest GTEST SOURCES SimulatedRimuTest.cpp LIBS rimu::devices rimu::engine LABELS unit)
target_compile_features(SimRimuTest PRIVATE cxx_std_17)
rimu_add_test(NAME SimLabTest GTEST SOURCES SimLabTest.cpp LIBS rimu::devices LABELS integration)
target_compile_features(SimLabTest PRIVATE cxx_std_17)
# The pseudo-terminal server through `rimu sim lab --pty`, as a script would use it.
rimu_add_test(NAME SimPtyTest GTEST SOURCES SimPtyTest.cpp LIBS rimu::devices LABELS integration)
target_compile_features(SimPtyTest PRIVATE cxx_std_17)
target_compile_definitions(SimPtyTest PRIVATE RIMU_CLI="$<TARGET_FILE:rimu>")
add_dependencies(SimPtyTest rimu)

add_test(NAME SimCliDemoLab COMMAND rimu sim lab --seed 3)
set_tests_properties(SimCliDemoLab PROPERTIES LABELS integration
                     PASS_REGULAR_EXPRESSION "jig -> host: 'S'.*jig -> host: 'N'.*jig -> host: 'E'.*rimu: [0-9]+ packets")
add_test(NAME SimCliDemoRimu COMMAND rimu sim rimu --action 0xA2 --duration 2)
set_tests_properties(SimCliDemoRimu PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "rimu: 1000 packets, 18000 bytes")
set(_fail "${CMAKE_SOURCE_DIR}/tests/engine/eval/ExpectFailure.cmake")
add_test(NAME SimCliBadDevice COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;sim;table" "-DEXPECT=jig, rimu or lab"
         -P ${_fail})
add_test(NAME SimCliBadAction COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;sim;rimu;--action;0xB0"
         "-DEXPECT=--action: '0xB0' is not a streaming action" -P ${_fail})
add_test(NAME SimCliBadDipole COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;sim;lab;--dipole;1,0,5"
         "-DEXPECT=--dipole: '1,0,5'" -P ${_fail})
add_test(NAME SimCliBadProfile COMMAND ${CMAKE_COMMAND}
         "-DCMD=$<TARGET_FILE:rimu>;sim;lab;--profile;${CMAKE_CURRENT_SOURCE_DIR}/no-such-profile.json"
         "-DEXPECT=no-such-profile.json" -P ${_fail})
set_tests_properties(SimCliBadDevice SimCliBadAction SimCliBadDipole SimCliBadProfile PROPERTIES LABELS integration)
