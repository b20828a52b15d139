// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file JigReport.hpp
/// The content of `rimu report` (issue 3, "Reports", in the dissertation's layout): the scores of filters on jig runs
/// with the per-sample errors and their box-plot statistics, and the report's HTML. Qt Core only; the plots are
/// rendered by ReportPlots.hpp (rimu_report, which needs widgets) and passed in as PNG figures.

#include "engine/Recording.hpp"
#include "engine/eval/BroadEvaluation.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include "rimu/core/metrics/ErrorMetrics.hpp"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <array>
#include <string>
#include <vector>

namespace rimu::engine {

/// Box-plot statistics of the per-sample errors of one axis, °.
using AxisBoxStats = core::metrics::BoxPlotStats<double>;

/// @brief One filter on one recording: its score and the box-plot statistics of its counted errors.
struct ReportFilterResult {
    FilterEvaluation evaluation;        ///< with the per-sample errors and the counted mask
    std::array<AxisBoxStats, 3> box{};  ///< yaw, roll, pitch over the counted samples, °
};

/// @brief One jig run of a report.
struct ReportRecording {
    std::string path;                         ///< file as given
    std::vector<std::string> notes;           ///< `JigEvaluation::notes()` (calibration and alignment sources, ...)
    std::vector<std::string> fixes;           ///< `JigEvaluation::fixes()` (empty for the dissertation profile)
    std::vector<double> time;                 ///< s, one per IMU sample
    std::vector<Vec3> jigEulerDeg;            ///< the jig reference (yaw, roll, pitch), °
    std::vector<ReportFilterResult> filters;  ///< in the order of `JigReport::filters`
};

/// @brief A jig-run report: the filters scored on every recording.
struct JigReport {
    EvalProfile profile = EvalProfile::Dissertation;  ///< method
    uint8_t scenario = 8;                             ///< sensor combination
    std::vector<std::string> filters;                 ///< filter names
    std::vector<ReportRecording> recordings;          ///< in input order
    /// Index in `filters` of the filter with the smallest mean KTE averaged over the recordings
    size_t best = 0;
};

/// @brief A jig run to report on: where it came from and its prepared evaluation.
struct JigReportInput {
    std::string path;                 ///< file as given
    const Recording* recording;       ///< the loaded recording (for the time axis)
    const JigEvaluation* evaluation;  ///< prepared with the report's options
};

/// @brief Scores every filter on every input (in parallel; `JigEvaluation::evaluate` is thread-safe) with the
/// profile's parameters, keeping the per-sample errors, and computes the box-plot statistics.
/// @param inputs one or more jig runs prepared with the same options
/// @param filters names of `JigEvaluation::filterNames()`; empty: all
/// @throws InputError for an unknown filter or an empty input list
JigReport buildJigReport(const std::vector<JigReportInput>& inputs, const std::vector<std::string>& filters);

/// @brief A rendered plot of a report.
struct ReportFigure {
    QString name;     ///< file-like name, unique within the report ("box-0.png")
    QString caption;  ///< text under the figure
    QByteArray png;   ///< the PNG bytes
    int width = 0;    ///< px
    int height = 0;   ///< px
};

/// @brief How the HTML refers to the figures.
enum class FigureEmbedding : uint8_t {
    DataUri,  ///< `src="data:image/png;base64,..."`: a self-contained HTML file
    Name,     ///< `src="NAME"`: for a QTextDocument that has the images as resources (the PDF)
};

/// @brief What the report's header says besides the results.
struct ReportHeader {
    QString title;      ///< first heading
    QString version;    ///< software version (QCoreApplication::applicationVersion)
    QString date;       ///< generation date and time, ISO 8601
    QStringList files;  ///< inputs as given
};

/// @brief The report as HTML (one source for the HTML and the PDF output): header, inputs, parameters per filter,
/// KTE/RMSE/σ per filter and recording, box-plot statistics, then the figures.
QString jigReportHtml(const JigReport& report, const ReportHeader& header, const std::vector<ReportFigure>& figures,
                      FigureEmbedding embedding);

/// @brief The report of BROAD-style recordings as HTML: total/heading/inclination RMSE per filter and trial.
QString broadReportHtml(const BroadReport& report, const ReportHeader& header);

/// @brief The jig part of a report (inputs, parameters, KTE/RMSE/σ, box plots, figures) without the page around it,
/// for reports that combine it with other sections.
QString jigReportBody(const JigReport& report, const std::vector<ReportFigure>& figures, FigureEmbedding embedding);

/// @brief One figure as an HTML paragraph (image at most 680 px wide, the PDF's text width, and its caption).
QString figureHtml(const ReportFigure& figure, FigureEmbedding embedding);

/// @brief The report's title and "generated by" line.
QString reportHeaderHtml(const ReportHeader& header);

/// @brief A complete HTML page (UTF-8, the report's style sheet) around `body`.
QString reportPage(const QString& title, const QString& body);

}  // namespace rimu::engine
