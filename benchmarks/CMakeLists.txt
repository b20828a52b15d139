# SPDX-License-Identifier: Apache-2.0
# core_benchmarks: ns per filter update (Google Benchmark). Build with host-release for meaningful numbers.
find_package(benchmark REQUIRED)

add_library(rimu_bench_baseline STATIC baseline/ReferenceAhrs.c baseline/ReferenceAhrs.h)
rimu_project_target(rimu_bench_baseline)
target_include_directories(rimu_bench_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(core_benchmarks CoreBenchmarks.cpp)
rimu_project_target(core_benchmarks)
target_compile_features(core_benchmarks PRIVATE cxx_std_17)
target_link_libraries(core_benchmarks PRIVATE rimu::core rimu::sim rimu_bench_baseline benchmark::benchmark)

# The full benchmark run as a `slow` test: JSON next to the build for the closing notes and for comparisons.
add_test(NAME core_benchmarks_full
         COMMAND core_benchmarks --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
                 --benchmark_format=json --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/core_benchmarks.json)
set_tests_properties(core_benchmarks_full PROPERTIES LABELS slow TIMEOUT 1800)

add_subdirectory(devices)
add_subdirectory(widgets)
