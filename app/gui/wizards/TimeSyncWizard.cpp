// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/TimeSyncWizard.hpp"

#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <QDir>
#include <QGridLayout>
#include <QLabel>
#include <QSplitter>
#include <QTableWidget>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <memory>

namespace rimu::gui {

namespace {}  // namespace

TimeSyncResultPage::TimeSyncResultPage(SourcePage* source, EvalOptionsWidget* options, QWidget* parent)
    : ComputePage(parent), m_source(source), m_options(options) {
    setTitle(tr("Time synchronisation"));
    setSubTitle(
        tr("The jig's replies against the reconstructed command starts: one clock rate and offset fitted "
           "to all replies, and what is left of each command's timing."));
    setFinalPage(true);
    ValueGrid values(this);
    m_lag = values.add(tr("Lag of the estimate:"), QStringLiteral("lagValue"));
    m_clock = values.add(tr("Reply clock:"), QStringLiteral("clockValue"));
    m_totals = values.add(tr("Run length:"), QStringLiteral("totalsValue"));
    m_residual = values.add(tr("Residual timing:"), QStringLiteral("residualValue"));
    resultsLayout()->addLayout(values.layout());
    auto* split = new QSplitter(Qt::Vertical, this);
    m_plot = makePlot(QStringLiteral("timingPlot"), split);
    m_plot->xAxis->setLabel(tr("command"));
    m_plot->yAxis->setLabel(tr("ms"));
    m_plot->legend->setVisible(true);
    m_table = makeTable(QStringLiteral("commandTable"),
                        {tr("command"), tr("nominal start, s"), tr("reply start, s"), tr("nominal length, s"),
                         tr("measured length, s"), tr("scale"), tr("residual, ms")},
                        split);
    split->addWidget(m_plot);
    split->addWidget(m_table);
    resultsLayout()->addWidget(split, 1);
}

void TimeSyncResultPage::begin() {
    SourceSelector* source = m_source->source();
    if (source->isLive()) {
        runLive(source->liveProfile(), source->liveTarget(), QStringLiteral("timesync"),
                [this](const QString& path) { compute(path); });
    } else {
        compute(source->filePath());
    }
}

void TimeSyncResultPage::compute(const QString& file) {
    engine::JigEvalOptions options = m_options->options();
    auto out = std::make_shared<TimeSyncResult>();
    setStatus(tr("Timing %1…").arg(QDir::toNativeSeparators(file)));
    runTask(
        [out, file, options](const std::atomic<bool>&, const TaskRunner::Progress& progress) mutable {
            progress(0, 2, rimu::gui::TimeSyncResultPage::tr("Reading %1…").arg(file));
            const engine::Recording recording = engine::loadRecording(file.toStdString());
            if (recording.kind != engine::RecordingKind::JigRun || !recording.jig) {
                throw engine::InputError(rimu::gui::TimeSyncResultPage::tr("%1: not a jig run (no jig command list)")
                                             .arg(file)
                                             .toStdString());
            }
            options.alignmentPath = zeroAlignmentFile();
            const engine::JigEvaluation evaluation(recording, options);
            // The BNO055's own estimate has no parameters to tune; Madgwick's when the file has none.
            out->filter = recording.bnoQuat.empty() ? "madgwick" : "bno";
            progress(
                1, 2,
                rimu::gui::TimeSyncResultPage::tr("Lag of the %1 estimate…").arg(QString::fromStdString(out->filter)));
            const engine::FilterEvaluation e = evaluation.evaluate(out->filter);
            out->rateHz = recording.rateHz > 0.0 ? recording.rateHz : 100.0;
            out->lagSamples = e.lag;
            out->report = engine::timeSyncReport(recording, e.lag / out->rateHz);
            out->file = file;
        },
        [this, out] { m_result = std::move(*out); });
}

void TimeSyncResultPage::clearResults() { m_result = TimeSyncResult(); }

void TimeSyncResultPage::showResults() {
    const engine::TimeSyncReport& r = m_result.report;
    setStatus(tr("%1 commands of %2.").arg(r.commands.size()).arg(QDir::toNativeSeparators(m_result.file)));
    m_lag->setText(tr("%1 s (%2 samples of the %3 estimate; negative: the estimate led)")
                       .arg(r.lagSeconds.value_or(0.0), 0, 'f', 3)
                       .arg(m_result.lagSamples)
                       .arg(QString::fromStdString(m_result.filter)));
    m_clock->setText(tr("rate %1, offset %2 ms; ratio(2) %3")
                         .arg(r.rate, 0, 'f', 6)
                         .arg(r.offset * 1e3, 0, 'f', 1)
                         .arg(r.ratio2, 0, 'f', 6));
    m_totals->setText(tr("'E' − 'S' measured %1 s, reconstructed %2 s")
                          .arg(r.measuredTotal, 0, 'f', 3)
                          .arg(r.expectedTotal, 0, 'f', 3));
    m_residual->setText(tr("%1 ms σ of the replies about the fit; measured − nominal length %2 ± %3 ms")
                            .arg(r.residualStd * 1e3, 0, 'f', 2)
                            .arg(r.durationDiffMean * 1e3, 0, 'f', 2)
                            .arg(r.durationDiffStd * 1e3, 0, 'f', 2));
    m_table->setRowCount(0);
    QVector<double> x;
    QVector<double> residual;
    QVector<double> lengthDiff;
    for (size_t i = 0; i < r.commands.size(); ++i) {
        const engine::CommandTiming& c = r.commands[i];
        const int row = static_cast<int>(i);
        setCell(m_table, row, 0, QString::number(i + 1));
        setCell(m_table, row, 1, QString::number(c.expectedStart, 'f', 3));
        setCell(m_table, row, 2, QString::number(c.replyStart, 'f', 3));
        setCell(m_table, row, 3, QString::number(c.expectedDuration, 'f', 3));
        setCell(m_table, row, 4, QString::number(c.replyDuration, 'f', 3));
        setCell(m_table, row, 5, QString::number(c.scale, 'f', 5));
        setCell(m_table, row, 6, QString::number(c.residual * 1e3, 'f', 2));
        x << static_cast<double>(i + 1);
        residual << c.residual * 1e3;
        lengthDiff << (c.replyDuration - c.expectedDuration) * 1e3;
    }
    m_plot->clearGraphs();
    QCPGraph* g = m_plot->addGraph();
    g->setName(tr("reply start − fitted clock"));
    g->setPen(QPen(QColor(0x29, 0x80, 0xb9), 1.5));
    g->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssCircle, 5));
    g->setData(x, residual);
    QCPGraph* d = m_plot->addGraph();
    d->setName(tr("measured − nominal length"));
    d->setPen(QPen(QColor(0xc0, 0x39, 0x2b), 1.5));
    d->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, 5));
    d->setData(x, lengthDiff);
    m_plot->rescaleAxes();
    m_plot->replot();
}

// ---------------------------------------------------------------------------------------------------------------

TimeSyncWizard::TimeSyncWizard(const WizardContext& ctx, QWidget* parent) : QWizard(parent) {
    setWindowTitle(tr("Time synchronisation"));
    setObjectName(QStringLiteral("timeSyncWizard"));
    m_source = new SourcePage(tr("Time synchronisation: data"),
                              tr("Any jig run with the jig's replies: a recorded session or a profile run now."), this);
    m_source->addSource(new SourceSelector(tr("Jig run"), ctx.sessionFiles,
                                           devices::makeTemplate(QStringLiteral("slow")),
                                           devices::templateDescription(QStringLiteral("slow"))));
    // Scenario 1 (the BNO055 alone) needs no LIS3MDL calibration, and the lag is the BNO055 estimate's.
    m_options = new EvalOptionsWidget(engine::EvalProfile::Default, 1, m_source);
    m_source->addRow(tr("Evaluation:"), m_options);
    m_result = new TimeSyncResultPage(m_source, m_options, this);
    addPage(m_source);
    addPage(m_result);
    resize(1000, 720);
}

}  // namespace rimu::gui
