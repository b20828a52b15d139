// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file TimeSyncWizard.hpp
/// The time-synchronisation wizard: a jig run (recorded, or a template run live), then the evaluation's lag of the
/// BNO055's own estimate (Madgwick's without one) and `engine::timeSyncReport`: the fitted clock rate and offset of
/// the jig's replies against the reconstructed command starts, and per command the nominal and measured start and
/// duration, the rescaling factor and the residual timing, as a table and a plot (what `rimu align --sync` prints).

#include "engine/calib/TimeSync.hpp"
#include "gui/wizards/WizardSupport.hpp"
#include "gui/wizards/Wizards.hpp"

#include <QWizard>

class QComboBox;
class QTableWidget;

namespace rimu::gui {

/// @brief What the time-sync page computed.
struct TimeSyncResult {
    engine::TimeSyncReport report;
    QString file;        ///< the recording
    std::string filter;  ///< estimator whose lag is shown
    int lagSamples = 0;  ///< its lag, samples (negative: the estimate led)
    double rateHz = 100.0;
};

/// @brief Page 2: the timing report.
class TimeSyncResultPage : public ComputePage {
    Q_OBJECT
public:
    TimeSyncResultPage(SourcePage* source, EvalOptionsWidget* options, QWidget* parent = nullptr);
    /// @brief The result (valid once isDone()).
    const TimeSyncResult& result() const { return m_result; }

protected:
    void begin() override;
    void showResults() override;
    void clearResults() override;

private:
    void compute(const QString& file);

    SourcePage* m_source;
    EvalOptionsWidget* m_options;
    TimeSyncResult m_result;
    QLabel* m_lag = nullptr;
    QLabel* m_clock = nullptr;
    QLabel* m_totals = nullptr;
    QLabel* m_residual = nullptr;
    QTableWidget* m_table = nullptr;
    QCustomPlot* m_plot = nullptr;
};

/// @brief The wizard.
class TimeSyncWizard : public QWizard {
    Q_OBJECT
public:
    explicit TimeSyncWizard(const WizardContext& ctx, QWidget* parent = nullptr);
    /// @brief Page 1.
    SourcePage* sourcePage() const { return m_source; }
    /// @brief The evaluation options of page 1.
    EvalOptionsWidget* options() const { return m_options; }
    /// @brief Page 2.
    TimeSyncResultPage* resultPage() const { return m_result; }

private:
    SourcePage* m_source;
    EvalOptionsWidget* m_options;
    TimeSyncResultPage* m_result;
};

}  // namespace rimu::gui
