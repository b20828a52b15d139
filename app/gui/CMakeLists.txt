# SPDX-License-Identifier: Apache-2.0
# The desktop application rimu-workbench (Qt Widgets) on the engine and the devices. The wizards are a library of
# their own (app/gui/wizards) so that they build and test without the main window.
# Found before the wizards so that their folder sees the same imported targets (QCustomPlot needs PrintSupport).
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets Concurrent PrintSupport SerialPort Bluetooth LinguistTools)
find_package(Qt6 6.4 QUIET OPTIONAL_COMPONENTS Svg)
find_package(QCustomPlotQt6 REQUIRED)
find_package(SQLite3 REQUIRED)

add_subdirectory(wizards)

# The panels draw with the reusable widgets (widgets/); without them there is nothing to build.
if(NOT TARGET rimu::widgets)
  message(STATUS "rimu-workbench: the rimu::widgets library is not available, the application is not built")
  return()
endif()

# rimu_gui: everything of the application but main(), so that the GUI tests link the real windows.
add_library(rimu_gui STATIC
  AttitudePanel.cpp AttitudePanel.hpp
  DevicesPanel.cpp DevicesPanel.hpp
  GuiSettings.cpp GuiSettings.hpp
  LiveFusion.cpp LiveFusion.hpp
  LivePanel.cpp LivePanel.hpp
  LiveSample.cpp LiveSample.hpp
  MainWindow.cpp MainWindow.hpp
  ProfileEditor.cpp ProfileEditor.hpp
  ProfileTableModel.cpp ProfileTableModel.hpp
  ResultsModel.cpp ResultsModel.hpp
  ResultsView.cpp ResultsView.hpp
  RunController.cpp RunController.hpp
  SessionTail.cpp SessionTail.hpp
  SettingsDialog.cpp SettingsDialog.hpp
  SimulatedLab.cpp SimulatedLab.hpp)
add_library(rimu::gui ALIAS rimu_gui)
rimu_project_target(rimu_gui)
target_compile_features(rimu_gui PUBLIC cxx_std_17)
set_target_properties(rimu_gui PROPERTIES AUTOMOC ON)
target_include_directories(rimu_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(rimu_gui
  PUBLIC rimu::devices rimu::engine rimu::report rimu::bench rimu::widgets Qt6::Widgets Qt6::Concurrent
         Qt6::SerialPort Qt6::Bluetooth Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6
  PRIVATE SQLite::SQLite3)
target_compile_definitions(rimu_gui PRIVATE RIMU_VERSION="${PROJECT_VERSION}"
                           RIMU_PROFILES_DIR="${PROJECT_SOURCE_DIR}/resources/profiles")
if(TARGET rimu::wizards)
  target_link_libraries(rimu_gui PUBLIC rimu::wizards)
  target_compile_definitions(rimu_gui PUBLIC RIMU_GUI_HAS_WIZARDS=1)
endif()
if(TARGET Qt6::Svg)
  target_link_libraries(rimu_gui PRIVATE Qt6::Svg)
  target_compile_definitions(rimu_gui PRIVATE RIMU_GUI_HAS_SVG=1)
endif()

# Translations: translations/rimu_<lang>.ts, kept up to date by `cmake --build B --target update_translations`
# (lupdate over the application's, the wizards' and the widgets' sources) and embedded as :/i18n/rimu_<lang>.qm.
# The glob only feeds lupdate's scan (the build lists its sources explicitly above).
file(GLOB_RECURSE _rimu_tr_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp" "${CMAKE_CURRENT_SOURCE_DIR}/*.hpp"
  "${PROJECT_SOURCE_DIR}/widgets/*.cpp" "${PROJECT_SOURCE_DIR}/widgets/*.hpp")
qt_add_translations(rimu_gui
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rimu_en.ts ${PROJECT_SOURCE_DIR}/translations/rimu_pt_BR.ts
  SOURCES ${_rimu_tr_sources}
  INCLUDE_DIRECTORIES ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/..
  LUPDATE_OPTIONS -no-obsolete -locations none)

add_executable(rimu-workbench main.cpp)
rimu_project_target(rimu-workbench)
target_link_libraries(rimu-workbench PRIVATE rimu::gui)
target_compile_definitions(rimu-workbench PRIVATE RIMU_VERSION="${PROJECT_VERSION}")
