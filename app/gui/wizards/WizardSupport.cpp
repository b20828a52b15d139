// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/WizardSupport.hpp"

#include "devices/acquire/LabRun.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/sim/SimLab.hpp"
#include "devices/sim/SimServer.hpp"
#include "engine/Errors.hpp"
#include "engine/calib/Alignment.hpp"
#include "engine/eval/ScenarioInputs.hpp"

#include <QApplication>
#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFuture>
#include <QFutureWatcher>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QRadioButton>
#include <QSaveFile>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>

namespace rimu::gui {

namespace {
/// Context of the free functions' texts.
class SupportTr {
    Q_DECLARE_TR_FUNCTIONS(rimu::gui::WizardSupport)
};
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// TaskRunner

struct TaskRunner::Run {
    std::atomic<bool> cancel{false};
    QFuture<void> future;
    QString error;  // written by the worker before it returns
    bool ok = false;
    std::function<void()> onSuccess;
};

TaskRunner::TaskRunner(QObject* parent) : QObject(parent) {}

TaskRunner::~TaskRunner() {
    // The workers post progress to this object and hold references to their callers' data: let them return.
    for (const auto& run : m_pending) {
        run->cancel = true;
    }
    for (const auto& run : m_pending) {
        run->future.waitForFinished();
    }
}

void TaskRunner::start(Work work, std::function<void()> onSuccess) {
    if (m_run) {
        m_run->cancel = true;
    }
    auto run = std::make_shared<Run>();
    run->onSuccess = std::move(onSuccess);
    m_run = run;
    m_pending.push_back(run);
    const quint64 generation = ++m_generation;
    m_running = true;
    const Progress progress = [this, generation](int done, int total, const QString& text) {
        QMetaObject::invokeMethod(
            this,
            [this, generation, done, total, text] {
                if (generation == m_generation && m_running) {
                    emit progressed(done, total, text);
                }
            },
            Qt::QueuedConnection);
    };
    auto* watcher = new QFutureWatcher<void>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, run, generation] {
        watcher->deleteLater();
        m_pending.erase(std::remove(m_pending.begin(), m_pending.end(), run), m_pending.end());
        if (generation != m_generation || !m_running) {
            return;  // abandoned or superseded
        }
        m_running = false;
        m_run.reset();
        if (run->ok) {
            if (run->onSuccess) {
                run->onSuccess();
            }
            emit succeeded();
        } else {
            emit failed(run->error);
        }
    });
    run->future = QtConcurrent::run([work = std::move(work), run, progress] {
        try {
            work(run->cancel, progress);
            run->ok = true;
        } catch (const engine::InputError& e) {
            run->error = QString::fromUtf8(e.what());
        } catch (const std::exception& e) {
            run->error = tr("the computation failed: %1").arg(QString::fromUtf8(e.what()));
        } catch (...) {
            run->error = tr("the computation failed");
        }
    });
    watcher->setFuture(run->future);
}

void TaskRunner::requestCancel() {
    if (m_run) {
        m_run->cancel = true;
    }
}

void TaskRunner::abandon() {
    if (!m_running) {
        return;
    }
    requestCancel();
    m_running = false;
    m_run.reset();
    emit cancelled();
}

void TaskRunner::wait() {
    const auto pending = m_pending;
    for (const auto& run : pending) {
        run->future.waitForFinished();
    }
}

// ---------------------------------------------------------------------------------------------------------------
// LiveAcquisition

LiveAcquisition::LiveAcquisition(QObject* parent) : QObject(parent) {}

LiveAcquisition::~LiveAcquisition() {
    if (m_run && !m_run->isFinished()) {
        m_run->disconnect(this);
        m_run->abort();
    }
    m_run.reset();
    m_server.reset();
    m_lab.reset();
}

bool LiveAcquisition::isRunning() const { return m_run && !m_run->isFinished(); }

