# SPDX-License-Identifier: Apache-2.0
# The jig firmware's real ELF in simavr (libsimavr, Debian libsimavr-dev): step times against core's schedule,
# angles against core's kinematic reference, replies, limits. The ELF comes from the avr-atmega2560 preset, built
# into this host tree by the fixture test firmware_jig_build_elf (also: cmake --build <tree> --target
# rimu_jig_firmware_elf).
# The firmware's 32-bit scheduler (core) against core's StepScheduler, on the host.
rimu_add_test(NAME CompactStepSchedulerTest GTEST SOURCES CompactStepSchedulerTest.cpp LIBS rimu::core
              LABELS unit firmware)
target_compile_features(CompactStepSchedulerTest PRIVATE cxx_std_17)

find_path(RIMU_SIMAVR_INCLUDE_DIR sim_avr.h PATH_SUFFIXES simavr)
find_library(RIMU_SIMAVR_LIBRARY simavr)
find_program(RIMU_AVR_GXX avr-g++)
if(NOT RIMU_SIMAVR_INCLUDE_DIR OR NOT RIMU_SIMAVR_LIBRARY OR NOT RIMU_AVR_GXX)
  message(STATUS "simavr or avr-g++ not found: the jig firmware tests are not built")
  return()
endif()

set(_jig_avr_tree "${CMAKE_CURRENT_BINARY_DIR}/avr-atmega2560")
set(_jig_elf "${_jig_avr_tree}/bin/rimu-jig-firmware.elf")
set(_jig_build ${CMAKE_CURRENT_SOURCE_DIR}/build_jig_elf.sh ${PROJECT_SOURCE_DIR} ${_jig_avr_tree})

add_custom_target(rimu_jig_firmware_elf COMMAND ${_jig_build} USES_TERMINAL
                  COMMENT "Building the jig firmware ELF (avr-atmega2560 preset)")

add_library(rimu_jig_simavr STATIC JigSimavr.cpp)
rimu_project_target(rimu_jig_simavr)
target_include_directories(rimu_jig_simavr PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(rimu_jig_simavr SYSTEM PRIVATE ${RIMU_SIMAVR_INCLUDE_DIR})
target_link_libraries(rimu_jig_simavr PUBLIC ${RIMU_SIMAVR_LIBRARY})

add_test(NAME firmware_jig_build_elf COMMAND ${_jig_build})
set_tests_properties(firmware_jig_build_elf PROPERTIES LABELS "firmware;integration" TIMEOUT 600
                     RESOURCE_LOCK cross_build FIXTURES_SETUP rimu_jig_elf)

rimu_add_test(NAME JigFirmwareSimTest GTEST SOURCES JigFirmwareSimTest.cpp
              LIBS rimu_jig_simavr rimu::core
              LABELS firmware integration TIMEOUT 300
              ENV "RIMU_JIG_ELF=${_jig_elf}" "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/simavr.supp")
target_compile_features(JigFirmwareSimTest PRIVATE cxx_std_17)
set_tests_properties(JigFirmwareSimTest PROPERTIES FIXTURES_REQUIRED rimu_jig_elf)
