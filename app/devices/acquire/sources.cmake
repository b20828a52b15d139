# SPDX-License-Identifier: Apache-2.0
# The synchronised lab run: jig sequence, RIMU command, "St", recording into a session.
target_sources(rimu_devices PRIVATE ${CMAKE_CURRENT_LIST_DIR}/LabRun.hpp ${CMAKE_CURRENT_LIST_DIR}/LabRun.cpp
  ${CMAKE_CURRENT_LIST_DIR}/RimuConnector.hpp ${CMAKE_CURRENT_LIST_DIR}/RimuConnector.cpp
  ${CMAKE_CURRENT_LIST_DIR}/SimulatedLabRun.hpp ${CMAKE_CURRENT_LIST_DIR}/SimulatedLabRun.cpp)
