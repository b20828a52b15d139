// SPDX-License-Identifier: Apache-2.0
#include "gui/MainWindow.hpp"

#include "devices/acquire/LabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "gui/AttitudePanel.hpp"
#include "gui/DevicesPanel.hpp"
#include "gui/GuiSettings.hpp"
#include "gui/LivePanel.hpp"
#include "gui/ProfileEditor.hpp"
#include "gui/ResultsView.hpp"
#include "gui/RunController.hpp"
#include "gui/SettingsDialog.hpp"
#include "gui/SimulatedLab.hpp"
#include "widgets/attitude/AttitudeView.hpp"

#ifdef RIMU_GUI_HAS_WIZARDS
#include "gui/wizards/Wizards.hpp"

#include <QWizard>
#endif

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QToolBar>

namespace rimu::gui {

MainWindow::MainWindow(const MainWindowOptions& options, QWidget* parent) : QMainWindow(parent), m_options(options) {
    setObjectName(QStringLiteral("rimuMainWindow"));
    setWindowTitle(tr("RIMU Workbench"));
    setDockNestingEnabled(true);
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
    m_sim = new SimulatedLab(options.simulationSeed, this);
    m_run = new RunController(this);
    createDocks();
    createActions();

    m_rimuStatus = new QLabel(this);
    m_rimuStatus->setObjectName(QStringLiteral("statusRimu"));
    m_jigStatus = new QLabel(this);
    m_jigStatus->setObjectName(QStringLiteral("statusJig"));
    m_runStatus = new QLabel(this);
    statusBar()->addPermanentWidget(m_runStatus, 1);
    statusBar()->addPermanentWidget(m_rimuStatus);
    statusBar()->addPermanentWidget(m_jigStatus);
    m_statusTimer.setInterval(1000);
    connect(&m_statusTimer, &QTimer::timeout, this, &MainWindow::updateStatus);
    m_statusTimer.start();

    connect(m_devices, &DevicesPanel::samplesArrived, this, &MainWindow::showLiveSamples);
    connect(m_devices, &DevicesPanel::statusMessage, this,
            [this](const QString& t) { statusBar()->showMessage(t, 5000); });
    connect(m_devices, &DevicesPanel::linkStateChanged, this, [this] { updateStatus(); });
    connect(m_run, &RunController::samplesArrived, this, &MainWindow::showLiveSamples);
    connect(m_run, &RunController::referenceStarted, this, [this](double t) { m_fusion.setReferenceStart(t); });
    connect(m_run, &RunController::progress, m_profile, &ProfileEditor::setRunProgress);
    connect(m_run, &RunController::status, this, [this](const QString& t) {
        m_profile->setRunStatus(t);
        m_runStatus->setText(t);
    });
    connect(m_run, &RunController::finished, this, &MainWindow::onRunFinished);
    connect(m_profile, &ProfileEditor::runRequested, this, [this] {
        QString error;
        if (!startRun(&error)) {
            m_profile->setRunStatus(error);
        }
    });
    connect(m_profile, &ProfileEditor::abortRequested, this, &MainWindow::abortRun);
    connect(m_results, &ResultsView::statusMessage, this,
            [this](const QString& t) { statusBar()->showMessage(t, 8000); });

    std::vector<std::string> names = m_fusion.filterNames();
    m_live->setFilterNames(names);
    m_attitude->setFilterNames(names);

    resize(1280, 800);
    m_defaultState = saveState();
    restoreLayout();

    const QSettings settings;
    const QString rimuPort = settings.value(QLatin1String(settingskey::kRimuPort)).toString();
    const QString jigPort = settings.value(QLatin1String(settingskey::kJigPort)).toString();
    bool simulate = false;
    switch (options.simulation) {
        case MainWindowOptions::Simulation::Always:
            simulate = true;
            break;
        case MainWindowOptions::Simulation::Never:
            simulate = false;
            break;
        case MainWindowOptions::Simulation::Auto:
            simulate = rimuPort.isEmpty() && jigPort.isEmpty() && !hardwarePortsPresent();
            break;
    }
    if (simulate) {
        startSimulation();
    } else {
        m_devices->setPorts(rimuPort, jigPort);
    }
    updateRecentMenu();
    updateStatus();
}

MainWindow::~MainWindow() { m_run->abort(); }

void MainWindow::createDocks() {
    auto makeDock = [this](const QString& name, const QString& title, QWidget* widget) {
        auto* dock = new QDockWidget(title, this);
        dock->setObjectName(name);
        dock->setWidget(widget);
        dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                          QDockWidget::DockWidgetFloatable);
        return dock;
    };
    m_devices = new DevicesPanel(m_sim, this);
    m_profile = new ProfileEditor(this);
    m_live = new LivePanel(this);
    m_attitude = new AttitudePanel(m_options.prefer3D, this);
    m_results = new ResultsView(this);
    QDockWidget* devices = makeDock(QStringLiteral("devicesDock"), tr("Devices"), m_devices);
    QDockWidget* profile = makeDock(QStringLiteral("profileDock"), tr("Profile"), m_profile);
    QDockWidget* live = makeDock(QStringLiteral("liveDock"), tr("Live plots"), m_live);
    QDockWidget* attitude = makeDock(QStringLiteral("attitudeDock"), tr("3D attitude"), m_attitude);
    QDockWidget* results = makeDock(QStringLiteral("resultsDock"), tr("Results"), m_results);
    addDockWidget(Qt::LeftDockWidgetArea, profile);
    addDockWidget(Qt::RightDockWidgetArea, live);
    splitDockWidget(live, attitude, Qt::Horizontal);
    tabifyDockWidget(profile, devices);
    tabifyDockWidget(live, results);
    profile->raise();
    live->raise();
    resizeDocks({profile, live, attitude}, {430, 560, 290}, Qt::Horizontal);
}

