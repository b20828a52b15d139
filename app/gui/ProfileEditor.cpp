// SPDX-License-Identifier: Apache-2.0
#include "gui/ProfileEditor.hpp"

#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"
#include "gui/ProfileTableModel.hpp"

#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QShortcut>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QTableView>
#include <QTextBlock>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <qcustomplot.h>

namespace rimu::gui {

namespace {

constexpr int kIssueRowRole = Qt::UserRole + 1;
constexpr int kIssueLineRole = Qt::UserRole + 2;

QString jsonString(const QString& s) {
    const QByteArray a = QJsonDocument(QJsonArray{s}).toJson(QJsonDocument::Compact);
    return QString::fromUtf8(a.mid(1, a.size() - 2));
}

}  // namespace

QString profileAsScript(const devices::MotionProfile& profile) {
    QString out;
    if (!profile.name.isEmpty()) {
        out += QStringLiteral("name(%1);\n").arg(jsonString(profile.name));
    }
    if (!profile.notes.isEmpty()) {
        out += QStringLiteral("notes(%1);\n").arg(jsonString(profile.notes));
    }
    try {
        const QJsonObject doc = QJsonDocument::fromJson(devices::profileToJson(profile)).object();
        for (const QJsonValue& c : doc.value(QStringLiteral("commands")).toArray()) {
            out += QStringLiteral("add(%1);\n")
                       .arg(QString::fromUtf8(QJsonDocument(c.toObject()).toJson(QJsonDocument::Compact)));
        }
    } catch (const engine::InputError& e) {
        out += QStringLiteral("// %1\n").arg(QString::fromStdString(e.what()));
    }
    return out;
}

ProfileEditor::ProfileEditor(QWidget* parent) : QWidget(parent), m_model(new ProfileTableModel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);

    // Name, templates, files.
    auto* top = new QHBoxLayout;
    m_name = new QLineEdit(this);
    m_name->setPlaceholderText(tr("profile name"));
    m_templates = new QComboBox(this);
    m_templates->setObjectName(QStringLiteral("profileTemplates"));
    for (const QString& t : devices::templateNames()) {
        m_templates->addItem(t, t);
        m_templates->setItemData(m_templates->count() - 1, devices::templateDescription(t), Qt::ToolTipRole);
    }
    m_seed = new QSpinBox(this);
    m_seed->setRange(1, 1000000);
    m_seed->setPrefix(tr("seed "));
    auto* applyTemplateButton = new QPushButton(tr("Use template"), this);
    auto* open = new QPushButton(tr("Open…"), this);
    auto* save = new QPushButton(tr("Save…"), this);
    // Two rows, so that the dock stays narrow.
    auto* nameRow = new QHBoxLayout;
    nameRow->addWidget(new QLabel(tr("Name:"), this));
    nameRow->addWidget(m_name, 1);
    nameRow->addWidget(open);
    nameRow->addWidget(save);
    layout->addLayout(nameRow);
    top->addWidget(m_templates, 1);
    top->addWidget(m_seed);
    top->addWidget(applyTemplateButton);
    layout->addLayout(top);
    connect(m_name, &QLineEdit::textEdited, this, [this](const QString& text) {
        devices::MotionProfile p = m_model->profile();
        p.name = text;
        const QSignalBlocker block(m_model);
        m_model->setProfile(p);
    });
    connect(applyTemplateButton, &QPushButton::clicked, this,
            [this] { applyTemplate(m_templates->currentData().toString()); });
    connect(open, &QPushButton::clicked, this, &ProfileEditor::openFileDialog);
    connect(save, &QPushButton::clicked, this, &ProfileEditor::saveFileDialog);

    auto* splitter = new QSplitter(Qt::Vertical, this);
    layout->addWidget(splitter, 1);

    // The two views over the profile.
    m_views = new QTabWidget(splitter);
    auto* tablePage = new QWidget(m_views);
    auto* tableLayout = new QVBoxLayout(tablePage);
    tableLayout->setContentsMargins(0, 0, 0, 0);
    m_table = new QTableView(tablePage);
    m_table->setObjectName(QStringLiteral("profileTable"));
    m_table->setModel(m_model);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setEditTriggers(QAbstractItemView::AllEditTriggers);
    tableLayout->addWidget(m_table, 1);
    auto* rowButtons = new QHBoxLayout;
    auto* addMove = new QPushButton(tr("Add move"), tablePage);
    auto* addWait = new QPushButton(tr("Add wait"), tablePage);
    auto* remove = new QPushButton(tr("Remove"), tablePage);
    rowButtons->addWidget(addMove);
    rowButtons->addWidget(addWait);
    rowButtons->addWidget(remove);
    rowButtons->addStretch(1);
    tableLayout->addLayout(rowButtons);
    connect(addMove, &QPushButton::clicked, this, [this] {
        m_model->insertCommand(m_table->currentIndex().isValid() ? m_table->currentIndex().row() : -1, false);
    });
    connect(addWait, &QPushButton::clicked, this, [this] {
        m_model->insertCommand(m_table->currentIndex().isValid() ? m_table->currentIndex().row() : -1, true);
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (m_table->currentIndex().isValid()) {
            m_model->removeRows(m_table->currentIndex().row(), 1);
        }
    });
    m_views->addTab(tablePage, tr("Table"));

