// SPDX-License-Identifier: Apache-2.0
// `rimu sim jig|rimu|lab` (product.md): the simulated devices. With --pty they are served on pseudo-terminals in
// real time (or --speed times real time) until SIGINT/SIGTERM, and stdout gets exactly one line per device,
// "jig: /dev/pts/N" and/or "rimu: /dev/pts/M", flushed at once for scripts. Without --pty an in-process run on a
// stepped clock (as fast as the computer goes) sends a profile and/or a RIMU command and prints what the devices
// answer. Exit status: 0 done (or stopped by a signal), 1 failure (no pseudo-terminal, bad profile), 2 bad command
// line.
//
//   rimu sim jig|rimu|lab [--pty] [--seed N] [--speed FACTOR] [--action CODE] [--duration S] [--profile FILE]
//                         [--drift-ppm PPM] [--latency-ms MS] [--dipole T,D,M[,V]]... [--legacy-firmware] [--no-reset]
//                         [--legacy-rimu]
#include "cli/Command.hpp"
#include "cli/Interrupt.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileScript.hpp"
#include "devices/sim/SimLab.hpp"
#include "devices/sim/SimServer.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTimer>

#include <cmath>
#include <cstdio>
#include <vector>

namespace rimu::cli {
namespace {

namespace sim = rimu::devices::sim;
namespace motion = rimu::core::motion;
namespace proto = rimu::core::protocol;

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

constexpr int kFailure = 1;
constexpr int kUsageError = 2;

QString usage() {
    return tr(
        "Usage: rimu sim jig|rimu|lab [--pty] [--seed N] [--speed FACTOR] [--action CODE] [--duration S]\n"
        "                [--profile FILE] [--drift-ppm PPM] [--latency-ms MS] [--dipole T,D,M[,V]]...\n"
        "                [--legacy-firmware] [--no-reset] [--legacy-rimu]");
}

double number(const QCommandLineParser& parser, const QString& option, bool positive) {
    bool ok = false;
    const double v = parser.value(option).toDouble(&ok);
    if (!ok || !std::isfinite(v) || (positive && v <= 0.0)) {
        const QString text = positive ? tr("--%1: '%2' is not a positive number") : tr("--%1: '%2' is not a number");
        throw engine::InputError(text.arg(option, parser.value(option)).toStdString());
    }
    return v;
}

sim::DipolePass parseDipole(const QString& text) {
    const QStringList parts = text.split(QLatin1Char(','));
    std::vector<double> v;
    for (const QString& p : parts) {
        bool ok = false;
        const double x = p.trimmed().toDouble(&ok);
        if (!ok || !std::isfinite(x)) {
            v.clear();
            break;
        }
        v.push_back(x);
    }
    if ((v.size() != 3 && v.size() != 4) || v[1] <= 0.0) {
        throw engine::InputError(tr("--dipole: '%1' is not TIME_S,DISTANCE_M,MOMENT_AM2[,SPEED_MPS] with a positive "
                                    "distance")
                                     .arg(text)
                                     .toStdString());
    }
    sim::DipolePass d;
    d.closestTime = v[0];
    d.closestDistance = v[1];
    d.moment = sim::Vec3{0.0, 0.0, v[2]};
    d.speed = v.size() == 4 ? v[3] : d.speed;
    return d;
}

/// The profile of the in-process run: 2 s rest, a base move, a top move, both back, 1 s rest.
std::vector<motion::JigCommand> builtInProfile() {
    std::vector<motion::JigCommand> c;
    c.push_back(motion::JigCommand::wait(2000));
    c.push_back(motion::JigCommand{motion::MotorCommand::move(90.0, 60.0), motion::MotorCommand::wait(0)});
    c.push_back(motion::JigCommand{motion::MotorCommand::wait(0), motion::MotorCommand::move(45.0, 90.0)});
    c.push_back(motion::JigCommand{motion::MotorCommand::move(-90.0, 60.0), motion::MotorCommand::move(-45.0, 90.0)});
    c.push_back(motion::JigCommand::wait(1000));
    return c;
}

QString replyText(const QByteArray& bytes) {
    QString s;
    for (const char c : bytes) {
        if (c == 'S' || c == 'N' || c == 'E') {
            s += QStringLiteral("'%1' ").arg(QLatin1Char(c));
        } else if (c == '\r') {
            s += QLatin1String("\\r");
        } else if (c == '\n') {
            s += QLatin1String("\\n ");
        } else {
            s += QLatin1Char(c);
        }
    }
    return s.trimmed();
}

int serve(const QString& which, sim::SimLab& lab, sim::SimulatedRimu& rimuAlone, double speed, Io& io) {
    sim::SimServer server(sim::SimClock::realTime(speed));
    const bool jig = which != QLatin1String("rimu");
    const bool rimu = which != QLatin1String("jig");
    if (jig && !server.addDevice(QStringLiteral("jig"), lab.jig())) {
        io.err << "rimu sim: " << server.errorString() << "\n";
        return kFailure;
    }
    if (rimu && !server.addDevice(QStringLiteral("rimu"), which == QLatin1String("lab")
                                                              ? static_cast<sim::SimDevice&>(lab.rimu())
                                                              : static_cast<sim::SimDevice&>(rimuAlone))) {
        io.err << "rimu sim: " << server.errorString() << "\n";
        return kFailure;
    }
    // SIGINT/SIGTERM end the serving loop (polled: a signal handler may only set a flag).
    InterruptGuard interrupt;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, [] {
        if (InterruptGuard::raised()) {
            QCoreApplication::quit();
        }
    });
    poll.start(50);

