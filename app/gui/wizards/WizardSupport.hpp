// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file WizardSupport.hpp
/// Pieces every wizard shares: a worker-thread task with progress and cancel, a live lab run (the simulated lab
/// or real ports) that produces a session file, the "recorded or live" source selector, the evaluation options
/// (profile, scenario, LIS3MDL calibration) and a results page that computes on entry.

#include "devices/profile/MotionProfile.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <QGridLayout>
#include <QLabel>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QStringList>
#include <QVector>
#include <QWidget>
#include <QWizardPage>

#include <atomic>
#include <functional>
#include <memory>
#include <vector>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QFormLayout;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QRadioButton;
class QTableWidget;
class QVBoxLayout;

namespace rimu::devices {
class LabRun;
struct LabRunResult;
namespace sim {
class SimLab;
class SimServer;
}  // namespace sim
}  // namespace rimu::devices

namespace rimu::gui {

// ---------------------------------------------------------------------------------------------------------------
// Worker-thread tasks
// ---------------------------------------------------------------------------------------------------------------

/// @brief Runs one computation at a time on the global thread pool (QtConcurrent) and reports back on the GUI
/// thread. The work gets a cancellation flag and a progress function; an `engine::InputError` or any other
/// exception it throws becomes `failed(message)`. Engine steps that cannot be interrupted finish in the background
/// after cancel(); their result is dropped.
class TaskRunner : public QObject {
    Q_OBJECT
public:
    /// Progress of the work: `done` of `total` steps (total 0: unknown), and an optional line of text.
    using Progress = std::function<void(int done, int total, const QString& text)>;
    /// The work, run on a worker thread; it stores its result where the caller can read it after succeeded().
    using Work = std::function<void(const std::atomic<bool>& cancel, const Progress& progress)>;

    /// @param parent QObject parent
    explicit TaskRunner(QObject* parent = nullptr);
    /// @brief Cancels a running task and waits for it (it holds references to its caller's data).
    ~TaskRunner() override;

    /// @brief Starts `work`; a task still running is abandoned first (its outcome dropped).
    /// @param work the computation
    /// @param onSuccess called on the GUI thread after `work` returned (before succeeded()); may be empty
    void start(Work work, std::function<void()> onSuccess = {});
    /// @brief Sets the cancellation flag only: an optimiser stops and its (partial) outcome is still delivered.
    void requestCancel();
    /// @brief Sets the cancellation flag and drops the outcome; cancelled() follows at once.
    void abandon();
    /// @brief Waits until the worker thread has finished (tests, shutdown).
    void wait();
    /// @brief True while a task runs and has not been cancelled.
    bool isRunning() const { return m_running; }

signals:
    /// @brief Progress reported by the work (queued to the GUI thread).
    void progressed(int done, int total, const QString& text);
    /// @brief The work returned normally.
    void succeeded();
    /// @brief The work threw; `message` names the input (the engine's messages name the file).
    void failed(const QString& message);
    /// @brief cancel() was called while the task ran.
    void cancelled();

private:
    struct Run;
    std::shared_ptr<Run> m_run;
    std::vector<std::shared_ptr<Run>> m_pending;  // runs whose worker has not returned yet
    bool m_running = false;
    quint64 m_generation = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// Live runs
// ---------------------------------------------------------------------------------------------------------------

/// @brief Where a live run acquires.
struct LiveTarget {
    bool simulated = true;  ///< the built-in simulated lab (jig + RIMU on pseudo-terminals). Default true
    QString rimuPort;       ///< real lab: the RIMU's port (tty or bt:NAME)
    QString jigPort;        ///< real lab: the jig's port
    uint64_t seed = 1;      ///< simulated lab seed. Default 1
};

/// @brief One synchronised lab run (`devices::LabRun`) of a profile into a new session file, on the simulated lab
/// (served on pseudo-terminals in real time) or on real ports.
class LiveAcquisition : public QObject {
    Q_OBJECT
public:
    /// @param parent QObject parent
    explicit LiveAcquisition(QObject* parent = nullptr);
    ~LiveAcquisition() override;

