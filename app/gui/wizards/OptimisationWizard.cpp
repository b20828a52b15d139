// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/OptimisationWizard.hpp"

#include "engine/Errors.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/io/Import.hpp"
#include "engine/opt/GeneticAlgorithm.hpp"
#include "engine/opt/GridSearch.hpp"
#include "engine/opt/NloptMinimize.hpp"
#include "engine/opt/OptimizationDefaults.hpp"

#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPixmap>
#include <QPushButton>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <vector>

namespace rimu::gui {

namespace {

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// The search box of the GA and NLopt (the CLI's defaults; the one-parameter filters over their grid's range).
engine::ParameterSpace searchBox(const std::string& filter) {
    if (std::optional<engine::ParameterSpace> box = engine::defaultMultiParameterBox(filter)) {
        return *box;
    }
    if (std::optional<engine::ParameterSpace> box = engine::defaultGridFilterBox(filter)) {
        return *box;
    }
    throw engine::InputError(
        rimu::gui::OptimisationWizard::tr("filter '%1' has no default search box; choose another filter or method")
            .arg(qs(filter))
            .toStdString());
}

std::string methodFor(const QString& method, const std::string& filter) {
    if (method != QLatin1String("auto")) {
        return method.toStdString();
    }
    if (!engine::defaultGridParameter(filter).empty()) {
        return "grid";
    }
    return filter == "mekf" ? "ga" : "nlopt";
}

using Prepared = std::vector<std::unique_ptr<engine::JigEvaluation>>;

/// Mean of the metric over a set at `overrides`; NaN when the filter rejects a value (a divergent point).
double meanMetric(const Prepared& set, const std::string& filter, const engine::ParameterSet& overrides, bool rmse) {
    std::vector<const engine::JigEvaluation*> runs;
    runs.reserve(set.size());
    for (const auto& e : set) {
        runs.push_back(e.get());
    }
    return engine::meanJigCost(runs, filter, overrides, rmse ? engine::JigCost::Rmse : engine::JigCost::Kte);
}

QString paramsText(const OptimisationRow& row) {
    QStringList parts;
    for (size_t k = 0; k < row.names.size() && k < row.result.best.size(); ++k) {
        parts << QStringLiteral("%1 = %2").arg(qs(row.names[k])).arg(row.result.best[k], 0, 'g', 6);
    }
    return parts.join(QStringLiteral(", "));
}

QString degrees(double v) { return std::isfinite(v) ? QString::number(v, 'f', 4) : QStringLiteral("—"); }

const QColor kPalette[] = {QColor(0x1f, 0x77, 0xb4), QColor(0xff, 0x7f, 0x0e), QColor(0x2c, 0xa0, 0x2c),
                           QColor(0xd6, 0x27, 0x28), QColor(0x94, 0x67, 0xbd), QColor(0x8c, 0x56, 0x4b),
                           QColor(0xe3, 0x77, 0xc2), QColor(0x7f, 0x7f, 0x7f), QColor(0xbc, 0xbd, 0x22)};

QColor paletteColour(size_t i) { return kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))]; }

}  // namespace

