// SPDX-License-Identifier: Apache-2.0
// The profile editor as a user drives it: the table filled cell by cell (model setData and key clicks into the
// view's editors) gives the expected MotionProfile; a command beyond a jig limit shows core's reason at its row; a
// script with a syntax error shows its line; templates fill the table and the preview gives the duration.
#include "GuiTestSupport.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "gui/ProfileEditor.hpp"
#include "gui/ProfileTableModel.hpp"

#include <QApplication>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPlainTextEdit>
#include <QTableView>
#include <QTest>
#include <QTextBlock>

using namespace rimu;
using devices::MotionProfile;
using devices::MotorPart;
using devices::ProfileCommand;
using gui::ProfileTableModel;

class ProfileEditorTest : public QObject {
    Q_OBJECT

private slots:
    void initTestCase() { m_settings = std::make_unique<test::TemporarySettings>(); }

    void modelEditsGiveTheProfile() {
        ProfileTableModel model;
        model.setProfile(MotionProfile());
        model.insertCommand(-1, true);   // row 0: wait
        model.insertCommand(-1, false);  // row 1: move
        QVERIFY(model.setData(model.index(0, ProfileTableModel::WaitMs), QStringLiteral("2500")));
        QVERIFY(model.setData(model.index(1, ProfileTableModel::BaseAngle), QStringLiteral("90")));
        QVERIFY(model.setData(model.index(1, ProfileTableModel::BaseSpeed), QStringLiteral("60")));
        QVERIFY(model.setData(model.index(1, ProfileTableModel::TopHold), QStringLiteral("1500")));
        QVERIFY(!model.setData(model.index(1, ProfileTableModel::TopAngle), QStringLiteral("ninety")));

        MotionProfile expected;
        expected.commands.push_back(ProfileCommand::wait(2500));
        expected.commands.push_back(ProfileCommand::move(MotorPart::move(90, 60), MotorPart::wait(1500)));
        QCOMPARE(model.profile(), expected);
        QVERIFY(model.issues().empty() || !devices::hasErrors(model.issues()));
        QCOMPARE(model.data(model.index(1, ProfileTableModel::Kind)).toString(), QStringLiteral("Move"));
    }

    void keyClicksInTheTableGiveTheProfile() {
        gui::ProfileEditor editor;
        MotionProfile start;
        start.commands.push_back(ProfileCommand::move(MotorPart::still(), MotorPart::still()));
        editor.setProfile(start);
        editor.show();
        QVERIFY(QTest::qWaitForWindowExposed(&editor));
        QTableView* view = editor.tableView();
        typeInto(view, editor.model()->index(0, ProfileTableModel::BaseAngle), QStringLiteral("-45"));
        typeInto(view, editor.model()->index(0, ProfileTableModel::BaseSpeed), QStringLiteral("30"));
        typeInto(view, editor.model()->index(0, ProfileTableModel::TopAngle), QStringLiteral("10.0125"));
        typeInto(view, editor.model()->index(0, ProfileTableModel::TopSpeed), QStringLiteral("20"));

        MotionProfile expected;
        expected.commands.push_back(ProfileCommand::move(MotorPart::move(-45, 30), MotorPart::move(10.0125, 20)));
        QCOMPARE(editor.profile().commands.size(), size_t{1});
        QCOMPARE(editor.profile(), expected);
        QVERIFY(editor.isRunnable());
        QVERIFY(editor.durationLabel()->text().contains(QLatin1String("s")));
        QVERIFY(editor.preview().durationS > 1.0);
    }

