// SPDX-License-Identifier: Apache-2.0
// rimu-workbench: the desktop application. main() only wires: settings, language, palette, the main window, and the
// options that regenerate the documentation's screenshots and measure the live plots.
//
//   rimu-workbench [--simulation|--no-simulation] [--screenshot FILE [--after S]] [--measure-live S [--rate HZ]]
#include "devices/profile/MotionProfile.hpp"
#include "gui/GuiSettings.hpp"
#include "gui/LivePanel.hpp"
#include "gui/MainWindow.hpp"
#include "gui/ProfileEditor.hpp"
#include "gui/RunController.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QApplication>
#include <QCommandLineParser>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QSettings>
#include <QTimer>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <memory>

namespace {

using namespace rimu;

double cpuSeconds() {
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

/// A short profile for the screenshot: rest, both motors out and back.
devices::MotionProfile screenshotProfile() {
    devices::MotionProfile p;
    p.name = QStringLiteral("screenshot");
    p.commands.push_back(devices::ProfileCommand::wait(2000));
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(90, 60), devices::MotorPart::move(45, 45)));
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(-180, 90), devices::MotorPart::still()));
    p.commands.push_back(
        devices::ProfileCommand::move(devices::MotorPart::move(90, 60), devices::MotorPart::move(-45, 45)));
    p.commands.push_back(devices::ProfileCommand::wait(1000));
    return p;
}

