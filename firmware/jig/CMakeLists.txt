# SPDX-License-Identifier: Apache-2.0
# The jig's ATmega2560 firmware (register level, no Arduino core) on the shared core: core's device-side parser,
# planner and exact step schedule, played on Timers 1/3 (base/top steps) and 4 (ramp ticks). Built only by the AVR
# preset (cmake --preset avr-atmega2560); the host build tests the ELF in simavr (tests/firmware/jig).
if(NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  return()
endif()

add_executable(rimu-jig-firmware
  src/main.cpp
  src/Board.cpp
  src/Serial.cpp
  src/StepPlayer.cpp
  # core's compact scheduler and planner once more, here at -O3 like the rest of the firmware: they run for every
  # step (up to 12800 per second with both motors at 720 °/s). The linker then takes no member of libcore.a for
  # them.
  ${PROJECT_SOURCE_DIR}/core/src/motion/CompactStepScheduler.cpp
  ${PROJECT_SOURCE_DIR}/core/src/motion/JigPlanner.cpp)
# Our warnings as errors; the language is the core's C++14 (avr-gcc 5.4 has no libstdc++).
target_link_libraries(rimu-jig-firmware PRIVATE rimu::core rimu::warnings)
set_target_properties(rimu-jig-firmware PROPERTIES SUFFIX ".elf" COMPILE_WARNING_AS_ERROR ON CXX_STANDARD 14
                                                   CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
# -O3 (after the preset's -Os): speed over size, flash is plentiful.
target_compile_options(rimu-jig-firmware PRIVATE -O3 -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections
                                                 -fstack-usage)
target_link_options(rimu-jig-firmware PRIVATE -Wl,--gc-sections
                    "-Wl,-Map=$<TARGET_FILE_DIR:rimu-jig-firmware>/rimu-jig-firmware.map")

# Flash (.text + .data) and RAM (.data + .bss) of the linked image, against the ATmega2560's 256 KiB / 8 KiB.
add_custom_command(TARGET rimu-jig-firmware POST_BUILD
                   COMMAND ${CMAKE_SIZE} --format=avr --mcu=${RIMU_MCU} $<TARGET_FILE:rimu-jig-firmware>
                   COMMAND ${CMAKE_OBJCOPY} -O ihex -R .eeprom $<TARGET_FILE:rimu-jig-firmware>
                           $<TARGET_FILE_DIR:rimu-jig-firmware>/rimu-jig-firmware.hex
                   VERBATIM)
