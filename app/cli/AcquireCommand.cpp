// SPDX-License-Identifier: Apache-2.0
// `rimu acquire --rimu PORT --jig PORT --profile PROFILE --action 0xA5 --out SESSION`: a headless lab run. The
// RIMU's protocol is found by the framed handshake (legacy when unanswered; --protocol legacy skips it); stdout
// gets one summary line naming the session, the outcome and the protocol.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "cli/Interrupt.hpp"
#include "devices/acquire/LabRun.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "devices/profile/ProfileScript.hpp"
#include "engine/Errors.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>
#include <QTimer>

namespace rimu::cli {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

}  // namespace

int runAcquire(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Run a profile on the jig while recording the RIMU into a session file."));
    parser.addHelpOption();
    parser.addOption({"rimu", tr("RIMU port: a tty path, bt:NAME or bt:ADDRESS"), "port"});
    parser.addOption({"jig", tr("jig port: a tty path"), "port"});
    parser.addOption({"profile", tr("motion profile (.json or .js)"), "file"});
    parser.addOption({"action", tr("RIMU action code (default 0xA5)"), "code", "0xA5"});
    parser.addOption({"duration", tr("RIMU acquisition time in s (default: the profile's duration + 2 s)"), "s"});
    parser.addOption({"out", tr("session file to create"), "file"});
    parser.addOption({"no-reset-wait", tr("do not wait 3 s for the jig's Arduino to reset (simulators)")});
    parser.addOption({"connect-timeout", tr("seconds to wait for both devices (default 40)"), "s", "40"});
    parser.addOption({"note", tr("a note recorded in the session"), "text"});
    parser.addOption({"protocol",
                      tr("RIMU protocol: auto (framed handshake, legacy when unanswered; default) or legacy"), "p",
                      "auto"});
    parser.addOption(
        {"handshake-ms", tr("wait for the framed handshake reply per attempt, ms (default 300)"), "ms", "300"});
    parser.addOption({"json", tr("write the run summary as JSON to a file or - for stdout"), "out"});
    if (!parser.parse(arguments)) {
        io.err << parser.errorText() << "\n";
        return 2;
    }
    if (parser.isSet("help")) {
        io.out << parser.helpText();
        return 0;
    }
    for (const char* required : {"rimu", "jig", "profile", "out"}) {
        if (!parser.isSet(required)) {
            io.err << tr("rimu acquire: --%1 is required").arg(QString::fromLatin1(required)) << "\n";
            return 2;
        }
    }
    bool ok = false;
    const uint action = parser.value("action").toUInt(&ok, 0);
    if (!ok || action > 0xFF) {
        io.err << tr("rimu acquire: --action '%1' is not an action code such as 0xA5").arg(parser.value("action"))
               << "\n";
        return 2;
    }
    uint duration = 0;
    if (parser.isSet("duration")) {
        duration = parser.value("duration").toUInt(&ok);
        if (!ok || duration == 0 || duration > 65279) {
            io.err << tr("rimu acquire: --duration '%1' must be 1..65279 s").arg(parser.value("duration")) << "\n";
            return 2;
        }
    }
    const int connectTimeout = parser.value("connect-timeout").toInt(&ok);
    if (!ok || connectTimeout <= 0) {
        io.err << tr("rimu acquire: --connect-timeout '%1' must be a positive number of seconds")
                      .arg(parser.value("connect-timeout"))
               << "\n";
        return 2;
    }

    const QString protocol = parser.value("protocol");
    if (protocol != QLatin1String("auto") && protocol != QLatin1String("legacy")) {
        io.err << tr("rimu acquire: --protocol '%1' must be auto or legacy").arg(protocol) << "\n";
        return 2;
    }
    const int handshakeMs = parser.value("handshake-ms").toInt(&ok);
    if (!ok || handshakeMs <= 0 || handshakeMs > 60000) {
        io.err << tr("rimu acquire: --handshake-ms '%1' must be 1..60000").arg(parser.value("handshake-ms")) << "\n";
        return 2;
    }

    devices::LabRunConfig config;
    config.rimu.handshakeTimeoutMs = handshakeMs;
    if (protocol == QLatin1String("legacy")) {
        config.rimu.handshakeAttempts = 0;
    }
    try {
        const devices::MotionProfile profile = devices::loadProfileFile(parser.value("profile"));
        const auto issues = devices::validateProfile(profile);
        if (devices::hasErrors(issues)) {
            for (const auto& issue : issues) {
                io.err << issue.toString(parser.value("profile")) << "\n";
            }
            return 1;
        }
        config.commands = devices::toJigCommands(profile);
        config.profileDurationS = devices::previewCommands(config.commands).durationS;
        config.profileJson = devices::profileToJson(profile).toStdString();
    } catch (const engine::InputError& e) {
        io.err << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
    config.rimuPort = parser.value("rimu");
    config.jigPort = parser.value("jig");
    config.action = static_cast<uint8_t>(action);
    config.durationS = static_cast<uint16_t>(duration);
    config.sessionPath = parser.value("out").toStdString();
    config.softwareVersion = QCoreApplication::applicationVersion().toStdString();
    config.jigResetWait = !parser.isSet("no-reset-wait");
    config.connectTimeoutMs = connectTimeout * 1000;
    for (const QString& note : parser.values("note")) {
        config.notes.push_back(note.toStdString());
    }

    devices::LabRun run(config);
    QObject::connect(&run, &devices::LabRun::status, [&io](const QString& text) {
        io.err << text << "\n";
        io.err.flush();
    });
    // Ctrl-C aborts the run (the jig is reset by closing its port) and keeps everything recorded so far.
    InterruptGuard interrupt;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &run, [&run] {
        if (InterruptGuard::raised()) {
            run.abort();
        }
    });
    poll.start(100);
    const devices::LabRunResult result = run.runBlocking();
    const char* outcome = result.outcome == devices::LabRunOutcome::Completed ? "completed"
                          : result.outcome == devices::LabRunOutcome::Aborted ? "aborted"
                                                                              : "failed";
    // One summary line on stdout for scripts (stderr when stdout carries the JSON); the status lines went to stderr.
    QTextStream& summaryOut = parser.value("json") == QLatin1String("-") ? io.err : io.out;
    summaryOut << tr("%1: %2, RIMU protocol %3, %4 of %5 samples, %6 jig replies, %7 slips")
                      .arg(parser.value("out"), QString::fromLatin1(outcome),
                           QString::fromLatin1(devices::rimuProtocolName(result.protocol)))
                      .arg(result.samples)
                      .arg(result.expectedSamples)
                      .arg(result.replies)
                      .arg(result.slips)
               << "\n";
    summaryOut.flush();

    if (parser.isSet("json")) {
        const QJsonObject summary{{"outcome", outcome},
                                  {"message", result.message},
                                  {"session", parser.value("out")},
                                  {"samples", static_cast<qint64>(result.samples)},
                                  {"expected_samples", static_cast<qint64>(result.expectedSamples)},
                                  {"jig_replies", static_cast<qint64>(result.replies)},
                                  {"slips", static_cast<qint64>(result.slips)},
                                  {"lost_frames", static_cast<qint64>(result.lostFrames)},
                                  {"rimu_protocol", QString::fromLatin1(devices::rimuProtocolName(result.protocol))},
                                  {"rimu_bytes", static_cast<qint64>(result.rimuBytes)},
                                  {"seconds", result.seconds}};
        if (!writeJson(QJsonDocument(summary), parser.value("json"), io)) {
            return 1;
        }
    }
    return result.outcome == devices::LabRunOutcome::Completed ? 0 : 1;
}

}  // namespace rimu::cli
