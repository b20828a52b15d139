// SPDX-License-Identifier: Apache-2.0
// Profile scripts: the helpers build the same list as the equivalent JSON, with source lines; the sandbox (no
// XMLHttpRequest, Qt, require, import or file access), the time limit, and errors with lines.
#include "ProfileTestSupport.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfileScript.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"

#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace rimu::devices::test {
namespace {

using MP = MotorPart;
using PC = ProfileCommand;

ScriptResult run(const char* source, double limitS = 2.0) {
    ScriptOptions o;
    o.timeLimitS = limitS;
    return runProfileScript(QString::fromUtf8(source), QStringLiteral("t.js"), o);
}

::testing::AssertionResult failsWith(const ScriptResult& r, IssueCode code, int line, const char* text) {
    if (r.ok()) {
        return ::testing::AssertionFailure() << "the script succeeded";
    }
    const ProfileIssue& e = *r.error;
    if (e.code != code || e.line != line || e.severity != IssueSeverity::Error ||
        e.message.indexOf(QString::fromUtf8(text)) < 0) {
        return ::testing::AssertionFailure()
               << "got code " << int(e.code) << ", " << s(e.toString(QStringLiteral("t.js")));
    }
    return ::testing::AssertionSuccess();
}

TEST(ProfileScript, HelpersBuildTheSameListAsJson) {
    const ScriptResult r =
        run("name('same');\n"
            "notes('as the JSON');\n"
            "wait(5000);\n"
            "move(10, 60, -20, 100);\n"
            "base(-90, 120);\n"
            "top(45, 30);\n"
            "add({base: {wait_ms: 1500}, top: [30, 100]});\n"
            "repeat(2, function (i) {\n"
            "    base(10 * (i + 1), 60);\n"
            "});\n");
    ASSERT_TRUE(r.ok()) << s(r.error->toString());
    EXPECT_EQ(r.source, QStringLiteral("t.js"));
    const MotionProfile json = parseProfileJson(
        R"({"version": 1, "name": "same", "notes": "as the JSON", "commands": [
            {"wait_ms": 5000},
            {"base": [10, 60], "top": [-20, 100]},
            {"base": [-90, 120], "top": [0, 0]},
            {"base": [0, 0], "top": [45, 30]},
            {"base": {"wait_ms": 1500}, "top": [30, 100]},
            {"base": [10, 60], "top": [0, 0]},
            {"base": [20, 60], "top": [0, 0]}]})",
        QStringLiteral("same.json"));
    EXPECT_EQ(r.profile, json);
    EXPECT_TRUE(sameCommands(toJigCommands(r.profile), toJigCommands(json)));
    // each command knows the line of the call that made it
    std::vector<int> lines;
    for (const PC& c : r.profile.commands) {
        lines.push_back(c.sourceLine);
    }
    EXPECT_EQ(lines, (std::vector<int>{3, 4, 5, 6, 7, 9, 9}));
}

TEST(ProfileScript, ValidationPointsAtTheScriptLine) {
    const ScriptResult r = run("wait(1000);\n\nbase(90, 800);\n");
    ASSERT_TRUE(r.ok());
    const std::vector<ProfileIssue> issues = validateProfile(r.profile);
    ASSERT_EQ(issues.size(), 1U);
    EXPECT_EQ(issues[0].line, 3);
    EXPECT_EQ(issues[0].commandIndex, 1);
    EXPECT_EQ(s(issues[0].toString(QStringLiteral("p.js"))),
              "p.js:3: command 1 (base): error: speed 800 °/s is above the jig's maximum of 720 °/s");
}

TEST(ProfileScript, MatlabListsAsInTheLab) {
    // the mid-range run's first lists shortened: the same as createComVector through core
    const ScriptResult r = run("matlab([5000, 30, 1000], [0, 60, 0], [5000, 45], [0, 200]);");
    ASSERT_TRUE(r.ok()) << s(r.error->toString());
    EXPECT_TRUE(
        sameCommands(toJigCommands(r.profile), {{{0, 5000}, {0, 5000}}, {{60, 267}, {200, 400}}, {{0, 1000}, {0, 0}}}));
    EXPECT_TRUE(failsWith(run("matlab([1, 2], [0], [], []);"), IssueCode::ScriptArgument, 1, "2 angles but 1"));
}

