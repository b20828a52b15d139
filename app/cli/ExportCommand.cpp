// SPDX-License-Identifier: Apache-2.0
// `rimu export FILE --csv DIR | --mat OUT.mat` (product.md): any readable recording to one CSV per stream (one row per
// sample, units in the header) or to a MATLAB v5 file. Both writers are atomic: a failure leaves no partial output.
#include "cli/CliSupport.hpp"
#include "cli/Command.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"

#include <QCommandLineParser>
#include <QCoreApplication>

namespace rimu::cli {

int runExport(const QStringList& arguments, Io& io) {
    auto tr = [](const char* text) { return QCoreApplication::translate("rimu", text); };
    QCommandLineParser parser;
    parser.setApplicationDescription(tr("Exports a recording as CSV files (one per stream) or as a MATLAB file."));
    parser.addHelpOption();
    parser.addPositionalArgument(QStringLiteral("FILE"), tr("Recording to export."));
    const QCommandLineOption csvOpt(QStringLiteral("csv"), tr("Write one CSV per stream into DIR."),
                                    QStringLiteral("DIR"));
    const QCommandLineOption matOpt(QStringLiteral("mat"), tr("Write a MATLAB v5 file."), QStringLiteral("OUT"));
    parser.addOption(csvOpt);
    parser.addOption(matOpt);
    if (const auto exit = parseCommandLine(parser, arguments, QStringLiteral("export"), io)) {
        return *exit;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1 || parser.isSet(csvOpt) == parser.isSet(matOpt)) {
        io.err << tr("rimu export: give one FILE and exactly one of --csv DIR or --mat OUT.mat") << "\n";
        return 2;
    }
    try {
        const engine::Recording rec = engine::loadRecording(files.front().toStdString());
        if (parser.isSet(csvOpt)) {
            const auto written = engine::exportCsv(rec, parser.value(csvOpt).toStdString());
            io.out << tr("%1: %2 CSV files in %3").arg(files.front()).arg(written.size()).arg(parser.value(csvOpt))
                   << "\n";
        } else {
            engine::exportMat(rec, parser.value(matOpt).toStdString());
            io.out << tr("%1: written to %2").arg(files.front(), parser.value(matOpt)) << "\n";
        }
    } catch (const engine::InputError& e) {
        io.err << "rimu export: " << QString::fromStdString(e.what()) << "\n";
        return 1;
    }
    return 0;
}

}  // namespace rimu::cli
