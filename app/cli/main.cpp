// SPDX-License-Identifier: Apache-2.0
// `rimu`: the command-line face of the engine (product.md, "The command-line tool"). Sub-commands are listed in
// kCommands; each parses its own options.
#include "cli/Command.hpp"
#include "engine/report/ReportRender.hpp"

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>
#include <cstring>
#include <iterator>
#include <memory>

namespace {

using rimu::cli::Command;

constexpr Command kCommands[] = {
    {"demo", QT_TRANSLATE_NOOP("rimu", "Run every filter on a simulated jig profile and print its errors"),
     &rimu::cli::runDemo},
    {"bench", QT_TRANSLATE_NOOP("rimu", "Run filters on recordings and report KTE/RMSE or BROAD errors"),
     &rimu::cli::runBench},
    {"optimize", QT_TRANSLATE_NOOP("rimu", "Tune a filter's parameters on jig recordings (grid, GA, NLopt)"),
     &rimu::cli::runOptimize},
    {"export", QT_TRANSLATE_NOOP("rimu", "Export a recording as CSV (one file per stream) or MATLAB .mat"),
     &rimu::cli::runExport},
    {"calibrate", QT_TRANSLATE_NOOP("rimu", "Magnetometer ellipsoid or gyro bias/gain calibration"),
     &rimu::cli::runCalibrate},
    {"align", QT_TRANSLATE_NOOP("rimu", "Misalignment polynomials from yaw/pitch alignment runs; jig time sync"),
     &rimu::cli::runAlign},
    {"report", QT_TRANSLATE_NOOP("rimu", "Write an HTML or PDF report of filters on recordings (tables and plots)"),
     &rimu::cli::runReport},
    {"analyze", QT_TRANSLATE_NOOP("rimu", "Quasi-static, long-term stability and magnetic-disturbance analyses"),
     &rimu::cli::runAnalyze},
    {"jig", QT_TRANSLATE_NOOP("rimu", "Check or preview a jig motion profile (JSON or JavaScript)"),
     &rimu::cli::runJig},
    {"sim", QT_TRANSLATE_NOOP("rimu", "Run the simulated jig, RIMU or both (optionally on pseudo-terminals)"),
     &rimu::cli::runSim},
    {"acquire", QT_TRANSLATE_NOOP("rimu", "Run a profile on the jig while recording the RIMU into a session"),
     &rimu::cli::runAcquire},
};

void printUsage(QTextStream& s) {
    s << QCoreApplication::translate("rimu", "Usage: rimu COMMAND [OPTIONS]") << "\n\n"
      << QCoreApplication::translate("rimu", "Commands:") << "\n";
    for (const Command& c : kCommands) {
        s << "  " << QString::fromLatin1(c.name).leftJustified(10) << QCoreApplication::translate("rimu", c.summary)
          << "\n";
    }
    s << "\n" << QCoreApplication::translate("rimu", "rimu COMMAND --help describes a command's options.") << "\n";
}

}  // namespace

int main(int argc, char** argv) {
    // Only `rimu report` renders plots and so needs a QApplication (offscreen when there is no display).
    const bool rendering = argc > 1 && std::strcmp(argv[1], "report") == 0;
    const std::unique_ptr<QCoreApplication> app = rendering ? rimu::engine::createRenderingApplication(argc, argv)
                                                            : std::make_unique<QCoreApplication>(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("rimu"));
    QCoreApplication::setApplicationVersion(QStringLiteral(RIMU_VERSION));
    QCoreApplication::setOrganizationName(QStringLiteral("RIMU Workbench"));

    QTextStream out(stdout);
    QTextStream err(stderr);
    rimu::cli::Io io{out, err};

    const QStringList args = QCoreApplication::arguments();
    if (args.size() < 2 || args.at(1) == QLatin1String("--help") || args.at(1) == QLatin1String("-h")) {
        printUsage(args.size() < 2 ? err : out);
        return args.size() < 2 ? 2 : 0;
    }
    if (args.at(1) == QLatin1String("--version")) {
        out << "rimu " << QCoreApplication::applicationVersion() << "\n";
        return 0;
    }
    for (const Command& c : kCommands) {
        if (args.at(1) == QLatin1String(c.name)) {
            return c.run(args.mid(1), io);
        }
    }
    err << QCoreApplication::translate("rimu", "rimu: unknown command '%1'").arg(args.at(1)) << "\n";
    printUsage(err);
    return 2;
}
