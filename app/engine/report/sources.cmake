# SPDX-License-Identifier: Apache-2.0
# Reports (`rimu report`): the content and HTML in rimu_engine (Qt Core only); the plots (QCustomPlot, offscreen) and
# the PDF in rimu_report, so that rimu_engine does not depend on widgets.
target_sources(rimu_engine PRIVATE report/JigReport.hpp report/JigReport.cpp report/ParameterStudy.hpp
               report/ParameterStudy.cpp report/AnalysisReport.hpp report/AnalysisReport.cpp)

find_package(Qt6 6.4 REQUIRED COMPONENTS Gui Widgets PrintSupport)
find_package(QCustomPlotQt6 REQUIRED)
add_library(rimu_report STATIC report/ReportRender.hpp report/ReportRender.cpp)
add_library(rimu::report ALIAS rimu_report)
rimu_project_target(rimu_report)
target_link_libraries(rimu_report PUBLIC rimu::engine Qt6::Widgets
                      PRIVATE Qt6::Gui Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