OptimisationOutcome runOptimisation(const OptimisationSettings& s, const std::atomic<bool>& cancel,
                                    const OptimisationObserver& observer) {
    QElapsedTimer clock;
    clock.start();
    if (s.training.isEmpty()) {
        throw engine::InputError(rimu::gui::OptimisationWizard::tr("no training recording chosen").toStdString());
    }
    if (s.filters.empty() || s.scenarios.empty()) {
        throw engine::InputError(
            rimu::gui::OptimisationWizard::tr("choose at least one filter and one scenario").toStdString());
    }
    const auto load = [](const QStringList& files) {
        std::vector<engine::Recording> out;
        for (const QString& f : files) {
            engine::Recording r = engine::loadRecording(f.toStdString());
            if (r.kind != engine::RecordingKind::JigRun || !r.jig) {
                throw engine::InputError(
                    rimu::gui::OptimisationWizard::tr("%1: not a jig run (no jig command list)").arg(f).toStdString());
            }
            out.push_back(std::move(r));
        }
        return out;
    };
    const std::vector<engine::Recording> training = load(s.training);
    const std::vector<engine::Recording> validation = load(s.validation);
    const std::vector<double> customGrid = s.gridSpec.trimmed().isEmpty()
                                               ? std::vector<double>{}
                                               : engine::parseColonSpec(s.gridSpec.trimmed().toStdString(), "grid");

    OptimisationOutcome outcome;
    const int jobs = static_cast<int>(s.scenarios.size() * s.filters.size());
    int job = -1;
    for (const uint8_t scenario : s.scenarios) {
        engine::JigEvalOptions options;
        options.profile = s.profile;
        options.scenario = scenario;
        options.magCalibrationPath = s.magCalibrationPath;
        Prepared train;
        Prepared valid;
        QString prepareError;
        try {
            for (const engine::Recording& r : training) {
                train.push_back(std::make_unique<engine::JigEvaluation>(r, options));
            }
            for (const engine::Recording& r : validation) {
                valid.push_back(std::make_unique<engine::JigEvaluation>(r, options));
            }
        } catch (const engine::InputError& e) {
            prepareError = QString::fromUtf8(e.what());
        }
        for (const std::string& filter : s.filters) {
            ++job;
            if (cancel) {
                outcome.cancelled = true;
                break;
            }
            OptimisationRow row;
            row.filter = filter;
            row.scenario = scenario;
            row.method = methodFor(s.method, filter);
            if (!prepareError.isEmpty()) {
                row.error = prepareError;
                outcome.rows.push_back(row);
                continue;
            }
            const QString what = rimu::gui::OptimisationWizard::tr("%1 in scenario %2")
                                     .arg(qs(filter), qs(engine::scenarioName(scenario)));
            std::function<double(double)> transform = [](double v) { return v; };
            const auto costAt = [&](const std::vector<double>& x) {
                engine::ParameterSet overrides;
                for (size_t k = 0; k < row.names.size(); ++k) {
                    overrides[row.names[k]] = row.names.size() == 1 ? transform(x[k]) : x[k];
                }
                const double c = meanMetric(train, filter, overrides, s.rmseCost);
                if (observer.cost) {
                    observer.cost(job, c);
                }
                return c;
            };
            const engine::ProgressCallback progress = [&](const engine::OptimizationProgress& p) {
                if (observer.progress) {
                    observer.progress(job, jobs, what, p);
                }
            };
            try {
                if (row.method == "grid") {
                    const std::string name = engine::defaultGridParameter(filter);
                    if (name.empty()) {
                        throw engine::InputError(rimu::gui::OptimisationWizard::tr(
                                                     "the grid tunes one parameter (madgwick, mahony, cf); use "
                                                     "ga or nlopt for '%1'")
                                                     .arg(qs(filter))
                                                     .toStdString());
                    }
                    row.names = {name};
                    std::vector<double> values = customGrid;
                    if (values.empty()) {
                        values = engine::dissertationGridValues();
                        if (name == "cf.crossover") {
                            transform = [](double i) { return engine::dissertationCfCrossover(i); };
                        }
                    }
                    row.result =
                        engine::gridSearch({engine::GridAxis{name, values}}, costAt, s.threads, progress, &cancel);
                    // Report the parameter the filter ran with.
                    for (auto& point : row.result.curve) {
                        point.first[0] = transform(point.first[0]);
                    }
                    if (!row.result.best.empty()) {
                        row.result.best[0] = transform(row.result.best[0]);
                    }
                    transform = [](double v) { return v; };
                } else if (row.method == "ga" || row.method == "nlopt") {
                    const engine::ParameterSpace space = searchBox(filter);
                    row.names = space.names;
                    if (row.method == "ga") {
                        engine::GaOptions ga;
                        ga.population = s.population;
                        ga.generations = s.generations;
                        ga.seed = s.seed;
                        ga.threads = s.threads;
                        row.result = engine::geneticAlgorithm(space, costAt, ga, progress, &cancel);
                    } else {
                        engine::NloptOptions nl;
                        nl.maxEvaluations = s.maxEvaluations;
                        nl.seed = s.seed;
                        nl.logScale =
                            std::all_of(space.lower.begin(), space.lower.end(), [](double v) { return v > 0.0; });
                        row.result = engine::nloptMinimize(space, costAt, nl, progress, &cancel);
                    }
                } else {
                    throw engine::InputError(rimu::gui::OptimisationWizard::tr("method '%1' is not grid, ga or nlopt")
                                                 .arg(qs(row.method))
                                                 .toStdString());
                }
            } catch (const engine::InputError& e) {
                row.error = QString::fromUtf8(e.what());
            }
            outcome.evaluations += row.result.evaluations;
            if (!row.result.best.empty()) {
                engine::ParameterSet best;
                for (size_t k = 0; k < row.names.size(); ++k) {
                    best[row.names[k]] = row.result.best[k];
                }
                row.trainingKte = meanMetric(train, filter, best, false);
                row.trainingRmse = meanMetric(train, filter, best, true);
                if (!valid.empty()) {
                    row.validationKte = meanMetric(valid, filter, best, false);
                    row.validationRmse = meanMetric(valid, filter, best, true);
                }
            }
            const bool stopped = row.result.cancelled || (cancel && !row.error.isEmpty());
            outcome.rows.push_back(row);
            if (stopped) {
                outcome.cancelled = true;
                break;
            }
        }
        if (outcome.cancelled) {
            break;
        }
    }
    outcome.seconds = static_cast<double>(clock.elapsed()) / 1000.0;
    return outcome;
}

