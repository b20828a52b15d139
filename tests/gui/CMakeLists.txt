# SPDX-License-Identifier: Apache-2.0
add_subdirectory(wizards)

# The application's panels and main window driven as a user does (Qt Test, offscreen), and one test under Xvfb with
# the Qt 3D view. They need the application library, which is only built when the widgets are.
if(NOT TARGET rimu::gui)
  return()
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Widgets)

function(rimu_gui_test name)
  cmake_parse_arguments(G "" "TIMEOUT" "LABELS" ${ARGN})
  if(NOT G_LABELS)
    set(G_LABELS gui)
  endif()
  if(NOT G_TIMEOUT)
    set(G_TIMEOUT 120)
  endif()
  rimu_add_test(NAME ${name} SOURCES ${name}.cpp GuiTestSupport.hpp LIBS rimu::gui Qt6::Test
                LABELS ${G_LABELS} ENV QT_QPA_PLATFORM=offscreen TIMEOUT ${G_TIMEOUT})
  target_compile_features(${name} PRIVATE cxx_std_17)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/engine/eval)
endfunction()

rimu_gui_test(MainWindowTest)
rimu_gui_test(ProfileEditorTest)
rimu_gui_test(LabRunGuiTest)
rimu_gui_test(ResultsViewTest)
rimu_gui_test(LanguageTest)
target_link_libraries(ResultsViewTest PRIVATE rimu::sim)

# The main window with the Qt 3D attitude view needs OpenGL: Xvfb with Mesa instead of the offscreen platform. It
# saves its screenshot next to the test binary (main-window-xvfb.png).
add_executable(MainWindowXvfbTest MainWindowXvfbTest.cpp GuiTestSupport.hpp)
rimu_project_target(MainWindowXvfbTest)
target_compile_features(MainWindowXvfbTest PRIVATE cxx_std_17)
set_target_properties(MainWindowXvfbTest PROPERTIES AUTOMOC ON)
target_link_libraries(MainWindowXvfbTest PRIVATE rimu::gui Qt6::Test)
add_test(NAME MainWindowXvfbTest
         COMMAND xvfb-run -a -s "-screen 0 1280x800x24" $<TARGET_FILE:MainWindowXvfbTest>)
set_tests_properties(MainWindowXvfbTest PROPERTIES LABELS "gui;xvfb" TIMEOUT 120
                     ENVIRONMENT "QT_QPA_PLATFORM=xcb;RIMU_SCREENSHOT=${CMAKE_CURRENT_BINARY_DIR}/main-window-xvfb.png")
