# SPDX-License-Identifier: Apache-2.0
# Test-only helpers: where the shared datasets are, and a small libmatio reader for them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)

add_library(rimu_test_support STATIC Datasets.cpp MatReader.cpp)
rimu_project_target(rimu_test_support)
target_include_directories(rimu_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_features(rimu_test_support PUBLIC cxx_std_17)
target_link_libraries(rimu_test_support PUBLIC PkgConfig::MATIO GTest::gtest)
target_compile_definitions(rimu_test_support PRIVATE
  RIMU_DEFAULT_DATASETS="${RIMU_SHARED_DATASETS}"
  RIMU_TEST_VECTORS="${CMAKE_CURRENT_SOURCE_DIR}/../core/vectors")

# Running the `rimu` tool from a test (Qt Core), for the tests of its sub-commands.
if(RIMU_BUILD_APP)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core)
  add_library(rimu_tool_test_support STATIC ToolRun.hpp ToolRun.cpp)
  rimu_project_target(rimu_tool_test_support)
  target_include_directories(rimu_tool_test_support PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_features(rimu_tool_test_support PUBLIC cxx_std_17)
  target_link_libraries(rimu_tool_test_support PUBLIC Qt6::Core GTest::gtest)
endif()