// ---------------------------------------------------------------------------------------------------------------

namespace {

QListWidgetItem* addChecked(QListWidget* list, const QString& text, const QVariant& data, bool checked) {
    auto* item = new QListWidgetItem(text, list);
    item->setData(Qt::UserRole, data);
    item->setFlags(item->flags() | Qt::ItemIsUserCheckable);
    item->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
    return item;
}

QStringList checkedFiles(const QListWidget* list) {
    QStringList out;
    for (int i = 0; i < list->count(); ++i) {
        if (list->item(i)->checkState() == Qt::Checked) {
            out << list->item(i)->data(Qt::UserRole).toString();
        }
    }
    return out;
}

/// A list of files with Add… and Remove buttons.
QWidget* fileListBox(const QString& title, QListWidget* list, QWidget* parent) {
    auto* box = new QGroupBox(title, parent);
    auto* layout = new QVBoxLayout(box);
    layout->addWidget(list);
    auto* buttons = new QHBoxLayout;
    auto* add = new QPushButton(rimu::gui::OptimisationWizard::tr("Add…"), box);
    auto* remove = new QPushButton(rimu::gui::OptimisationWizard::tr("Remove"), box);
    buttons->addWidget(add);
    buttons->addWidget(remove);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    QObject::connect(add, &QPushButton::clicked, list, [list] {
        const QStringList files = QFileDialog::getOpenFileNames(
            list, rimu::gui::OptimisationWizard::tr("Add recordings"), QDir::homePath(),
            rimu::gui::OptimisationWizard::tr("Recordings (*.rimu *.mat *.csv);;All files (*)"));
        for (const QString& f : files) {
            addChecked(list, QDir::toNativeSeparators(f), f, true);
        }
    });
    QObject::connect(remove, &QPushButton::clicked, list, [list] { delete list->currentItem(); });
    return box;
}

}  // namespace

OptimisationDataPage::OptimisationDataPage(const WizardContext& ctx, QWidget* parent) : QWizardPage(parent) {
    setTitle(tr("Parameter optimisation: data"));
    setSubTitle(
        tr("Tune on the training sessions, check on the validation sessions; every checked filter in every "
           "checked scenario."));
    auto* grid = new QGridLayout(this);
    m_training = new QListWidget(this);
    m_training->setObjectName(QStringLiteral("trainingList"));
    m_validation = new QListWidget(this);
    m_validation->setObjectName(QStringLiteral("validationList"));
    for (const QString& f : ctx.sessionFiles) {
        addChecked(m_training, QDir::toNativeSeparators(f), f, false);
        addChecked(m_validation, QDir::toNativeSeparators(f), f, false);
    }
    grid->addWidget(fileListBox(tr("Training sessions"), m_training, this), 0, 0);
    grid->addWidget(fileListBox(tr("Validation sessions"), m_validation, this), 0, 1);

    auto* filterBox = new QGroupBox(tr("Filters"), this);
    auto* filterLayout = new QVBoxLayout(filterBox);
    m_filters = new QListWidget(filterBox);
    m_filters->setObjectName(QStringLiteral("filterList"));
    for (const std::string& f : engine::JigEvaluation::filterNames()) {
        if (f != "bno") {
            addChecked(m_filters, qs(f), qs(f), f == "madgwick" || f == "mahony" || f == "cf");
        }
    }
    filterLayout->addWidget(m_filters);
    grid->addWidget(filterBox, 1, 0);
    auto* scenarioBox = new QGroupBox(tr("Scenarios"), this);
    auto* scenarioLayout = new QVBoxLayout(scenarioBox);
    m_scenarios = new QListWidget(scenarioBox);
    m_scenarios->setObjectName(QStringLiteral("scenarioList"));
    for (uint8_t s = 1; s <= 8; ++s) {
        addChecked(m_scenarios, scenarioLabel(s), s, s == 8);
    }
    addChecked(m_scenarios, scenarioLabel(engine::kInverseVarianceScenario), engine::kInverseVarianceScenario, false);
    scenarioLayout->addWidget(m_scenarios);
    grid->addWidget(scenarioBox, 1, 1);

    auto* form = new QFormLayout;
    m_profile = new QComboBox(this);
    m_profile->setObjectName(QStringLiteral("profileCombo"));
    m_profile->addItem(tr("default (quirks fixed)"), static_cast<int>(engine::EvalProfile::Default));
    m_profile->addItem(tr("dissertation"), static_cast<int>(engine::EvalProfile::Dissertation));
    form->addRow(tr("Evaluation profile:"), m_profile);
    m_magCal = new QLineEdit(this);
    m_magCal->setObjectName(QStringLiteral("magCalEdit"));
    m_magCal->setPlaceholderText(tr("looked for next to each recording"));
    form->addRow(tr("LIS3MDL calibration:"), m_magCal);
    grid->addLayout(form, 2, 0, 1, 2);
    for (QListWidget* l : {m_training, m_filters, m_scenarios}) {
        connect(l, &QListWidget::itemChanged, this, &QWizardPage::completeChanged);
        connect(l->model(), &QAbstractItemModel::rowsInserted, this, &QWizardPage::completeChanged);
        connect(l->model(), &QAbstractItemModel::rowsRemoved, this, &QWizardPage::completeChanged);
    }
}

