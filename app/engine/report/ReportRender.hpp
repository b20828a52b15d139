// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ReportRender.hpp
/// The widget side of `rimu report` (library rimu_report, Qt Widgets/PrintSupport and QCustomPlot, so that
/// rimu_engine stays headless): the plots rendered offscreen to PNG, the HTML or PDF file, and the QApplication the
/// rendering needs.

#include "engine/report/AnalysisReport.hpp"
#include "engine/report/JigReport.hpp"

#include <QCoreApplication>
#include <QString>

#include <memory>
#include <vector>

namespace rimu::engine {

/// Size of every report figure, px.
inline constexpr int kReportFigureWidth = 900;
/// Height of a figure with one plot, px (the three-axis figures are 2× as high).
inline constexpr int kReportFigureHeight = 360;

/// @brief Renders the report's plots with QCustomPlot (offscreen): per recording, the Euler angles of the best
/// filter against the jig reference, the errors against time of each filter, and the box plots of the errors per
/// axis. Needs a QApplication.
std::vector<ReportFigure> renderJigFigures(const JigReport& report);

/// @brief Renders the figures of the extras (offscreen, needs a QApplication): per filter of the parameter study the
/// cost-vs-parameter curves of the eight scenarios; per quasi-static recording every filter's yaw error against time
/// over the counted samples; per long-term recording the 10 s averaged Euler angles (and the temperature); per
/// disturbance recording every filter's total deviation from q0 against time, one plot row per parameter set.
std::vector<ReportFigure> renderExtraFigures(const ReportExtras& extras);

/// @brief Output format of a report, from the file name's extension.
enum class ReportFormat : uint8_t { Html, Pdf };

/// @brief The format of `path` (".html"/".htm" or ".pdf", case-insensitive); false for any other extension.
bool reportFormatFromPath(const QString& path, ReportFormat& format);

/// @brief Writes a jig report to `path` atomically (QSaveFile): HTML with the figures as data URIs, or the same HTML
/// laid out by QTextDocument and printed to PDF (A4).
/// @throws InputError naming the file when it cannot be written or has an unknown extension
void writeJigReport(const QString& path, const JigReport& report, const ReportHeader& header,
                    const std::vector<ReportFigure>& figures);

/// @brief Writes a report of jig runs (may be null: extras only) and extras to `path` atomically (HTML or PDF).
/// @throws InputError naming the file when it cannot be written or has an unknown extension
void writeReport(const QString& path, const JigReport* jig, const ReportExtras& extras, const ReportHeader& header,
                 const std::vector<ReportFigure>& jigFigures, const std::vector<ReportFigure>& extraFigures);

/// @brief Writes a BROAD report to `path` (HTML or PDF, atomically).
/// @throws InputError naming the file when it cannot be written or has an unknown extension
void writeBroadReport(const QString& path, const BroadReport& report, const ReportHeader& header);

/// @brief A QApplication for rendering, with QT_QPA_PLATFORM defaulting to "offscreen" when neither DISPLAY nor
/// WAYLAND_DISPLAY is set (a headless `rimu report`).
std::unique_ptr<QCoreApplication> createRenderingApplication(int& argc, char** argv);

}  // namespace rimu::engine
