# SPDX-License-Identifier: Apache-2.0
# Runs a command that must fail with a message and leave no file behind:
#   -DCMD=exe;args -DEXPECT=regex (on stderr) -DNOFILE=path
file(REMOVE "${NOFILE}")
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "expected a non-zero exit status, got 0; stdout: ${out}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "stderr does not match '${EXPECT}': ${err}")
endif()
if(EXISTS "${NOFILE}")
  message(FATAL_ERROR "${NOFILE} was created")
endif()
message(STATUS "failed as expected (${rc}): ${err}")
