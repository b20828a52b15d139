# SPDX-License-Identifier: Apache-2.0
# Wire protocols shared by the desktop and both firmwares. The jig protocol is in the AVR build too.
target_sources(rimu_core PRIVATE
  ${CMAKE_CURRENT_LIST_DIR}/Crc16.cpp
  ${CMAKE_CURRENT_LIST_DIR}/JigProtocol.cpp)
if(NOT RIMU_CORE_JIG_ONLY)
  target_sources(rimu_core PRIVATE
    ${CMAKE_CURRENT_LIST_DIR}/RimuLegacy.cpp
    ${CMAKE_CURRENT_LIST_DIR}/FramedProtocol.cpp)
endif()
