# SPDX-License-Identifier: Apache-2.0
# rimu_widgets: reusable views for the GUI and the wizards (live plots, attitude view, error box plots). Plain data
# in: no dependency on the engine or the devices, only on the core for its statistics.
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport OpenGL Charts 3DCore 3DRender 3DExtras 3DInput)
# QCustomPlot's package needs Qt6::PrintSupport found first.
find_package(QCustomPlotQt6 REQUIRED)

add_library(rimu_widgets STATIC
  plot/DecimatedSeries.hpp plot/DecimatedSeries.cpp
  plot/LivePlot.hpp plot/LivePlot.cpp
  attitude/AttitudeView.hpp attitude/AttitudeView.cpp
  attitude/AttitudeView2D.hpp attitude/AttitudeView2D.cpp
  attitude/AttitudeView3D.hpp attitude/AttitudeView3D.cpp
  charts/ErrorBoxPlot.hpp charts/ErrorBoxPlot.cpp)
add_library(rimu::widgets ALIAS rimu_widgets)
rimu_project_target(rimu_widgets)
set_target_properties(rimu_widgets PROPERTIES AUTOMOC ON)
# Headers are included as "widgets/plot/LivePlot.hpp".
target_include_directories(rimu_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# QCustomPlot and Qt Charts types appear in the public headers (LivePlot::plot(), ErrorBoxPlot::series()).
target_link_libraries(rimu_widgets
  PUBLIC rimu::core Qt6::Widgets Qt6::Charts QCustomPlotQt6::QCustomPlotQt6
  PRIVATE Qt6::Gui Qt6::OpenGL Qt6::3DCore Qt6::3DRender Qt6::3DExtras Qt6::3DInput)
