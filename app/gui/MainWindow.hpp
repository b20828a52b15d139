// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file MainWindow.hpp
/// The main window of rimu-workbench: dockable, rearrangeable panels (devices, profile editor, live plots, 3D
/// attitude, results) whose layout is saved in QSettings, menus, toolbar, keyboard shortcuts, status bar with the
/// link states and rates, recent sessions, light/dark palettes, the settings dialog and the wizards. With no
/// hardware attached (and no ports configured) it opens on the simulated lab, connected and streaming.

#include "gui/LiveFusion.hpp"
#include "gui/LiveSample.hpp"

#include <QImage>
#include <QMainWindow>
#include <QMap>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <vector>

class QAction;
class QDockWidget;
class QLabel;
class QMenu;

namespace rimu::devices {
struct LabRunResult;
}

namespace rimu::gui {

class AttitudePanel;
class DevicesPanel;
class LivePanel;
class ProfileEditor;
class ResultsView;
class RunController;
class SimulatedLab;

/// @brief Start-up choices of the main window.
struct MainWindowOptions {
    /// Whether to open on the simulated lab.
    enum class Simulation {
        Auto,    ///< when no ports are configured and no lab hardware is attached (the default)
        Always,  ///< always (tests, screenshots)
        Never,   ///< never
    };
    Simulation simulation = Simulation::Auto;  ///< Default Auto
    bool prefer3D = true;                      ///< try Qt 3D for the attitude view. Default true
    uint64_t simulationSeed = 1;               ///< seed of the simulated lab. Default 1
    bool evaluateAfterRun = true;              ///< open a finished run's session in the results view. Default true
};

/// @brief The main window.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(const MainWindowOptions& options = MainWindowOptions(), QWidget* parent = nullptr);
    ~MainWindow() override;

    /// @brief The panels.
    DevicesPanel* devicesPanel() const { return m_devices; }
    ProfileEditor* profileEditor() const { return m_profile; }
    LivePanel* livePanel() const { return m_live; }
    AttitudePanel* attitudePanel() const { return m_attitude; }
    ResultsView* resultsView() const { return m_results; }
    /// @brief The simulated lab (running or not).
    SimulatedLab* simulatedLab() const { return m_sim; }
    /// @brief The lab run controller.
    RunController* runController() const { return m_run; }
    /// @brief The live filters.
    LiveFusion& fusion() { return m_fusion; }
    /// @brief A dock by object name ("devicesDock", "profileDock", "liveDock", "attitudeDock", "resultsDock").
    QDockWidget* dock(const QString& objectName) const;
    /// @brief An action by object name (for tests and the toolbar).
    QAction* action(const QString& objectName) const;

    /// @brief Runs the profile editor's profile on the chosen ports. @return false with `error` when it cannot start
    bool startRun(QString* error = nullptr);
    /// @brief Aborts the run.
    void abortRun();
    /// @brief Opens a session or recording in the results view.
    void openSession(const QString& path);
    /// @brief Sets parameters of a live filter (the wizards' applyParameters).
    void applyFilterParameters(const QString& filter, const QMap<QString, double>& params);
    /// @brief Saves geometry and dock layout to QSettings.
    void saveLayout();
    /// @brief Restores geometry and dock layout from QSettings; false when none is stored.
    bool restoreLayout();
    /// @brief Puts the docks where they start.
    void resetLayout();
    /// @brief The status bar's link text (for tests).
    QString linkStatusText() const;
    /// @brief Shows samples in the live plots, runs the live filters on them and updates the 3D view (what a link or
    /// a run delivers; public for the live-plot measurement and tests).
    void showLiveSamples(const std::vector<LiveSample>& samples);
    /// @brief The window as an image, with the 3D view's rendered frame painted in (QWidget::grab() leaves an OpenGL
    /// window container blank).
    QImage screenshot();
    /// @brief Live samples received so far (links and runs).
    uint64_t liveSamples() const { return m_liveSamples; }

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createDocks();
    void createActions();
    void updateRecentMenu();
    void onRunFinished(const devices::LabRunResult& result, const QString& session);
    void updateStatus();
    void openSettings();
    void openWizard(int kind);
    void startSimulation();

    MainWindowOptions m_options;
    SimulatedLab* m_sim = nullptr;
    RunController* m_run = nullptr;
    DevicesPanel* m_devices = nullptr;
    ProfileEditor* m_profile = nullptr;
    LivePanel* m_live = nullptr;
    AttitudePanel* m_attitude = nullptr;
    ResultsView* m_results = nullptr;
    LiveFusion m_fusion;
    QMenu* m_recentMenu = nullptr;
    QLabel* m_rimuStatus = nullptr;
    QLabel* m_jigStatus = nullptr;
    QLabel* m_runStatus = nullptr;
    QTimer m_statusTimer;
    QByteArray m_defaultState;
    uint64_t m_liveSamples = 0;
    uint64_t m_liveSamplesAtTick = 0;
    double m_liveRateHz = 0.0;
};

}  // namespace rimu::gui