    /// @brief Starts the run; finished() follows (also for a failure to start).
    /// @param profile the jig profile (validated here: errors end the run with the reason)
    /// @param target simulated lab or ports
    /// @param sessionPath the session file to create (must not exist)
    void start(const devices::MotionProfile& profile, const LiveTarget& target, const QString& sessionPath);
    /// @brief Aborts the run (the jig stops, what was received is kept).
    void abort();
    /// @brief True while a run is going.
    bool isRunning() const;
    /// @brief The profile's duration from the planner, s (0 before start()).
    double durationS() const { return m_durationS; }

signals:
    /// @brief The jig runs command `command` of `count` (0-based; `count` at the end).
    void progress(int command, int count);
    /// @brief A translated status line.
    void status(const QString& text);
    /// @brief The run ended. `ok`: the jig reported the end and the session holds the run.
    void finished(bool ok, const QString& sessionPath, const QString& message);

private:
    void onFinished(const devices::LabRunResult& result);

    std::unique_ptr<devices::sim::SimLab> m_lab;
    std::unique_ptr<devices::sim::SimServer> m_server;
    std::unique_ptr<devices::LabRun> m_run;
    QString m_sessionPath;
    double m_durationS = 0.0;
};

/// @brief A new session path for a live run of a wizard: `<temp>/rimu-wizard-sessions/<stem>-<time>.rimu`.
/// @param stem what the run is for ("mag", "gyro", ...)
QString newLiveSessionPath(const QString& stem);

// ---------------------------------------------------------------------------------------------------------------
// Source selection
// ---------------------------------------------------------------------------------------------------------------

/// @brief "Recorded session" (a combo of the context's files, editable, with Browse…) or "Live run" (a generated
/// profile on the simulated lab or on real ports).
class SourceSelector : public QWidget {
    Q_OBJECT
public:
    /// @param title group caption, e.g. "Yaw run"
    /// @param files recorded sessions offered in the combo
    /// @param liveProfile the profile a live run executes
    /// @param liveDescription what the live profile does (shown next to the radio button)
    /// @param parent parent widget
    SourceSelector(const QString& title, const QStringList& files, const devices::MotionProfile& liveProfile,
                   const QString& liveDescription, QWidget* parent = nullptr);

    /// @brief True when "live" is selected.
    bool isLive() const;
    /// @brief Selects the live run (true) or the recorded file (false).
    void setLive(bool live);
    /// @brief The chosen file (trimmed combo text).
    QString filePath() const;
    /// @brief Sets the file (and selects "recorded").
    void setFilePath(const QString& path);
    /// @brief Where a live run acquires (simulated unless the user entered ports).
    LiveTarget liveTarget() const;
    /// @brief The profile of a live run.
    const devices::MotionProfile& liveProfile() const { return m_profile; }
    /// @brief Replaces the live profile (e.g. a shorter one in tests).
    void setLiveProfile(const devices::MotionProfile& profile, const QString& description);
    /// @brief A problem that keeps the page from going on (empty when the source is usable).
    QString problem() const;

signals:
    /// @brief The selection or the file changed.
    void changed();

private:
    void browse();

