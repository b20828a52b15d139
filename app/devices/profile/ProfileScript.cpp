// SPDX-License-Identifier: Apache-2.0
#include "devices/profile/ProfileScript.hpp"

#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/Errors.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJSEngine>
#include <QJSValue>
#include <QJSValueIterator>
#include <QJsonValue>
#include <QObject>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <iterator>
#include <mutex>
#include <thread>

namespace rimu::devices {

namespace cm = core::motion;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

// Fixed internal file names: stack frames are matched against them, whatever the user's file is called.
const QString kUserFile = QStringLiteral("rimu-profile-script.js");
const QString kHelperFile = QStringLiteral("rimu-profile-helpers.js");

const char* const kHelperNames[] = {"move",     "base",   "top",  "wait",  "add",      "repeat", "random",
                                    "template", "matlab", "name", "notes", "position", "count",  "print"};

// Every helper forwards its arguments as one array, so that the native side sees exactly what was passed.
// repeat() loops in JavaScript: the loop is then interruptible and exceptions of `fn` propagate unchanged.
const char kPrelude[] = R"JS((function (api, names) {
    var out = {};
    names.forEach(function (n) {
        out[n] = function () { return api.invoke(n, Array.prototype.slice.call(arguments)); };
    });
    out.repeat = function (n, fn) {
        api.invoke('repeat', [n, fn]);
        for (var i = 0; i < n; ++i) {
            fn(i);
        }
    };
    return out;
}))JS";

// Native built-ins are not interruptible: one call such as new Array(1e9).fill(0) or 'x'.repeat(1e9) would run
// (and allocate) far past the time limit. They get a size check in front; unused binary-data and URL types are
// removed. Loops written in JavaScript stay interruptible, so this only has to cover the amplifying built-ins.
const char kSandbox[] = R"JS((function (global) {
    var limit = 10000000;
    var apply = Reflect.apply;
    function guard(object, name, size) {
        var original = object[name];
        if (typeof original !== 'function') {
            return;
        }
        Object.defineProperty(object, name, {
            value: function () {
                var n = apply(size, this, arguments);
                if (n > limit) {
                    throw new RangeError(name + '(): ' + n + ' elements are more than a profile script may use (' +
                                         limit + ')');
                }
                return apply(original, this, arguments);
            },
            writable: false, configurable: false, enumerable: false
        });
    }
    function ownLength() { return this === null || this === undefined ? 0 : Number(this.length) || 0; }
    ['concat', 'copyWithin', 'every', 'fill', 'filter', 'find', 'findIndex', 'flat', 'flatMap', 'forEach', 'includes',
     'indexOf', 'join', 'lastIndexOf', 'map', 'reduce', 'reduceRight', 'reverse', 'slice', 'some', 'sort', 'splice',
     'toLocaleString', 'toString'].forEach(function (n) { guard(Array.prototype, n, ownLength); });
    guard(Array, 'from', function (a) { return a === null || a === undefined ? 0 : Number(a.length) || 0; });
    guard(String.prototype, 'repeat', function (n) { return this.length * Number(n); });
    guard(String.prototype, 'padStart', function (n) { return Number(n); });
    guard(String.prototype, 'padEnd', function (n) { return Number(n); });
    guard(JSON, 'stringify', function (v) { return Array.isArray(v) ? v.length : 0; });
    ['ArrayBuffer', 'SharedArrayBuffer', 'DataView', 'Atomics', 'Int8Array', 'Uint8Array', 'Uint8ClampedArray',
     'Int16Array', 'Uint16Array', 'Int32Array', 'Uint32Array', 'Float32Array', 'Float64Array', 'URL',
     'URLSearchParams'].forEach(function (n) { delete global[n]; });
}))JS";

QString jsTypeName(const QJSValue& v) {
    if (v.isUndefined()) {
        return tr("undefined");
    }
    if (v.isNull()) {
        return tr("null");
    }
    if (v.isBool()) {
        return tr("a boolean");
    }
    if (v.isNumber()) {
        return tr("a number");
    }
    if (v.isString()) {
        return tr("a string");
    }
    if (v.isArray()) {
        return tr("an array");
    }
    if (v.isCallable()) {
        return tr("a function");
    }
    return tr("an object");
}

