// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file OptimisationWizard.hpp
/// The parameter optimisation wizard (the dissertation's BruteFit/GA_4_Kalman as `rimu optimize` runs them): training
/// and validation sessions, filters, sensor scenarios and a method (exhaustive grid, the genetic algorithm, NLopt);
/// the run on a worker thread with a live cost curve, the best so far, a progress bar and Cancel (the optimisers stop
/// at once and keep the best point); then the results as the dissertation's table (best parameter and KTE/RMSE per
/// scenario and filter, training and validation) and the KTE-vs-parameter curves, and "Apply to live filters".

#include "engine/opt/Optimization.hpp"
#include "gui/wizards/WizardSupport.hpp"
#include "gui/wizards/Wizards.hpp"

#include <QWizard>

#include <atomic>
#include <functional>
#include <limits>
#include <mutex>
#include <string>
#include <vector>

class QComboBox;
class QLineEdit;
class QListWidget;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace rimu::gui {

/// @brief Everything one optimisation run needs.
struct OptimisationSettings {
    QStringList training;                                        ///< training recordings (jig runs), at least one
    QStringList validation;                                      ///< validation recordings (may be empty)
    std::vector<std::string> filters;                            ///< filters to tune (not "bno")
    std::vector<uint8_t> scenarios;                              ///< sensor scenarios (1…8, kInverseVarianceScenario)
    engine::EvalProfile profile = engine::EvalProfile::Default;  ///< evaluation profile. Default "default"
    std::string magCalibrationPath;  ///< LIS3MDL calibration file; empty: next to each recording
    /// "auto" (grid for madgwick/mahony/cf, ga for mekf, nlopt otherwise), "grid", "ga" or "nlopt". Default auto
    QString method = QStringLiteral("auto");
    QString gridSpec;          ///< FROM:STEP:TO; empty: the dissertation's 0.01:0.01:3 (CF: i/3 − 0.001)
    int population = 40;       ///< GA population. Default 40
    int generations = 20;      ///< GA generations. Default 20
    uint32_t seed = 1;         ///< GA / NLopt seed. Default 1
    int maxEvaluations = 500;  ///< NLopt budget. Default 500
    int threads = 0;           ///< worker threads of the grid and the GA (0: all cores). Default 0
    bool rmseCost = false;     ///< minimise the mean RMSE instead of the mean KTE. Default false
};

/// @brief The outcome of one filter in one scenario.
struct OptimisationRow {
    std::string filter;
    uint8_t scenario = 8;
    std::string method;                 ///< grid, ga or nlopt
    std::vector<std::string> names;     ///< parameter names, in the order of `result.best`
    engine::OptimizationResult result;  ///< best (as the filter ran it), curve, evaluations, cancelled
    double trainingKte = std::numeric_limits<double>::quiet_NaN();    ///< mean KTE at the best point, °
    double trainingRmse = std::numeric_limits<double>::quiet_NaN();   ///< mean RMSE at the best point, °
    double validationKte = std::numeric_limits<double>::quiet_NaN();  ///< on the validation set (NaN: none)
    double validationRmse = std::numeric_limits<double>::quiet_NaN();
    QString error;  ///< why this job could not run (empty when it did)
};

/// @brief The outcome of a whole run.
struct OptimisationOutcome {
    std::vector<OptimisationRow> rows;  ///< one per (scenario, filter), scenario-major
    bool cancelled = false;             ///< stopped by Cancel (the rows so far are kept)
    int evaluations = 0;                ///< cost evaluations in all
    double seconds = 0.0;               ///< wall time, s
};

/// @brief Live reports of a run, called on the worker thread (or the optimiser's threads for `cost`).
struct OptimisationObserver {
    /// Progress of job `job` of `jobs` (0-based) with the optimiser's report.
    std::function<void(int job, int jobs, const QString& what, const engine::OptimizationProgress& p)> progress;
    /// One cost evaluation of job `job` (may be called concurrently; NaN for a divergent point).
    std::function<void(int job, double cost)> cost;
};

/// @brief Runs the optimisation of `settings` (on the calling thread; the wizard calls it on a worker thread): per
/// scenario the training and validation recordings are prepared once, then per filter the method's search with
/// the mean KTE (or RMSE) over the training recordings as the cost (a parameter the filter rejects counts as a
/// divergent point), then the best point is scored on the training and validation sets.
/// @throws engine::InputError for bad settings or a recording that cannot be read (naming it); a scenario or filter
/// that cannot run becomes a row with `error`
OptimisationOutcome runOptimisation(const OptimisationSettings& settings, const std::atomic<bool>& cancel,
                                    const OptimisationObserver& observer = {});

/// @brief Page 1: recordings, filters, scenarios, evaluation profile.
class OptimisationDataPage : public QWizardPage {
    Q_OBJECT
public:
    OptimisationDataPage(const WizardContext& ctx, QWidget* parent = nullptr);
    bool isComplete() const override;
    /// @brief Adds a training recording (checked).
    void addTrainingFile(const QString& path);
    /// @brief Adds a validation recording (checked).
    void addValidationFile(const QString& path);
    /// @brief Checks or unchecks a filter.
    void setFilterChecked(const QString& filter, bool checked);
    /// @brief Checks or unchecks a scenario.
    void setScenarioChecked(uint8_t scenario, bool checked);
    /// @brief Selects the evaluation profile.
    void setProfile(engine::EvalProfile profile);
    /// @brief Fills the data part of `settings`.
    void fill(OptimisationSettings& settings) const;

private:
    QListWidget* m_training = nullptr;
    QListWidget* m_validation = nullptr;
    QListWidget* m_filters = nullptr;
    QListWidget* m_scenarios = nullptr;
    QComboBox* m_profile = nullptr;
    QLineEdit* m_magCal = nullptr;
};

/// @brief Page 2: the method and its settings.
class OptimisationMethodPage : public QWizardPage {
    Q_OBJECT
public:
    explicit OptimisationMethodPage(QWidget* parent = nullptr);
    bool validatePage() override;
    /// @brief Selects a method ("auto", "grid", "ga", "nlopt").
    void setMethod(const QString& method);
    /// @brief Sets the grid (FROM:STEP:TO; empty for the dissertation's).
    void setGridSpec(const QString& spec);
    /// @brief Sets the GA size.
    void setGa(int population, int generations);
    /// @brief Fills the method part of `settings`.
    void fill(OptimisationSettings& settings) const;

private:
    QComboBox* m_method = nullptr;
    QLineEdit* m_grid = nullptr;
    QSpinBox* m_population = nullptr;
    QSpinBox* m_generations = nullptr;
    QSpinBox* m_seed = nullptr;
    QSpinBox* m_maxEvaluations = nullptr;
    QSpinBox* m_threads = nullptr;
    QComboBox* m_cost = nullptr;
    QLabel* m_problem = nullptr;
};

/// @brief Page 3: the run with its live cost curve.
class OptimisationRunPage : public ComputePage {
    Q_OBJECT
public:
    OptimisationRunPage(OptimisationDataPage* dataPage, OptimisationMethodPage* methodPage, QWidget* parent = nullptr);
    ~OptimisationRunPage() override;
    /// @brief The outcome (valid once isDone()).
    const OptimisationOutcome& outcome() const { return m_outcome; }
    /// @brief The settings of the last run.
    const OptimisationSettings& settings() const { return m_settings; }
    /// @brief Points on the live cost curve so far.
    int liveEvaluations() const { return m_liveCount; }

protected:
    void begin() override;
    void showResults() override;
    void clearResults() override;
    bool keepsPartialResults() const override { return true; }

private:
    struct LiveBuffer;
    void drain();