/// Feeds the live pipeline (plots, filters, 3D) with synthetic samples at `rateHz` for `seconds` and prints the CPU
/// time it took per second of wall time: the figure of "live plot CPU use".
int measureLive(gui::MainWindow& window, double seconds, double rateHz) {
    struct State {
        QElapsedTimer wall;
        double t = 0.0;
        uint32_t index = 0;
        double cpu0 = 0.0;
    };
    auto state = std::make_shared<State>();
    auto* timer = new QTimer(&window);
    // RIMU_MEASURE_PAUSED=1: the same with the plots paused, to separate the plots from the filters and the 3D view.
    if (qEnvironmentVariableIntValue("RIMU_MEASURE_PAUSED") == 1) {
        window.livePanel()->setPaused(true);
    }
    state->cpu0 = cpuSeconds();
    state->wall.start();
    QObject::connect(timer, &QTimer::timeout, &window, [&window, state, seconds, rateHz] {
        const double now = static_cast<double>(state->wall.nsecsElapsed()) * 1e-9;
        std::vector<gui::LiveSample> batch;
        while (state->t < now) {
            const double t = state->t;
            gui::LiveSample s;
            s.t = t;
            s.raw.index = state->index++;
            s.raw.fields = 0x3F;  // LSM gyro/acc, LIS mag, BNO acc/mag/gyro: 18 raw channels
            for (int k = 0; k < 3; ++k) {
                const double ph = 2.0 * M_PI * (0.3 + 0.1 * k) * t;
                s.raw.lsmGyro[k] = static_cast<int16_t>(3000.0 * std::sin(ph));
                s.raw.lsmAcc[k] = static_cast<int16_t>(k == 2 ? 4096 : 200.0 * std::cos(ph));
                s.raw.lisMag[k] = static_cast<int16_t>(k == 0 ? 3000 : 300.0 * std::sin(ph));
                s.raw.bnoAcc[k] = static_cast<int16_t>(k == 2 ? 1024 : 30.0 * std::cos(ph));
                s.raw.bnoMag[k] = static_cast<int16_t>(k == 0 ? 5000 : 300.0 * std::cos(ph));
                s.raw.bnoGyro[k] = static_cast<int16_t>(1500.0 * std::sin(ph));
            }
            batch.push_back(s);
            state->t += 1.0 / rateHz;
        }
        window.showLiveSamples(batch);
        if (now >= seconds) {
            const double cpu = cpuSeconds() - state->cpu0;
            std::printf(
                "live pipeline at %.0f Hz for %.1f s: %.2f s CPU = %.1f %% of one core; %llu samples, %llu points "
                "plotted\n",
                rateHz, now, cpu, 100.0 * cpu / now,
                static_cast<unsigned long long>(window.livePanel()->samplesShown()),
                static_cast<unsigned long long>(window.livePanel()->pointsShown()));
            std::fflush(stdout);
            QCoreApplication::exit(0);
        }
    });
    timer->start(10);  // a link batch every 10 ms (DeviceLink cuts batches every 20 ms at most)
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName(QStringLiteral("RIMU"));
    QCoreApplication::setApplicationName(QStringLiteral("rimu-workbench"));
    QCoreApplication::setApplicationVersion(QStringLiteral(RIMU_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QCoreApplication::translate("main", "RIMU Workbench"));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption simulation(QStringLiteral("simulation"),
                                        QCoreApplication::translate("main", "Open on the simulated lab."));
    const QCommandLineOption noSimulation(QStringLiteral("no-simulation"),
                                          QCoreApplication::translate("main", "Never start the simulated lab."));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QCoreApplication::translate("main", "Run a short profile on the simulated lab and save the window to FILE."),
        QStringLiteral("FILE"));
    const QCommandLineOption after(QStringLiteral("after"),
                                   QCoreApplication::translate("main", "Seconds into the run for --screenshot."),
                                   QStringLiteral("S"), QStringLiteral("6"));
    const QCommandLineOption measure(
        QStringLiteral("measure-live"),
        QCoreApplication::translate("main",
                                    "Feed the live views synthetic samples for S seconds and print the CPU used."),
        QStringLiteral("S"));
    const QCommandLineOption rate(QStringLiteral("rate"),
                                  QCoreApplication::translate("main", "Sample rate of --measure-live, Hz."),
                                  QStringLiteral("HZ"), QStringLiteral("1000"));
    const QCommandLineOption streamOnly(
        QStringLiteral("stream-only"),
        QCoreApplication::translate("main", "With --screenshot: no profile run, the simulated RIMU streaming only."));
    parser.addOptions({simulation, noSimulation, screenshot, after, measure, rate, streamOnly});
    parser.process(app);

    const QSettings settings;
    gui::installTranslations(app, settings.value(QLatin1String(gui::settingskey::kLanguage)).toString());
    gui::applyPalette(app, gui::paletteFromName(settings.value(QLatin1String(gui::settingskey::kPalette)).toString()));

    gui::MainWindowOptions options;
    if (parser.isSet(simulation) || parser.isSet(screenshot)) {
        options.simulation = gui::MainWindowOptions::Simulation::Always;
    }
    if (parser.isSet(noSimulation) || parser.isSet(measure)) {
        options.simulation = gui::MainWindowOptions::Simulation::Never;
    }
    if (parser.isSet(screenshot)) {
        options.evaluateAfterRun = false;
    }
    gui::MainWindow window(options);
    window.show();

    if (parser.isSet(measure)) {
        bool ok = false;
        const double seconds = parser.value(measure).toDouble(&ok);
        const double hz = parser.value(rate).toDouble();
        if (!ok || seconds <= 0.0 || !(hz > 0.0)) {
            std::fprintf(stderr, "rimu-workbench: --measure-live needs a positive number of seconds and --rate Hz\n");
            return 2;
        }
        measureLive(window, seconds, hz);
    }
    if (parser.isSet(screenshot)) {
        const QString file = parser.value(screenshot);
        const int afterMs = static_cast<int>(parser.value(after).toDouble() * 1000.0);
        window.profileEditor()->setProfile(screenshotProfile());
        const bool run = !parser.isSet(streamOnly);
        QTimer::singleShot(1500, &window, [&window, file, afterMs, run] {
            QString error;
            if (run && !window.startRun(&error)) {
                std::fprintf(stderr, "rimu-workbench: %s\n", qPrintable(error));
                QCoreApplication::exit(1);
                return;
            }
            QTimer::singleShot(afterMs, &window, [&window, file] {
                const bool saved = window.screenshot().save(file);
                std::fprintf(saved ? stdout : stderr, "%s %s\n", saved ? "saved" : "cannot write", qPrintable(file));
                window.abortRun();
                QCoreApplication::exit(saved ? 0 : 1);
            });
        });
    }
    return QApplication::exec();
}