/// Innermost frame of the user's script in a V4 stack ("function@url:line" per line), or 0.
int userLineFromStack(const QString& stack) {
    for (const QString& frame : stack.split(QLatin1Char('\n'), Qt::SkipEmptyParts)) {
        const qsizetype colon = frame.lastIndexOf(QLatin1Char(':'));
        if (colon <= 0) {
            continue;
        }
        const QString location = frame.left(colon);
        if (!location.endsWith(kUserFile)) {
            continue;
        }
        bool ok = false;
        const int line = frame.mid(colon + 1).toInt(&ok);
        if (ok && line > 0) {
            return line;
        }
    }
    return 0;
}

/// Innermost frame of the user's script in an evaluate() trace ("function:line:column:url" per entry).
struct TracePosition {
    int line = 0;
    int column = 0;
};
TracePosition userPositionFromTrace(const QStringList& trace) {
    for (const QString& entry : trace) {
        const QStringList parts = entry.split(QLatin1Char(':'));
        if (parts.size() < 4 || !parts.mid(3).join(QLatin1Char(':')).endsWith(kUserFile)) {
            continue;
        }
        TracePosition p;
        p.line = std::max(0, parts.at(1).toInt());
        p.column = std::max(0, parts.at(2).toInt());
        if (p.line > 0) {
            return p;
        }
    }
    return TracePosition();
}

/// Thrown inside the API to abort a helper with a recorded error.
struct HelperFailure {};

}  // namespace

/// The native side of the helpers. It lives for one run.
class ScriptApi : public QObject {
    Q_OBJECT

public:
    ScriptApi(QJSEngine& engine, const ScriptOptions& options, ScriptResult& result)
        : m_engine(engine), m_options(options), m_result(result) {}

    void install() {
        m_stack = m_engine.evaluate(QStringLiteral("(function () { return new Error().stack; })"), kHelperFile);
        QJSValue names = m_engine.newArray(uint(std::size(kHelperNames)));
        for (quint32 i = 0; i < std::size(kHelperNames); ++i) {
            names.setProperty(i, QString::fromLatin1(kHelperNames[i]));
        }
        m_engine.evaluate(QString::fromLatin1(kSandbox), kHelperFile).call({m_engine.globalObject()});
        QJSEngine::setObjectOwnership(this, QJSEngine::CppOwnership);
        const QJSValue factory = m_engine.evaluate(QString::fromLatin1(kPrelude), kHelperFile);
        const QJSValue helpers = factory.call({m_engine.newQObject(this), names});
        QJSValue global = m_engine.globalObject();
        for (const char* name : kHelperNames) {
            global.setProperty(QString::fromLatin1(name), helpers.property(QString::fromLatin1(name)));
        }
        QJSValue console = m_engine.newObject();
        console.setProperty(QStringLiteral("log"), helpers.property(QStringLiteral("print")));
        global.setProperty(QStringLiteral("console"), console);
        QJSValue jig = m_engine.newObject();
        jig.setProperty(QStringLiteral("minSpeed"), int(cm::kMinSpeed));
        jig.setProperty(QStringLiteral("maxSpeed"), int(cm::kMaxSpeed));
        jig.setProperty(QStringLiteral("acceleration"), int(cm::kAcceleration));
        jig.setProperty(QStringLiteral("degPerStep"), cm::degPerStep<double>());
        jig.setProperty(QStringLiteral("maxCommands"), int(cm::kMaxCommands));
        jig.setProperty(QStringLiteral("baseLimitDeg"), double(cm::kBaseTravelLimitSteps) * cm::degPerStep<double>());
        const QJSValue freeze =
            m_engine.globalObject().property(QStringLiteral("Object")).property(QStringLiteral("freeze"));
        freeze.call({jig});
        global.setProperty(QStringLiteral("jig"), jig);
    }

