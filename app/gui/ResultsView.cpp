// SPDX-License-Identifier: Apache-2.0
#include "gui/ResultsView.hpp"

#include "engine/Errors.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"
#include "engine/report/JigReport.hpp"
#include "engine/report/ReportRender.hpp"
#include "gui/ResultsModel.hpp"
#include "widgets/charts/ErrorBoxPlot.hpp"

#include "rimu/core/math/AngleMath.hpp"

#include <QComboBox>
#include <QCoreApplication>
#include <QDateTime>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QStandardItemModel>
#include <QTabWidget>
#include <QTableView>
#include <QTimer>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>
#include <qcustomplot.h>

#ifdef RIMU_GUI_HAS_SVG
#include <QSvgGenerator>
#endif

#include <cmath>

namespace rimu::gui {

namespace {

constexpr double kDegPerRad = 57.29577951308232;
const QColor kAxisColors[3] = {QColor(220, 50, 47), QColor(38, 160, 60), QColor(38, 110, 220)};

QString axisName(int a) {
    static const char* const names[3] = {QT_TRANSLATE_NOOP("rimu::gui::ResultsView", "yaw"),
                                         QT_TRANSLATE_NOOP("rimu::gui::ResultsView", "roll"),
                                         QT_TRANSLATE_NOOP("rimu::gui::ResultsView", "pitch")};
    return QCoreApplication::translate("rimu::gui::ResultsView", names[a]);
}

/// The whole evaluation of one recording, on a worker thread; `done` counts the filters evaluated.
EvaluationOutcome evaluateRecording(std::shared_ptr<const engine::Recording> recording, const QString& path,
                                    engine::JigEvalOptions options, std::shared_ptr<std::atomic<bool>> cancel,
                                    std::shared_ptr<std::atomic<int>> done) {
    EvaluationOutcome out;
    try {
        if (!recording) {
            recording = std::make_shared<const engine::Recording>(engine::loadRecording(path.toStdString()));
        }
        out.recording = recording;
        if (recording->kind != engine::RecordingKind::JigRun || !recording->jig) {
            out.error = ResultsView::tr(
                            "%1 is not a jig run (no jig commands): it can be exported but not evaluated "
                            "against the jig")
                            .arg(QString::fromStdString(recording->path.empty() ? recording->name : recording->path));
            return out;
        }
        auto evaluation = std::make_shared<const engine::JigEvaluation>(*recording, options);
        for (const std::string& filter : engine::JigEvaluation::filterNames()) {
            if (cancel->load()) {
                out.cancelled = true;
                break;
            }
            out.filters.push_back(evaluation->evaluate(filter, {}, true));
            done->fetch_add(1);
        }
        out.evaluation = evaluation;
    } catch (const std::exception& e) {
        out.error = QString::fromStdString(e.what());
    }
    return out;
}

}  // namespace

ResultsView::ResultsView(QWidget* parent)
    : QWidget(parent), m_model(new ResultsModel(this)), m_comparison(new QStandardItemModel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);

