// SPDX-License-Identifier: Apache-2.0
// The optimisation wizard driven through its four pages on synthetic jig runs: a Madgwick grid gives the best β
// and the KTE of `engine::gridSearch` with the same cost, on training and on validation; the live curve received
// every evaluation; "Apply to live filters" hands exactly that β to the application; the GA gives the engine's elite;
// Cancel stops a long grid and keeps the best so far; a bad training file is named.
//
// With RIMU_WIZARD_SCREENSHOT=path.png in the environment, renderResultScreenshot saves a result page there (docs/).
#include "Datasets.hpp"
#include "WizardTestSupport.hpp"
#include "engine/io/Import.hpp"
#include "engine/opt/GeneticAlgorithm.hpp"
#include "engine/opt/GridSearch.hpp"
#include "gui/wizards/OptimisationWizard.hpp"

#include <QImage>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>
#include <qcustomplot.h>

using namespace rimu;
using namespace rimu::wizardtest;
using gui::OptimisationWizard;

namespace {

/// The wizard's cost, computed here from the engine alone: mean KTE of madgwick over the prepared runs.
double madgwickKte(const std::vector<std::unique_ptr<engine::JigEvaluation>>& set, double beta) {
    double sum = 0.0;
    for (const auto& e : set) {
        sum += e->evaluate("madgwick", {{"madgwick.beta", beta}}).metrics.meanKte;
    }
    return sum / static_cast<double>(set.size());
}

std::vector<std::unique_ptr<engine::JigEvaluation>> prepare(const QStringList& files) {
    engine::JigEvalOptions options;
    options.profile = engine::EvalProfile::Default;
    options.scenario = 1;
    std::vector<std::unique_ptr<engine::JigEvaluation>> out;
    for (const QString& f : files) {
        const engine::Recording rec = engine::loadRecording(f.toStdString());
        out.push_back(std::make_unique<engine::JigEvaluation>(rec, options));
    }
    return out;
}

}  // namespace

class OptimisationWizardTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_train;
    QString m_valid;

    /// Pages 1 and 2 filled for madgwick in scenario 1 with `method`, then Next to the run page.
    void startRun(OptimisationWizard& w, const QString& method, const QString& grid, const QStringList& training) {
        w.show();
        for (const QString& f : training) {
            w.dataPage()->addTrainingFile(f);
        }
        w.dataPage()->addValidationFile(m_valid);
        for (const char* f : {"mahony", "cf"}) {
            w.dataPage()->setFilterChecked(QLatin1String(f), false);
        }
        w.dataPage()->setFilterChecked(QStringLiteral("madgwick"), true);
        w.dataPage()->setScenarioChecked(8, false);
        w.dataPage()->setScenarioChecked(1, true);
        w.dataPage()->setProfile(engine::EvalProfile::Default);
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        press(w, QWizard::NextButton);
        QCOMPARE(w.currentPage(), w.methodPage());
        w.methodPage()->setMethod(method);
        w.methodPage()->setGridSpec(grid);
        w.methodPage()->setGa(4, 2);
        press(w, QWizard::NextButton);
        QCOMPARE(w.currentPage(), w.runPage());
    }

