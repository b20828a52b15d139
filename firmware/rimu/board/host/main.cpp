// SPDX-License-Identifier: Apache-2.0
// rimu-firmware-host: the RIMU firmware (RimuApp) on the host board layer, served on a pseudo-terminal. It prints the
// pty path and then streams exactly like the board: the legacy 5-byte commands and our framed protocol.
#include "board/host/PtyRunner.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QTimer>

#include <cmath>
#include <cstdio>

namespace {

namespace sim = rimu::devices::sim;

/// The jig turning its base at 30 °/s and swinging its top ±45° with a 12 s period.
sim::JigMotionState demoMotion(double t) {
    constexpr double kPi = 3.14159265358979323846;
    sim::JigMotionState s;
    s.baseDeg = 30.0 * t;
    s.baseRateDps = 30.0;
    s.topDeg = 45.0 * std::sin(2.0 * kPi * t / 12.0);
    s.topRateDps = 45.0 * 2.0 * kPi / 12.0 * std::cos(2.0 * kPi * t / 12.0);
    s.baseSteps = s.baseDeg / 360.0 * 3200.0;
    s.topSteps = s.topDeg / 360.0 * 3200.0;
    s.driversEnabled = true;
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rimu-firmware-host"));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("The RIMU firmware on simulated sensors, served on a pseudo-terminal."));
    parser.addHelpOption();
    const QCommandLineOption speedOption(QStringLiteral("speed"),
                                         QStringLiteral("Simulated seconds per real second (default 1)."),
                                         QStringLiteral("factor"), QStringLiteral("1"));
    const QCommandLineOption seedOption(QStringLiteral("seed"), QStringLiteral("Sensor seed (default 1)."),
                                        QStringLiteral("n"), QStringLiteral("1"));
    const QCommandLineOption motionOption(QStringLiteral("moving"),
                                          QStringLiteral("Move the board (jig base 30 deg/s, top +-45 deg)."));
    const QCommandLineOption noFusionOption(QStringLiteral("no-fusion"),
                                            QStringLiteral("Do not run the on-board Madgwick filter."));
    const QCommandLineOption durationOption(QStringLiteral("exit-after"),
                                            QStringLiteral("Quit after this many real seconds (default: never)."),
                                            QStringLiteral("s"), QStringLiteral("0"));
    parser.addOptions({speedOption, seedOption, motionOption, noFusionOption, durationOption});
    parser.process(app);

    rimu::firmware::host::HostBoardParams board;
    board.seed = parser.value(seedOption).toULongLong();
    rimu::firmware::RimuAppConfig config;
    config.fusion = !parser.isSet(noFusionOption);
    config.serialNumber = 0x51U;
    sim::MotionSource motion;
    if (parser.isSet(motionOption)) {
        motion = demoMotion;
    }
    rimu::firmware::host::HostFirmware firmware(board, config, motion);
    firmware.powerUp();
    rimu::firmware::host::PtyRunner runner(firmware, parser.value(speedOption).toDouble());
    if (!runner.start()) {
        std::fprintf(stderr, "rimu-firmware-host: no pseudo-terminal: %s\n", qPrintable(runner.errorString()));
        return 1;
    }
    QObject::connect(&runner.pty(), &rimu::devices::Transport::stateChanged, [&runner](auto state) {
        if (state == rimu::devices::Transport::State::Failed) {
            std::fprintf(stderr, "rimu-firmware-host: %s\n", qPrintable(runner.errorString()));
            QCoreApplication::exit(1);
        }
    });
    std::printf("%s\n", qPrintable(runner.path()));
    std::fflush(stdout);
    const double exitAfter = parser.value(durationOption).toDouble();
    if (exitAfter > 0.0) {
        QTimer::singleShot(static_cast<int>(exitAfter * 1000.0), &app, &QCoreApplication::quit);
    }
    return app.exec();
}