    auto* bar = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open…"), this);
    m_file = new QLabel(tr("no recording"), this);
    m_profile = new QComboBox(this);
    m_profile->addItem(tr("default profile"), static_cast<int>(engine::EvalProfile::Default));
    m_profile->addItem(tr("dissertation profile"), static_cast<int>(engine::EvalProfile::Dissertation));
    m_profile->setToolTip(tr("Evaluation method: the dissertation's pipeline exactly, or with its quirks fixed"));
    m_scenario = new QComboBox(this);
    for (int s = 1; s <= 8; ++s) {
        m_scenario->addItem(tr("scenario %1").arg(s), s);
    }
    m_scenario->addItem(tr("inverse variance"), static_cast<int>(engine::kInverseVarianceScenario));
    m_scenario->setCurrentIndex(0);
    m_scenario->setToolTip(
        tr("Sensor combination (scenarios 1 and 6 use the BNO055 magnetometer and need no LIS3MDL "
           "calibration)"));
    m_magCal = new QLineEdit(this);
    m_magCal->setPlaceholderText(tr("LIS3MDL calibration (optional)"));
    auto* browseCal = new QPushButton(tr("…"), this);
    m_evaluate = new QPushButton(tr("Evaluate"), this);
    m_cancel = new QPushButton(tr("Cancel"), this);
    m_cancel->setEnabled(false);
    m_progress = new QProgressBar(this);
    m_progress->setMaximumWidth(160);
    bar->addWidget(open);
    bar->addWidget(m_file, 1);
    bar->addWidget(m_profile);
    bar->addWidget(m_scenario);
    bar->addWidget(m_magCal);
    bar->addWidget(browseCal);
    bar->addWidget(m_evaluate);
    bar->addWidget(m_cancel);
    bar->addWidget(m_progress);
    layout->addLayout(bar);
    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open recording"), QString(),
                                                          tr("Recordings (*.rimu *.mat *.csv);;All files (*)"));
        if (!path.isEmpty()) {
            openFile(path);
        }
    });
    connect(browseCal, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("LIS3MDL calibration"), QString(),
                                                          tr("Calibrations (*.mat *.csv *.json);;All files (*)"));
        if (!path.isEmpty()) {
            m_magCal->setText(path);
        }
    });
    connect(m_evaluate, &QPushButton::clicked, this, &ResultsView::evaluate);
    connect(m_cancel, &QPushButton::clicked, this, &ResultsView::cancel);

    m_tabs = new QTabWidget(this);
    layout->addWidget(m_tabs, 1);
    m_table = new QTableView(m_tabs);
    m_table->setObjectName(QStringLiteral("resultsTable"));
    m_table->setModel(m_model);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_tabs->addTab(m_table, tr("Table"));

    auto* plots = new QWidget(m_tabs);
    auto* plotsLayout = new QVBoxLayout(plots);
    auto* filterBar = new QHBoxLayout;
    m_filter = new QComboBox(plots);
    filterBar->addWidget(new QLabel(tr("Filter:"), plots));
    filterBar->addWidget(m_filter);
    filterBar->addStretch(1);
    plotsLayout->addLayout(filterBar);
    m_euler = new QCustomPlot(plots);
    m_errors = new QCustomPlot(plots);
    for (QCustomPlot* p : {m_euler, m_errors}) {
        p->setInteractions(QCP::iRangeDrag | QCP::iRangeZoom);
        p->legend->setVisible(true);
        p->xAxis->setLabel(tr("time [s]"));
        p->setMinimumHeight(150);
        plotsLayout->addWidget(p, 1);
    }
    m_euler->yAxis->setLabel(tr("Euler angle [°]"));
    m_errors->yAxis->setLabel(tr("error [°]"));
    m_tabs->addTab(plots, tr("Euler and errors"));
    connect(m_filter, &QComboBox::currentIndexChanged, this, &ResultsView::showFilter);
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                if (current.isValid()) {
                    m_filter->setCurrentIndex(current.row());
                }
            });

    auto* boxPage = new QWidget(m_tabs);
    auto* boxLayout = new QVBoxLayout(boxPage);
    m_boxAxis = new QComboBox(boxPage);
    for (int a = 0; a < 3; ++a) {
        m_boxAxis->addItem(axisName(a), a);
    }
    m_box = new widgets::ErrorBoxPlot(boxPage);
    boxLayout->addWidget(m_boxAxis);
    boxLayout->addWidget(m_box, 1);
    m_tabs->addTab(boxPage, tr("Box plots"));
    connect(m_boxAxis, &QComboBox::currentIndexChanged, this, &ResultsView::updateBoxPlot);

    auto* comparison = new QTableView(m_tabs);
    comparison->setModel(m_comparison);
    m_tabs->addTab(comparison, tr("Comparison"));

    auto* exports = new QHBoxLayout;
    auto* csv = new QPushButton(tr("Export CSV…"), this);
    auto* mat = new QPushButton(tr("Export .mat…"), this);
    auto* plot = new QPushButton(tr("Save plot…"), this);
    auto* report = new QPushButton(tr("Report…"), this);
    exports->addWidget(csv);
    exports->addWidget(mat);
    exports->addWidget(plot);
    exports->addWidget(report);
    exports->addStretch(1);
    layout->addLayout(exports);
    m_notes = new QLabel(this);
    m_notes->setWordWrap(true);
    layout->addWidget(m_notes);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("resultsStatus"));
    m_status->setWordWrap(true);
    layout->addWidget(m_status);
    connect(csv, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Export CSV into"));
        if (!dir.isEmpty()) {
            exportCsv(dir);
        }
    });
    connect(mat, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Export .mat"), QString(), tr("MATLAB (*.mat)"));
        if (!path.isEmpty()) {
            exportMat(path);
        }
    });
    connect(plot, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Save plot"), QString(), tr("PNG (*.png);;PDF (*.pdf);;SVG (*.svg)"));
        if (!path.isEmpty()) {
            savePlot(path);
        }
    });
    connect(report, &QPushButton::clicked, this, [this] {
        const QString path =
            QFileDialog::getSaveFileName(this, tr("Report"), QString(), tr("PDF (*.pdf);;HTML (*.html)"));
        if (!path.isEmpty()) {
            writeReport(path);
        }
    });
    connect(&m_watcher, &QFutureWatcher<EvaluationOutcome>::finished, this, &ResultsView::onWorkFinished);
}