    auto* scriptPage = new QWidget(m_views);
    auto* scriptLayout = new QVBoxLayout(scriptPage);
    scriptLayout->setContentsMargins(0, 0, 0, 0);
    m_script = new QPlainTextEdit(scriptPage);
    m_script->setObjectName(QStringLiteral("profileScript"));
    m_script->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    m_script->setPlaceholderText(
        tr("// JavaScript: move(base°, base°/s, top°, top°/s), wait(ms), repeat(n, fn), "
           "random({preset: \"slow\"}), template(\"yaw-steps\") …"));
    scriptLayout->addWidget(m_script, 1);
    auto* scriptButtons = new QHBoxLayout;
    m_runScript = new QPushButton(tr("Apply script (Ctrl+Return)"), scriptPage);
    auto* fromTable = new QPushButton(tr("Script from table"), scriptPage);
    scriptButtons->addWidget(m_runScript);
    scriptButtons->addWidget(fromTable);
    scriptButtons->addStretch(1);
    scriptLayout->addLayout(scriptButtons);
    auto* shortcut = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), m_script);
    shortcut->setContext(Qt::WidgetShortcut);
    connect(shortcut, &QShortcut::activated, this, &ProfileEditor::runScript);
    connect(m_runScript, &QPushButton::clicked, this, &ProfileEditor::runScript);
    connect(fromTable, &QPushButton::clicked, this, [this] { m_script->setPlainText(profileAsScript(profile())); });
    m_views->addTab(scriptPage, tr("Script"));

    // Validation messages; a double click goes to the row or line.
    m_issuesList = new QListWidget(splitter);
    m_issuesList->setObjectName(QStringLiteral("profileIssues"));
    connect(m_issuesList, &QListWidget::itemActivated, this, [this](QListWidgetItem* item) {
        const int row = item->data(kIssueRowRole).toInt();
        const int line = item->data(kIssueLineRole).toInt();
        if (line > 0) {
            m_views->setCurrentIndex(1);
            markScriptLine(line);
        } else if (row >= 0) {
            m_views->setCurrentIndex(0);
            m_table->setCurrentIndex(m_model->index(row, ProfileTableModel::Kind));
            m_table->scrollTo(m_model->index(row, 0));
        }
    });

    // The preview: angles on the left axis, speeds on the right.
    auto* previewBox = new QWidget(splitter);
    auto* previewLayout = new QVBoxLayout(previewBox);
    previewLayout->setContentsMargins(0, 0, 0, 0);
    m_plot = new QCustomPlot(previewBox);
    m_plot->setMinimumHeight(160);
    m_plot->xAxis->setLabel(tr("time [s]"));
    m_plot->yAxis->setLabel(tr("angle [°]"));
    m_plot->yAxis2->setVisible(true);
    m_plot->yAxis2->setLabel(tr("speed [°/s]"));
    m_plot->legend->setVisible(true);
    m_plot->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
    const char* names[4] = {QT_TR_NOOP("base angle"), QT_TR_NOOP("top angle"), QT_TR_NOOP("base speed"),
                            QT_TR_NOOP("top speed")};
    const QColor colors[4] = {QColor(38, 110, 220), QColor(220, 50, 47), QColor(120, 170, 240), QColor(240, 140, 120)};
    for (int i = 0; i < 4; ++i) {
        QCPGraph* g = m_plot->addGraph(m_plot->xAxis, i < 2 ? m_plot->yAxis : m_plot->yAxis2);
        g->setName(tr(names[i]));
        QPen pen(colors[i]);
        if (i >= 2) {
            pen.setStyle(Qt::DashLine);
        }
        g->setPen(pen);
    }
    m_marker = new QCPItemStraightLine(m_plot);
    m_marker->setVisible(false);
    m_marker->setPen(QPen(QColor(40, 160, 60), 2));
    previewLayout->addWidget(m_plot, 1);
    m_duration = new QLabel(previewBox);
    m_duration->setObjectName(QStringLiteral("profileDuration"));
    previewLayout->addWidget(m_duration);

    // Run controls.
    auto* runBar = new QHBoxLayout;
    m_run = new QPushButton(tr("Run on the jig"), previewBox);
    m_run->setObjectName(QStringLiteral("profileRun"));
    m_abort = new QPushButton(tr("Abort"), previewBox);
    m_abort->setObjectName(QStringLiteral("profileAbort"));
    m_abort->setEnabled(false);
    m_progress = new QProgressBar(previewBox);
    m_progress->setFormat(tr("command %v of %m"));
    m_progress->setValue(0);
    m_runStatus = new QLabel(previewBox);
    m_runStatus->setWordWrap(true);
    runBar->addWidget(m_run);
    runBar->addWidget(m_abort);
    runBar->addWidget(m_progress, 1);
    previewLayout->addLayout(runBar);
    previewLayout->addWidget(m_runStatus);
    connect(m_run, &QPushButton::clicked, this, [this] {
        if (isRunnable()) {
            emit runRequested();
        }
    });
    connect(m_abort, &QPushButton::clicked, this, &ProfileEditor::abortRequested);

    splitter->addWidget(m_views);
    splitter->addWidget(m_issuesList);
    splitter->addWidget(previewBox);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 1);
    splitter->setStretchFactor(2, 2);

    connect(m_model, &ProfileTableModel::profileChanged, this, &ProfileEditor::onProfileChanged);
    connect(&m_scriptWatcher, &QFutureWatcher<devices::ScriptResult>::finished, this, &ProfileEditor::onScriptFinished);

    applyTemplate(QStringLiteral("slow"));
}

