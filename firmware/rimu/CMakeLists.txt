# SPDX-License-Identifier: Apache-2.0
# The RIMU firmware: a board-independent application (app/, drivers/: freestanding C++14 on core) and two board
# layers. board/samc21 (the SAMC21E18A of the RIMU) builds only in the Cortex-M0+ cross build; board/host (sensors
# simulated by register models driven by the devices' sensor models, UART on a pseudo-terminal) only on the host
# with the app's libraries.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  return()  # the AVR core has no RIMU protocol; the jig firmware is firmware/jig
endif()

add_library(rimu_firmware_app STATIC
  drivers/Bus.cpp
  drivers/Lsm6ds33.cpp
  drivers/Lis3mdl.cpp
  drivers/Bno055.cpp
  app/RimuApp.cpp)
add_library(rimu::firmware_app ALIAS rimu_firmware_app)
rimu_project_target(rimu_firmware_app)
# The language of the firmware is the core's: C++14, freestanding (no std::, no heap, no exceptions, no RTTI).
set_target_properties(rimu_firmware_app PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
target_include_directories(rimu_firmware_app PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rimu_firmware_app PUBLIC rimu::core)
if(CMAKE_CROSSCOMPILING)
  target_compile_options(rimu_firmware_app PRIVATE -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections
                                                   -fstack-usage)
else()
  target_compile_options(rimu_firmware_app PRIVATE -fno-exceptions -fno-rtti)
endif()

set(_rimu_cm0plus OFF)
if(CMAKE_CROSSCOMPILING AND CMAKE_SYSTEM_PROCESSOR STREQUAL "arm" AND CMAKE_CXX_FLAGS MATCHES "cortex-m0plus")
  set(_rimu_cm0plus ON)
endif()
if(_rimu_cm0plus)
  add_subdirectory(board/samc21)
elseif(NOT CMAKE_CROSSCOMPILING AND RIMU_BUILD_APP)
  add_subdirectory(board/host)
endif()