bool OptimisationDataPage::isComplete() const {
    const auto anyChecked = [](const QListWidget* l) {
        for (int i = 0; i < l->count(); ++i) {
            if (l->item(i)->checkState() == Qt::Checked) {
                return true;
            }
        }
        return false;
    };
    return anyChecked(m_training) && anyChecked(m_filters) && anyChecked(m_scenarios);
}

void OptimisationDataPage::addTrainingFile(const QString& path) {
    addChecked(m_training, QDir::toNativeSeparators(path), path, true);
}

void OptimisationDataPage::addValidationFile(const QString& path) {
    addChecked(m_validation, QDir::toNativeSeparators(path), path, true);
}

void OptimisationDataPage::setFilterChecked(const QString& filter, bool checked) {
    for (int i = 0; i < m_filters->count(); ++i) {
        if (m_filters->item(i)->data(Qt::UserRole).toString() == filter) {
            m_filters->item(i)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
        }
    }
}

void OptimisationDataPage::setScenarioChecked(uint8_t scenario, bool checked) {
    for (int i = 0; i < m_scenarios->count(); ++i) {
        if (m_scenarios->item(i)->data(Qt::UserRole).toInt() == scenario) {
            m_scenarios->item(i)->setCheckState(checked ? Qt::Checked : Qt::Unchecked);
        }
    }
}

void OptimisationDataPage::setProfile(engine::EvalProfile profile) {
    m_profile->setCurrentIndex(m_profile->findData(static_cast<int>(profile)));
}

void OptimisationDataPage::fill(OptimisationSettings& s) const {
    s.training = checkedFiles(m_training);
    s.validation = checkedFiles(m_validation);
    s.filters.clear();
    for (int i = 0; i < m_filters->count(); ++i) {
        if (m_filters->item(i)->checkState() == Qt::Checked) {
            s.filters.push_back(m_filters->item(i)->data(Qt::UserRole).toString().toStdString());
        }
    }
    s.scenarios.clear();
    for (int i = 0; i < m_scenarios->count(); ++i) {
        if (m_scenarios->item(i)->checkState() == Qt::Checked) {
            s.scenarios.push_back(static_cast<uint8_t>(m_scenarios->item(i)->data(Qt::UserRole).toInt()));
        }
    }
    s.profile = static_cast<engine::EvalProfile>(m_profile->currentData().toInt());
    s.magCalibrationPath = m_magCal->text().trimmed().toStdString();
}

// ---------------------------------------------------------------------------------------------------------------

