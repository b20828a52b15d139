# SPDX-License-Identifier: Apache-2.0
# The host board layer: RimuApp on simulated chips (register models driven by the devices' sensor models), with the
# UART on a pseudo-terminal (rimu-firmware-host) or an in-process pipe (tests).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

add_library(rimu_firmware_host STATIC RegisterModels.cpp RegisterModels.hpp HostBoard.cpp HostBoard.hpp
  PtyRunner.cpp PtyRunner.hpp)
add_library(rimu::firmware_host ALIAS rimu_firmware_host)
rimu_project_target(rimu_firmware_host)
target_compile_features(rimu_firmware_host PUBLIC cxx_std_17)
target_include_directories(rimu_firmware_host PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/../..")
target_link_libraries(rimu_firmware_host PUBLIC rimu::firmware_app rimu::devices)

add_executable(rimu-firmware-host main.cpp)
rimu_project_target(rimu-firmware-host)
target_link_libraries(rimu-firmware-host PRIVATE rimu::firmware_host rimu::devices Qt6::Core)
