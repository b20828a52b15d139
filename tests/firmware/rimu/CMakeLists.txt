# SPDX-License-Identifier: Apache-2.0
# The RIMU firmware on its host board layer: the chip register models, the drivers against them, every legacy action
# end to end through the app's decoders, the framed protocol, and a run through a real pseudo-terminal.
if(NOT RIMU_BUILD_APP OR NOT TARGET rimu_firmware_host)
  return()
endif()

rimu_add_test(NAME RimuFirmwareRegisterModelTest GTEST SOURCES RegisterModelTest.cpp
  LIBS rimu::firmware_host LABELS "firmware;unit")
target_compile_features(RimuFirmwareRegisterModelTest PRIVATE cxx_std_17)

rimu_add_test(NAME RimuFirmwareDriverTest GTEST SOURCES DriverTest.cpp FirmwareTestSupport.hpp
  LIBS rimu::firmware_host LABELS "firmware;unit")
target_compile_features(RimuFirmwareDriverTest PRIVATE cxx_std_17)

rimu_add_test(NAME RimuFirmwareLegacyTest GTEST SOURCES LegacyActionsTest.cpp FirmwareTestSupport.hpp
  LIBS rimu::firmware_host LABELS "firmware;integration" TIMEOUT 300)
target_compile_features(RimuFirmwareLegacyTest PRIVATE cxx_std_17)

rimu_add_test(NAME RimuFirmwareFramedTest GTEST SOURCES FramedProtocolTest.cpp FirmwareTestSupport.hpp
  LIBS rimu::firmware_host LABELS "firmware;integration" TIMEOUT 300)
target_compile_features(RimuFirmwareFramedTest PRIVATE cxx_std_17)

rimu_add_test(NAME RimuFirmwarePtyTest GTEST SOURCES PtyLinkTest.cpp FirmwareTestSupport.hpp
  LIBS rimu::firmware_host LABELS "firmware;integration" ENV QT_QPA_PLATFORM=offscreen TIMEOUT 180)
target_compile_features(RimuFirmwarePtyTest PRIVATE cxx_std_17)