private slots:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        test::SyntheticRunSpec spec;
        m_train = writeMat(test::syntheticJigRun(spec), m_dir.filePath(QStringLiteral("train.mat")));
        spec.seed = 11;
        m_valid = writeMat(test::syntheticJigRun(spec), m_dir.filePath(QStringLiteral("valid.mat")));
    }

    void gridGivesTheEngineBestAndApplies() {
        QString appliedFilter;
        QMap<QString, double> appliedParams;
        gui::WizardContext ctx;
        ctx.applyParameters = [&](const QString& filter, const QMap<QString, double>& params) {
            appliedFilter = filter;
            appliedParams = params;
        };
        OptimisationWizard w(ctx);
        startRun(w, QStringLiteral("grid"), QStringLiteral("0.02:0.02:0.3"), {m_train});
        QTRY_VERIFY_WITH_TIMEOUT(!w.runPage()->isBusy(), 120000);
        QVERIFY2(w.runPage()->isDone(), qPrintable(w.runPage()->errorText()));
        QCOMPARE(w.runPage()->liveEvaluations(), 15);  // every grid point reached the live curve
        QVERIFY(w.button(QWizard::NextButton)->isEnabled());
        press(w, QWizard::NextButton);
        QCOMPARE(w.currentPage(), w.resultPage());

        // The engine on the same input.
        const auto train = prepare({m_train});
        const auto valid = prepare({m_valid});
        const engine::OptimizationResult expected =
            engine::gridSearch({engine::GridAxis{"madgwick.beta", engine::parseColonSpec("0.02:0.02:0.3")}},
                               [&](const std::vector<double>& x) { return madgwickKte(train, x[0]); });
        const double best = expected.best[0];

        const gui::OptimisationRow& row = w.runPage()->outcome().rows.at(0);
        QCOMPARE(row.result.best.at(0), best);
        QCOMPARE(row.result.bestCost, expected.bestCost);
        const auto* table = w.resultPage()->findChild<QTableWidget*>(QStringLiteral("resultTable"));
        QCOMPARE(table->rowCount(), 1);
        QCOMPARE(table->item(0, 1)->text(), QStringLiteral("madgwick"));
        QCOMPARE(table->item(0, 3)->text(), QStringLiteral("madgwick.beta = %1").arg(best, 0, 'g', 6));
        QCOMPARE(table->item(0, 4)->text().toDouble(), std::round(expected.bestCost * 1e4) / 1e4);
        QVERIFY(std::fabs(table->item(0, 6)->text().toDouble() - madgwickKte(valid, best)) < 5.1e-5);
        const auto* curves = w.resultPage()->findChild<QCustomPlot*>(QStringLiteral("kteCurvePlot"));
        QVERIFY(curves->isVisible());
        QCOMPARE(curves->graph(0)->dataCount(), 15);
        for (int i = 0; i < 15; ++i) {
            QCOMPARE(curves->graph(0)->data()->at(i)->value, expected.curve[static_cast<size_t>(i)].second);
        }

        auto* apply = w.resultPage()->findChild<QPushButton*>(QStringLiteral("applyButton"));
        QVERIFY(apply->isEnabled());
        QTest::mouseClick(apply, Qt::LeftButton);
        QCOMPARE(appliedFilter, QStringLiteral("madgwick"));
        QCOMPARE(appliedParams.size(), 1);
        QCOMPARE(appliedParams.value(QStringLiteral("madgwick.beta")), best);

        // The result page as a picture (for the documentation); RIMU_WIZARD_SCREENSHOT keeps a copy.
        const QString png = m_dir.filePath(QStringLiteral("optimisation.png"));
        QVERIFY(w.saveResultScreenshot(png));
        QImage image(png);
        QCOMPARE(image.size(), QSize(1200, 800));
        press(w, QWizard::FinishButton);
        QVERIFY(!w.isVisible());
    }

    /// Not a check: renders the result page of a study worth showing (the shared slow-range run when present, the
    /// Madgwick, Mahony and CF grids in scenarios 1 and 8) to $RIMU_WIZARD_SCREENSHOT. Skipped without it.
    void renderResultScreenshot() {
        const QByteArray target = qgetenv("RIMU_WIZARD_SCREENSHOT");
        if (target.isEmpty()) {
            QSKIP("set RIMU_WIZARD_SCREENSHOT=file.png to render the result page");
        }
        const std::string shared = test::datasetPath("rimu/slow_range_data.mat");
        gui::WizardContext ctx;
        ctx.applyParameters = [](const QString&, const QMap<QString, double>&) {};
        OptimisationWizard w(ctx);
        w.show();
        w.dataPage()->addTrainingFile(shared.empty() ? m_train : QString::fromStdString(shared));
        if (shared.empty()) {
            w.dataPage()->addValidationFile(m_valid);
        }
        w.dataPage()->setScenarioChecked(1, true);
        w.dataPage()->setScenarioChecked(8, !shared.empty());  // the synthetic runs have no LIS3MDL calibration
        w.dataPage()->setProfile(engine::EvalProfile::Dissertation);
        press(w, QWizard::NextButton);
        w.methodPage()->setMethod(QStringLiteral("grid"));
        w.methodPage()->setGridSpec(QStringLiteral("0.03:0.03:1.5"));
        press(w, QWizard::NextButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.runPage()->isBusy(), 600000);
        QVERIFY2(w.runPage()->isDone(), qPrintable(w.runPage()->errorText()));
        press(w, QWizard::NextButton);
        QVERIFY(w.saveResultScreenshot(QString::fromLocal8Bit(target)));
        qInfo("result page saved to %s", target.constData());
    }

    void gaGivesTheEngineElite() {
        gui::WizardContext ctx;
        OptimisationWizard w(ctx);
        startRun(w, QStringLiteral("ga"), QString(), {m_train});
        QTRY_VERIFY_WITH_TIMEOUT(!w.runPage()->isBusy(), 120000);
        QVERIFY2(w.runPage()->isDone(), qPrintable(w.runPage()->errorText()));
        const auto train = prepare({m_train});
        engine::GaOptions ga;
        ga.population = 4;
        ga.generations = 2;
        ga.seed = 1;
        const engine::OptimizationResult expected = engine::geneticAlgorithm(
            engine::ParameterSpace{{"madgwick.beta"}, {0.01}, {3.0}},
            [&](const std::vector<double>& x) { return madgwickKte(train, x[0]); }, ga);
        const gui::OptimisationRow& row = w.runPage()->outcome().rows.at(0);
        QCOMPARE(row.method, std::string("ga"));
        QCOMPARE(row.result.best.at(0), expected.best[0]);
        QCOMPARE(row.result.evaluations, expected.evaluations);
        press(w, QWizard::NextButton);
        const auto* convergence = w.resultPage()->findChild<QCustomPlot*>(QStringLiteral("convergencePlot"));
        QVERIFY(convergence->isVisible());
        QCOMPARE(convergence->graph(0)->dataCount(), static_cast<int>(expected.curve.size()));
    }

    void cancelKeepsTheBestSoFar() {
        gui::WizardContext ctx;
        OptimisationWizard w(ctx);
        startRun(w, QStringLiteral("grid"), QStringLiteral("0.001:0.001:3"), {m_train});  // 3000 points
        QTRY_VERIFY_WITH_TIMEOUT(w.runPage()->liveEvaluations() >= 5, 60000);
        QTest::mouseClick(w.runPage()->findChild<QPushButton*>(QStringLiteral("cancelButton")), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(!w.runPage()->isBusy(), 60000);
        QVERIFY(w.runPage()->isDone());
        const gui::OptimisationOutcome& o = w.runPage()->outcome();
        QVERIFY(o.cancelled);
        QCOMPARE(o.rows.size(), size_t{1});
        QVERIFY(o.rows[0].result.cancelled);
        QVERIFY(o.rows[0].result.evaluations < 3000);
        QVERIFY(!o.rows[0].result.best.empty());
        QVERIFY(w.runPage()->findChild<QLabel*>(QStringLiteral("statusLabel"))->text().contains("Cancelled"));
        press(w, QWizard::NextButton);
        const auto* table = w.resultPage()->findChild<QTableWidget*>(QStringLiteral("resultTable"));
        QVERIFY(table->item(0, 9)->text().contains(QStringLiteral("cancelled")));
    }

    void aBadTrainingFileIsNamed() {
        const QString bad = m_dir.filePath(QStringLiteral("not_a_run.mat"));
        writeMat(magRecording("not_a_run.mat"), bad);
        gui::WizardContext ctx;
        OptimisationWizard w(ctx);
        startRun(w, QStringLiteral("grid"), QStringLiteral("0.1:0.1:0.3"), {bad});
        QTRY_VERIFY_WITH_TIMEOUT(!w.runPage()->isBusy(), 60000);
        QVERIFY(!w.runPage()->isDone());
        QVERIFY2(w.runPage()->errorText().contains(QStringLiteral("not_a_run.mat")),
                 qPrintable(w.runPage()->errorText()));
        QVERIFY(!w.button(QWizard::NextButton)->isEnabled());
    }

    void aMalformedGridIsRefusedOnTheMethodPage() {
        gui::WizardContext ctx;
        OptimisationWizard w(ctx);
        w.show();
        w.dataPage()->addTrainingFile(m_train);
        press(w, QWizard::NextButton);
        w.methodPage()->setGridSpec(QStringLiteral("1:0:3"));
        press(w, QWizard::NextButton);
        QCOMPARE(w.currentPage(), w.methodPage());
        QVERIFY(!w.methodPage()->findChild<QLabel*>(QStringLiteral("problemLabel"))->text().isEmpty());
    }
};

QTEST_MAIN(OptimisationWizardTest)
#include "OptimisationWizardTest.moc"