ProfileEditor::~ProfileEditor() { m_scriptWatcher.waitForFinished(); }

const devices::MotionProfile& ProfileEditor::profile() const { return m_model->profile(); }

void ProfileEditor::setProfile(const devices::MotionProfile& profile) {
    m_model->setProfile(profile);
    m_script->setPlainText(profileAsScript(profile));
}

bool ProfileEditor::loadFile(const QString& path) {
    try {
        if (path.endsWith(QLatin1String(".js"), Qt::CaseInsensitive)) {
            QFile f(path);
            if (!f.open(QIODevice::ReadOnly)) {
                throw engine::InputError(tr("%1: cannot be read: %2").arg(path, f.errorString()).toStdString());
            }
            m_script->setPlainText(QString::fromUtf8(f.readAll()));
            m_views->setCurrentIndex(1);
            runScript();
            return true;
        }
        setProfile(devices::loadProfileJson(path));
        return true;
    } catch (const engine::InputError& e) {
        m_issuesList->clear();
        m_issuesList->addItem(QString::fromStdString(e.what()));
        return false;
    }
}

bool ProfileEditor::applyTemplate(const QString& name) {
    try {
        devices::TemplateParams params;
        params.seed = static_cast<uint64_t>(m_seed->value());
        setProfile(devices::makeTemplate(name, params));
        return true;
    } catch (const engine::InputError& e) {
        m_issuesList->clear();
        m_issuesList->addItem(QString::fromStdString(e.what()));
        return false;
    }
}

void ProfileEditor::runScript() {
    if (m_scriptWatcher.isRunning()) {
        return;
    }
    m_runScript->setEnabled(false);
    m_issuesList->clear();
    m_issuesList->addItem(tr("running the script…"));
    const QString source = m_script->toPlainText();
    // Up to the script's 2 s time limit: on a worker thread (the engine is created and used there).
    m_scriptWatcher.setFuture(
        QtConcurrent::run([source] { return devices::runProfileScript(source, QStringLiteral("script")); }));
}

void ProfileEditor::onScriptFinished() {
    m_runScript->setEnabled(true);
    const devices::ScriptResult result = m_scriptWatcher.result();
    if (!result.ok()) {
        m_issues = {*result.error};
        showIssues(m_issues, tr("script"));
        markScriptLine(result.error->line);
        return;
    }
    m_model->setProfile(result.profile);
    for (const QString& line : result.log) {
        m_issuesList->addItem(tr("script: %1").arg(line));
    }
}

void ProfileEditor::markScriptLine(int line) {
    QList<QTextEdit::ExtraSelection> marks;
    if (line > 0) {
        const QTextBlock block = m_script->document()->findBlockByNumber(line - 1);
        if (block.isValid()) {
            QTextEdit::ExtraSelection sel;
            sel.format.setBackground(QColor(255, 120, 120, 110));
            sel.format.setProperty(QTextFormat::FullWidthSelection, true);
            sel.cursor = QTextCursor(block);
            marks << sel;
            m_script->setTextCursor(QTextCursor(block));
            m_script->ensureCursorVisible();
        }
    }
    m_script->setExtraSelections(marks);
}

