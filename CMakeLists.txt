# SPDX-License-Identifier: Apache-2.0
cmake_minimum_required(VERSION 3.25)
project(RimuWorkbench VERSION 0.1.0 LANGUAGES C CXX DESCRIPTION "RIMU Workbench: IMU evaluation with a 2-DoF test jig")

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# A cross build (avr-gcc, arm-none-eabi) builds only the freestanding core and the firmware.
if(CMAKE_CROSSCOMPILING)
  set(_rimu_host OFF)
else()
  set(_rimu_host ON)
endif()
option(RIMU_BUILD_TESTS "Build the test suite" ${_rimu_host})
option(RIMU_BUILD_BENCHMARKS "Build the Google Benchmark suites" ${_rimu_host})
option(RIMU_BUILD_APP "Build the Qt application and the rimu tool" ${_rimu_host})
option(RIMU_BUILD_GUI "Build the desktop application and its widgets (with RIMU_BUILD_APP)" ON)
option(RIMU_BUILD_FIRMWARE "Build the firmware (cross presets) and its host parts and tests" ON)
option(RIMU_ENABLE_FUZZ "Build libFuzzer targets (needs clang)" OFF)

# Executables of every folder land in one place: build/<preset>/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/bin")

include(Warnings)
include(Sanitizers)

if(RIMU_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(core)
# The firmware of both boards: the jig's only on the AVR, the RIMU's on the Cortex-M presets and, with a host board
# layer backed by simulated sensors, on the host.
if(RIMU_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()
if(RIMU_BUILD_APP)
  if(RIMU_BUILD_GUI)
    add_subdirectory(widgets)
  endif()
  add_subdirectory(app)
endif()
if(RIMU_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(RIMU_BUILD_TESTS)
  include(ProjectTest)
  add_subdirectory(tests)
endif()