    devices::MotionProfile m_profile;
    QRadioButton* m_recorded = nullptr;
    QRadioButton* m_live = nullptr;
    QComboBox* m_file = nullptr;
    QPushButton* m_browse = nullptr;
    QLabel* m_liveText = nullptr;
    QCheckBox* m_realLab = nullptr;
    QLineEdit* m_rimuPort = nullptr;
    QLineEdit* m_jigPort = nullptr;
};

/// @brief Evaluation settings of the jig-run wizards: profile, scenario and an optional LIS3MDL calibration file.
class EvalOptionsWidget : public QWidget {
    Q_OBJECT
public:
    /// @param defaultProfile profile selected first
    /// @param defaultScenario scenario selected first (1…8 or engine::kInverseVarianceScenario)
    /// @param parent parent widget
    EvalOptionsWidget(engine::EvalProfile defaultProfile, uint8_t defaultScenario, QWidget* parent = nullptr);
    /// @brief The options (alignment path left empty).
    engine::JigEvalOptions options() const;
    /// @brief Selects a profile.
    void setProfile(engine::EvalProfile profile);
    /// @brief Selects a scenario (1…8 or kInverseVarianceScenario).
    void setScenario(uint8_t scenario);
    /// @brief Sets the LIS3MDL calibration file (empty: looked for next to the recording).
    void setMagCalibration(const QString& path);

private:
    QComboBox* m_profile = nullptr;
    QComboBox* m_scenario = nullptr;
    QLineEdit* m_magCal = nullptr;
};

/// @brief A wizard page with one or more sources and a form of options below them; complete when every source is
/// usable (the problem of the first one that is not is shown).
class SourcePage : public QWizardPage {
    Q_OBJECT
public:
    /// @param title page title
    /// @param subTitle what the wizard does
    /// @param parent parent widget
    SourcePage(const QString& title, const QString& subTitle, QWidget* parent = nullptr);
    /// @brief Adds a source (the page takes ownership).
    void addSource(SourceSelector* source);
    /// @brief Adds a row to the options form.
    void addRow(const QString& caption, QWidget* widget);
    bool isComplete() const override;
    /// @brief Source `i` (0-based, in the order added).
    SourceSelector* source(int i = 0) const { return m_sources.at(static_cast<size_t>(i)); }

private:
    void update();

    std::vector<SourceSelector*> m_sources;
    QVBoxLayout* m_layout = nullptr;
    QFormLayout* m_form = nullptr;
    QLabel* m_problem = nullptr;
};

// ---------------------------------------------------------------------------------------------------------------
// The computing results page
// ---------------------------------------------------------------------------------------------------------------

/// @brief A wizard page that computes when it is entered: an optional live run first, then a task on a worker
/// thread, with a status line, a progress bar, a Cancel button and an error line (red, naming the file); the
/// results area is shown when the computation succeeded. Complete when done and `acceptable()`.
class ComputePage : public QWizardPage {
    Q_OBJECT
public:
    /// @param parent parent widget
    explicit ComputePage(QWidget* parent = nullptr);
    ~ComputePage() override;

    void initializePage() override;
    void cleanupPage() override;
    bool isComplete() const override;

    /// @brief True once the computation has succeeded.
    bool isDone() const { return m_done; }
    /// @brief True while a live run or a task is going.
    bool isBusy() const;
    /// @brief The error shown (empty when none).
    QString errorText() const;
    /// @brief The status line shown.
    QString statusText() const;
    /// @brief The task runner (tests wait on it).
    TaskRunner& runner() { return m_runner; }

public slots:
    /// @brief Cancels the live run or the task.
    void cancel();
    /// @brief Starts over (the Retry button).
    void restart();

protected:
    /// @brief Called on entry: start with runLive() and/or runTask().
    virtual void begin() = 0;
    /// @brief Called on the GUI thread when the task succeeded: fill the results area.
    virtual void showResults() = 0;
    /// @brief Whether Finish/Next may be pressed once done (e.g. coverage and fit good enough).
    virtual bool acceptable() const { return true; }
    /// @brief Forgets the previous results (on re-entry).
    virtual void clearResults() {}

