# SPDX-License-Identifier: Apache-2.0
# The headless engine: recordings, importers/exporters, evaluation profiles, calibration. Qt Core, Eigen and
# libmatio only (no widgets), so the GUI, the `rimu` tool and the tests share it.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

add_library(rimu_engine STATIC Recording.hpp Recording.cpp ParallelFor.hpp)
add_library(rimu::engine ALIAS rimu_engine)
rimu_project_target(rimu_engine)
target_include_directories(rimu_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rimu_engine PUBLIC rimu::core rimu::bench Qt6::Core Eigen3::Eigen PRIVATE PkgConfig::MATIO)
# One list per area so that their owners do not edit the same file.
include(io/sources.cmake)
include(eval/sources.cmake)
include(calib/sources.cmake)
include(opt/sources.cmake)
include(report/sources.cmake)
# Our session files (SQLite, written by devices::SessionWriter) and the legacy scalings they share with the lab files.
find_package(SQLite3 REQUIRED)
target_sources(rimu_engine PRIVATE io/SessionSchema.hpp io/SessionImport.hpp io/SessionImport.cpp io/LegacyScaling.hpp)
target_link_libraries(rimu_engine PRIVATE SQLite::SQLite3)
