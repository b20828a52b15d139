# SPDX-License-Identifier: Apache-2.0
# Links: the port syntax, Bluetooth without an adapter (bounded), the pseudo-terminal server, SerialTransport and
# DeviceLink over pseudo-terminal loopbacks. Event-loop waits with generous bounds; nothing depends on tight timing.
rimu_add_test(NAME LinkPortSpecTest GTEST SOURCES PortSpecTest.cpp LIBS rimu::devices LABELS unit)
target_compile_features(LinkPortSpecTest PRIVATE cxx_std_17)

rimu_add_test(NAME LinkTransportTest GTEST
  SOURCES PseudoTerminalTest.cpp SerialTransportTest.cpp BluetoothTransportTest.cpp LinkTestSupport.hpp
  LIBS rimu::devices LABELS integration ENV QT_QPA_PLATFORM=offscreen TIMEOUT 120)
target_compile_features(LinkTransportTest PRIVATE cxx_std_17)

rimu_add_test(NAME DeviceLinkTest GTEST SOURCES DeviceLinkTest.cpp LinkTestSupport.hpp
  LIBS rimu::devices LABELS integration ENV QT_QPA_PLATFORM=offscreen TIMEOUT 180)
target_compile_features(DeviceLinkTest PRIVATE cxx_std_17)

# Throughput and CPU through a pseudo-terminal (a benchmark that prints numbers, not a timed test).
rimu_add_test(NAME LinkThroughputBench SOURCES LinkThroughputBench.cpp LinkTestSupport.hpp
  LIBS rimu::devices LABELS slow ENV QT_QPA_PLATFORM=offscreen TIMEOUT 300)
target_compile_features(LinkThroughputBench PRIVATE cxx_std_17)

# The RIMU decoder stage of both protocols (framed sample assembly, gaps, resyncs, the switch to legacy).
rimu_add_test(NAME RimuWireDecoderTest GTEST SOURCES RimuWireDecoderTest.cpp LIBS rimu::devices LABELS unit)
target_compile_features(RimuWireDecoderTest PRIVATE cxx_std_17)
