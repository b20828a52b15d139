# SPDX-License-Identifier: Apache-2.0
# devices_benchmarks: decode + record throughput of the RIMU streams (legacy 0xA5, framed) into a session file, and
# the memory of a 1-hour 1 kHz run (Google Benchmark). Run in a Release tree, pinned to one core:
#   taskset -c 1 build/<release>/bin/devices_benchmarks
add_executable(devices_benchmarks DevicesBenchmarks.cpp)
rimu_project_target(devices_benchmarks)
target_compile_features(devices_benchmarks PRIVATE cxx_std_17)
target_link_libraries(devices_benchmarks PRIVATE rimu::devices benchmark::benchmark)
