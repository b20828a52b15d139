// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/AlignmentWizard.hpp"

#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <QComboBox>
#include <QDir>
#include <QFormLayout>
#include <QGridLayout>
#include <QJsonDocument>
#include <QLabel>
#include <QLineEdit>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <cmath>
#include <memory>

namespace rimu::gui {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

QString qs(const std::string& s) { return QString::fromStdString(s); }

/// The five estimators on one prepared run, then the poly4 fits; the notes naming the zero set are dropped.
engine::AlignmentSetFit fitRun(const QString& file, engine::JigEvalOptions options, uint8_t axis) {
    const engine::Recording recording = engine::loadRecording(file.toStdString());
    if (recording.kind != engine::RecordingKind::JigRun || !recording.jig) {
        throw engine::InputError(
            rimu::gui::AlignmentResultPage::tr("%1: not a jig run (no jig command list)").arg(file).toStdString());
    }
    // The misalignment itself is fitted: none may be applied before (not even the published fallback).
    options.alignmentPath = zeroAlignmentFile();
    const engine::JigEvaluation evaluation(recording, options);
    engine::AlignmentSetFit set = engine::fitAlignmentSet(recording, evaluation, axis);
    std::vector<std::string> kept;
    for (const std::string& n : set.notes) {
        if (n.find(options.alignmentPath) == std::string::npos) {
            kept.push_back(n);
        }
    }
    kept.push_back(rimu::gui::AlignmentResultPage::tr("no alignment polynomials applied before the fit").toStdString());
    set.notes = kept;
    return set;
}

}  // namespace

QString alignmentPath(const QString& dir, const QString& device) {
    return QDir(dir).filePath(sanitizeDeviceId(device) + QStringLiteral(".alignment.json"));
}

AlignmentResultPage::AlignmentResultPage(const WizardContext& ctx, SourcePage* source, EvalOptionsWidget* options,
                                         QComboBox* pitchProfile, QWidget* parent)
    : ComputePage(parent), m_ctx(ctx), m_source(source), m_options(options), m_pitchProfile(pitchProfile) {
    setTitle(tr("Alignment: misalignment fits"));
    setSubTitle(
        tr("Mean error of the five estimators at each rest against the jig angle, with the 4th-order fit "
           "and its 95 % prediction band (MATLAB predint)."));
    setFinalPage(true);
    auto* tabs = new QTabWidget(this);
    tabs->setObjectName(QStringLiteral("alignmentTabs"));
    const QString axes[3] = {tr("yaw error"), tr("roll error"), tr("pitch error")};
    for (int set = 0; set < 2; ++set) {
        auto* page = new QWidget(tabs);
        auto* grid = new QGridLayout(page);
        for (int a = 0; a < 3; ++a) {
            QCustomPlot* plot = makePlot(QStringLiteral("alignmentPlot_%1_%2")
                                             .arg(set == 0 ? QStringLiteral("yaw") : QStringLiteral("pitch"))
                                             .arg(a),
                                         page);
            plot->xAxis->setLabel(set == 0 ? tr("jig yaw, °") : tr("jig pitch, °"));
            plot->yAxis->setLabel(tr("%1, °").arg(axes[a]));
            grid->addWidget(plot, 0, a);
            m_plots[static_cast<size_t>(set * 3 + a)] = plot;
        }
        tabs->addTab(page, set == 0 ? tr("Yaw run") : tr("Pitch run"));
    }
    m_table = makeTable(QStringLiteral("coefficientTable"),
                        {tr("polynomial"), tr("p1 (x⁴)"), tr("p2 (x³)"), tr("p3 (x²)"), tr("p4 (x)"), tr("p5"),
                         tr("RMSE, °"), tr("R²"), tr("max band, °"), tr("points")},
                        tabs);
    tabs->addTab(m_table, tr("Coefficients (rad, ± 95 %)"));
    resultsLayout()->addWidget(tabs, 1);
    m_notes = new QLabel(this);
    m_notes->setObjectName(QStringLiteral("notesLabel"));
    m_notes->setWordWrap(true);
    resultsLayout()->addWidget(m_notes);
    auto* save = new QFormLayout;
    m_device = new QLineEdit(QStringLiteral("rimu"), this);
    m_device->setObjectName(QStringLiteral("deviceEdit"));
    save->addRow(tr("Device id:"), m_device);
    resultsLayout()->addLayout(save);
    connect(m_device, &QLineEdit::textChanged, this, [this] { refreshComplete(); });
}

void AlignmentResultPage::begin() { startSource(0, {}); }