    void validationMessageAtTheOffendingRow() {
        gui::ProfileEditor editor;
        MotionProfile p;
        p.commands.push_back(ProfileCommand::wait(1000));
        p.commands.push_back(ProfileCommand::move(MotorPart::move(45, 60), MotorPart::still()));
        p.commands.push_back(ProfileCommand::move(MotorPart::move(-45, 60), MotorPart::still()));
        editor.setProfile(p);
        QVERIFY(editor.isRunnable());
        ProfileTableModel* model = editor.model();
        // 5 °/s is below the jig's 10 °/s: an error at row 2, none elsewhere.
        QVERIFY(model->setData(model->index(2, ProfileTableModel::BaseSpeed), QStringLiteral("5")));
        QVERIFY(!editor.isRunnable());
        QVERIFY(model->rowMessage(0).isEmpty());
        QVERIFY(model->rowMessage(1).isEmpty());
        const QString message = model->data(model->index(2, ProfileTableModel::Message)).toString();
        QVERIFY2(message.contains(QLatin1String("error")), qPrintable(message));
        QVERIFY(model->data(model->index(2, 0), Qt::BackgroundRole).isValid());
        QVERIFY(!model->data(model->index(1, 0), Qt::BackgroundRole).isValid());
        bool found = false;
        for (const auto& issue : editor.issues()) {
            if (issue.code == devices::IssueCode::SpeedTooLow) {
                QCOMPARE(issue.commandIndex, 2);
                found = true;
            }
        }
        QVERIFY(found);
        QVERIFY(editor.issueList()->count() >= 1);
        QVERIFY(editor.issueList()->item(0)->text().contains(QLatin1String("command 2")));
        QVERIFY(editor.durationLabel()->text().contains(QLatin1String("errors")));
    }

    void scriptSyntaxErrorShowsTheLine() {
        gui::ProfileEditor editor;
        editor.scriptEdit()->setPlainText(
            QStringLiteral("wait(1000);\nmove(10, 60, 0, 0);\nmove(10, 60,, ;\nwait(500);\n"));
        editor.runScript();
        QTRY_VERIFY_WITH_TIMEOUT(!editor.scriptRunning(), 10000);
        QCoreApplication::processEvents();
        QCOMPARE(editor.issues().size(), size_t{1});
        QCOMPARE(editor.issues().front().code, devices::IssueCode::ScriptSyntax);
        QCOMPARE(editor.issues().front().line, 3);
        QVERIFY2(editor.issueList()->item(0)->text().contains(QLatin1String(":3:")),
                 qPrintable(editor.issueList()->item(0)->text()));
        const auto marks = editor.scriptEdit()->extraSelections();
        QCOMPARE(marks.size(), 1);
        QCOMPARE(marks.front().cursor.block().blockNumber(), 2);

        // Fixed, it replaces the table, with each command's source line.
        editor.scriptEdit()->setPlainText(QStringLiteral("wait(1000);\nmove(10, 60, 0, 0);\nmove(-10, 60, 0, 0);\n"));
        editor.runScript();
        QTRY_VERIFY_WITH_TIMEOUT(!editor.scriptRunning(), 10000);
        QCoreApplication::processEvents();
        QCOMPARE(editor.model()->rowCount(), 3);
        QCOMPARE(editor.profile().commands[1].sourceLine, 2);
        QVERIFY(editor.isRunnable());
    }

    void templatesFillTheTable() {
        gui::ProfileEditor editor;
        QVERIFY(editor.applyTemplate(QStringLiteral("yaw-steps")));
        QCOMPARE(editor.model()->rowCount(),
                 static_cast<int>(devices::makeTemplate(QStringLiteral("yaw-steps")).commands.size()));
        QVERIFY(editor.preview().durationS > 100.0);  // 36 × (10° at 60 °/s + 5 s)
        QVERIFY(!editor.applyTemplate(QStringLiteral("no-such-template")));
        QVERIFY(editor.issueList()->item(0)->text().contains(QLatin1String("no-such-template")));
    }

private:
    static void typeInto(QTableView* view, const QModelIndex& index, const QString& text) {
        view->setFocus();
        view->setCurrentIndex(index);
        QTest::keyClick(view, Qt::Key_F2);
        QWidget* editorWidget = QApplication::focusWidget();
        auto* line = qobject_cast<QLineEdit*>(editorWidget);
        if (line == nullptr) {
            line = view->findChild<QLineEdit*>();
        }
        QVERIFY2(line != nullptr, "no line edit opened for the cell");
        line->selectAll();
        QTest::keyClicks(line, text);
        QTest::keyClick(line, Qt::Key_Return);
        QCoreApplication::processEvents();
    }

    std::unique_ptr<test::TemporarySettings> m_settings;
};

QTEST_MAIN(ProfileEditorTest)
#include "ProfileEditorTest.moc"
