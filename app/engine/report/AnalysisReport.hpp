// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AnalysisReport.hpp
/// The report sections beyond the jig runs' scores (issue 3, "Reports"): the per-scenario best parameters (the
/// dissertation's Table 5) with the cost-vs-parameter curves, and the quasi-static, long-term and magnetic-disturbance
/// analyses. Qt Core only; the figures come from ReportRender.hpp.

#include "engine/eval/StaticAnalyses.hpp"
#include "engine/report/JigReport.hpp"
#include "engine/report/ParameterStudy.hpp"

#include <QString>

#include <optional>
#include <vector>

namespace rimu::engine {

/// @brief What a report holds besides the jig runs' scores.
struct ReportExtras {
    std::optional<ParameterStudy> study;         ///< per-scenario best parameters (`rimu report --study`)
    std::vector<StaticTestResult> staticTests;   ///< `--static FILE`
    std::vector<LongTermResult> longTerm;        ///< `--longterm FILE`
    std::vector<DisturbanceResult> disturbance;  ///< `--disturbance FILE`
    /// @brief True when there is nothing to add.
    bool empty() const { return !study && staticTests.empty() && longTerm.empty() && disturbance.empty(); }
};

/// Name prefixes of the extras' figures, by section.
inline constexpr const char* kStudyFigurePrefix = "study-";
inline constexpr const char* kStaticFigurePrefix = "static-";            ///< see kStudyFigurePrefix
inline constexpr const char* kLongTermFigurePrefix = "longterm-";        ///< see kStudyFigurePrefix
inline constexpr const char* kDisturbanceFigurePrefix = "disturbance-";  ///< see kStudyFigurePrefix

/// @brief The extras' sections as HTML (no page around them), each followed by its figures (matched by the name
/// prefixes above): the study table in the layout of the dissertation's Table 5, the static test's yaw KTE/RMSE/σ
/// per filter, the long-term noise energies, drift and temperature, and the disturbance peaks per parameter set.
QString extrasHtml(const ReportExtras& extras, const std::vector<ReportFigure>& figures, FigureEmbedding embedding);

/// @brief A whole report page: the header, the jig part when `jig` is not null, then the extras.
/// @param jig the jig runs' scores, or nullptr for a report of the extras only
/// @param extras the other sections
/// @param header title, version, date, inputs
/// @param jigFigures figures of the jig part
/// @param extraFigures figures of the extras
/// @param embedding how images are referenced
QString reportHtml(const JigReport* jig, const ReportExtras& extras, const ReportHeader& header,
                   const std::vector<ReportFigure>& jigFigures, const std::vector<ReportFigure>& extraFigures,
                   FigureEmbedding embedding);

}  // namespace rimu::engine