TEST(ProfileScript, QueriesAndLog) {
    const ScriptResult r =
        run("base(10, 60);\n"  // 89 µsteps = 10.0125°
            "top(-45, 60);\n"
            "var p = position();\n"
            "print('at', p.base, p.top, count());\n"
            "console.log('max', jig.maxSpeed, jig.minSpeed, jig.maxCommands, jig.degPerStep, jig.baseLimitDeg);\n"
            "jig.maxSpeed = 5;\n"
            "print(jig.maxSpeed);\n");
    ASSERT_TRUE(r.ok()) << s(r.error->toString());
    EXPECT_EQ(r.log, (QStringList{QStringLiteral("at 10.0125 -45 2"), QStringLiteral("max 720 10 249 0.1125 720"),
                                  QStringLiteral("720")}));
}

TEST(ProfileScript, RandomIsSeededAndReturnsToTheStart) {
    const ScriptResult a = run("base(30, 60);\nrandom({seed: 5, count: 12});\nprint(JSON.stringify(position()));");
    ASSERT_TRUE(a.ok()) << s(a.error->toString());
    EXPECT_EQ(a.log, QStringList{QStringLiteral("{\"base\":30.0375,\"top\":0}")});  // 267 µsteps
    const ScriptResult b = run("base(30, 60);\nrandom({seed: 5, count: 12});");
    EXPECT_EQ(a.profile, b.profile);
    const ScriptResult c = run("base(30, 60);\nrandom({seed: 6, count: 12});");
    EXPECT_NE(a.profile, c.profile);
    // the same as the C++ generator with the same options
    RandomProfileOptions o = randomPreset(RandomPreset::Fast);
    o.seed = 9;
    o.count = 7;
    o.motors = RandomMotors::Top;
    const ScriptResult d = run("random({preset: 'fast', seed: 9, count: 7, motors: 'top'});");
    ASSERT_TRUE(d.ok()) << s(d.error->toString());
    EXPECT_EQ(d.profile.commands, randomProfile(o).commands);
    for (const PC& cmd : d.profile.commands) {
        EXPECT_EQ(cmd.sourceLine, 1);
    }
}

TEST(ProfileScript, Templates) {
    const ScriptResult r = run("template('yaw-steps', {count: 3});\nprint(count());");
    ASSERT_TRUE(r.ok()) << s(r.error->toString());
    AlignmentStepOptions o;
    o.steps = 3;
    EXPECT_EQ(r.profile.commands, alignmentSteps(core::motion::Motor::Base, o).commands);
    EXPECT_EQ(r.log, QStringList{QStringLiteral("7")});
    EXPECT_TRUE(failsWith(run("\ntemplate('nope');"), IssueCode::ScriptArgument, 2, "unknown template 'nope'"));
}

TEST(ProfileScript, SandboxExposesNoHostObjects) {
    const ScriptResult r =
        run("name([typeof XMLHttpRequest, typeof Qt, typeof require, typeof include, typeof qsTr, typeof gc,\n"
            "      typeof readFile, typeof process, typeof importScripts].join(','));\n"
            "var own = Object.getOwnPropertyNames(this).filter(function (k) {\n"
            "    return ['move', 'base', 'top', 'wait', 'add', 'repeat', 'random', 'template', 'matlab', 'name',\n"
            "            'notes', 'position', 'count', 'print', 'console', 'jig'].indexOf(k) >= 0;\n"
            "});\n"
            "notes(own.length + ' ' + typeof console.log + ' ' + Object.keys(console).join(','));\n");
    ASSERT_TRUE(r.ok()) << s(r.error->toString());
    EXPECT_EQ(s(r.profile.name),
              "undefined,undefined,undefined,undefined,undefined,undefined,undefined,undefined,"
              "undefined");
    EXPECT_EQ(s(r.profile.notes), "16 function log");
}