OptimisationMethodPage::OptimisationMethodPage(QWidget* parent) : QWizardPage(parent) {
    setTitle(tr("Parameter optimisation: method"));
    setSubTitle(
        tr("The exhaustive grid of BruteFit.m for the one-parameter filters, the dissertation's genetic "
           "algorithm for the MEKF, or a local NLopt search."));
    auto* form = new QFormLayout(this);
    m_method = new QComboBox(this);
    m_method->setObjectName(QStringLiteral("methodCombo"));
    m_method->addItem(tr("automatic (grid for Madgwick, Mahony, CF; GA for the MEKF; NLopt otherwise)"),
                      QStringLiteral("auto"));
    m_method->addItem(tr("exhaustive grid"), QStringLiteral("grid"));
    m_method->addItem(tr("genetic algorithm"), QStringLiteral("ga"));
    m_method->addItem(tr("NLopt (Subplex)"), QStringLiteral("nlopt"));
    form->addRow(tr("Method:"), m_method);
    m_grid = new QLineEdit(this);
    m_grid->setObjectName(QStringLiteral("gridEdit"));
    m_grid->setPlaceholderText(tr("0.01:0.01:3 (the dissertation's; CF crossover i/3 − 0.001)"));
    form->addRow(tr("Grid FROM:STEP:TO:"), m_grid);
    const auto spin = [this](const QString& name, int lo, int hi, int value) {
        auto* s = new QSpinBox(this);
        s->setObjectName(name);
        s->setRange(lo, hi);
        s->setValue(value);
        return s;
    };
    m_population = spin(QStringLiteral("populationSpin"), 2, 1000, 40);
    form->addRow(tr("GA population:"), m_population);
    m_generations = spin(QStringLiteral("generationsSpin"), 0, 1000, 20);
    form->addRow(tr("GA generations:"), m_generations);
    m_seed = spin(QStringLiteral("seedSpin"), 0, 1000000000, 1);
    form->addRow(tr("Seed (GA, NLopt):"), m_seed);
    m_maxEvaluations = spin(QStringLiteral("maxEvaluationsSpin"), 1, 1000000, 500);
    form->addRow(tr("NLopt evaluations:"), m_maxEvaluations);
    m_threads = spin(QStringLiteral("threadsSpin"), 0, 256, 0);
    m_threads->setSpecialValueText(tr("all cores"));
    form->addRow(tr("Threads:"), m_threads);
    m_cost = new QComboBox(this);
    m_cost->setObjectName(QStringLiteral("costCombo"));
    m_cost->addItem(tr("mean KTE of the three axes"), false);
    m_cost->addItem(tr("mean RMSE of the three axes"), true);
    form->addRow(tr("Cost:"), m_cost);
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("problemLabel"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #c0392b;"));
    form->addRow(m_problem);
}

bool OptimisationMethodPage::validatePage() {
    m_problem->clear();
    if (!m_grid->text().trimmed().isEmpty()) {
        try {
            engine::parseColonSpec(m_grid->text().trimmed().toStdString(), "grid");
        } catch (const engine::InputError& e) {
            m_problem->setText(QString::fromUtf8(e.what()));
            return false;
        }
    }
    return true;
}

void OptimisationMethodPage::setMethod(const QString& method) {
    m_method->setCurrentIndex(std::max(0, m_method->findData(method)));
}

void OptimisationMethodPage::setGridSpec(const QString& spec) { m_grid->setText(spec); }

void OptimisationMethodPage::setGa(int population, int generations) {
    m_population->setValue(population);
    m_generations->setValue(generations);
}

void OptimisationMethodPage::fill(OptimisationSettings& s) const {
    s.method = m_method->currentData().toString();
    s.gridSpec = m_grid->text().trimmed();
    s.population = m_population->value();
    s.generations = m_generations->value();
    s.seed = static_cast<uint32_t>(m_seed->value());
    s.maxEvaluations = m_maxEvaluations->value();
    s.threads = m_threads->value();
    s.rmseCost = m_cost->currentData().toBool();
}

// ---------------------------------------------------------------------------------------------------------------

struct OptimisationRunPage::LiveBuffer {
    std::mutex mutex;
    std::vector<std::pair<int, double>> points;  // (job, cost), in completion order
};

OptimisationRunPage::OptimisationRunPage(OptimisationDataPage* dataPage, OptimisationMethodPage* methodPage,
                                         QWidget* parent)
    : ComputePage(parent), m_data(dataPage), m_method(methodPage) {
    setTitle(tr("Parameter optimisation: running"));
    setSubTitle(
        tr("Every evaluation's cost as it arrives and the best so far; Cancel stops the search and keeps "
           "the best point found."));
    m_best = makeValueLabel(QStringLiteral("bestLabel"), this);
    m_live = makePlot(QStringLiteral("liveCostPlot"), this);
    m_live->xAxis->setLabel(tr("evaluation"));
    m_live->yAxis->setLabel(tr("cost, °"));
    m_live->legend->setVisible(true);
    QCPGraph* cost = m_live->addGraph();
    cost->setName(tr("cost"));
    cost->setLineStyle(QCPGraph::lsNone);
    cost->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, QColor(0x7f, 0x8c, 0x8d), 3));
    QCPGraph* best = m_live->addGraph();
    best->setName(tr("best so far"));
    best->setPen(QPen(QColor(0xc0, 0x39, 0x2b), 2.0));
    best->setLineStyle(QCPGraph::lsStepLeft);
    // The live area sits above the results area of the base page, visible while running.
    auto* layout = qobject_cast<QVBoxLayout*>(this->layout());
    layout->insertWidget(1, m_best);
    layout->insertWidget(2, m_live, 1);
    m_timer = new QTimer(this);
    m_timer->setInterval(100);  // 10 Hz: smooth enough, and a replot per evaluation would load the GUI thread
    connect(m_timer, &QTimer::timeout, this, &OptimisationRunPage::drain);
}

