# SPDX-License-Identifier: Apache-2.0
# The live half, headless: links (serial, Bluetooth SPP, pseudo-terminals), simulated jig and RIMU, motion
# profiles, acquisition and crash-safe sessions. Qt Core/SerialPort/Bluetooth/Qml and SQLite; no widgets.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core SerialPort Bluetooth Qml)
find_package(SQLite3 REQUIRED)

add_library(rimu_devices STATIC)
add_library(rimu::devices ALIAS rimu_devices)
rimu_project_target(rimu_devices)
target_compile_features(rimu_devices PUBLIC cxx_std_17)
target_include_directories(rimu_devices PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rimu_devices PUBLIC rimu::core rimu::engine rimu::sim Qt6::Core Qt6::SerialPort Qt6::Bluetooth
                      Qt6::Qml PRIVATE SQLite::SQLite3 util)
# One list per area so that their owners do not edit the same file.
include(link/sources.cmake)
include(sim/sources.cmake)
include(profile/sources.cmake)
include(session/sources.cmake)
include(acquire/sources.cmake)