void LiveAcquisition::start(const devices::MotionProfile& profile, const LiveTarget& target,
                            const QString& sessionPath) {
    m_sessionPath = sessionPath;
    const auto failLater = [this](const QString& message) {
        QTimer::singleShot(0, this, [this, message] { emit finished(false, m_sessionPath, message); });
    };
    const std::vector<devices::ProfileIssue> issues = devices::validateProfile(profile);
    if (devices::hasErrors(issues)) {
        for (const devices::ProfileIssue& issue : issues) {
            if (issue.severity == devices::IssueSeverity::Error) {
                failLater(tr("the profile cannot run: %1").arg(issue.toString(profile.name)));
                return;
            }
        }
    }
    devices::LabRunConfig config;
    config.commands = devices::toJigCommands(profile);
    config.profileDurationS = devices::previewCommands(config.commands).durationS;
    config.profileJson = devices::profileToJson(profile).toStdString();
    config.sessionPath = sessionPath.toStdString();
    config.softwareVersion = "rimu-workbench";
    m_durationS = config.profileDurationS;
    if (target.simulated) {
        m_lab = std::make_unique<devices::sim::SimLab>(devices::sim::SimLabParams(), target.seed);
        m_server = std::make_unique<devices::sim::SimServer>();
        if (!m_server->addDevice(QStringLiteral("jig"), m_lab->jig()) ||
            !m_server->addDevice(QStringLiteral("rimu"), m_lab->rimu())) {
            failLater(tr("the simulated lab cannot start: %1").arg(m_server->errorString()));
            return;
        }
        m_server->start();
        config.rimuPort = m_server->slavePath(QStringLiteral("rimu"));
        config.jigPort = m_server->slavePath(QStringLiteral("jig"));
        config.jigResetWait = false;  // no Arduino to reset
        config.connectTimeoutMs = 10000;
    } else {
        config.rimuPort = target.rimuPort;
        config.jigPort = target.jigPort;
    }
    QDir().mkpath(QFileInfo(sessionPath).absolutePath());
    m_run = std::make_unique<devices::LabRun>(config);
    connect(m_run.get(), &devices::LabRun::progress, this, &LiveAcquisition::progress);
    connect(m_run.get(), &devices::LabRun::status, this, &LiveAcquisition::status);
    connect(m_run.get(), &devices::LabRun::finished, this, &LiveAcquisition::onFinished);
    m_run->start();
}

void LiveAcquisition::abort() {
    if (isRunning()) {
        m_run->abort();
    }
}

void LiveAcquisition::onFinished(const devices::LabRunResult& result) {
    const bool ok = result.outcome == devices::LabRunOutcome::Completed;
    QString message = result.message;
    if (ok) {
        message = tr("recorded %1 samples and %2 jig replies into %3")
                      .arg(result.samples)
                      .arg(result.replies)
                      .arg(QDir::toNativeSeparators(m_sessionPath));
    } else if (message.isEmpty()) {
        message = result.outcome == devices::LabRunOutcome::Aborted ? tr("the run was aborted") : tr("the run failed");
    }
    // The run emits from inside its own code: tear it down after it returned (a new start() may come first).
    devices::LabRun* run = m_run.release();
    devices::sim::SimServer* server = m_server.release();
    devices::sim::SimLab* lab = m_lab.release();
    QTimer::singleShot(0, qApp, [run, server, lab] {
        delete run;
        delete server;
        delete lab;
    });
    emit finished(ok, m_sessionPath, message);
}

QString newLiveSessionPath(const QString& stem) {
    const QString dir = QDir::temp().filePath(QStringLiteral("rimu-wizard-sessions"));
    QDir().mkpath(dir);
    const QString time = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss-zzz"));
    return QDir(dir).filePath(QStringLiteral("%1-%2.rimu").arg(stem, time));
}

// ---------------------------------------------------------------------------------------------------------------
// SourceSelector

