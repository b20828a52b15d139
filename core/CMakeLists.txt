# SPDX-License-Identifier: Apache-2.0
# The freestanding core shared by the desktop app and both firmwares. It references no sibling folder, so it
# also builds as a project of its own (cmake -S core).
cmake_minimum_required(VERSION 3.25)
if(PROJECT_IS_TOP_LEVEL OR NOT DEFINED PROJECT_NAME)
  project(rimu_core VERSION 0.1.0 LANGUAGES CXX)
  list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/../cmake")
endif()
if(NOT COMMAND rimu_project_target)
  # Standalone build without the parent's helpers: warnings as errors on this target only.
  function(rimu_project_target target)
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wdouble-promotion)
    set_target_properties(${target} PROPERTIES COMPILE_WARNING_AS_ERROR ON)
  endfunction()
endif()

# The ATmega2560 build (avr-gcc 5.4, C++14, no libstdc++) takes only what the jig firmware needs.
if(CMAKE_SYSTEM_PROCESSOR STREQUAL "avr")
  set(_rimu_jig_only ON)
else()
  set(_rimu_jig_only OFF)
endif()
option(RIMU_CORE_JIG_ONLY "Build only the jig parts of the core (kinematics, limits)" ${_rimu_jig_only})

add_library(rimu_core STATIC)
add_library(rimu::core ALIAS rimu_core)
rimu_project_target(rimu_core)
target_include_directories(rimu_core PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# C++14 is the language of the core: the AVR compiler stops there. Consumers may use a newer standard.
target_compile_features(rimu_core PUBLIC cxx_std_14)
set_target_properties(rimu_core PROPERTIES CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF OUTPUT_NAME core)
if(CMAKE_CROSSCOMPILING)
  # -fstack-usage: the target tests report the stack of every filter update from the .su files.
  target_compile_options(rimu_core PRIVATE -fno-exceptions -fno-rtti -ffunction-sections -fdata-sections -fstack-usage)
endif()
if(UNIX AND NOT CMAKE_CROSSCOMPILING)
  target_link_libraries(rimu_core PUBLIC m)
endif()

include(src/motion/sources.cmake)
include(src/protocol/sources.cmake)
if(NOT RIMU_CORE_JIG_ONLY)
  include(src/math/sources.cmake)
  include(src/signal/sources.cmake)
  include(src/fusion/sources.cmake)
  include(src/metrics/sources.cmake)
endif()