OptimisationRunPage::~OptimisationRunPage() {
    runner().abandon();
    runner().wait();
}

void OptimisationRunPage::clearResults() {
    m_outcome = OptimisationOutcome();
    m_liveCount = 0;
    m_liveJob = -1;
    m_bestSoFar = std::numeric_limits<double>::infinity();
    m_live->graph(0)->data()->clear();
    m_live->graph(1)->data()->clear();
    m_live->replot();
    m_best->clear();
}

void OptimisationRunPage::begin() {
    m_settings = OptimisationSettings();
    m_data->fill(m_settings);
    m_method->fill(m_settings);
    auto buffer = std::make_shared<LiveBuffer>();
    m_buffer = buffer;
    auto out = std::make_shared<OptimisationOutcome>();
    const OptimisationSettings settings = m_settings;
    setStatus(tr("Preparing %1 training and %2 validation sessions…")
                  .arg(settings.training.size())
                  .arg(settings.validation.size()));
    m_timer->start();
    runTask(
        [settings, buffer, out](const std::atomic<bool>& cancel, const TaskRunner::Progress& progress) {
            OptimisationObserver observer;
            observer.progress = [&progress](int job, int jobs, const QString& what,
                                            const engine::OptimizationProgress& p) {
                const double fraction = p.total > 0 ? std::min(1.0, static_cast<double>(p.evaluations) / p.total) : 0.0;
                const int done = static_cast<int>(1000.0 * (job + fraction) / std::max(1, jobs));
                progress(done, 1000,
                         rimu::gui::OptimisationWizard::tr("%1: %2 of %3 evaluations, best %4°")
                             .arg(what)
                             .arg(p.evaluations)
                             .arg(p.total)
                             .arg(p.bestCost, 0, 'f', 4));
            };
            observer.cost = [buffer](int job, double cost) {
                const std::lock_guard<std::mutex> lock(buffer->mutex);
                buffer->points.emplace_back(job, cost);
            };
            *out = runOptimisation(settings, cancel, observer);
        },
        [this, out] {
            drain();
            m_timer->stop();
            m_outcome = std::move(*out);
        });
}

void OptimisationRunPage::drain() {
    if (!m_buffer) {
        return;
    }
    std::vector<std::pair<int, double>> points;
    {
        const std::lock_guard<std::mutex> lock(m_buffer->mutex);
        points.swap(m_buffer->points);
    }
    if (points.empty()) {
        return;
    }
    const size_t filters = std::max<size_t>(1, m_settings.filters.size());
    for (const auto& [job, cost] : points) {
        if (job != m_liveJob) {  // a new filter or scenario: a new curve
            m_liveJob = job;
            m_liveCount = 0;
            m_bestSoFar = std::numeric_limits<double>::infinity();
            m_live->graph(0)->data()->clear();
            m_live->graph(1)->data()->clear();
        }
        ++m_liveCount;
        if (std::isfinite(cost)) {
            m_live->graph(0)->addData(m_liveCount, cost);
            m_bestSoFar = std::min(m_bestSoFar, cost);
        }
        if (std::isfinite(m_bestSoFar)) {
            m_live->graph(1)->addData(m_liveCount, m_bestSoFar);
        }
    }
    const auto job = static_cast<size_t>(m_liveJob);
    const std::string& filter = m_settings.filters[job % filters];
    const uint8_t scenario = m_settings.scenarios[std::min(job / filters, m_settings.scenarios.size() - 1)];
    m_best->setText(tr("Best so far: %1° (%2 in scenario %3, %4 evaluations)")
                        .arg(m_bestSoFar, 0, 'f', 4)
                        .arg(qs(filter), qs(engine::scenarioName(scenario)))
                        .arg(m_liveCount));
    m_live->rescaleAxes();
    m_live->replot();
}

