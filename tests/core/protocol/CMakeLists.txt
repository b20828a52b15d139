# SPDX-License-Identifier: Apache-2.0
# Wire protocol tests (jig legacy, RIMU legacy, framed).
foreach(_test Crc16Test JigProtocolTest RimuLegacyTest FramedProtocolTest)
  rimu_add_test(NAME ${_test} GTEST
    SOURCES ${CMAKE_CURRENT_LIST_DIR}/${_test}.cpp
    LIBS rimu::core rimu_test_support
    LABELS unit)
  target_compile_features(${_test} PRIVATE cxx_std_17)
endforeach()