    /// Error recorded by a helper (sticky: reported even when the script caught the exception).
    const std::optional<ProfileIssue>& error() const { return m_error; }

    /// Entry point of every helper.
    Q_INVOKABLE QJSValue invoke(const QString& name, const QJSValue& args) {
        if (m_error) {
            m_engine.throwError(m_error->message);  // a caught failure does not let the script go on building
            return QJSValue();
        }
        try {
            return dispatch(name, args);
        } catch (const HelperFailure&) {
            m_engine.throwError(m_error->message);
            return QJSValue();
        }
    }

private:
    QJSValue dispatch(const QString& name, const QJSValue& args) {
        m_name = name;
        m_args = args;
        m_argc = args.property(QStringLiteral("length")).toInt();
        if (name == QLatin1String("move")) {
            expectCount(4, QStringLiteral("move(baseAngle, baseSpeed, topAngle, topSpeed)"));
            append(ProfileCommand::move(MotorPart::move(numberArg(0), numberArg(1)),
                                        MotorPart::move(numberArg(2), numberArg(3))));
            return QJSValue();
        }
        if (name == QLatin1String("base") || name == QLatin1String("top")) {
            expectCount(2, name + QStringLiteral("(angle, speed)"));
            const MotorPart part = MotorPart::move(numberArg(0), numberArg(1));
            append(name == QLatin1String("base") ? ProfileCommand::move(part, MotorPart::still())
                                                 : ProfileCommand::move(MotorPart::still(), part));
            return QJSValue();
        }
        if (name == QLatin1String("wait")) {
            expectCount(1, QStringLiteral("wait(ms)"));
            append(ProfileCommand::wait(numberArg(0)));
            return QJSValue();
        }
        if (name == QLatin1String("add")) {
            return add();
        }
        if (name == QLatin1String("repeat")) {
            expectCount(2, QStringLiteral("repeat(n, fn)"));
            const double n = numberArg(0);
            if (n != std::floor(n) || n < 0.0 || n > double(m_options.maxCommands)) {
                fail(IssueCode::ScriptArgument,
                     tr("repeat(n, fn): n = %1 must be a whole number 0..%2").arg(n).arg(m_options.maxCommands));
            }
            if (!arg(1).isCallable()) {
                fail(IssueCode::ScriptArgument,
                     tr("repeat(n, fn): fn must be a function, got %1").arg(jsTypeName(arg(1))));
            }
            return QJSValue();
        }
        if (name == QLatin1String("random")) {
            return random();
        }
        if (name == QLatin1String("template")) {
            return templ();
        }
        if (name == QLatin1String("matlab")) {
            return matlab();
        }
        if (name == QLatin1String("name") || name == QLatin1String("notes")) {
            expectCount(1, name + QStringLiteral("(text)"));
            if (!arg(0).isString()) {
                fail(IssueCode::ScriptArgument,
                     tr("%1(text): expected a string, got %2").arg(name, jsTypeName(arg(0))));
            }
            (name == QLatin1String("name") ? m_result.profile.name : m_result.profile.notes) = arg(0).toString();
            return QJSValue();
        }
        if (name == QLatin1String("position")) {
            const MotorPositions p = endPositions(toJigCommands(m_result.profile));
            QJSValue o = m_engine.newObject();
            o.setProperty(QStringLiteral("base"), stepsToDegrees(p.baseSteps));
            o.setProperty(QStringLiteral("top"), stepsToDegrees(p.topSteps));
            return o;
        }
        if (name == QLatin1String("count")) {
            return QJSValue(double(m_result.profile.commands.size()));
        }
        if (name == QLatin1String("print")) {
            QStringList parts;
            for (int i = 0; i < m_argc; ++i) {
                parts << arg(i).toString();
            }
            if (m_result.log.size() < m_options.maxLogLines) {
                m_result.log << parts.join(QLatin1Char(' '));
            }
            return QJSValue();
        }
        fail(IssueCode::ScriptArgument, tr("unknown helper %1").arg(name));
    }

