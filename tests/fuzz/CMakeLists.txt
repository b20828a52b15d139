# SPDX-License-Identifier: Apache-2.0
# libFuzzer targets (RIMU_ENABLE_FUZZ=ON with clang: `cmake --preset host-fuzz`). Each target has a ctest entry,
# label fuzz, that runs it for ~10 s from the committed corpus; new inputs go to the build tree, never into it.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "RIMU_ENABLE_FUZZ needs clang (libFuzzer); the fuzz targets are not built")
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

# scripts/test.sh builds this one target; every fuzz target joins it with add_dependencies(fuzzers X).
add_custom_target(fuzzers)

set(_rimu_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer)

# The CSV parser is compiled into the target from its sources: the host-fuzz preset does not build the app, so
# there is no engine library to link. It needs only the core and Qt Core.
add_executable(CsvImportFuzz CsvImportFuzz.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/CsvImport.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/Recording.cpp)
rimu_project_target(CsvImportFuzz)
target_include_directories(CsvImportFuzz PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(CsvImportFuzz PRIVATE rimu::core Qt6::Core)
target_compile_options(CsvImportFuzz PRIVATE ${_rimu_fuzz_flags})
target_link_options(CsvImportFuzz PRIVATE ${_rimu_fuzz_flags})

add_dependencies(fuzzers CsvImportFuzz)

set(_csv_work "${CMAKE_CURRENT_BINARY_DIR}/corpus-work/csv")
file(MAKE_DIRECTORY "${_csv_work}")
add_test(NAME CsvImportFuzz
  COMMAND CsvImportFuzz -max_total_time=10 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ "${_csv_work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/csv")
set_tests_properties(CsvImportFuzz PROPERTIES LABELS fuzz TIMEOUT 120)

include(${CMAKE_CURRENT_SOURCE_DIR}/protocol.cmake)
include(${CMAKE_CURRENT_SOURCE_DIR}/matio.cmake)