void AlignmentResultPage::startSource(int index, std::array<QString, 2> files) {
    if (index == 2) {
        compute(files[0], files[1]);
        return;
    }
    SourceSelector* source = m_source->source(index);
    if (!source->isLive()) {
        files[static_cast<size_t>(index)] = source->filePath();
        startSource(index + 1, files);
        return;
    }
    runLive(source->liveProfile(), source->liveTarget(),
            index == 0 ? QStringLiteral("yaw-steps") : QStringLiteral("pitch-steps"),
            [this, index, files](const QString& path) mutable {
                files[static_cast<size_t>(index)] = path;
                startSource(index + 1, files);
            });
}

void AlignmentResultPage::compute(const QString& yawFile, const QString& pitchFile) {
    engine::JigEvalOptions yawOptions = m_options->options();
    engine::JigEvalOptions pitchOptions = yawOptions;
    pitchOptions.profile = static_cast<engine::EvalProfile>(m_pitchProfile->currentData().toInt());
    auto yaw = std::make_shared<engine::AlignmentSetFit>();
    auto pitch = std::make_shared<engine::AlignmentSetFit>();
    setStatus(tr("Running the five estimators on the two runs…"));
    runTask(
        [=](const std::atomic<bool>& cancel, const TaskRunner::Progress& progress) {
            progress(0, 2, rimu::gui::AlignmentResultPage::tr("Yaw run %1…").arg(yawFile));
            *yaw = fitRun(yawFile, yawOptions, 0);
            if (cancel) {
                return;
            }
            progress(1, 2, rimu::gui::AlignmentResultPage::tr("Pitch run %1…").arg(pitchFile));
            *pitch = fitRun(pitchFile, pitchOptions, 2);
            progress(2, 2, QString());
        },
        [this, yaw, pitch, yawFile, pitchFile] {
            m_yaw = std::move(*yaw);
            m_pitch = std::move(*pitch);
            m_yawFile = yawFile;
            m_pitchFile = pitchFile;
        });
}

void AlignmentResultPage::clearResults() {
    m_yaw = engine::AlignmentSetFit();
    m_pitch = engine::AlignmentSetFit();
    m_savedPath.clear();
}

void AlignmentResultPage::showResults() {
    setStatus(tr("Fitted %1 rest points of %2 and %3 of %4.")
                  .arg(m_yaw.points.angle.size())
                  .arg(QDir::toNativeSeparators(m_yawFile))
                  .arg(m_pitch.points.angle.size())
                  .arg(QDir::toNativeSeparators(m_pitchFile)));
    m_table->setRowCount(0);
    const engine::AlignmentSetFit* sets[2] = {&m_yaw, &m_pitch};
    for (int s = 0; s < 2; ++s) {
        const engine::AlignmentSetFit& set = *sets[s];
        for (int a = 0; a < 3; ++a) {
            const engine::Poly4Fit& fit = set.fits[static_cast<size_t>(a)];
            QCustomPlot* plot = m_plots[static_cast<size_t>(s * 3 + a)];
            plot->clearGraphs();
            // Band first so that the points and the curve are drawn over it.
            QVector<double> x;
            QVector<double> y;
            QVector<double> lo;
            QVector<double> hi;
            constexpr int kSteps = 120;
            for (int i = 0; i <= kSteps; ++i) {
                const double xr = fit.xMin + (fit.xMax - fit.xMin) * i / kSteps;
                const double yr = fit.poly(xr);
                const double band = fit.predictionHalfWidth(xr);
                x << xr * kRadToDeg;
                y << yr * kRadToDeg;
                lo << (yr - band) * kRadToDeg;
                hi << (yr + band) * kRadToDeg;
            }
            QCPGraph* lower = plot->addGraph();
            lower->setPen(QPen(QColor(0x29, 0x80, 0xb9, 80)));
            lower->setData(x, lo, true);
            QCPGraph* upper = plot->addGraph();
            upper->setPen(QPen(QColor(0x29, 0x80, 0xb9, 80)));
            upper->setBrush(QBrush(QColor(0x29, 0x80, 0xb9, 50)));
            upper->setChannelFillGraph(lower);
            upper->setData(x, hi, true);
            QCPGraph* curve = plot->addGraph();
            curve->setPen(QPen(QColor(0x1f, 0x4e, 0x79), 2.0));
            curve->setData(x, y, true);
            QVector<double> px;
            QVector<double> py;
            for (size_t i = 0; i < set.points.angle.size(); ++i) {
                px << set.points.angle[i] * kRadToDeg;
                py << set.points.meanError[i][static_cast<uint8_t>(a)] * kRadToDeg;
            }
            QCPGraph* points = plot->addGraph();
            points->setLineStyle(QCPGraph::lsNone);
            points->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, QColor(0xc0, 0x39, 0x2b), 5));
            points->setData(px, py);
            plot->rescaleAxes();
            plot->replot();

            const int row = s * 3 + a;
            setCell(m_table, row, 0, QString::fromLatin1(engine::kAlignmentPolynomialNames[s][a]));
            for (int c = 0; c < 5; ++c) {
                setCell(m_table, row, 1 + c,
                        QStringLiteral("%1 ± %2")
                            .arg(fit.poly.p[static_cast<size_t>(c)], 0, 'e', 4)
                            .arg(fit.ci95[static_cast<size_t>(c)], 0, 'e', 2));
            }
            double maxBand = 0.0;
            for (int i = 0; i <= 100; ++i) {
                maxBand = std::max(maxBand, fit.predictionHalfWidth(fit.xMin + (fit.xMax - fit.xMin) * i / 100.0));
            }
            setCell(m_table, row, 6, QString::number(fit.rmse * kRadToDeg, 'f', 4));
            setCell(m_table, row, 7, QString::number(fit.rSquared, 'f', 4));
            setCell(m_table, row, 8, QString::number(maxBand * kRadToDeg, 'f', 4));
            setCell(m_table, row, 9, QString::number(set.points.angle.size()));
        }
    }
    QStringList notes;
    for (const engine::AlignmentSetFit* set : sets) {
        QStringList lags;
        for (size_t i = 0; i < set->filters.size() && i < set->lags.size(); ++i) {
            lags << QStringLiteral("%1 %2").arg(qs(set->filters[i])).arg(set->lags[i]);
        }
        notes << tr("%1 run (%2 profile), lags in samples: %3.")
                     .arg(set->axis == 0 ? tr("Yaw") : tr("Pitch"), qs(set->profile), lags.join(QStringLiteral(", ")));
        for (const std::string& n : set->notes) {
            notes << qs(n);
        }
    }
    m_notes->setText(notes.join(QLatin1Char('\n')));
}

