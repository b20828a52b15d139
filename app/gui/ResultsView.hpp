// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ResultsView.hpp
/// The results view of a session: open a session or a .mat through the engine's loadRecording, run the jig
/// evaluation (engine JigEvaluation, profile and scenario chosen) on a worker thread with progress and cancel, the
/// table of KTE/RMSE per filter and axis, Euler and error plots, box plots (widgets::ErrorBoxPlot), a comparison of
/// the sessions evaluated so far, exports (CSV and .mat through the engine, plots as PNG/PDF and SVG when Qt SVG is
/// installed) and the PDF/HTML report through the engine (rimu::report).

#include "engine/Recording.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <QFutureWatcher>
#include <QPointer>
#include <QString>
#include <QWidget>

#include <atomic>
#include <map>
#include <memory>
#include <string>
#include <vector>

class QComboBox;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QStandardItemModel;
class QTabWidget;
class QTableView;

namespace rimu::widgets {
class ErrorBoxPlot;
}

namespace rimu::gui {

class ResultsModel;

/// @brief What a worker run of the view produced.
struct EvaluationOutcome {
    std::shared_ptr<const engine::Recording> recording;       ///< the recording
    std::shared_ptr<const engine::JigEvaluation> evaluation;  ///< prepared evaluation (null on error)
    std::vector<engine::FilterEvaluation> filters;            ///< one per filter evaluated, with per-sample errors
    QString error;                                            ///< translated, names the file; empty on success
    bool cancelled = false;                                   ///< the operator cancelled
};

/// @brief The results view.
class ResultsView : public QWidget {
    Q_OBJECT
public:
    explicit ResultsView(QWidget* parent = nullptr);
    ~ResultsView() override;

    /// @brief Loads a recording on a worker thread, then evaluates it.
    void openFile(const QString& path);
    /// @brief Uses an in-memory recording (e.g. synthetic), then evaluates it.
    void setRecording(std::shared_ptr<const engine::Recording> recording);
    /// @brief The LIS3MDL calibration file for the scenarios that use it (empty: looked for next to the file).
    void setMagCalibrationPath(const QString& path);
    /// @brief Sets the evaluation profile and scenario (see engine::JigEvalOptions).
    void setOptions(engine::EvalProfile profile, uint8_t scenario);
    /// @brief Evaluates the current recording with the chosen options (worker thread).
    void evaluate();
    /// @brief Cancels the running evaluation.
    void cancel();
    /// @brief True while loading or evaluating.
    bool isBusy() const { return m_watcher.isRunning(); }

    /// @brief Exports the recording as a CSV directory. @return false with a message in the status line
    bool exportCsv(const QString& directory);
    /// @brief Exports the recording as MATLAB .mat.
    bool exportMat(const QString& path);
    /// @brief Saves the current plot (.png, .pdf, or .svg when available).
    bool savePlot(const QString& path);
    /// @brief Writes the engine's report (.pdf or .html) of the evaluated recording.
    bool writeReport(const QString& path);

    /// @brief Children for tests and the main window.
    ResultsModel* model() const { return m_model; }
    QStandardItemModel* comparisonModel() const { return m_comparison; }
    QLabel* statusLabel() const { return m_status; }
    QProgressBar* progressBar() const { return m_progress; }
    QTabWidget* tabs() const { return m_tabs; }
    const engine::Recording* recording() const { return m_recording.get(); }

signals:
    /// @brief An evaluation finished with results.
    void evaluated(const QString& name);
    /// @brief A line for the status bar.
    void statusMessage(const QString& text);

private:
    void startWork(std::shared_ptr<const engine::Recording> recording, const QString& path);
    void onWorkFinished();
    void showFilter(int row);
    void updateBoxPlot();
    void addComparison(const QString& name, const std::vector<engine::FilterEvaluation>& filters);
    void setStatus(const QString& text);
    QCustomPlot* currentPlot() const;

    ResultsModel* m_model = nullptr;
    QStandardItemModel* m_comparison = nullptr;
    QTableView* m_table = nullptr;
    QTabWidget* m_tabs = nullptr;
    QCustomPlot* m_euler = nullptr;
    QCustomPlot* m_errors = nullptr;
    widgets::ErrorBoxPlot* m_box = nullptr;
    QComboBox* m_boxAxis = nullptr;
    QComboBox* m_filter = nullptr;
    QComboBox* m_profile = nullptr;
    QComboBox* m_scenario = nullptr;
    QLineEdit* m_magCal = nullptr;
    QLabel* m_file = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_notes = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_evaluate = nullptr;
    QPushButton* m_cancel = nullptr;
    QFutureWatcher<EvaluationOutcome> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    std::shared_ptr<const engine::Recording> m_recording;
    std::shared_ptr<const engine::JigEvaluation> m_evaluation;
    QString m_path;
    std::map<QString, std::map<std::string, double>> m_sessions;  // name → filter → mean KTE
};

}  // namespace rimu::gui
