// SPDX-License-Identifier: Apache-2.0
#include "cli/Command.hpp"

#include <QCoreApplication>

namespace rimu::cli {

int runAnalyze(const QStringList& /*arguments*/, Io& io) {
    io.err << QCoreApplication::translate("rimu", "this command is not available yet") << "\n";
    return 2;
}

}  // namespace rimu::cli