ResultsView::~ResultsView() {
    cancel();
    m_watcher.waitForFinished();
}

void ResultsView::setStatus(const QString& text) {
    m_status->setText(text);
    emit statusMessage(text);
}

void ResultsView::openFile(const QString& path) {
    m_path = path;
    m_file->setText(QFileInfo(path).fileName());
    startWork(nullptr, path);
}

void ResultsView::setRecording(std::shared_ptr<const engine::Recording> recording) {
    m_path = QString::fromStdString(recording->path);
    m_file->setText(QString::fromStdString(recording->name));
    startWork(std::move(recording), m_path);
}

void ResultsView::setMagCalibrationPath(const QString& path) { m_magCal->setText(path); }

void ResultsView::setOptions(engine::EvalProfile profile, uint8_t scenario) {
    m_profile->setCurrentIndex(m_profile->findData(static_cast<int>(profile)));
    m_scenario->setCurrentIndex(m_scenario->findData(static_cast<int>(scenario)));
}

void ResultsView::evaluate() {
    if (m_recording || !m_path.isEmpty()) {
        startWork(m_recording, m_path);
    }
}

void ResultsView::cancel() {
    if (m_cancelFlag) {
        m_cancelFlag->store(true);
    }
}

void ResultsView::startWork(std::shared_ptr<const engine::Recording> recording, const QString& path) {
    if (m_watcher.isRunning()) {
        setStatus(tr("an evaluation is running; cancel it first"));
        return;
    }
    engine::JigEvalOptions options;
    options.profile = static_cast<engine::EvalProfile>(m_profile->currentData().toInt());
    options.scenario = static_cast<uint8_t>(m_scenario->currentData().toInt());
    options.magCalibrationPath = m_magCal->text().trimmed().toStdString();
    m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
    auto done = std::make_shared<std::atomic<int>>(0);
    const int total = static_cast<int>(engine::JigEvaluation::filterNames().size());
    m_progress->setRange(0, total);
    m_progress->setValue(0);
    m_evaluate->setEnabled(false);
    m_cancel->setEnabled(true);
    setStatus(recording ? tr("evaluating %1…").arg(m_file->text()) : tr("loading %1…").arg(path));
    // The progress bar follows the worker's counter (no cross-thread calls into the widgets).
    auto* poll = new QTimer(this);
    connect(poll, &QTimer::timeout, this, [this, done, poll] {
        m_progress->setValue(done->load());
        if (!m_watcher.isRunning()) {
            poll->deleteLater();
        }
    });
    poll->start(100);
    m_watcher.setFuture(QtConcurrent::run(evaluateRecording, std::move(recording), path, options, m_cancelFlag, done));
}

void ResultsView::onWorkFinished() {
    EvaluationOutcome out = m_watcher.result();
    m_evaluate->setEnabled(true);
    m_cancel->setEnabled(false);
    if (out.recording) {
        m_recording = out.recording;
    }
    if (!out.error.isEmpty()) {
        setStatus(out.error);
        return;
    }
    if (out.cancelled) {
        m_progress->setValue(0);
        setStatus(tr("evaluation cancelled"));
        return;
    }
    m_evaluation = out.evaluation;
    m_progress->setValue(m_progress->maximum());
    m_model->setResults(out.filters);
    {
        const QSignalBlocker block(m_filter);
        m_filter->clear();
        for (const auto& f : out.filters) {
            m_filter->addItem(QString::fromStdString(f.filter));
        }
    }
    const int best = m_model->bestRow();
    m_filter->setCurrentIndex(std::max(best, 0));
    showFilter(m_filter->currentIndex());
    updateBoxPlot();
    QStringList notes;
    for (const std::string& n : m_evaluation->fixes()) {
        notes << QString::fromStdString(n);
    }
    for (const std::string& n : m_evaluation->notes()) {
        notes << QString::fromStdString(n);
    }
    m_notes->setText(notes.join(QLatin1Char(' ')));
    const QString name = QString::fromStdString(m_recording->name);
    addComparison(name, out.filters);
    setStatus(
        tr("%1: %n filter(s) evaluated with the %2 profile, scenario %3", nullptr, static_cast<int>(out.filters.size()))
            .arg(name, QString::fromLatin1(engine::profileName(m_evaluation->options().profile)),
                 QString::fromStdString(engine::scenarioName(m_evaluation->options().scenario))));
    emit evaluated(name);
}

