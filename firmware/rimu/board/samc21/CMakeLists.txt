# SPDX-License-Identifier: Apache-2.0
# The SAMC21E18A board (Cortex-M0+ preset only): startup, vector table, linker script, the board layer, and the
# firmware ELF. A post-build step reports flash/RAM (arm-none-eabi-size), checks that nothing of the heap or the
# exception runtime is linked, and reports the worst-case stack from GCC's call-graph and stack-usage output.
add_executable(rimu-firmware-samc21 Startup.cpp Board.cpp Registers.hpp)
set_target_properties(rimu-firmware-samc21 PROPERTIES SUFFIX ".elf" CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON
                                                      CXX_EXTENSIONS OFF)
target_link_libraries(rimu-firmware-samc21 PRIVATE rimu::firmware_app rimu::warnings m)
# Linked by the C driver: nothing of libstdc++ is needed (and Debian ships no libstdc++_nano for nano.specs).
set_target_properties(rimu-firmware-samc21 PROPERTIES COMPILE_WARNING_AS_ERROR ON LINKER_LANGUAGE C)
target_compile_options(rimu-firmware-samc21 PRIVATE -fstack-usage -fcallgraph-info=su)
target_link_options(rimu-firmware-samc21 PRIVATE -T${CMAKE_CURRENT_SOURCE_DIR}/samc21e18a.ld -nostartfiles
                    -Wl,-Map=$<TARGET_FILE_DIR:rimu-firmware-samc21>/rimu-firmware-samc21.map -Wl,--print-memory-usage)
set_target_properties(rimu-firmware-samc21 PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/samc21e18a.ld)
# Call graphs of everything linked into the ELF, for the stack analysis (the core's sources too; output files only).
target_compile_options(rimu_firmware_app PRIVATE -fcallgraph-info=su)
target_compile_options(rimu_core PRIVATE -fcallgraph-info=su)

find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(_rimu_cxxfilt NAMES arm-none-eabi-c++filt c++filt)
if(NOT _rimu_cxxfilt)
  set(_rimu_cxxfilt "")
endif()
add_custom_command(TARGET rimu-firmware-samc21 POST_BUILD
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report.py
          --elf $<TARGET_FILE:rimu-firmware-samc21> --size ${CMAKE_SIZE} --nm ${CMAKE_NM}
          --objects ${PROJECT_BINARY_DIR} --flash 262144 --ram 32768 --stack-reserved 4096
          --report $<TARGET_FILE_DIR:rimu-firmware-samc21>/rimu-firmware-samc21-report.txt
          --cxxfilt ${_rimu_cxxfilt} --forbidden-from ${PROJECT_SOURCE_DIR}/tests/target/check_archive.sh
  COMMENT "RIMU firmware: size, heap/exception check, stack use"
  VERBATIM)
