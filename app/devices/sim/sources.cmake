# SPDX-License-Identifier: Apache-2.0
# Simulated devices: sensor models of the RIMU's chips, the jig and the RIMU in simulated time, the lab (RIMU on the
# jig), the clock and the pseudo-terminal server of `rimu sim`.
target_sources(rimu_devices PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/SensorModels.hpp ${CMAKE_CURRENT_LIST_DIR}/SensorModels.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimDevice.hpp ${CMAKE_CURRENT_LIST_DIR}/SimDevice.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimulatedJig.hpp ${CMAKE_CURRENT_LIST_DIR}/SimulatedJig.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimulatedRimu.hpp ${CMAKE_CURRENT_LIST_DIR}/SimulatedRimu.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimLab.hpp ${CMAKE_CURRENT_LIST_DIR}/SimLab.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimClock.hpp ${CMAKE_CURRENT_LIST_DIR}/SimClock.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimServer.hpp ${CMAKE_CURRENT_LIST_DIR}/SimServer.cpp)
