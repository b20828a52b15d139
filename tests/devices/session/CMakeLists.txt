# SPDX-License-Identifier: Apache-2.0
find_package(SQLite3 REQUIRED)
rimu_add_test(NAME SessionWriterTest GTEST SOURCES SessionWriterTest.cpp LIBS rimu::devices SQLite::SQLite3 LABELS unit)
target_compile_features(SessionWriterTest PRIVATE cxx_std_17)
rimu_add_test(NAME SessionImportTest GTEST SOURCES SessionImportTest.cpp LIBS rimu::devices rimu::engine SQLite::SQLite3
              LABELS unit)
target_compile_features(SessionImportTest PRIVATE cxx_std_17)