void OptimisationRunPage::showResults() {
    setStatus(m_outcome.cancelled
                  ? tr("Cancelled after %1 evaluations (%2 s); the best points so far are kept.")
                        .arg(m_outcome.evaluations)
                        .arg(m_outcome.seconds, 0, 'f', 1)
                  : tr("Done: %1 evaluations in %2 s.").arg(m_outcome.evaluations).arg(m_outcome.seconds, 0, 'f', 1));
}

// ---------------------------------------------------------------------------------------------------------------

OptimisationResultPage::OptimisationResultPage(const WizardContext& ctx, OptimisationRunPage* run, QWidget* parent)
    : QWizardPage(parent), m_ctx(ctx), m_run(run) {
    setTitle(tr("Parameter optimisation: results"));
    setSubTitle(
        tr("Best parameter and errors per scenario and filter (Table 5 of the dissertation), and the cost "
           "against the parameter."));
    setFinalPage(true);
    auto* layout = new QVBoxLayout(this);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("summaryLabel"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    m_table = makeTable(
        QStringLiteral("resultTable"),
        {tr("scenario"), tr("filter"), tr("method"), tr("best parameters"), tr("training KTE, °"),
         tr("training RMSE, °"), tr("validation KTE, °"), tr("validation RMSE, °"), tr("evaluations"), tr("note")},
        this);
    layout->addWidget(m_table, 1);
    auto* plots = new QHBoxLayout;
    m_curves = makePlot(QStringLiteral("kteCurvePlot"), this);
    m_curves->xAxis->setLabel(tr("parameter value"));
    m_curves->yAxis->setLabel(tr("mean KTE over the training sessions, °"));
    m_curves->legend->setVisible(true);
    m_convergence = makePlot(QStringLiteral("convergencePlot"), this);
    m_convergence->xAxis->setLabel(tr("generation (GA) / evaluation (NLopt)"));
    m_convergence->yAxis->setLabel(tr("best cost, °"));
    m_convergence->legend->setVisible(true);
    plots->addWidget(m_curves);
    plots->addWidget(m_convergence);
    layout->addLayout(plots, 2);
    auto* applyRow = new QHBoxLayout;
    m_apply = new QPushButton(tr("Apply to live filters"), this);
    m_apply->setObjectName(QStringLiteral("applyButton"));
    m_applied = new QLabel(this);
    m_applied->setObjectName(QStringLiteral("appliedLabel"));
    applyRow->addWidget(m_apply);
    applyRow->addWidget(m_applied, 1);
    layout->addLayout(applyRow);
    connect(m_apply, &QPushButton::clicked, this, &OptimisationResultPage::applySelected);
    connect(m_table, &QTableWidget::itemSelectionChanged, this, [this] {
        const int row = selectedRow();
        const auto& rows = m_run->outcome().rows;
        m_apply->setEnabled(static_cast<bool>(m_ctx.applyParameters) && row >= 0 &&
                            static_cast<size_t>(row) < rows.size() &&
                            !rows[static_cast<size_t>(row)].result.best.empty());
    });
}

void OptimisationResultPage::initializePage() {
    const OptimisationOutcome& o = m_run->outcome();
    const OptimisationSettings& s = m_run->settings();
    m_summary->setText(tr("%1 evaluations in %2 s%3; profile %4; training: %5; validation: %6.")
                           .arg(o.evaluations)
                           .arg(o.seconds, 0, 'f', 1)
                           .arg(o.cancelled ? tr(" (cancelled)") : QString())
                           .arg(QString::fromLatin1(engine::profileName(s.profile)))
                           .arg(s.training.join(QStringLiteral(", ")))
                           .arg(s.validation.isEmpty() ? tr("none") : s.validation.join(QStringLiteral(", "))));
    m_table->setRowCount(0);
    m_curves->clearGraphs();
    m_convergence->clearGraphs();
    m_applied->clear();
    bool anyCurve = false;
    bool anyConvergence = false;
    for (size_t i = 0; i < o.rows.size(); ++i) {
        const OptimisationRow& r = o.rows[i];
        const int row = static_cast<int>(i);
        setCell(m_table, row, 0, qs(engine::scenarioName(r.scenario)));
        setCell(m_table, row, 1, qs(r.filter));
        setCell(m_table, row, 2, qs(r.method));
        setCell(m_table, row, 3, paramsText(r));
        setCell(m_table, row, 4, degrees(r.trainingKte));
        setCell(m_table, row, 5, degrees(r.trainingRmse));
        setCell(m_table, row, 6, degrees(r.validationKte));
        setCell(m_table, row, 7, degrees(r.validationRmse));
        setCell(m_table, row, 8, QString::number(r.result.evaluations));
        setCell(m_table, row, 9,
                !r.error.isEmpty() ? r.error
                                   : (r.result.cancelled ? tr("cancelled: best so far") : qs(r.result.stopReason)));
        const QString name = tr("%1, scenario %2").arg(qs(r.filter), qs(engine::scenarioName(r.scenario)));
        if (r.method == "grid" && r.names.size() == 1) {
            QVector<double> x;
            QVector<double> y;
            for (const auto& [params, cost] : r.result.curve) {
                if (std::isfinite(cost)) {
                    x << params[0];
                    y << cost;
                }
            }
            QCPGraph* g = m_curves->addGraph();
            g->setName(name);
            g->setPen(QPen(paletteColour(i), 1.5));
            g->setData(x, y);
            if (!r.result.best.empty()) {
                QCPGraph* best = m_curves->addGraph();
                best->removeFromLegend();
                best->setLineStyle(QCPGraph::lsNone);
                best->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, paletteColour(i), 8));
                best->setData(QVector<double>{r.result.best[0]}, QVector<double>{r.result.bestCost});
            }
            anyCurve = true;
        } else if (!r.result.curve.empty()) {
            QVector<double> x;
            QVector<double> y;
            double best = std::numeric_limits<double>::infinity();
            for (size_t k = 0; k < r.result.curve.size(); ++k) {
                if (std::isfinite(r.result.curve[k].second)) {
                    best = std::min(best, r.result.curve[k].second);
                }
                if (std::isfinite(best)) {
                    x << static_cast<double>(k);
                    y << best;
                }
            }
            QCPGraph* g = m_convergence->addGraph();
            g->setName(name);
            g->setPen(QPen(paletteColour(i), 1.5));
            g->setData(x, y);
            anyConvergence = true;
        }
    }
    m_curves->setVisible(anyCurve);
    m_convergence->setVisible(anyConvergence);
    m_curves->rescaleAxes();
    m_curves->replot();
    m_convergence->rescaleAxes();
    m_convergence->replot();
    m_apply->setEnabled(false);
    for (size_t i = 0; i < o.rows.size(); ++i) {
        if (!o.rows[i].result.best.empty()) {
            selectRow(static_cast<int>(i));
            break;
        }
    }
    if (!m_ctx.applyParameters) {
        m_apply->setToolTip(tr("No live filters to apply the parameters to."));
    }
}