TEST(ProfileScript, NoFileAccess) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString secret = dir.filePath(QStringLiteral("secret.mjs"));
    {
        QFile f(secret);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("export default 'SECRET-7431'; name('SECRET-7431');\n");
    }
    const QByteArray url = QStringLiteral("file://%1").arg(secret).toUtf8();
    const QByteArray attempts[] = {
        "import('" + url + "').then(function (m) { name(m.default); });",
        "import x from '" + secret.toUtf8() + "';\nname(x);",
        "var r = new XMLHttpRequest();\nr.open('GET', '" + url + "', false);",
        "Qt.include('" + secret.toUtf8() + "');",
        "require('" + secret.toUtf8() + "');",
    };
    for (const QByteArray& source : attempts) {
        const ScriptResult r = run(source.constData());
        EXPECT_FALSE(r.ok()) << source.constData();
        EXPECT_EQ(r.profile.name.indexOf(QStringLiteral("SECRET")), -1) << source.constData();
    }
}

TEST(ProfileScript, NativeBuiltinsCannotOutrunTheTimeLimit) {
    // one native call is not interruptible: the amplifying built-ins refuse huge sizes up front
    const char* bombs[] = {"var s = 'x'.repeat(1 << 28);",
                           "new Array(1e9).fill(0);",
                           "new Array(1e9).join('x');",
                           "JSON.stringify(new Array(1e9));",
                           "var a = [];\na.length = 1e9;\na.sort();",
                           "'' + new Array(1e9);",
                           "'x'.padEnd(1e9);",
                           "Array.from({length: 1e9});"};
    for (const char* source : bombs) {
        const ScriptResult r = run(source, 5.0);
        ASSERT_FALSE(r.ok()) << source;
        EXPECT_EQ(r.error->code, IssueCode::ScriptRuntime) << source;
        EXPECT_NE(r.error->message.indexOf(QStringLiteral("RangeError")), -1) << s(r.error->message);
        EXPECT_LT(r.elapsedS, 1.0) << source;
    }
    // ordinary use is untouched
    const ScriptResult ok =
        run("name([3, 1, 2].sort().map(function (x) { return x * 2; }).join(',') + 'ab'.repeat(2) +\n"
            "     JSON.stringify([1]) + typeof ArrayBuffer + typeof Float64Array);");
    ASSERT_TRUE(ok.ok()) << s(ok.error->toString());
    EXPECT_EQ(s(ok.profile.name), "2,4,6abab[1]undefinedundefined");
}

TEST(ProfileScript, EndlessLoopStopsAtTheTimeLimit) {
    const char* loops[] = {"while (true) {}", "for (;;) { Math.sqrt(2); }",
                           "function spin() { for (;;) {} }\nrepeat(3, spin);",
                           "var a = [];\nfor (;;) { a.length = 0; }"};
    for (const char* source : loops) {
        const ScriptResult r = run(source, 0.2);
        ASSERT_FALSE(r.ok()) << source;
        EXPECT_EQ(r.error->code, IssueCode::ScriptTimeLimit) << source;
        EXPECT_NE(r.error->message.indexOf(QStringLiteral("time limit of 0.2 s")), -1) << s(r.error->message);
        EXPECT_GE(r.elapsedS, 0.2) << source;
        EXPECT_LT(r.elapsedS, 0.2 + 0.8) << source;  // "well under a second over the limit"
    }
    // the engine of the next run is not left interrupted
    EXPECT_TRUE(run("wait(1);").ok());
}

TEST(ProfileScript, SyntaxErrorLine) {
    const ScriptResult r = run("wait(1000);\nbase(10, 60);\nvar x = ;\n");
    EXPECT_TRUE(failsWith(r, IssueCode::ScriptSyntax, 3, "syntax error"));
    EXPECT_TRUE(r.profile.commands.empty());  // nothing ran
    EXPECT_TRUE(failsWith(run("\n\nmove(1, 2, 3, 4"), IssueCode::ScriptSyntax, 3, "syntax error"));
}

TEST(ProfileScript, RuntimeErrorsWithLines) {
    EXPECT_TRUE(failsWith(run("wait(1);\n\n\nnull.foo;"), IssueCode::ScriptRuntime, 4, "TypeError"));
    EXPECT_TRUE(failsWith(run("wait(1);\nundefinedThing();"), IssueCode::ScriptRuntime, 2, "ReferenceError"));
    EXPECT_TRUE(failsWith(run("\nthrow 'boom';"), IssueCode::ScriptRuntime, 2, "uncaught exception: boom"));
    EXPECT_TRUE(
        failsWith(run("function f(i) {\n  if (i == 2) throw new Error('at two');\n  wait(1);\n}\nrepeat(5, f);"),
                  IssueCode::ScriptRuntime, 2, "at two"));
}

