# SPDX-License-Identifier: Apache-2.0
# libFuzzer target of the MATLAB importers: content detection (loadRecording with its v5 structural check), the lab
# importer, the BROAD importer and the calibration reader. Like CsvImportFuzz it is compiled from the engine's io
# sources, because the host-fuzz preset does not build the app (no engine library to link). HDF5 (v7.3) inputs are
# skipped inside the fuzzer only: see MatImportFuzz.cpp.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)
find_package(SQLite3 REQUIRED)  # the content detection also recognises our session files

add_executable(MatImportFuzz MatImportFuzz.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/Recording.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/Import.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/LabMatImporter.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/BroadImporter.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/MatVariables.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/Export.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/CsvImport.cpp
  ${PROJECT_SOURCE_DIR}/app/engine/io/SessionImport.cpp)
rimu_project_target(MatImportFuzz)
target_include_directories(MatImportFuzz PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(MatImportFuzz PRIVATE rimu::core Qt6::Core Eigen3::Eigen PkgConfig::MATIO ZLIB::ZLIB
                                            SQLite::SQLite3)
target_compile_options(MatImportFuzz PRIVATE ${_rimu_fuzz_flags})
target_link_options(MatImportFuzz PRIVATE ${_rimu_fuzz_flags})
add_dependencies(fuzzers MatImportFuzz)

# The seed corpus generator (synthetic files only; the committed corpus/mat was written by it).
add_executable(MatFuzzCorpus MatFuzzCorpus.cpp)
rimu_project_target(MatFuzzCorpus)
target_link_libraries(MatFuzzCorpus PRIVATE PkgConfig::MATIO)

set(_mat_work "${CMAKE_CURRENT_BINARY_DIR}/corpus-work/mat")
file(MAKE_DIRECTORY "${_mat_work}")
add_test(NAME MatImportFuzz
  COMMAND MatImportFuzz -max_total_time=10 -timeout=5 -rss_limit_mb=2048 -print_final_stats=1
          -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/ "${_mat_work}" "${CMAKE_CURRENT_SOURCE_DIR}/corpus/mat")
# A UBSan report is a finding too: stop at it rather than print and go on.
set_tests_properties(MatImportFuzz PROPERTIES LABELS fuzz TIMEOUT 120
                     ENVIRONMENT "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