QDockWidget* MainWindow::dock(const QString& objectName) const { return findChild<QDockWidget*>(objectName); }

QAction* MainWindow::action(const QString& objectName) const { return findChild<QAction*>(objectName); }

void MainWindow::createActions() {
    auto make = [this](const QString& name, const QString& text, const QKeySequence& key = QKeySequence()) {
        auto* a = new QAction(text, this);
        a->setObjectName(name);
        if (!key.isEmpty()) {
            a->setShortcut(key);
        }
        return a;
    };
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = make(QStringLiteral("actionOpen"), tr("&Open session…"), QKeySequence::Open);
    connect(open, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open session"), sessionsDirectory(),
                                                          tr("Recordings (*.rimu *.mat *.csv);;All files (*)"));
        if (!path.isEmpty()) {
            openSession(path);
        }
    });
    file->addAction(open);
    m_recentMenu = file->addMenu(tr("Recent sessions"));
    QAction* openProfile = make(QStringLiteral("actionOpenProfile"), tr("Open &profile…"), QKeySequence(tr("Ctrl+P")));
    connect(openProfile, &QAction::triggered, m_profile, &ProfileEditor::openFileDialog);
    QAction* saveProfile = make(QStringLiteral("actionSaveProfile"), tr("&Save profile…"), QKeySequence::Save);
    connect(saveProfile, &QAction::triggered, m_profile, &ProfileEditor::saveFileDialog);
    file->addAction(openProfile);
    file->addAction(saveProfile);
    file->addSeparator();
    QAction* csv = make(QStringLiteral("actionExportCsv"), tr("Export &CSV…"));
    connect(csv, &QAction::triggered, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export CSV into"));
        if (!dir.isEmpty()) {
            m_results->exportCsv(dir);
        }
    });
    QAction* mat = make(QStringLiteral("actionExportMat"), tr("Export .&mat…"));
    connect(mat, &QAction::triggered, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export .mat"), QString(), tr("MATLAB (*.mat)"));
        if (!path.isEmpty()) {
            m_results->exportMat(path);
        }
    });
    QAction* report = make(QStringLiteral("actionReport"), tr("&Report…"), QKeySequence(tr("Ctrl+Shift+R")));
    connect(report, &QAction::triggered, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Report"), QString(), tr("PDF (*.pdf);;HTML (*.html)"));
        if (!path.isEmpty()) {
            m_results->writeReport(path);
        }
    });
    file->addAction(csv);
    file->addAction(mat);
    file->addAction(report);
    file->addSeparator();
    QAction* quit = make(QStringLiteral("actionQuit"), tr("&Quit"), QKeySequence::Quit);
    connect(quit, &QAction::triggered, this, &MainWindow::close);
    file->addAction(quit);

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    QAction* start = make(QStringLiteral("actionRun"), tr("&Run profile"), QKeySequence(Qt::Key_F5));
    connect(start, &QAction::triggered, this, [this] {
        QString error;
        if (!startRun(&error)) {
            statusBar()->showMessage(error, 8000);
            m_profile->setRunStatus(error);
        }
    });
    QAction* abort = make(QStringLiteral("actionAbort"), tr("&Abort run"), QKeySequence(Qt::SHIFT | Qt::Key_F5));
    connect(abort, &QAction::triggered, this, &MainWindow::abortRun);
    QAction* stream = make(QStringLiteral("actionStream"), tr("Start RIMU &stream"), QKeySequence(Qt::Key_F6));
    connect(stream, &QAction::triggered, m_devices, &DevicesPanel::startStream);
    QAction* stop =
        make(QStringLiteral("actionStopStream"), tr("S&top RIMU stream"), QKeySequence(Qt::SHIFT | Qt::Key_F6));
    connect(stop, &QAction::triggered, m_devices, &DevicesPanel::stopStream);
    QAction* sim = make(QStringLiteral("actionSimulation"), tr("Use the &simulated lab"));
    connect(sim, &QAction::triggered, this, &MainWindow::startSimulation);
    run->addAction(start);
    run->addAction(abort);
    run->addSeparator();
    run->addAction(stream);
    run->addAction(stop);
    run->addAction(sim);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        view->addAction(d->toggleViewAction());
    }
    view->addSeparator();
    QAction* pause = make(QStringLiteral("actionPause"), tr("&Pause live plots"));
    pause->setCheckable(true);
    pause->setToolTip(tr("F8 in the live plots"));
    connect(pause, &QAction::toggled, m_live, &LivePanel::setPaused);
    connect(m_live, &LivePanel::pausedChanged, pause, &QAction::setChecked);
    view->addAction(pause);
    QAction* resetLayoutAction = make(QStringLiteral("actionResetLayout"), tr("Reset &layout"));
    connect(resetLayoutAction, &QAction::triggered, this, &MainWindow::resetLayout);
    view->addAction(resetLayoutAction);
    QMenu* palette = view->addMenu(tr("Pa&lette"));
    for (const auto& [name, text] : {std::pair<QString, QString>{QStringLiteral("light"), tr("&Light")},
                                     std::pair<QString, QString>{QStringLiteral("dark"), tr("&Dark")}}) {
        QAction* a = make(QStringLiteral("actionPalette_%1").arg(name), text);
        const QString n = name;
        connect(a, &QAction::triggered, this, [n] {
            QSettings().setValue(QLatin1String(settingskey::kPalette), n);
            if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) {
                applyPalette(*app, paletteFromName(n));
            }
        });
        palette->addAction(a);
    }

    QMenu* wizards = menuBar()->addMenu(tr("&Wizards"));
    const std::pair<const char*, const char*> kinds[] = {{"actionWizardMag", QT_TR_NOOP("&Magnetometer calibration…")},
                                                         {"actionWizardGyro", QT_TR_NOOP("&Gyroscope calibration…")},
                                                         {"actionWizardAlign", QT_TR_NOOP("&Alignment…")},
                                                         {"actionWizardSync", QT_TR_NOOP("&Time synchronisation…")},
                                                         {"actionWizardOpt", QT_TR_NOOP("Parameter &optimisation…")}};
    for (int k = 0; k < 5; ++k) {
        QAction* a = make(QString::fromLatin1(kinds[k].first), tr(kinds[k].second));
        connect(a, &QAction::triggered, this, [this, k] { openWizard(k); });
#ifndef RIMU_GUI_HAS_WIZARDS
        a->setEnabled(false);
        a->setToolTip(tr("The wizards library is not part of this build"));
#endif
        wizards->addAction(a);
    }

    QMenu* tools = menuBar()->addMenu(tr("&Tools"));
    QAction* settingsAction = make(QStringLiteral("actionSettings"), tr("&Settings…"), QKeySequence::Preferences);
    if (settingsAction->shortcut().isEmpty()) {
        settingsAction->setShortcut(QKeySequence(tr("Ctrl+,")));
    }
    connect(settingsAction, &QAction::triggered, this, &MainWindow::openSettings);
    tools->addAction(settingsAction);

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = make(QStringLiteral("actionAbout"), tr("&About"));
    connect(about, &QAction::triggered, this, [this] {
        QMessageBox::about(this, tr("About RIMU Workbench"),
                           tr("RIMU Workbench %1\nThe 2-DoF test jig and the redundant IMU board RIMU: profiles, live "
                              "data, calibration, evaluation and reports.")
                               .arg(QCoreApplication::applicationVersion()));
    });
    help->addAction(about);

    QToolBar* bar = addToolBar(tr("Main"));
    bar->setObjectName(QStringLiteral("mainToolBar"));
    bar->addAction(open);
    bar->addSeparator();
    bar->addAction(start);
    bar->addAction(abort);
    bar->addAction(stream);
    bar->addAction(stop);
    bar->addSeparator();
    bar->addAction(pause);
    bar->addAction(settingsAction);
}