TEST(ProfileScript, BadHelperArguments) {
    EXPECT_TRUE(failsWith(run("\n\nmove(1, 2, 3);"), IssueCode::ScriptArgument, 3, "expected 4 arguments, got 3"));
    EXPECT_TRUE(failsWith(run("base('10', 60);"), IssueCode::ScriptArgument, 1, "argument 1 must be a number"));
    EXPECT_TRUE(failsWith(run("function f(i) {\n  top(i, 'fast');\n}\nrepeat(3, f);"), IssueCode::ScriptArgument, 2,
                          "argument 2 must be a number, got a string"));
    EXPECT_TRUE(failsWith(run("wait();"), IssueCode::ScriptArgument, 1, "wait(ms): expected 1 arguments, got 0"));
    EXPECT_TRUE(failsWith(run("repeat(-1, function () {});"), IssueCode::ScriptArgument, 1, "whole number"));
    EXPECT_TRUE(failsWith(run("repeat(2, 3);"), IssueCode::ScriptArgument, 1, "fn must be a function"));
    EXPECT_TRUE(
        failsWith(run("\nrandom({seed: 1, speed: 3});"), IssueCode::ScriptArgument, 2, "unknown option 'speed'"));
    EXPECT_TRUE(failsWith(run("random({minSpeed: 5});"), IssueCode::ScriptArgument, 1, "minSpeed = 5"));
    EXPECT_TRUE(failsWith(run("random({seed: 1.5});"), IssueCode::ScriptArgument, 1, "seed = 1.5"));
    EXPECT_TRUE(failsWith(run("random({count: 200});"), IssueCode::ScriptArgument, 1, "count = 200"));
    EXPECT_TRUE(failsWith(run("add({base: [1, 2]});"), IssueCode::ScriptArgument, 1, "missing key \"top\""));
    EXPECT_TRUE(failsWith(run("add(5);"), IssueCode::ScriptArgument, 1, "expected an object"));
    EXPECT_TRUE(failsWith(run("name(5);"), IssueCode::ScriptArgument, 1, "expected a string"));
}

TEST(ProfileScript, CaughtHelperErrorsStillFail) {
    EXPECT_TRUE(failsWith(run("try {\n  move(1);\n} catch (e) {}\nwait(10);"), IssueCode::ScriptArgument, 2,
                          "expected 4 arguments"));
}

TEST(ProfileScript, TooManyCommands) {
    ScriptOptions o;
    o.maxCommands = 100;
    const ScriptResult r =
        runProfileScript(QStringLiteral("repeat(100, function () { wait(1); });\nwait(1);"), QStringLiteral("t.js"), o);
    EXPECT_TRUE(failsWith(r, IssueCode::ScriptTooLarge, 2, "more than 100 commands"));
    EXPECT_EQ(r.profile.commands.size(), 100U);
}

TEST(ProfileScript, FilesAndDispatch) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString good = dir.filePath(QStringLiteral("good.js"));
    const QString bad = dir.filePath(QStringLiteral("bad.js"));
    for (const auto& [path, text] : {std::pair<QString, QByteArray>{good, "wait(100);\nprint('hi');\n"},
                                     std::pair<QString, QByteArray>{bad, "wait(100);\n\nbase(1);\n"}}) {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(text);
    }
    QStringList log;
    EXPECT_EQ(loadProfileScript(good, ScriptOptions(), &log).commands, std::vector<PC>{PC::wait(100)});
    EXPECT_EQ(log, QStringList{QStringLiteral("hi")});
    EXPECT_EQ(loadProfileFile(good).commands.size(), 1U);
    try {
        loadProfileFile(bad);
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_EQ(std::string(e.what()), s(bad) + ":3: error: base(angle, speed): expected 2 arguments, got 1");
    }
    try {
        loadProfileFile(dir.filePath(QStringLiteral("absent.js")));
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.js: cannot read"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace rimu::devices::test