SourceSelector::SourceSelector(const QString& title, const QStringList& files,
                               const devices::MotionProfile& liveProfile, const QString& liveDescription,
                               QWidget* parent)
    : QWidget(parent), m_profile(liveProfile) {
    auto* box = new QGroupBox(title, this);
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->addWidget(box);
    auto* layout = new QVBoxLayout(box);

    m_recorded = new QRadioButton(tr("Recorded session"), box);
    m_recorded->setObjectName(QStringLiteral("recordedRadio"));
    layout->addWidget(m_recorded);
    auto* fileRow = new QHBoxLayout;
    m_file = new QComboBox(box);
    m_file->setObjectName(QStringLiteral("fileCombo"));
    m_file->setEditable(true);
    m_file->setInsertPolicy(QComboBox::NoInsert);
    m_file->addItems(files);
    m_file->setMinimumContentsLength(40);
    m_file->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    m_browse = new QPushButton(tr("Browse…"), box);
    m_browse->setObjectName(QStringLiteral("browseButton"));
    fileRow->addWidget(m_file, 1);
    fileRow->addWidget(m_browse);
    layout->addLayout(fileRow);

    m_live = new QRadioButton(tr("Live run of a generated profile"), box);
    m_live->setObjectName(QStringLiteral("liveRadio"));
    layout->addWidget(m_live);
    m_liveText = new QLabel(box);
    m_liveText->setWordWrap(true);
    m_liveText->setIndent(20);
    layout->addWidget(m_liveText);
    m_realLab = new QCheckBox(tr("On the real lab (otherwise the simulated lab)"), box);
    m_realLab->setObjectName(QStringLiteral("realLabCheck"));
    auto* ports = new QFormLayout;
    m_rimuPort = new QLineEdit(box);
    m_rimuPort->setPlaceholderText(tr("/dev/ttyUSB0 or bt:RIMU"));
    m_jigPort = new QLineEdit(box);
    m_jigPort->setPlaceholderText(tr("/dev/ttyACM0"));
    ports->addRow(tr("RIMU port:"), m_rimuPort);
    ports->addRow(tr("Jig port:"), m_jigPort);
    auto* liveBox = new QVBoxLayout;
    liveBox->setContentsMargins(20, 0, 0, 0);
    liveBox->addWidget(m_realLab);
    liveBox->addLayout(ports);
    layout->addLayout(liveBox);

    auto* group = new QButtonGroup(this);
    group->addButton(m_recorded);
    group->addButton(m_live);
    m_recorded->setChecked(true);
    setLiveProfile(liveProfile, liveDescription);

    const auto update = [this] {
        const bool live = m_live->isChecked();
        m_file->setEnabled(!live);
        m_browse->setEnabled(!live);
        m_realLab->setEnabled(live);
        m_rimuPort->setEnabled(live && m_realLab->isChecked());
        m_jigPort->setEnabled(live && m_realLab->isChecked());
        emit changed();
    };
    connect(m_recorded, &QRadioButton::toggled, this, update);
    connect(m_realLab, &QCheckBox::toggled, this, update);
    connect(m_file, &QComboBox::currentTextChanged, this, [this] { emit changed(); });
    connect(m_rimuPort, &QLineEdit::textChanged, this, [this] { emit changed(); });
    connect(m_jigPort, &QLineEdit::textChanged, this, [this] { emit changed(); });
    connect(m_browse, &QPushButton::clicked, this, &SourceSelector::browse);
    update();
}

void SourceSelector::setLiveProfile(const devices::MotionProfile& profile, const QString& description) {
    m_profile = profile;
    const double duration = devices::previewProfile(profile).durationS;
    m_liveText->setText(
        tr("%1 (%2 commands, %3 s)").arg(description).arg(profile.commands.size()).arg(duration, 0, 'f', 0));
}

bool SourceSelector::isLive() const { return m_live->isChecked(); }

void SourceSelector::setLive(bool live) { (live ? m_live : m_recorded)->setChecked(true); }

QString SourceSelector::filePath() const { return m_file->currentText().trimmed(); }

