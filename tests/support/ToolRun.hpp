// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ToolRun.hpp
/// Runs a command-line tool (the `rimu` under test) as a user would and keeps what it printed.

#include <QByteArray>
#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace rimu::test {

/// @brief The outcome of one run of a tool.
struct ToolRun {
    int exitCode = -1;  ///< −1 when it crashed or did not finish in time
    QByteArray out;     ///< standard output
    QByteArray err;     ///< standard error
};

/// @brief Runs `program args...` and waits at most `timeoutMs` (then kills it).
ToolRun runTool(const QString& program, const QStringList& args, int timeoutMs = 300000);

/// @brief The JSON object in `bytes`; a parse error fails the current test (and gives an empty object).
QJsonObject parseJsonObject(const QByteArray& bytes);

}  // namespace rimu::test
