# SPDX-License-Identifier: Apache-2.0
# Runs a command that must succeed with a given output: -DCMD=exe;args -DEXPECT=regex (on stdout). Unlike ctest's
# PASS_REGULAR_EXPRESSION, which ignores the exit status, a crash or an error exit after the expected text fails.
execute_process(COMMAND ${CMD} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "exit status ${rc}, expected 0; stderr: ${err}\nstdout: ${out}")
endif()
if(NOT out MATCHES "${EXPECT}")
  message(FATAL_ERROR "stdout does not match '${EXPECT}':\n${out}")
endif()
message(STATUS "output as expected:\n${out}")