bool AlignmentResultPage::acceptable() const { return !sanitizeDeviceId(m_device->text()).isEmpty(); }

bool AlignmentResultPage::validatePage() {
    if (!isComplete()) {
        return false;
    }
    QString error;
    const QString dir = ensureCalibrationDir(m_ctx.calibrationDir, &error);
    const QString path = dir.isEmpty() ? QString() : alignmentPath(dir, m_device->text());
    const QJsonObject json =
        engine::alignmentToJson(m_yaw, m_pitch, m_yawFile.toStdString(), m_pitchFile.toStdString());
    if (dir.isEmpty() || !writeJsonFile(path, QJsonDocument(json).toJson(QJsonDocument::Indented), &error)) {
        showError(error);
        return false;
    }
    m_savedPath = path;
    return true;
}

// ---------------------------------------------------------------------------------------------------------------

AlignmentWizard::AlignmentWizard(const WizardContext& ctx, QWidget* parent) : QWizard(parent) {
    setWindowTitle(tr("Alignment"));
    setObjectName(QStringLiteral("alignmentWizard"));
    m_source = new SourcePage(tr("Alignment: the two step runs"),
                              tr("A run of 10° steps of the base (yaw) and one of the top (pitch), each resting 5 s "
                                 "after every step, as yaw_comp_data and pitch_comp_data."),
                              this);
    m_source->addSource(new SourceSelector(tr("Yaw run"), ctx.sessionFiles,
                                           devices::makeTemplate(QStringLiteral("yaw-steps")),
                                           devices::templateDescription(QStringLiteral("yaw-steps"))));
    m_source->addSource(new SourceSelector(tr("Pitch run"), ctx.sessionFiles,
                                           devices::makeTemplate(QStringLiteral("pitch-steps")),
                                           devices::templateDescription(QStringLiteral("pitch-steps"))));
    m_options = new EvalOptionsWidget(engine::EvalProfile::Dissertation, 8, m_source);
    m_source->addRow(tr("Yaw run evaluation:"), m_options);
    auto* pitchProfile = new QComboBox(m_source);
    pitchProfile->setObjectName(QStringLiteral("pitchProfileCombo"));
    // The dissertation's lag search degenerates on a run whose jig yaw never moves: default for the pitch run.
    pitchProfile->addItem(tr("default (quirks fixed)"), static_cast<int>(engine::EvalProfile::Default));
    pitchProfile->addItem(tr("dissertation"), static_cast<int>(engine::EvalProfile::Dissertation));
    m_source->addRow(tr("Pitch run profile:"), pitchProfile);
    m_result = new AlignmentResultPage(ctx, m_source, m_options, pitchProfile, this);
    addPage(m_source);
    addPage(m_result);
    resize(1100, 760);
}

}  // namespace rimu::gui
