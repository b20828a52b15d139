# SPDX-License-Identifier: Apache-2.0
# The lab run against the simulated devices on pseudo-terminals, in real time (each run lasts a few seconds).
find_package(SQLite3 REQUIRED)
rimu_add_test(NAME LabRunTest GTEST SOURCES LabRunTest.cpp LIBS rimu::devices rimu::engine SQLite::SQLite3 LABELS integration
              ENV QT_QPA_PLATFORM=offscreen TIMEOUT 240)
target_compile_features(LabRunTest PRIVATE cxx_std_17)

# The slow-range profile through the simulated lab in real time (~80 s): label slow, outside the default suite.
rimu_add_test(NAME SimulatedLabEvaluationTest GTEST SOURCES SimulatedLabEvaluationTest.cpp
              LIBS rimu::devices rimu::engine LABELS slow TIMEOUT 300)
target_compile_features(SimulatedLabEvaluationTest PRIVATE cxx_std_17)
target_compile_definitions(SimulatedLabEvaluationTest PRIVATE RIMU_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")

# The lab run in simulated time: both protocols, and the slow-range profile evaluated (seconds, not 80 s).
rimu_add_test(NAME SimulatedLabRunTest GTEST SOURCES SimulatedLabRunTest.cpp LIBS rimu::devices rimu::engine
              LABELS integration TIMEOUT 300)
target_compile_features(SimulatedLabRunTest PRIVATE cxx_std_17)
target_compile_definitions(SimulatedLabRunTest PRIVATE RIMU_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")

# `rimu acquire` with a malformed profile script: the file and the line in the message, no session file.
add_test(NAME AcquireMalformedScript
         COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:rimu>;acquire;--rimu;/dev/null;--jig;/dev/null;--profile;${CMAKE_CURRENT_SOURCE_DIR}/data/bad-profile.js;--out;${CMAKE_CURRENT_BINARY_DIR}/bad-profile.session"
                 "-DEXPECT=bad-profile\\.js:4: error: .*syntax"
                 "-DNOFILE=${CMAKE_CURRENT_BINARY_DIR}/bad-profile.session" -P ${CMAKE_CURRENT_SOURCE_DIR}/ExpectFailureNoFile.cmake)
set_tests_properties(AcquireMalformedScript PROPERTIES LABELS integration TIMEOUT 30)

# The command-line chain: `rimu sim lab --pty` in the background, `rimu acquire`, `rimu bench --json -` (about 12 s
# each); the framed board and the silent legacy one.
foreach(_protocol auto legacy)
  add_test(NAME AcquireCliChain_${_protocol}
           COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli_chain.sh $<TARGET_FILE:rimu>
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/short-profile.json ${CMAKE_CURRENT_BINARY_DIR}/cli-chain ${_protocol})
  set_tests_properties(AcquireCliChain_${_protocol} PROPERTIES LABELS integration TIMEOUT 60
                       ENVIRONMENT QT_QPA_PLATFORM=offscreen)
endforeach()
