// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfileEditor.hpp
/// The profile editor: the table view and the script view (JavaScript via devices::ProfileScript, run on a worker
/// thread) over one profile, the validation messages at the offending row or line, templates, open/save, the preview
/// plot (angle and speed vs time, devices::ProfilePreview) with the total duration, and run/abort with the live
/// progress of the current command.

#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/profile/ProfileScript.hpp"

#include <QFutureWatcher>
#include <QWidget>

#include <vector>

class QComboBox;
class QCPItemStraightLine;
class QCustomPlot;
class QLabel;
class QLineEdit;
class QListWidget;
class QPlainTextEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTabWidget;
class QTableView;

namespace rimu::gui {

class ProfileTableModel;

/// @brief The profile editor panel.
class ProfileEditor : public QWidget {
    Q_OBJECT
public:
    explicit ProfileEditor(QWidget* parent = nullptr);
    ~ProfileEditor() override;

    /// @brief The profile as edited (table and script share it).
    const devices::MotionProfile& profile() const;
    /// @brief Replaces the profile (the script view gets the equivalent script).
    void setProfile(const devices::MotionProfile& profile);
    /// @brief Loads a .json or .js file; false (and a message in the issue list) when it cannot be read.
    bool loadFile(const QString& path);
    /// @brief Builds a template (devices::makeTemplate) with the seed of the seed box.
    bool applyTemplate(const QString& name);
    /// @brief Runs the script view's text (asynchronously); the table gets its commands when it succeeds.
    void runScript();
    /// @brief True while a script runs.
    bool scriptRunning() const { return m_scriptWatcher.isRunning(); }
    /// @brief The issues of the last validation or script run.
    const std::vector<devices::ProfileIssue>& issues() const { return m_issues; }
    /// @brief True when the profile has no errors (it may be sent).
    bool isRunnable() const;
    /// @brief The preview of the current profile (duration in s).
    const devices::ProfilePreview& preview() const { return m_preview; }
    /// @brief Enables Run or Abort.
    void setRunning(bool running);
    /// @brief The jig reports command `command` of `count` (== count: the end).
    void setRunProgress(int command, int count);
    /// @brief A status line under the run buttons.
    void setRunStatus(const QString& text);

    /// @brief Child widgets, for tests and the main window.
    ProfileTableModel* model() const { return m_model; }
    QTableView* tableView() const { return m_table; }
    QPlainTextEdit* scriptEdit() const { return m_script; }
    QListWidget* issueList() const { return m_issuesList; }
    QLabel* durationLabel() const { return m_duration; }
    QProgressBar* progressBar() const { return m_progress; }
    QCustomPlot* previewPlot() const { return m_plot; }
    QTabWidget* views() const { return m_views; }

public slots:
    /// @brief Asks for a file and opens it.
    void openFileDialog();
    /// @brief Asks for a file name and saves the profile as JSON.
    void saveFileDialog();

signals:
    /// @brief The operator pressed Run (the profile is valid).
    void runRequested();
    /// @brief The operator pressed Abort.
    void abortRequested();
    /// @brief The profile changed.
    void profileChanged();

private:
    void onProfileChanged();
    void showIssues(const std::vector<devices::ProfileIssue>& issues, const QString& source);
    void updatePreview();
    void markScriptLine(int line);
    void onScriptFinished();

    ProfileTableModel* m_model = nullptr;
    QTabWidget* m_views = nullptr;
    QTableView* m_table = nullptr;
    QPlainTextEdit* m_script = nullptr;
    QListWidget* m_issuesList = nullptr;
    QLineEdit* m_name = nullptr;
    QComboBox* m_templates = nullptr;
    QSpinBox* m_seed = nullptr;
    QCustomPlot* m_plot = nullptr;
    QCPItemStraightLine* m_marker = nullptr;
    QLabel* m_duration = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_runStatus = nullptr;
    QPushButton* m_run = nullptr;
    QPushButton* m_abort = nullptr;
    QPushButton* m_runScript = nullptr;
    QFutureWatcher<devices::ScriptResult> m_scriptWatcher;
    std::vector<devices::ProfileIssue> m_issues;
    devices::ProfilePreview m_preview;
    bool m_running = false;
};

/// @brief A profile script equivalent to `profile` (name, notes and one add({...}) per command).
QString profileAsScript(const devices::MotionProfile& profile);

}  // namespace rimu::gui