void ResultsView::showFilter(int row) {
    m_euler->clearGraphs();
    m_errors->clearGraphs();
    const auto& results = m_model->results();
    if (!m_evaluation || !m_recording || row < 0 || static_cast<size_t>(row) >= results.size()) {
        m_euler->replot();
        m_errors->replot();
        return;
    }
    const engine::FilterEvaluation& r = results[static_cast<size_t>(row)];
    const std::vector<engine::Vec3>& jig = m_evaluation->jigEuler();
    const size_t n = std::min(jig.size(), r.errorsDeg.size());
    const double rate = m_recording->rateHz > 0.0 ? m_recording->rateHz : 100.0;
    QVector<double> t(static_cast<qsizetype>(n));
    for (size_t k = 0; k < n; ++k) {
        t[static_cast<qsizetype>(k)] =
            k < m_recording->time.size() ? m_recording->time[k] : static_cast<double>(k) / rate;
    }
    for (uint8_t a = 0; a < 3; ++a) {
        QVector<double> ref(static_cast<qsizetype>(n)), est(static_cast<qsizetype>(n)), err(static_cast<qsizetype>(n));
        for (size_t k = 0; k < n; ++k) {
            const double jd = jig[k][a] * kDegPerRad;
            const double e = r.errorsDeg[k][a];
            ref[static_cast<qsizetype>(k)] = jd;
            // e = angdiff(jig, estimate) = wrap(jig − estimate), so the estimate is wrap(jig − e).
            est[static_cast<qsizetype>(k)] = core::angleDifference((jd - e) / kDegPerRad, 0.0) * kDegPerRad;
            err[static_cast<qsizetype>(k)] = e;
        }
        QCPGraph* g = m_euler->addGraph();
        g->setName(tr("jig %1").arg(axisName(a)));
        g->setPen(QPen(kAxisColors[a].darker(130), 1.0, Qt::DashLine));
        g->setData(t, ref, true);
        g = m_euler->addGraph();
        g->setName(QStringLiteral("%1 %2").arg(QString::fromStdString(r.filter), axisName(a)));
        g->setPen(QPen(kAxisColors[a]));
        g->setData(t, est, true);
        g = m_errors->addGraph();
        g->setName(tr("%1 error").arg(axisName(a)));
        g->setPen(QPen(kAxisColors[a]));
        g->setData(t, err, true);
    }
    m_euler->rescaleAxes();
    m_errors->rescaleAxes();
    m_euler->replot();
    m_errors->replot();
}

void ResultsView::updateBoxPlot() {
    const int axis = std::max(m_boxAxis->currentIndex(), 0);
    QStringList categories;
    std::vector<std::vector<double>> values;
    for (const engine::FilterEvaluation& r : m_model->results()) {
        categories << QString::fromStdString(r.filter);
        std::vector<double> v;
        v.reserve(r.errorsDeg.size());
        for (size_t k = 0; k < r.errorsDeg.size(); ++k) {
            if (r.counted.empty() || (k < r.counted.size() && r.counted[k] != 0)) {
                v.push_back(r.errorsDeg[k][static_cast<uint8_t>(axis)]);
            }
        }
        values.push_back(std::move(v));
    }
    m_box->setData(categories, values, tr("°"));
}

void ResultsView::addComparison(const QString& name, const std::vector<engine::FilterEvaluation>& filters) {
    auto& row = m_sessions[name];
    for (const auto& f : filters) {
        row[f.filter] = f.metrics.meanKte;
    }
    // Rows: filters; columns: sessions; cells: mean KTE, °.
    std::vector<std::string> filterNames;
    for (const auto& [session, scores] : m_sessions) {
        for (const auto& kv : scores) {
            if (std::find(filterNames.begin(), filterNames.end(), kv.first) == filterNames.end()) {
                filterNames.push_back(kv.first);
            }
        }
    }
    m_comparison->clear();
    QStringList headers;
    for (const auto& kv : m_sessions) {
        headers << kv.first;
    }
    m_comparison->setHorizontalHeaderLabels(headers);
    QStringList rowHeaders;
    for (const std::string& f : filterNames) {
        rowHeaders << tr("%1 mean KTE °").arg(QString::fromStdString(f));
        QList<QStandardItem*> items;
        for (const auto& kv : m_sessions) {
            const auto it = kv.second.find(f);
            items << new QStandardItem(it == kv.second.end() ? QString() : QLocale().toString(it->second, 'f', 3));
        }
        m_comparison->appendRow(items);
    }
    m_comparison->setVerticalHeaderLabels(rowHeaders);
}