void SourceSelector::setFilePath(const QString& path) {
    m_recorded->setChecked(true);
    m_file->setCurrentText(path);
}

LiveTarget SourceSelector::liveTarget() const {
    LiveTarget t;
    t.simulated = !m_realLab->isChecked();
    t.rimuPort = m_rimuPort->text().trimmed();
    t.jigPort = m_jigPort->text().trimmed();
    return t;
}

QString SourceSelector::problem() const {
    if (isLive()) {
        if (m_realLab->isChecked() &&
            (m_rimuPort->text().trimmed().isEmpty() || m_jigPort->text().trimmed().isEmpty())) {
            return tr("Enter the RIMU and the jig port for a run on the real lab.");
        }
        return {};
    }
    const QString path = filePath();
    if (path.isEmpty()) {
        return tr("Choose a recorded session.");
    }
    if (!QFileInfo::exists(path)) {
        return tr("%1: no such file.").arg(QDir::toNativeSeparators(path));
    }
    return {};
}

void SourceSelector::browse() {
    const QString start = filePath().isEmpty() ? QDir::homePath() : QFileInfo(filePath()).absolutePath();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open a recording"), start,
                                                      tr("Recordings (*.rimu *.mat *.csv);;All files (*)"));
    if (!path.isEmpty()) {
        setFilePath(path);
    }
}

// ---------------------------------------------------------------------------------------------------------------
// EvalOptionsWidget

EvalOptionsWidget::EvalOptionsWidget(engine::EvalProfile defaultProfile, uint8_t defaultScenario, QWidget* parent)
    : QWidget(parent) {
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    m_profile = new QComboBox(this);
    m_profile->setObjectName(QStringLiteral("profileCombo"));
    m_profile->addItem(tr("default (quirks fixed)"), static_cast<int>(engine::EvalProfile::Default));
    m_profile->addItem(tr("dissertation (2018 pipeline exactly)"), static_cast<int>(engine::EvalProfile::Dissertation));
    form->addRow(tr("Evaluation profile:"), m_profile);
    m_scenario = new QComboBox(this);
    m_scenario->setObjectName(QStringLiteral("scenarioCombo"));
    for (uint8_t s = 1; s <= 8; ++s) {
        m_scenario->addItem(scenarioLabel(s), s);
    }
    m_scenario->addItem(scenarioLabel(engine::kInverseVarianceScenario), engine::kInverseVarianceScenario);
    form->addRow(tr("Sensor scenario:"), m_scenario);
    auto* calRow = new QHBoxLayout;
    m_magCal = new QLineEdit(this);
    m_magCal->setObjectName(QStringLiteral("magCalEdit"));
    m_magCal->setPlaceholderText(tr("looked for next to the recording"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    calRow->addWidget(m_magCal, 1);
    calRow->addWidget(browse);
    form->addRow(tr("LIS3MDL calibration:"), calRow);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("LIS3MDL calibration"), m_magCal->text(),
                                                          tr("Calibrations (*.json *.mat *.csv);;All files (*)"));
        if (!path.isEmpty()) {
            m_magCal->setText(path);
        }
    });
    setProfile(defaultProfile);
    setScenario(defaultScenario);
}

engine::JigEvalOptions EvalOptionsWidget::options() const {
    engine::JigEvalOptions o;
    o.profile = static_cast<engine::EvalProfile>(m_profile->currentData().toInt());
    o.scenario = static_cast<uint8_t>(m_scenario->currentData().toInt());
    o.magCalibrationPath = m_magCal->text().trimmed().toStdString();
    return o;
}

void EvalOptionsWidget::setProfile(engine::EvalProfile profile) {
    m_profile->setCurrentIndex(m_profile->findData(static_cast<int>(profile)));
}

void EvalOptionsWidget::setScenario(uint8_t scenario) {
    m_scenario->setCurrentIndex(m_scenario->findData(static_cast<int>(scenario)));
}

void EvalOptionsWidget::setMagCalibration(const QString& path) { m_magCal->setText(path); }