    QJSValue add() {
        expectCount(1, QStringLiteral("add(command)"));
        if (!arg(0).isObject() || arg(0).isArray() || arg(0).isCallable()) {
            fail(IssueCode::ScriptArgument,
                 tr("add(command): expected an object such as {wait_ms: 1000}, got %1").arg(jsTypeName(arg(0))));
        }
        const QJsonValue json = QJsonValue::fromVariant(arg(0).toVariant());
        try {
            append(parseProfileCommand(json, QStringLiteral("add()")));
        } catch (const engine::InputError& e) {
            fail(IssueCode::ScriptArgument, QString::fromStdString(e.what()));
        }
        return QJSValue();
    }

    QJSValue random() {
        if (m_argc > 1) {
            expectCount(1, QStringLiteral("random(options)"));
        }
        const QJSValue options = m_argc == 0 ? QJSValue() : arg(0);
        RandomProfileOptions o = randomPreset(RandomPreset::Slow);
        if (!options.isUndefined()) {
            if (!options.isObject() || options.isArray() || options.isCallable()) {
                fail(IssueCode::ScriptArgument,
                     tr("random(options): expected an object such as {seed: 1}, got %1").arg(jsTypeName(options)));
            }
            const QJSValue preset = options.property(QStringLiteral("preset"));
            if (!preset.isUndefined()) {
                const QString p = preset.toString();
                if (p == QLatin1String("slow")) {
                    o = randomPreset(RandomPreset::Slow);
                } else if (p == QLatin1String("mid")) {
                    o = randomPreset(RandomPreset::Mid);
                } else if (p == QLatin1String("fast")) {
                    o = randomPreset(RandomPreset::Fast);
                } else {
                    fail(IssueCode::ScriptArgument, tr("random(options): preset '%1' is not slow, mid or fast").arg(p));
                }
            }
            QJSValueIterator it(options);
            while (it.hasNext()) {
                it.next();
                const QString key = it.name();
                const QJSValue v = it.value();
                if (key == QLatin1String("preset")) {
                    continue;
                }
                if (key == QLatin1String("motors")) {
                    const QString m = v.toString();
                    if (m == QLatin1String("both")) {
                        o.motors = RandomMotors::Both;
                    } else if (m == QLatin1String("base")) {
                        o.motors = RandomMotors::Base;
                    } else if (m == QLatin1String("top")) {
                        o.motors = RandomMotors::Top;
                    } else {
                        fail(IssueCode::ScriptArgument,
                             tr("random(options): motors '%1' is not both, base or top").arg(m));
                    }
                    continue;
                }
                double* target = nullptr;
                if (key == QLatin1String("minSpeed")) {
                    target = &o.minSpeedDps;
                } else if (key == QLatin1String("maxSpeed")) {
                    target = &o.maxSpeedDps;
                } else if (key == QLatin1String("minAngle")) {
                    target = &o.minAngleDeg;
                } else if (key == QLatin1String("maxAngle")) {
                    target = &o.maxAngleDeg;
                } else if (key == QLatin1String("bothProbability")) {
                    target = &o.bothProbability;
                } else if (key == QLatin1String("restProbability")) {
                    target = &o.restProbability;
                } else if (key == QLatin1String("minRestMs")) {
                    target = &o.minRestMs;
                } else if (key == QLatin1String("maxRestMs")) {
                    target = &o.maxRestMs;
                } else if (key == QLatin1String("maxExcursion")) {
                    target = &o.maxExcursionDeg;
                } else if (key == QLatin1String("startWaitMs")) {
                    target = &o.startWaitMs;
                } else if (key == QLatin1String("endWaitMs")) {
                    target = &o.endWaitMs;
                }
                if (key == QLatin1String("seed") || key == QLatin1String("count")) {
                    const double n = optionNumber(key, v);
                    if (n != std::floor(n) || n < 0.0 || n > 9007199254740992.0) {
                        fail(IssueCode::ScriptArgument,
                             tr("random(options): %1 = %2 must be a whole number ≥ 0").arg(key).arg(n));
                    }
                    if (key == QLatin1String("seed")) {
                        o.seed = uint64_t(n);
                    } else {
                        o.count = n > 1e6 ? 1000000 : int(n);
                    }
                    continue;
                }
                if (target == nullptr) {
                    fail(IssueCode::ScriptArgument,
                         tr("random(options): unknown option '%1' (known: preset, seed, count, minSpeed, maxSpeed, "
                            "minAngle, maxAngle, bothProbability, restProbability, minRestMs, maxRestMs, "
                            "maxExcursion, startWaitMs, endWaitMs, motors)")
                             .arg(key));
                }
                *target = optionNumber(key, v);
            }
        }
        try {
            return appendAll(randomProfile(o));
        } catch (const engine::InputError& e) {
            fail(IssueCode::ScriptArgument, QStringLiteral("random(): %1").arg(QString::fromStdString(e.what())));
        }
    }