int OptimisationResultPage::selectedRow() const {
    const QList<QTableWidgetItem*> items = m_table->selectedItems();
    return items.isEmpty() ? -1 : items.first()->row();
}

void OptimisationResultPage::selectRow(int row) { m_table->selectRow(row); }

void OptimisationResultPage::applySelected() {
    const int row = selectedRow();
    const auto& rows = m_run->outcome().rows;
    if (!m_ctx.applyParameters || row < 0 || static_cast<size_t>(row) >= rows.size()) {
        return;
    }
    const OptimisationRow& r = rows[static_cast<size_t>(row)];
    if (r.result.best.empty()) {
        return;
    }
    QMap<QString, double> params;
    for (size_t k = 0; k < r.names.size() && k < r.result.best.size(); ++k) {
        params.insert(qs(r.names[k]), r.result.best[k]);
    }
    m_ctx.applyParameters(qs(r.filter), params);
    m_applied->setText(tr("Applied %1 to the live %2 filter.").arg(paramsText(r), qs(r.filter)));
}

// ---------------------------------------------------------------------------------------------------------------

OptimisationWizard::OptimisationWizard(const WizardContext& ctx, QWidget* parent) : QWizard(parent) {
    setWindowTitle(tr("Parameter optimisation"));
    setObjectName(QStringLiteral("optimisationWizard"));
    m_data = new OptimisationDataPage(ctx, this);
    m_method = new OptimisationMethodPage(this);
    m_run = new OptimisationRunPage(m_data, m_method, this);
    m_result = new OptimisationResultPage(ctx, m_run, this);
    addPage(m_data);
    addPage(m_method);
    addPage(m_run);
    addPage(m_result);
    resize(1100, 780);
}

bool OptimisationWizard::saveResultScreenshot(const QString& path, const QSize& size) {
    resize(size);
    QWidget* target = currentPage() == m_result ? static_cast<QWidget*>(this) : static_cast<QWidget*>(m_result);
    if (target == m_result) {
        m_result->resize(size);
    }
    return target->grab().save(path, "PNG");
}

}  // namespace rimu::gui
