// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file CliSupport.hpp
/// What several `rimu` sub-commands share: the jig-evaluation options, opening recordings, and writing JSON.

#include "cli/Command.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <QCommandLineParser>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rimu::cli {

/// @brief The options --profile, --scenario, --mag-cal and --alignment of the jig evaluation.
struct EvalOptionSet {
    QCommandLineOption profile;
    QCommandLineOption scenario;
    QCommandLineOption magCal;
    QCommandLineOption alignment;
    EvalOptionSet();
    void addTo(QCommandLineParser& parser) const;
    /// @throws engine::InputError naming the option for a bad value
    engine::JigEvalOptions read(const QCommandLineParser& parser) const;
};

/// @brief A recording opened and prepared for evaluation.
struct PreparedRecording {
    QString path;
    std::unique_ptr<engine::JigEvaluation> evaluation;
};

/// @brief Opens and prepares each file as a jig run.
/// @throws engine::InputError naming the file
std::vector<PreparedRecording> prepareJigRuns(const QStringList& files, const engine::JigEvalOptions& options);

/// @brief The filters of `--filters` (comma-separated, case-insensitive, duplicates dropped; empty: all of `known`).
/// @throws engine::InputError naming an unknown filter and listing the known ones
std::vector<std::string> parseFilters(const QString& list, const std::vector<std::string>& known);

/// @brief Parses the arguments of `rimu COMMAND`: 2 with the error on io.err for a bad command line, 0 after
/// printing the help for --help, nothing when the command should run.
std::optional<int> parseCommandLine(QCommandLineParser& parser, const QStringList& arguments, const QString& command,
                                    Io& io);

/// @brief The recording of `file`, named by the file as the user gave it (our exports keep the name they were made
/// from). @throws engine::InputError naming the file
engine::Recording loadNamed(const QString& file);

/// @brief `--set NAME=VALUE` values by name. @throws engine::InputError naming the option for a malformed one
engine::ParameterSet parseSets(const QStringList& sets);

/// @brief A number for JSON: NaN and infinities become null (JSON has no NaN).
QJsonValue number(double v);

/// @brief Parameters as a JSON object by name.
QJsonObject paramsJson(const engine::ParameterSet& p);

/// @brief Strings as a JSON array.
QJsonArray strings(const std::vector<std::string>& list);

/// @brief Writes `bytes` to `target`: "-" for stdout, otherwise atomically through a temporary file. Returns false
/// (with a message on io.err) when the file cannot be written.
bool writeBytes(const QByteArray& bytes, const QString& target, Io& io);

/// @brief Writes `doc` to `target`: "-" for stdout, otherwise atomically through a temporary file, so that a failure
/// never leaves a half-written output. Returns false (with a message on io.err) when the file cannot be written.
bool writeJson(const QJsonDocument& doc, const QString& target, Io& io);

}  // namespace rimu::cli