    QJSValue templ() {
        if (m_argc < 1 || m_argc > 2) {
            expectCount(1, QStringLiteral("template(name, options)"));
        }
        if (!arg(0).isString()) {
            fail(IssueCode::ScriptArgument,
                 tr("template(name, options): name must be a string, got %1").arg(jsTypeName(arg(0))));
        }
        TemplateParams params;
        if (m_argc == 2 && !arg(1).isUndefined()) {
            const QJSValue options = arg(1);
            if (!options.isObject() || options.isArray() || options.isCallable()) {
                fail(IssueCode::ScriptArgument,
                     tr("template(name, options): expected an object such as {seed: 1}, got %1")
                         .arg(jsTypeName(options)));
            }
            QJSValueIterator it(options);
            while (it.hasNext()) {
                it.next();
                const QString key = it.name();
                const double v = optionNumber(key, it.value());
                if (key == QLatin1String("seed")) {
                    if (v != std::floor(v) || v < 0.0 || v > 9007199254740992.0) {
                        fail(IssueCode::ScriptArgument, tr("template(): seed = %1 must be a whole number ≥ 0").arg(v));
                    }
                    params.seed = uint64_t(v);
                } else if (key == QLatin1String("count")) {
                    if (v != std::floor(v) || v < 1.0 || v > 1e6) {
                        fail(IssueCode::ScriptArgument, tr("template(): count = %1 must be a whole number ≥ 1").arg(v));
                    }
                    params.count = int(v);
                } else if (key == QLatin1String("duration")) {
                    params.durationS = v;
                } else {
                    fail(IssueCode::ScriptArgument,
                         tr("template(): unknown option '%1' (known: seed, count, duration)").arg(key));
                }
            }
        }
        try {
            return appendAll(makeTemplate(arg(0).toString(), params));
        } catch (const engine::InputError& e) {
            fail(IssueCode::ScriptArgument, QStringLiteral("template(): %1").arg(QString::fromStdString(e.what())));
        }
    }

    QJSValue matlab() {
        expectCount(4, QStringLiteral("matlab(baseAngle, baseSpeed, topAngle, topSpeed)"));
        std::vector<double> lists[4];
        const char* names[4] = {"baseAngle", "baseSpeed", "topAngle", "topSpeed"};
        for (int k = 0; k < 4; ++k) {
            const QJSValue a = arg(k);
            if (!a.isArray()) {
                fail(
                    IssueCode::ScriptArgument,
                    tr("matlab(): %1 must be an array of numbers, got %2").arg(QLatin1String(names[k]), jsTypeName(a)));
            }
            const int n = a.property(QStringLiteral("length")).toInt();
            if (n > m_options.maxCommands) {
                fail(IssueCode::ScriptTooLarge, tr("matlab(): %1 has %2 elements, more than %3")
                                                    .arg(QLatin1String(names[k]))
                                                    .arg(n)
                                                    .arg(m_options.maxCommands));
            }
            for (int i = 0; i < n; ++i) {
                const QJSValue v = a.property(quint32(i));
                if (!v.isNumber()) {
                    fail(IssueCode::ScriptArgument, tr("matlab(): %1[%2] must be a number, got %3")
                                                        .arg(QLatin1String(names[k]))
                                                        .arg(i)
                                                        .arg(jsTypeName(v)));
                }
                lists[k].push_back(v.toNumber());
            }
        }
        QString error;
        const MotionProfile p = fromMatlabLists(lists[0], lists[1], lists[2], lists[3], &error);
        if (!error.isEmpty()) {
            fail(IssueCode::ScriptArgument, QStringLiteral("matlab(): %1").arg(error));
        }
        return appendAll(p);
    }

