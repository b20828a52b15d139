# SPDX-License-Identifier: Apache-2.0
# Tests of rimu_widgets: the decimation without a display (GoogleTest), the widgets under the offscreen platform
# (Qt Test), the Qt 3D view under Xvfb.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets Charts)

rimu_add_test(NAME DecimatedSeriesTest GTEST SOURCES DecimatedSeriesTest.cpp LIBS rimu::widgets LABELS unit)
target_compile_features(DecimatedSeriesTest PRIVATE cxx_std_17)

foreach(_t LivePlotTest ErrorBoxPlotTest AttitudeView2DTest)
  rimu_add_test(NAME ${_t} SOURCES ${_t}.cpp LIBS rimu::widgets Qt6::Test LABELS gui ENV QT_QPA_PLATFORM=offscreen)
  target_compile_features(${_t} PRIVATE cxx_std_17)
  set_target_properties(${_t} PROPERTIES AUTOMOC ON)
endforeach()

# Qt 3D needs OpenGL: a real X server (Xvfb with Mesa's llvmpipe) instead of the offscreen platform.
add_executable(AttitudeView3DTest AttitudeView3DTest.cpp)
rimu_project_target(AttitudeView3DTest)
target_compile_features(AttitudeView3DTest PRIVATE cxx_std_17)
set_target_properties(AttitudeView3DTest PROPERTIES AUTOMOC ON)
target_link_libraries(AttitudeView3DTest PRIVATE rimu::widgets Qt6::Test)
add_test(NAME AttitudeView3DTest
         COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:AttitudeView3DTest>)
set_tests_properties(AttitudeView3DTest PROPERTIES LABELS "gui;xvfb" TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=xcb")
