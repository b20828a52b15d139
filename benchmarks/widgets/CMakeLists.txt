# SPDX-License-Identifier: Apache-2.0
# widgets_benchmarks: the live-plot frame budget (decimation + replot, offscreen). Needs the app part of the build.
if(NOT TARGET rimu_widgets)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)

add_executable(widgets_benchmarks WidgetsBenchmarks.cpp)
rimu_project_target(widgets_benchmarks)
target_compile_features(widgets_benchmarks PRIVATE cxx_std_17)
target_link_libraries(widgets_benchmarks PRIVATE rimu::widgets Qt6::Widgets benchmark::benchmark)

add_test(NAME widgets_benchmarks_full
         COMMAND widgets_benchmarks --benchmark_counters_tabular=true --benchmark_format=json
                 --benchmark_out=${CMAKE_CURRENT_BINARY_DIR}/widgets_benchmarks.json)
set_tests_properties(widgets_benchmarks_full PROPERTIES LABELS slow TIMEOUT 1800 ENVIRONMENT QT_QPA_PLATFORM=offscreen)