void MainWindow::updateRecentMenu() {
    m_recentMenu->clear();
    const QStringList recent = recentSessions();
    for (const QString& path : recent) {
        QAction* a = m_recentMenu->addAction(QFileInfo(path).fileName());
        a->setToolTip(path);
        connect(a, &QAction::triggered, this, [this, path] { openSession(path); });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

void MainWindow::startSimulation() {
    if (!m_sim->isRunning() && !m_sim->start()) {
        statusBar()->showMessage(m_sim->errorString(), 10000);
        return;
    }
    m_devices->disconnectRimu();
    m_devices->disconnectJig();
    m_devices->refreshPorts();
    m_devices->setPorts(m_sim->rimuPort(), m_sim->jigPort());
    m_devices->connectRimu();
    m_devices->connectJig();
    if (QSettings().value(QLatin1String(settingskey::kSimulatedStream), true).toBool()) {
        m_devices->setDurationS(600);
        m_devices->startStream();
    }
    m_runStatus->setText(tr("simulated lab: RIMU on %1, jig on %2").arg(m_sim->rimuPort(), m_sim->jigPort()));
}

void MainWindow::showLiveSamples(const std::vector<LiveSample>& samples) {
    m_liveSamples += samples.size();
    std::vector<PhysicalSample> physical;
    physical.reserve(samples.size());
    for (const LiveSample& s : samples) {
        physical.push_back(toPhysical(s));
    }
    m_live->appendSamples(physical);
    std::vector<FusionFrame> frames;
    frames.reserve(physical.size());
    m_fusion.process(physical, frames);
    m_live->appendFusion(frames);
    m_attitude->showFrames(frames);
}

bool MainWindow::startRun(QString* error) {
    QString dummy;
    QString& err = error != nullptr ? *error : dummy;
    if (m_run->isRunning()) {
        err = tr("a run is already going on");
        return false;
    }
    if (!m_profile->isRunnable()) {
        err = tr("the profile has errors; see the messages under the table");
        return false;
    }
    const QString rimu = m_devices->rimuPort();
    const QString jig = m_devices->jigPort();
    if (rimu.isEmpty() || jig.isEmpty()) {
        err = tr("choose the RIMU and the jig port in the devices panel");
        return false;
    }
    RunRequest request;
    request.profile = m_profile->profile();
    request.rimuPort = rimu;
    request.jigPort = jig;
    request.action = m_devices->action();
    request.sessionDir = sessionsDirectory();
    request.jigResetWait = !m_sim->owns(jig);
    QJsonObject params;
    for (const std::string& f : m_fusion.filterNames()) {
        auto filter = bench::createFilter(f);
        if (!filter) {
            continue;
        }
        for (const bench::ParameterInfo& p : filter->parameters()) {
            params.insert(QString::fromStdString(p.name), m_fusion.parameter(f, p.name));
        }
    }
    request.meta["live_parameters"] = QJsonDocument(params).toJson(QJsonDocument::Compact).toStdString();
    m_devices->releasePorts();
    m_fusion.reset();
    m_fusion.setProfile(devices::toJigCommands(request.profile));
    m_live->clear();
    if (!m_run->start(request, &err)) {
        m_devices->restorePorts();
        return false;
    }
    m_profile->setRunning(true);
    m_runStatus->setText(tr("running %1 → %2").arg(request.profile.name, QFileInfo(m_run->sessionPath()).fileName()));
    return true;
}

void MainWindow::abortRun() { m_run->abort(); }

void MainWindow::onRunFinished(const devices::LabRunResult& result, const QString& session) {
    m_profile->setRunning(false);
    m_profile->setRunStatus(result.message);
    m_runStatus->setText(tr("%1 — session %2").arg(result.message, QFileInfo(session).fileName()));
    if (QFileInfo::exists(session)) {
        addRecentSession(session);
        updateRecentMenu();
        if (m_options.evaluateAfterRun && result.outcome == devices::LabRunOutcome::Completed) {
            m_results->openFile(session);
        }
    }
    m_devices->restorePorts();
}

void MainWindow::openSession(const QString& path) {
    if (!QFileInfo::exists(path)) {
        statusBar()->showMessage(tr("%1 does not exist").arg(path), 8000);
        return;
    }
    addRecentSession(path);
    updateRecentMenu();
    if (QDockWidget* d = dock(QStringLiteral("resultsDock"))) {
        d->show();
        d->raise();
    }
    m_results->openFile(path);
}

void MainWindow::applyFilterParameters(const QString& filter, const QMap<QString, double>& params) {
    std::map<std::string, double> p;
    for (auto it = params.begin(); it != params.end(); ++it) {
        p[it.key().toStdString()] = it.value();
    }
    const int n = m_fusion.setParameters(filter.toStdString(), p);
    statusBar()->showMessage(tr("%1: %n parameter(s) applied to the live filter", nullptr, n).arg(filter), 8000);
}

void MainWindow::updateStatus() {
    m_liveRateHz = static_cast<double>(m_liveSamples - m_liveSamplesAtTick) * 1000.0 / m_statusTimer.interval();
    m_liveSamplesAtTick = m_liveSamples;
    if (m_run->isRunning()) {
        m_rimuStatus->setText(tr("RIMU: recording, %1 Hz").arg(m_liveRateHz, 0, 'f', 0));
        m_jigStatus->setText(tr("jig: running"));
        return;
    }
    const devices::LinkStatistics s = m_devices->rimuStatistics();
    m_rimuStatus->setText(tr("RIMU: %1, %2 Hz, %3 kB/s")
                              .arg(devices::linkStateText(m_devices->rimuState()))
                              .arg(m_liveRateHz, 0, 'f', 0)
                              .arg(s.rateBytesPerSecond / 1000.0, 0, 'f', 1));
    m_jigStatus->setText(tr("jig: %1").arg(devices::linkStateText(m_devices->jigState())));
}

QImage MainWindow::screenshot() {
    QImage image = grab().toImage();
    widgets::AttitudeView* view = m_attitude->view();
    QWidget* w = view->widget();
    if (view->is3D() && w->isVisible()) {
        const QImage frame = view->grabFrame(5000);
        if (!frame.isNull()) {
            const QPoint at = w->mapTo(this, QPoint(0, 0)) * image.devicePixelRatio();
            QPainter painter(&image);
            painter.drawImage(QRect(at, w->size() * image.devicePixelRatio()), frame);
        }
    }
    return image;
}

QString MainWindow::linkStatusText() const { return m_rimuStatus->text() + QLatin1String(" | ") + m_jigStatus->text(); }

void MainWindow::saveLayout() {
    QSettings settings;
    settings.setValue(QLatin1String(settingskey::kGeometry), saveGeometry());
    settings.setValue(QLatin1String(settingskey::kState), saveState());
}

bool MainWindow::restoreLayout() {
    const QSettings settings;
    const QByteArray geometry = settings.value(QLatin1String(settingskey::kGeometry)).toByteArray();
    const QByteArray state = settings.value(QLatin1String(settingskey::kState)).toByteArray();
    if (!geometry.isEmpty()) {
        restoreGeometry(geometry);
    }
    return !state.isEmpty() && restoreState(state);
}

void MainWindow::resetLayout() {
    for (QDockWidget* d : findChildren<QDockWidget*>()) {
        d->setFloating(false);
        d->show();
    }
    restoreState(m_defaultState);
}

void MainWindow::openSettings() {
    SettingsDialog dialog(this);
    connect(&dialog, &SettingsDialog::paletteChanged, this, [](const QString& name) {
        if (auto* app = qobject_cast<QApplication*>(QCoreApplication::instance())) {
            applyPalette(*app, paletteFromName(name));
        }
    });
    connect(&dialog, &SettingsDialog::languageChanged, this, [this](const QString& code) {
        QMessageBox::information(this, tr("Language"),
                                 tr("%1 will be used from the next start.").arg(languageDisplayName(code)));
    });
    dialog.exec();
}

void MainWindow::openWizard(int kind) {
#ifdef RIMU_GUI_HAS_WIZARDS
    WizardContext ctx;
    ctx.sessionFiles = recentSessions();
    ctx.calibrationDir = calibrationDirectory();
    ctx.applyParameters = [this](const QString& filter, const QMap<QString, double>& params) {
        applyFilterParameters(filter, params);
    };
    QWizard* wizard = createWizard(static_cast<WizardKind>(kind), ctx, this);
    if (wizard != nullptr) {
        wizard->setAttribute(Qt::WA_DeleteOnClose);
        wizard->show();
    }
#else
    (void)kind;
    statusBar()->showMessage(tr("The wizards library is not part of this build"), 8000);
#endif
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (m_run->isRunning()) {
        const auto answer = QMessageBox::question(
            this, tr("Run in progress"), tr("A run is going on. Abort it and quit? What was received is kept."));
        if (answer != QMessageBox::Yes) {
            event->ignore();
            return;
        }
        m_run->abort();
    }
    saveLayout();
    QMainWindow::closeEvent(event);
}

}  // namespace rimu::gui