    OptimisationDataPage* m_data;
    OptimisationMethodPage* m_method;
    OptimisationSettings m_settings;
    OptimisationOutcome m_outcome;
    std::shared_ptr<LiveBuffer> m_buffer;
    QTimer* m_timer = nullptr;
    QCustomPlot* m_live = nullptr;
    QLabel* m_best = nullptr;
    int m_liveCount = 0;
    int m_liveJob = -1;
    double m_bestSoFar = std::numeric_limits<double>::infinity();
};

/// @brief Page 4: the table, the curves, Apply.
class OptimisationResultPage : public QWizardPage {
    Q_OBJECT
public:
    OptimisationResultPage(const WizardContext& ctx, OptimisationRunPage* run, QWidget* parent = nullptr);
    void initializePage() override;
    /// @brief The row selected for Apply (−1: none).
    int selectedRow() const;
    /// @brief Selects a row of the table.
    void selectRow(int row);

public slots:
    /// @brief Calls the context's applyParameters with the selected row's filter and best parameters.
    void applySelected();

private:
    WizardContext m_ctx;
    OptimisationRunPage* m_run;
    QTableWidget* m_table = nullptr;
    QCustomPlot* m_curves = nullptr;
    QCustomPlot* m_convergence = nullptr;
    QLabel* m_summary = nullptr;
    QPushButton* m_apply = nullptr;
    QLabel* m_applied = nullptr;
};

/// @brief The wizard.
class OptimisationWizard : public QWizard {
    Q_OBJECT
public:
    explicit OptimisationWizard(const WizardContext& ctx, QWidget* parent = nullptr);
    OptimisationDataPage* dataPage() const { return m_data; }
    OptimisationMethodPage* methodPage() const { return m_method; }
    OptimisationRunPage* runPage() const { return m_run; }
    OptimisationResultPage* resultPage() const { return m_result; }
    /// @brief Renders the result page to a PNG (QWidget::grab) for the documentation.
    /// @param path the image file
    /// @param size widget size to render at (the wizard is resized to it first), px
    /// @return false when the image could not be written
    bool saveResultScreenshot(const QString& path, const QSize& size = QSize(1200, 800));

private:
    OptimisationDataPage* m_data;
    OptimisationMethodPage* m_method;
    OptimisationRunPage* m_run;
    OptimisationResultPage* m_result;
};

}  // namespace rimu::gui