bool ResultsView::exportCsv(const QString& directory) {
    if (!m_recording) {
        setStatus(tr("open a recording first"));
        return false;
    }
    try {
        const auto files = engine::exportCsv(*m_recording, directory.toStdString());
        setStatus(tr("%n CSV file(s) written to %1", nullptr, static_cast<int>(files.size())).arg(directory));
        return true;
    } catch (const engine::InputError& e) {
        setStatus(QString::fromStdString(e.what()));
        return false;
    }
}

bool ResultsView::exportMat(const QString& path) {
    if (!m_recording) {
        setStatus(tr("open a recording first"));
        return false;
    }
    try {
        engine::exportMat(*m_recording, path.toStdString());
        setStatus(tr("written %1").arg(path));
        return true;
    } catch (const engine::InputError& e) {
        setStatus(QString::fromStdString(e.what()));
        return false;
    }
}

QCustomPlot* ResultsView::currentPlot() const { return m_euler; }

bool ResultsView::savePlot(const QString& path) {
    QCustomPlot* plot = currentPlot();
    const QString suffix = QFileInfo(path).suffix().toLower();
    bool ok = false;
    if (suffix == QLatin1String("png")) {
        ok = plot->savePng(path, 1200, 600);
    } else if (suffix == QLatin1String("pdf")) {
        ok = plot->savePdf(path, 1200, 600);
    } else if (suffix == QLatin1String("svg")) {
#ifdef RIMU_GUI_HAS_SVG
        QSvgGenerator svg;
        svg.setFileName(path);
        svg.setSize(QSize(1200, 600));
        svg.setViewBox(QRect(0, 0, 1200, 600));
        QCPPainter painter;
        ok = painter.begin(&svg);
        if (ok) {
            plot->toPainter(&painter, 1200, 600);
            painter.end();
        }
#else
        setStatus(tr("SVG export needs the Qt SVG module, which is not installed here; save as PNG or PDF"));
        return false;
#endif
    } else {
        setStatus(tr("%1: unknown plot format (use .png, .pdf or .svg)").arg(path));
        return false;
    }
    setStatus(ok ? tr("written %1").arg(path) : tr("%1 cannot be written").arg(path));
    return ok;
}

bool ResultsView::writeReport(const QString& path) {
    if (!m_evaluation || !m_recording) {
        setStatus(tr("evaluate a jig run first"));
        return false;
    }
    engine::ReportFormat format;
    if (!engine::reportFormatFromPath(path, format)) {
        setStatus(tr("%1: a report is .pdf or .html").arg(path));
        return false;
    }
    auto recording = m_recording;
    auto evaluation = m_evaluation;
    const std::string file = recording->path.empty() ? recording->name : recording->path;
    setStatus(tr("building the report…"));
    struct Built {
        engine::JigReport report;
        QString error;
    };
    auto* watcher = new QFutureWatcher<Built>(this);
    connect(watcher, &QFutureWatcher<Built>::finished, this, [this, watcher, path, file] {
        watcher->deleteLater();
        const Built built = watcher->result();
        if (!built.error.isEmpty()) {
            setStatus(built.error);
            return;
        }
        try {
            // The plots are widgets: rendered here on the GUI thread.
            const auto figures = engine::renderJigFigures(built.report);
            engine::ReportHeader header;
            header.title = tr("RIMU Workbench report");
            header.version = QCoreApplication::applicationVersion();
            header.date = QDateTime::currentDateTime().toString(Qt::ISODate);
            header.files << QString::fromStdString(file);
            engine::writeJigReport(path, built.report, header, figures);
            setStatus(tr("report written to %1").arg(path));
        } catch (const std::exception& e) {
            setStatus(QString::fromStdString(e.what()));
        }
    });
    watcher->setFuture(QtConcurrent::run([recording, evaluation, file] {
        Built b;
        try {
            b.report = engine::buildJigReport({engine::JigReportInput{file, recording.get(), evaluation.get()}}, {});
        } catch (const std::exception& e) {
            b.error = QString::fromStdString(e.what());
        }
        return b;
    }));
    return true;
}

}  // namespace rimu::gui
