// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Command.hpp
/// A `rimu` sub-command: its name, a one-line summary and the function that runs it.

#include <QStringList>
#include <QTextStream>

namespace rimu::cli {

/// Output streams of a command run (stdout for results, stderr for errors and progress).
struct Io {
    QTextStream& out;
    QTextStream& err;
};

/// Runs a sub-command with its own arguments (argv[0] is the sub-command's name); returns the exit status.
using CommandFunction = int (*)(const QStringList& arguments, Io& io);

struct Command {
    const char* name;
    const char* summary;  ///< untranslated source text; shown through QCoreApplication::translate
    CommandFunction run;
};

int runDemo(const QStringList& arguments, Io& io);
int runBench(const QStringList& arguments, Io& io);
int runCalibrate(const QStringList& arguments, Io& io);
int runOptimize(const QStringList& arguments, Io& io);
int runExport(const QStringList& arguments, Io& io);
int runAlign(const QStringList& arguments, Io& io);
int runReport(const QStringList& arguments, Io& io);
int runAnalyze(const QStringList& arguments, Io& io);
int runJig(const QStringList& arguments, Io& io);
int runSim(const QStringList& arguments, Io& io);
int runAcquire(const QStringList& arguments, Io& io);

}  // namespace rimu::cli