    if (jig) {
        io.out << "jig: " << server.slavePath(QStringLiteral("jig")) << "\n";
    }
    if (rimu) {
        io.out << "rimu: " << server.slavePath(QStringLiteral("rimu")) << "\n";
    }
    io.out.flush();
    std::fflush(stdout);
    server.start();
    QCoreApplication::exec();
    server.stop();
    return 0;
}

/// The in-process run: sends the profile and/or the RIMU command, advances in 1 ms steps and prints the replies.
int demo(const QString& which, sim::SimLab& lab, sim::SimulatedRimu& rimuAlone,
         const std::vector<motion::JigCommand>& commands, uint8_t action, double duration, uint64_t seed,
         double driftPpm, Io& io) {
    const bool useJig = which != QLatin1String("rimu");
    const bool useRimu = which != QLatin1String("jig");
    sim::SimulatedJig& jig = lab.jig();
    sim::SimulatedRimu& rimu = which == QLatin1String("lab") ? lab.rimu() : rimuAlone;
    auto advance = [&](double t) {
        if (useJig) {
            jig.advanceTo(t);
        }
        if (useRimu) {
            rimu.advanceTo(t);
        }
    };

    double nominal = 0.0;
    for (const motion::JigCommand& c : commands) {
        nominal += motion::commandDuration<double>(c);
    }
    const double acquisition = duration > 0.0 ? duration : std::ceil(nominal + 1.0);
    io.out << tr("simulated %1, seed %2").arg(which).arg(seed) << "\n";
    QElapsedTimer wall;
    wall.start();

    double t = 0.0;
    if (useJig) {
        std::vector<uint8_t> bytes(proto::jigSequenceBytes(static_cast<uint16_t>(commands.size())));
        const proto::JigEncodeResult r = proto::encodeJigSequence(
            commands.data(), static_cast<uint16_t>(commands.size()), bytes.data(), static_cast<uint16_t>(bytes.size()));
        if (!r.ok()) {
            io.err << "rimu sim: " << tr("the profile cannot be sent to the jig") << "\n";
            return kFailure;
        }
        jig.write(QByteArray(reinterpret_cast<const char*>(bytes.data()), r.length));
        io.out << QStringLiteral("%1 s  ").arg(t, 8, 'f', 3)
               << tr("host -> jig: \"Sc\" + %1 commands (%2 bytes), nominal %3 s")
                      .arg(commands.size())
                      .arg(r.length)
                      .arg(nominal, 0, 'f', 3)
               << "\n";
        // The sequence takes 0.35 s at 57600 baud for 249 commands; give it time like the lab's scripts do.
        t = 0.5;
        advance(t);
    }
    std::vector<sim::TimedBytes> rimuBytes;
    uint64_t rimuTotal = 0;
    if (useRimu) {
        uint8_t cmd[proto::kRimuCommandBytes];
        proto::encodeRimuCommand(proto::RimuCommand{action, static_cast<uint16_t>(std::lround(acquisition))}, cmd);
        rimu.write(QByteArray(reinterpret_cast<const char*>(cmd), proto::kRimuCommandBytes));
        QString hex;
        for (const uint8_t byte : cmd) {
            hex += QStringLiteral("%1 ").arg(byte, 2, 16, QLatin1Char('0')).toUpper();
        }
        io.out << QStringLiteral("%1 s  ").arg(t, 8, 'f', 3)
               << tr("host -> rimu: %1(action 0x%2, %3 s)")
                      .arg(hex)
                      .arg(QString::number(action, 16).toUpper())
                      .arg(std::lround(acquisition))
               << "\n";
    }
    if (useJig) {
        jig.write(QByteArrayLiteral("St"));
        io.out << QStringLiteral("%1 s  ").arg(t, 8, 'f', 3) << tr("host -> jig: \"St\"") << "\n";
    }
    const double end = t + std::max(useJig ? nominal + 2.0 : 0.0, useRimu ? acquisition + 1.0 : 0.0);
    double firstSample = -1.0;
    double lastSample = -1.0;
    while (t < end) {
        t += 0.001;
        advance(t);
        if (useJig) {
            for (const sim::TimedBytes& b : jig.readTimed()) {
                io.out << QStringLiteral("%1 s  ").arg(b.time, 8, 'f', 3)
                       << tr("jig -> host: %1").arg(replyText(b.bytes)) << "\n";
            }
        }
        if (useRimu) {
            for (const sim::TimedBytes& b : rimu.readTimed()) {
                if (firstSample < 0.0) {
                    firstSample = b.time;
                }
                lastSample = b.time;
                rimuTotal += static_cast<uint64_t>(b.bytes.size());
            }
        }
        if (useJig && !useRimu && !jig.running() && jig.stats().completedRuns > 0 && t > 0.6) {
            break;
        }
    }
    if (useJig) {
        const sim::JigMotionState s = jig.stateAt(t);
        io.out << tr("jig: %1 run(s) completed, base at %2°, top at %3°")
                      .arg(jig.stats().completedRuns)
                      .arg(s.baseDeg, 0, 'f', 4)
                      .arg(s.topDeg, 0, 'f', 4)
               << "\n";
    }
    if (useRimu) {
        const sim::SimRimuStats& st = rimu.stats();
        const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(action);
        io.out << tr("rimu: %1 packets, %2 bytes received between %3 s and %4 s (%5 Hz nominal, clock %6 ppm slow)")
                      .arg(st.packets)
                      .arg(rimuTotal)
                      .arg(firstSample, 0, 'f', 3)
                      .arg(lastSample, 0, 'f', 3)
                      .arg(layout != nullptr ? layout->rateHz : 0)
                      .arg(driftPpm)
               << "\n";
    }
    io.out
        << tr("simulated %1 s in %2 s").arg(t, 0, 'f', 3).arg(static_cast<double>(wall.elapsed()) / 1000.0, 0, 'f', 3)
        << "\n";
    return 0;
}

}  // namespace