    /// @brief Runs a live acquisition of `profile`; `then(sessionPath)` is called when it completed.
    void runLive(const devices::MotionProfile& profile, const LiveTarget& target, const QString& stem,
                 std::function<void(const QString&)> then);
    /// @brief Runs `work` on a worker thread; `onSuccess` then showResults() follow on success.
    void runTask(TaskRunner::Work work, std::function<void()> onSuccess);
    /// @brief What the Cancel button does with a running task: abandon it (default) or, for tasks that stop
    /// early with a usable partial result (the optimisers), only request the stop.
    virtual bool keepsPartialResults() const { return false; }
    /// @brief Shows an error (and ends the busy state); the results are no longer valid.
    void fail(const QString& message);
    /// @brief Shows an error line without touching the results (e.g. a file that could not be saved).
    void showError(const QString& message);
    /// @brief The layout results go into (hidden until done).
    QVBoxLayout* resultsLayout() { return m_resultsLayout; }
    /// @brief Sets the status line.
    void setStatus(const QString& text);
    /// @brief Re-evaluates completeness (call when acceptable() may have changed).
    void refreshComplete() { emit completeChanged(); }

private:
    void setBusy(bool busy);

    TaskRunner m_runner;
    LiveAcquisition m_live;
    std::function<void(const QString&)> m_afterLive;
    QLabel* m_status = nullptr;
    QProgressBar* m_progress = nullptr;
    QPushButton* m_cancel = nullptr;
    QPushButton* m_retry = nullptr;
    QLabel* m_error = nullptr;
    QWidget* m_results = nullptr;
    QVBoxLayout* m_resultsLayout = nullptr;
    bool m_done = false;
};

// ---------------------------------------------------------------------------------------------------------------
// Small helpers
// ---------------------------------------------------------------------------------------------------------------

/// @brief A QCustomPlot set up the wizards' way (interactions: drag and zoom; white background).
/// @param objectName object name (tests find plots by it)
/// @param parent parent widget
QCustomPlot* makePlot(const QString& objectName, QWidget* parent);

/// @brief A read-only table with column headers and an object name.
QTableWidget* makeTable(const QString& objectName, const QStringList& headers, QWidget* parent);

/// @brief Sets the text of a cell (creating the item), right-aligned when it is a number.
void setCell(QTableWidget* table, int row, int column, const QString& text);

/// @brief A std::vector<double> as a QVector.
QVector<double> toQVector(const std::vector<double>& v);

/// @brief A bold value label with an object name (tests read values by it).
QLabel* makeValueLabel(const QString& objectName, QWidget* parent);

/// @brief A two-column grid of captions and value labels, the value column stretching.
class ValueGrid {
public:
    /// @param parent owner of the labels
    explicit ValueGrid(QWidget* parent);
    /// @brief Adds a row; returns its value label (see makeValueLabel), word-wrapped when `wrap`.
    QLabel* add(const QString& caption, const QString& objectName, bool wrap = false);
    /// @brief The layout, to add to a page (ownership passes with it).
    QGridLayout* layout() const { return m_grid; }

private:
    QWidget* m_parent;
    QGridLayout* m_grid;
    int m_row = 0;
};

/// @brief The folder of the calibration files (the context's, or the working folder), created when missing.
/// @param dir the context's calibrationDir
/// @param error receives a translated message when the folder cannot be created
/// @return the absolute path, empty on error
QString ensureCalibrationDir(const QString& dir, QString* error);

/// @brief A file name from a device id: letters, digits, '-', '_' and '.' kept, anything else → '_'.
QString sanitizeDeviceId(const QString& id);

/// @brief Writes `json` to `path` atomically (QSaveFile).
/// @param error receives a translated message naming the file on failure
bool writeJsonFile(const QString& path, const QByteArray& json, QString* error);

/// @brief Display name of a scenario: "1 — BNO055 only" ….
QString scenarioLabel(uint8_t scenario);

/// @brief The zero alignment set the wizards pass as `alignmentPath` so that no alignment file next to the
/// recording (nor the dissertation's published fallback) is applied: a JSON file in the temp folder, written once.
/// @throws engine::InputError when it cannot be written
std::string zeroAlignmentFile();

}  // namespace rimu::gui