    // --- helpers of the helpers ---

    QJSValue arg(int i) const { return m_args.property(quint32(i)); }

    void expectCount(int n, const QString& signature) {
        if (m_argc != n) {
            fail(IssueCode::ScriptArgument, tr("%1: expected %2 arguments, got %3").arg(signature).arg(n).arg(m_argc));
        }
    }

    double numberArg(int i) {
        const QJSValue v = arg(i);
        if (!v.isNumber()) {
            fail(IssueCode::ScriptArgument,
                 tr("%1(): argument %2 must be a number, got %3").arg(m_name).arg(i + 1).arg(jsTypeName(v)));
        }
        return v.toNumber();
    }

    double optionNumber(const QString& key, const QJSValue& v) {
        if (!v.isNumber()) {
            fail(IssueCode::ScriptArgument,
                 tr("%1(): option %2 must be a number, got %3").arg(m_name, key, jsTypeName(v)));
        }
        return v.toNumber();
    }

    void append(ProfileCommand c) {
        if (m_result.profile.commands.size() >= size_t(m_options.maxCommands)) {
            fail(IssueCode::ScriptTooLarge, tr("the script made more than %1 commands (the jig holds %2)")
                                                .arg(m_options.maxCommands)
                                                .arg(cm::kMaxCommands));
        }
        c.sourceLine = userLine();
        m_result.profile.commands.push_back(c);
    }

    QJSValue appendAll(const MotionProfile& p) {
        const int line = userLine();
        for (ProfileCommand c : p.commands) {
            if (m_result.profile.commands.size() >= size_t(m_options.maxCommands)) {
                append(c);  // fails with the message
            }
            c.sourceLine = line;
            m_result.profile.commands.push_back(c);
        }
        if (m_result.profile.name.isEmpty()) {
            m_result.profile.name = p.name;
        }
        return QJSValue(double(p.commands.size()));
    }

    int userLine() { return userLineFromStack(m_stack.call().toString()); }

    [[noreturn]] void fail(IssueCode code, const QString& message) {
        ProfileIssue issue;
        issue.severity = IssueSeverity::Error;
        issue.code = code;
        issue.line = userLine();
        issue.message = message;
        m_error = issue;
        throw HelperFailure();
    }

    QJSEngine& m_engine;
    const ScriptOptions& m_options;
    ScriptResult& m_result;
    QJSValue m_stack;
    std::optional<ProfileIssue> m_error;
    QString m_name;
    QJSValue m_args;
    int m_argc = 0;
};

namespace {

/// Interrupts the engine when the time limit passes; stopped (and joined) by its destructor.
class Watchdog {
public:
    Watchdog(QJSEngine& engine, double seconds) : m_engine(engine) {
        const auto limit = std::chrono::duration<double>(seconds);
        m_thread = std::thread([this, limit] {
            std::unique_lock<std::mutex> lock(m_mutex);
            if (!m_done.wait_for(lock, limit, [this] { return m_stop; })) {
                m_fired = true;
                m_engine.setInterrupted(true);  // thread-safe by the QJSEngine contract
            }
        });
    }
    ~Watchdog() { stop(); }
    Watchdog(const Watchdog&) = delete;
    Watchdog& operator=(const Watchdog&) = delete;