int runSim(const QStringList& arguments, Io& io) {
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Runs the simulated jig, RIMU, or the RIMU mounted on the jig (lab)."));
    parser.addPositionalArgument(QStringLiteral("device"), tr("jig, rimu or lab"));
    const QCommandLineOption pty(QStringLiteral("pty"),
                                 tr("Serve on pseudo-terminals until stopped; print \"jig: PATH\" / \"rimu: PATH\"."));
    const QCommandLineOption seed(QStringLiteral("seed"), tr("Random seed (default 1)."), QStringLiteral("N"),
                                  QStringLiteral("1"));
    const QCommandLineOption speed(QStringLiteral("speed"),
                                   tr("Simulated seconds per real second with --pty (default 1)."),
                                   QStringLiteral("FACTOR"), QStringLiteral("1"));
    const QCommandLineOption action(QStringLiteral("action"), tr("RIMU action of the in-process run (default 0xA5)."),
                                    QStringLiteral("CODE"), QStringLiteral("0xA5"));
    const QCommandLineOption duration(
        QStringLiteral("duration"), tr("RIMU acquisition time of the in-process run, s (default: the profile + 1 s)."),
        QStringLiteral("S"));
    const QCommandLineOption profile(
        QStringLiteral("profile"), tr("Profile (JSON or JavaScript) of the in-process run (default: a built-in one)."),
        QStringLiteral("FILE"));
    const QCommandLineOption drift(QStringLiteral("drift-ppm"), tr("RIMU clock error, ppm slow (default 2500)."),
                                   QStringLiteral("PPM"));
    const QCommandLineOption latency(QStringLiteral("latency-ms"), tr("RIMU link latency, ms (default 12)."),
                                     QStringLiteral("MS"));
    const QCommandLineOption dipole(QStringLiteral("dipole"),
                                    tr("A vertical magnetic dipole passing the board: closest at TIME s, DISTANCE m, "
                                       "MOMENT A·m², SPEED m/s (default 0.5; 0: it stays). Repeatable."),
                                    QStringLiteral("T,D,M[,V]"));
    const QCommandLineOption legacy(QStringLiteral("legacy-firmware"),
                                    tr("Jig with the 2018 firmware's timing quirks (reference-hardware.md §1.6)."));
    const QCommandLineOption noReset(QStringLiteral("no-reset"), tr("The jig does not reset when its port is opened."));
    const QCommandLineOption legacyRimu(
        QStringLiteral("legacy-rimu"),
        tr("The RIMU speaks only the legacy protocol and is silent to the framed handshake (the lab's board)."));
    parser.addOptions(
        {pty, seed, speed, action, duration, profile, drift, latency, dipole, legacy, noReset, legacyRimu});
    parser.addHelpOption();
    if (!parser.parse(arguments)) {
        io.err << "rimu sim: " << parser.errorText() << "\n" << usage() << "\n";
        return kUsageError;
    }
    if (parser.isSet(QStringLiteral("help"))) {
        io.out << parser.helpText();
        return 0;
    }
    const QStringList pos = parser.positionalArguments();
    if (pos.size() != 1 ||
        (pos[0] != QLatin1String("jig") && pos[0] != QLatin1String("rimu") && pos[0] != QLatin1String("lab"))) {
        io.err << "rimu sim: " << tr("give one device: jig, rimu or lab") << "\n" << usage() << "\n";
        return kUsageError;
    }
    const QString which = pos[0];
    try {
        bool ok = false;
        const qulonglong seedValue = parser.value(seed).toULongLong(&ok, 0);
        if (!ok) {
            throw engine::InputError(
                tr("--seed: '%1' is not a non-negative integer").arg(parser.value(seed)).toStdString());
        }
        const double speedValue = number(parser, QStringLiteral("speed"), true);
        const uint actionValue = parser.value(action).toUInt(&ok, 0);
        if (!ok || actionValue > 0xFF || proto::rimuStreamLayout(static_cast<uint8_t>(actionValue)) == nullptr) {
            throw engine::InputError(tr("--action: '%1' is not a streaming action code (0xA0..0xAA, 0xC0, 0xC1)")
                                         .arg(parser.value(action))
                                         .toStdString());
        }
        const double durationValue = parser.isSet(duration) ? number(parser, QStringLiteral("duration"), true) : 0.0;
        if (durationValue > proto::kRimuMaxDurationS) {
            throw engine::InputError(tr("--duration: at most %1 s").arg(proto::kRimuMaxDurationS).toStdString());
        }

        sim::SimLabParams params;
        params.jig.schedule.legacy = parser.isSet(legacy);
        params.jig.resetOnOpen = !parser.isSet(noReset);
        params.rimu.framed = !parser.isSet(legacyRimu);
        if (parser.isSet(drift)) {
            params.rimu.clockDriftPpm = number(parser, QStringLiteral("drift-ppm"), false);
        }
        if (parser.isSet(latency)) {
            params.rimu.link.latency = number(parser, QStringLiteral("latency-ms"), false) / 1000.0;
            if (params.rimu.link.latency < 0.0) {
                throw engine::InputError(tr("--latency-ms: must not be negative").toStdString());
            }
        }
        for (const QString& d : parser.values(dipole)) {
            params.rimu.model.magnetic.disturbances.push_back(parseDipole(d));
        }
        std::vector<motion::JigCommand> commands = builtInProfile();
        if (parser.isSet(profile)) {
            commands = devices::toJigCommands(devices::loadProfileFile(parser.value(profile)));
            if (commands.empty() || commands.size() > motion::kMaxCommands) {
                throw engine::InputError(tr("%1: the jig takes 1 to %2 commands")
                                             .arg(parser.value(profile))
                                             .arg(motion::kMaxCommands)
                                             .toStdString());
            }
        }

        sim::SimLab lab(params, seedValue);
        sim::SimulatedRimu rimuAlone(params.rimu, sim::deriveSeed(seedValue, 3));
        if (parser.isSet(pty)) {
            return serve(which, lab, rimuAlone, speedValue, io);
        }
        return demo(which, lab, rimuAlone, commands, static_cast<uint8_t>(actionValue), durationValue, seedValue,
                    params.rimu.clockDriftPpm, io);
    } catch (const engine::InputError& e) {
        io.err << "rimu sim: " << QString::fromStdString(e.what()) << "\n";
        return kFailure;
    }
}

}  // namespace rimu::cli