// ---------------------------------------------------------------------------------------------------------------
// SourcePage

SourcePage::SourcePage(const QString& title, const QString& subTitle, QWidget* parent) : QWizardPage(parent) {
    setTitle(title);
    setSubTitle(subTitle);
    m_layout = new QVBoxLayout(this);
    m_form = new QFormLayout;
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problemLabel"));
    m_problem->setWordWrap(true);
    m_layout->addLayout(m_form);
    m_layout->addWidget(m_problem);
    m_layout->addStretch(1);
}

void SourcePage::addSource(SourceSelector* source) {
    source->setParent(this);
    m_layout->insertWidget(static_cast<int>(m_sources.size()), source);
    m_sources.push_back(source);
    connect(source, &SourceSelector::changed, this, &SourcePage::update);
    update();
}

void SourcePage::addRow(const QString& caption, QWidget* widget) { m_form->addRow(caption, widget); }

bool SourcePage::isComplete() const {
    return std::all_of(m_sources.begin(), m_sources.end(),
                       [](const SourceSelector* s) { return s->problem().isEmpty(); });
}

void SourcePage::update() {
    QString problem;
    for (const SourceSelector* s : m_sources) {
        if (!s->problem().isEmpty()) {
            problem = s->problem();
            break;
        }
    }
    m_problem->setText(problem);
    emit completeChanged();
}

// ---------------------------------------------------------------------------------------------------------------
// ComputePage

ComputePage::ComputePage(QWidget* parent) : QWizardPage(parent) {
    auto* layout = new QVBoxLayout(this);
    auto* statusRow = new QHBoxLayout;
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("statusLabel"));
    m_status->setWordWrap(true);
    m_progress = new QProgressBar(this);
    m_progress->setObjectName(QStringLiteral("progressBar"));
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setObjectName(QStringLiteral("cancelButton"));
    m_retry = new QPushButton(tr("Retry"), this);
    m_retry->setObjectName(QStringLiteral("retryButton"));
    statusRow->addWidget(m_status, 1);
    statusRow->addWidget(m_progress);
    statusRow->addWidget(m_cancel);
    statusRow->addWidget(m_retry);
    layout->addLayout(statusRow);
    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("errorLabel"));
    m_error->setWordWrap(true);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_error->setStyleSheet(QStringLiteral("color: #c0392b; font-weight: bold;"));
    m_error->hide();
    layout->addWidget(m_error);
    m_results = new QWidget(this);
    m_results->setObjectName(QStringLiteral("resultsArea"));
    m_resultsLayout = new QVBoxLayout(m_results);
    m_resultsLayout->setContentsMargins(0, 0, 0, 0);
    m_results->hide();
    layout->addWidget(m_results, 1);

    connect(m_cancel, &QPushButton::clicked, this, &ComputePage::cancel);
    connect(m_retry, &QPushButton::clicked, this, &ComputePage::restart);
    connect(&m_runner, &TaskRunner::progressed, this, [this](int done, int total, const QString& text) {
        m_progress->setRange(0, total > 0 ? total : 0);
        if (total > 0) {
            m_progress->setValue(done);
        }
        if (!text.isEmpty()) {
            m_status->setText(text);
        }
    });
    connect(&m_runner, &TaskRunner::succeeded, this, [this] {
        setBusy(false);
        m_done = true;
        m_progress->setRange(0, 1);
        m_progress->setValue(1);
        showResults();
        m_results->show();
        emit completeChanged();
    });
    connect(&m_runner, &TaskRunner::failed, this, &ComputePage::fail);
    connect(&m_runner, &TaskRunner::cancelled, this, [this] {
        setBusy(false);
        m_status->setText(tr("Cancelled."));
    });
    connect(&m_live, &LiveAcquisition::status, this, [this](const QString& text) { m_status->setText(text); });
    connect(&m_live, &LiveAcquisition::progress, this, [this](int command, int count) {
        m_progress->setRange(0, count);
        m_progress->setValue(command);
        m_status->setText(tr("Live run: command %1 of %2").arg(std::min(command + 1, count)).arg(count));
    });
    connect(&m_live, &LiveAcquisition::finished, this, [this](bool ok, const QString& path, const QString& message) {
        if (!ok) {
            fail(tr("Live run into %1: %2").arg(QDir::toNativeSeparators(path), message));
            return;
        }
        m_status->setText(message);
        if (m_afterLive) {
            const auto then = std::move(m_afterLive);
            m_afterLive = nullptr;
            then(path);
        }
    });
    setBusy(false);
}