    void stop() {
        {
            std::lock_guard<std::mutex> lock(m_mutex);
            m_stop = true;
        }
        m_done.notify_all();
        if (m_thread.joinable()) {
            m_thread.join();
        }
    }
    bool fired() const { return m_fired; }

private:
    QJSEngine& m_engine;
    std::mutex m_mutex;
    std::condition_variable m_done;
    bool m_stop = false;
    std::atomic<bool> m_fired{false};
    std::thread m_thread;
};

ProfileIssue scriptIssue(IssueCode code, int line, const QString& message) {
    ProfileIssue issue;
    issue.severity = IssueSeverity::Error;
    issue.code = code;
    issue.line = line;
    issue.message = message;
    return issue;
}

}  // namespace

ScriptResult runProfileScript(const QString& source, const QString& sourceName, const ScriptOptions& options) {
    ScriptResult result;
    result.source = sourceName;
    const auto started = std::chrono::steady_clock::now();
    {
        QJSEngine engine;  // no installExtensions(): no console/qsTr/gc, nothing that reaches files or stderr
        ScriptApi api(engine, options, result);
        api.install();
        QStringList trace;
        QJSValue value;
        bool timedOut = false;
        {
            Watchdog watchdog(engine, options.timeLimitS);
            value = engine.evaluate(source, kUserFile, 1, &trace);
            watchdog.stop();
            timedOut = watchdog.fired();
        }
        const bool threw = !trace.isEmpty() || engine.hasError();  // a returned Error object is no failure
        if (engine.hasError()) {
            value = engine.catchError();
        }
        const TracePosition position = userPositionFromTrace(trace);
        int line = value.isError() ? userLineFromStack(value.property(QStringLiteral("stack")).toString()) : 0;
        if (line == 0) {
            line = position.line;
        }
        if (timedOut) {
            result.error = scriptIssue(
                IssueCode::ScriptTimeLimit, line,
                tr("the script ran longer than its time limit of %1 s (an endless loop?)").arg(options.timeLimitS));
        } else if (api.error()) {
            result.error = api.error();
        } else if (threw) {
            const QString name = value.isError() ? value.property(QStringLiteral("name")).toString() : QString();
            // a syntax error comes from the compiler: its only frame has no function name
            const bool compileError =
                name == QLatin1String("SyntaxError") && trace.size() == 1 && trace.at(0).startsWith(QLatin1Char(':'));
            if (compileError) {
                const QString message = value.property(QStringLiteral("message")).toString();
                result.error = scriptIssue(IssueCode::ScriptSyntax, line,
                                           position.column > 0
                                               ? tr("syntax error at column %1: %2").arg(position.column).arg(message)
                                               : tr("syntax error: %1").arg(message));
            } else if (value.isError()) {
                result.error = scriptIssue(IssueCode::ScriptRuntime, line, value.toString());
            } else {
                result.error =
                    scriptIssue(IssueCode::ScriptRuntime, line, tr("uncaught exception: %1").arg(value.toString()));
            }
        }
        engine.setInterrupted(false);
    }
    result.elapsedS = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

MotionProfile loadProfileScript(const QString& path, const ScriptOptions& options, QStringList* log) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        throw engine::InputError(tr("%1: cannot read: %2").arg(path, file.errorString()).toStdString());
    }
    const QString source = QString::fromUtf8(file.readAll());
    ScriptResult r = runProfileScript(source, path, options);
    if (log != nullptr) {
        *log = r.log;
    }
    if (r.error) {
        throw engine::InputError(r.error->toString(path).toStdString());
    }
    return r.profile;
}

MotionProfile loadProfileFile(const QString& path, const ScriptOptions& options) {
    if (QFileInfo(path).suffix().compare(QLatin1String("js"), Qt::CaseInsensitive) == 0) {
        return loadProfileScript(path, options);
    }
    return loadProfileJson(path);
}

QStringList scriptHelperNames() {
    QStringList names;
    for (const char* n : kHelperNames) {
        names << QString::fromLatin1(n);
    }
    names << QStringLiteral("console") << QStringLiteral("jig");
    return names;
}

}  // namespace rimu::devices

#include "ProfileScript.moc"
