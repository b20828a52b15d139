# SPDX-License-Identifier: Apache-2.0
# Motion profiles: model and validation, JSON files, scripts, templates and preview (unit), and `rimu jig` as a
# user runs it (integration). Both also check the example profiles shipped in resources/profiles.
set(_profiles "${PROJECT_SOURCE_DIR}/resources/profiles")
rimu_add_test(NAME ProfileTest
  SOURCES ProfileTestMain.cpp ProfileTestSupport.hpp MotionProfileTest.cpp ProfileJsonTest.cpp ProfileScriptTest.cpp
          ProfileTemplatesTest.cpp ProfilePreviewTest.cpp
  LIBS rimu::devices rimu_test_support GTest::gtest LABELS unit)
target_compile_features(ProfileTest PRIVATE cxx_std_17)
target_compile_definitions(ProfileTest PRIVATE RIMU_PROFILES_DIR="${_profiles}")

rimu_add_test(NAME JigCliTest SOURCES JigCliTest.cpp
  LIBS rimu::devices rimu_tool_test_support GTest::gtest LABELS integration ARGS $<TARGET_FILE:rimu>)
target_compile_features(JigCliTest PRIVATE cxx_std_17)
target_compile_definitions(JigCliTest PRIVATE RIMU_PROFILES_DIR="${_profiles}")
add_dependencies(JigCliTest rimu)