ComputePage::~ComputePage() = default;

void ComputePage::initializePage() { restart(); }

void ComputePage::restart() {
    m_runner.abandon();
    m_live.abort();
    m_done = false;
    m_error->hide();
    m_error->clear();
    m_results->hide();
    clearResults();
    m_progress->setRange(0, 0);
    setBusy(true);
    emit completeChanged();
    begin();
}

void ComputePage::cleanupPage() {
    cancel();
    m_done = false;
    QWizardPage::cleanupPage();
}

bool ComputePage::isComplete() const { return m_done && acceptable(); }

bool ComputePage::isBusy() const { return m_runner.isRunning() || m_live.isRunning(); }

QString ComputePage::errorText() const { return m_error->isHidden() ? QString() : m_error->text(); }

QString ComputePage::statusText() const { return m_status->text(); }

void ComputePage::cancel() {
    m_afterLive = nullptr;
    if (m_live.isRunning()) {
        m_live.abort();
    }
    if (m_runner.isRunning()) {
        if (keepsPartialResults()) {
            m_status->setText(tr("Stopping…"));
            m_runner.requestCancel();
            return;
        }
        m_runner.abandon();
    }
    setBusy(false);
}

void ComputePage::runLive(const devices::MotionProfile& profile, const LiveTarget& target, const QString& stem,
                          std::function<void(const QString&)> then) {
    setBusy(true);
    m_afterLive = std::move(then);
    m_status->setText(tr("Starting the live run of '%1'…").arg(profile.name));
    m_live.start(profile, target, newLiveSessionPath(stem));
}

void ComputePage::runTask(TaskRunner::Work work, std::function<void()> onSuccess) {
    setBusy(true);
    m_runner.start(std::move(work), std::move(onSuccess));
}

void ComputePage::fail(const QString& message) {
    setBusy(false);
    m_done = false;
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    m_status->setText(tr("Failed."));
    showError(message);
    emit completeChanged();
}

void ComputePage::showError(const QString& message) {
    m_error->setText(message);
    m_error->show();
}

void ComputePage::setStatus(const QString& text) { m_status->setText(text); }

void ComputePage::setBusy(bool busy) {
    m_cancel->setEnabled(busy);
    m_retry->setEnabled(!busy);
    m_progress->setVisible(busy || m_done);
}

// ---------------------------------------------------------------------------------------------------------------
// Helpers

QCustomPlot* makePlot(const QString& objectName, QWidget* parent) {
    auto* plot = new QCustomPlot(parent);
    plot->setObjectName(objectName);
    plot->setMinimumHeight(180);
    plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    plot->legend->setVisible(false);
    return plot;
}

QTableWidget* makeTable(const QString& objectName, const QStringList& headers, QWidget* parent) {
    auto* table = new QTableWidget(0, static_cast<int>(headers.size()), parent);
    table->setObjectName(objectName);
    table->setHorizontalHeaderLabels(headers);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->verticalHeader()->setVisible(false);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    return table;
}

void setCell(QTableWidget* table, int row, int column, const QString& text) {
    if (table->rowCount() <= row) {
        table->setRowCount(row + 1);
    }
    auto* item = new QTableWidgetItem(text);
    bool number = false;
    text.split(QLatin1Char(' ')).constFirst().toDouble(&number);
    item->setTextAlignment(number ? (Qt::AlignRight | Qt::AlignVCenter) : (Qt::AlignLeft | Qt::AlignVCenter));
    table->setItem(row, column, item);
}