void ProfileEditor::onProfileChanged() {
    m_issues = m_model->issues();
    if (m_name->text() != m_model->profile().name) {
        m_name->setText(m_model->profile().name);
    }
    showIssues(m_issues, QString());
    int firstLine = 0;
    for (const auto& issue : m_issues) {
        if (issue.severity == devices::IssueSeverity::Error && issue.line > 0) {
            firstLine = issue.line;
            break;
        }
    }
    markScriptLine(firstLine);
    updatePreview();
    if (!m_running) {
        m_progress->setRange(0, std::max(1, static_cast<int>(m_model->profile().commands.size())));
        m_progress->setValue(0);
    }
    m_run->setEnabled(!m_running && isRunnable());
    emit profileChanged();
}

void ProfileEditor::showIssues(const std::vector<devices::ProfileIssue>& issues, const QString& source) {
    m_issuesList->clear();
    for (const devices::ProfileIssue& issue : issues) {
        auto* item = new QListWidgetItem(issue.toString(source), m_issuesList);
        item->setData(kIssueRowRole, issue.commandIndex);
        item->setData(kIssueLineRole, issue.line);
        item->setForeground(issue.severity == devices::IssueSeverity::Error ? QColor(200, 40, 40)
                                                                            : QColor(190, 130, 0));
    }
    if (issues.empty()) {
        m_issuesList->addItem(
            tr("The profile is valid: %n command(s).", nullptr, static_cast<int>(m_model->profile().commands.size())));
    }
}

void ProfileEditor::updatePreview() {
    m_preview = devices::ProfilePreview();
    for (int i = 0; i < 4; ++i) {
        m_plot->graph(i)->data()->clear();
    }
    const devices::MotionProfile& p = m_model->profile();
    if (devices::hasErrors(m_issues) || p.commands.empty()) {
        m_duration->setText(tr("No preview: the profile has errors."));
        m_plot->replot();
        return;
    }
    try {
        devices::PreviewOptions options;
        options.rateHz = 20.0;  // enough for the eye; a 10 min profile stays at 12 000 points
        m_preview = devices::previewProfile(p, options);
    } catch (const engine::InputError& e) {
        m_duration->setText(QString::fromStdString(e.what()));
        m_plot->replot();
        return;
    }
    QVector<double> t, b, tp, bs, ts;
    for (const devices::PreviewSample& s : m_preview.samples) {
        t << s.timeS;
        b << s.baseDeg;
        tp << s.topDeg;
        bs << s.baseDps;
        ts << s.topDps;
    }
    m_plot->graph(0)->setData(t, b, true);
    m_plot->graph(1)->setData(t, tp, true);
    m_plot->graph(2)->setData(t, bs, true);
    m_plot->graph(3)->setData(t, ts, true);
    m_plot->rescaleAxes();
    m_plot->replot();
    m_duration->setText(tr("Total duration %1 s (%n command(s)); ends at base %2°, top %3°", nullptr,
                           static_cast<int>(p.commands.size()))
                            .arg(m_preview.durationS, 0, 'f', 2)
                            .arg(m_preview.endBaseDeg, 0, 'f', 2)
                            .arg(m_preview.endTopDeg, 0, 'f', 2));
}

bool ProfileEditor::isRunnable() const { return !m_model->profile().commands.empty() && !devices::hasErrors(m_issues); }

void ProfileEditor::setRunning(bool running) {
    m_running = running;
    m_run->setEnabled(!running && isRunnable());
    m_abort->setEnabled(running);
    m_table->setEnabled(!running);
    m_script->setReadOnly(running);
    if (running) {
        m_progress->setRange(0, static_cast<int>(m_model->profile().commands.size()));
        m_progress->setValue(0);
    } else {
        m_marker->setVisible(false);
        m_plot->replot();
    }
}

void ProfileEditor::setRunProgress(int command, int count) {
    m_progress->setRange(0, count);
    m_progress->setValue(std::min(command + 1, count));
    if (command >= 0 && command < count) {
        m_table->selectRow(command);
        if (static_cast<size_t>(command) < m_preview.commands.size()) {
            const double t0 = m_preview.commands[static_cast<size_t>(command)].startS;
            m_marker->point1->setCoords(t0, 0.0);
            m_marker->point2->setCoords(t0, 1.0);
            m_marker->setVisible(true);
            m_plot->replot();
        }
    }
}

void ProfileEditor::setRunStatus(const QString& text) { m_runStatus->setText(text); }

void ProfileEditor::openFileDialog() {
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open profile"), QString(), tr("Profiles (*.json *.js);;All files (*)"));
    if (!path.isEmpty()) {
        loadFile(path);
    }
}

void ProfileEditor::saveFileDialog() {
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save profile"), m_model->profile().name + QStringLiteral(".json"), tr("Profile (*.json)"));
    if (path.isEmpty()) {
        return;
    }
    try {
        devices::saveProfileJson(m_model->profile(), path);
        setRunStatus(tr("saved %1").arg(QFileInfo(path).fileName()));
    } catch (const engine::InputError& e) {
        setRunStatus(QString::fromStdString(e.what()));
    }
}

}  // namespace rimu::gui