QVector<double> toQVector(const std::vector<double>& v) {
    QVector<double> out(static_cast<int>(v.size()));
    std::copy(v.begin(), v.end(), out.begin());
    return out;
}

QLabel* makeValueLabel(const QString& objectName, QWidget* parent) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    QFont f = label->font();
    f.setBold(true);
    label->setFont(f);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    return label;
}

ValueGrid::ValueGrid(QWidget* parent) : m_parent(parent), m_grid(new QGridLayout) { m_grid->setColumnStretch(1, 1); }

QLabel* ValueGrid::add(const QString& caption, const QString& objectName, bool wrap) {
    QLabel* label = makeValueLabel(objectName, m_parent);
    label->setWordWrap(wrap);
    m_grid->addWidget(new QLabel(caption, m_parent), m_row, 0);
    m_grid->addWidget(label, m_row, 1);
    ++m_row;
    return label;
}

QString ensureCalibrationDir(const QString& dir, QString* error) {
    const QString path = QDir(dir.isEmpty() ? QDir::currentPath() : dir).absolutePath();
    if (!QDir().mkpath(path)) {
        if (error != nullptr) {
            *error = SupportTr::tr("%1: cannot create the calibration folder").arg(QDir::toNativeSeparators(path));
        }
        return {};
    }
    return path;
}

QString sanitizeDeviceId(const QString& id) {
    QString out;
    for (const QChar c : id.trimmed()) {
        out += (c.isLetterOrNumber() && c.unicode() < 128) || c == QLatin1Char('-') || c == QLatin1Char('_') ||
                       c == QLatin1Char('.')
                   ? c
                   : QLatin1Char('_');
    }
    return out;
}

bool writeJsonFile(const QString& path, const QByteArray& json, QString* error) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
        if (error != nullptr) {
            *error =
                SupportTr::tr("%1: cannot write the file (%2)").arg(QDir::toNativeSeparators(path), file.errorString());
        }
        return false;
    }
    return true;
}

QString scenarioLabel(uint8_t scenario) {
    if (scenario == engine::kInverseVarianceScenario) {
        return SupportTr::tr("iv — inverse-variance weights of all sensors");
    }
    const engine::pipeline::ScenarioUse u = engine::pipeline::scenarioUse(scenario);
    const auto pick = [](bool lsm, bool bno, const QString& lsmName) {
        return lsm && bno ? SupportTr::tr("mean") : (lsm ? lsmName : QStringLiteral("BNO055"));
    };
    return SupportTr::tr("%1 — gyro %2, acc %3, mag %4")
        .arg(scenario)
        .arg(pick(u.lsmGyr, u.bnoGyr, QStringLiteral("LSM6DS33")), pick(u.lsmAcc, u.bnoAcc, QStringLiteral("LSM6DS33")),
             pick(u.lisMag, u.bnoMag, QStringLiteral("LIS3MDL")));
}

std::string zeroAlignmentFile() {
    static std::mutex mutex;
    static QString written;
    const std::lock_guard<std::mutex> lock(mutex);
    if (!written.isEmpty() && QFileInfo::exists(written)) {
        return written.toStdString();
    }
    const QString path = QDir::temp().filePath(
        QStringLiteral("rimu-wizard-zero-alignment-%1.json").arg(QCoreApplication::applicationPid()));
    QJsonObject zero;
    for (const auto& set : engine::kAlignmentPolynomialNames) {
        for (const char* name : set) {
            zero[QLatin1String(name)] = QJsonArray{0.0, 0.0, 0.0, 0.0, 0.0};
        }
    }
    QString error;
    if (!writeJsonFile(path, QJsonDocument(zero).toJson(), &error)) {
        throw engine::InputError(error.toStdString());
    }
    written = path;
    return path.toStdString();
}

}  // namespace rimu::gui
