// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfileScript.hpp
/// Profile scripts (`.js`): JavaScript run by a fresh QJSEngine that builds the same command list as a JSON file
/// through global helpers. Each helper appends commands and records the script line it was called from, so that
/// validation points at the line.
///
///     move(baseAngle, baseSpeed, topAngle, topSpeed)  both motors (°, °/s magnitude; 0, 0 = still)
///     base(angle, speed)  /  top(angle, speed)        one motor, the other still
///     wait(ms)                                        both motors wait
///     add({...})                                      one command in the JSON file format, e.g.
///                                                     add({base: [30, 100], top: {wait_ms: 1500}})
///     repeat(n, fn)                                   calls fn(i) for i = 0..n−1
///     random({seed, count, minSpeed, maxSpeed, minAngle, maxAngle, bothProbability, restProbability, minRestMs,
///             maxRestMs, maxExcursion, startWaitMs, endWaitMs, motors: "both"|"base"|"top",
///             preset: "slow"|"mid"|"fast"})          a seeded random sequence that returns to where it started
///                                                     (preset defaults, overridden by the other keys); returns the
///                                                     number of commands appended
///     template(name, {seed, count, duration})        a template of ProfileTemplates.hpp (slow, mid, fast,
///                                                     yaw-steps, pitch-steps, gyro-steps, static); returns the count
///     matlab(baseAngle[], baseSpeed[], topAngle[], topSpeed[])  the lab's four MATLAB lists, as createComVector
///     name(text)  /  notes(text)                      profile name and notes
///     position()                                      {base, top}: where the motors are so far, ° (microsteps)
///     count()                                         commands so far
///     print(...)  /  console.log(...)                 a line in the script's log
///     jig                                             read-only constants: minSpeed, maxSpeed, acceleration,
///                                                     degPerStep, maxCommands, baseLimitDeg
///
/// Sandbox: the engine gets no extension (no console with file or stderr output, no `Qt`, no `XMLHttpRequest`, no
/// `import`/`require`); the global object holds ECMAScript built-ins (without the binary-data and URL types) and the
/// helpers only. A watchdog thread interrupts the engine at the time limit. Native built-ins cannot be interrupted,
/// so those that turn a small argument into a long native loop or a large allocation (`repeat`, `padStart/End`,
/// `Array.from`, the length-walking `Array.prototype` methods, `JSON.stringify` of an array) refuse sizes above
/// 10 million with a RangeError. Errors (syntax, exceptions, bad helper arguments, time limit, too many commands)
/// come back as a `ProfileIssue` with the script line. Not covered: the engine has no memory limit of its own.

#include "devices/profile/MotionProfile.hpp"

#include <QString>
#include <QStringList>

#include <optional>

namespace rimu::devices {

/// @brief Limits of a script run.
struct ScriptOptions {
    double timeLimitS = 2.0;  ///< wall-clock limit of the whole run, s. Default 2
    int maxCommands = 10000;  ///< the run fails once the script has made more commands. Default 10000
    int maxLogLines = 1000;   ///< print() lines kept (later ones are counted, not kept). Default 1000
};

/// @brief What a script run produced.
struct ScriptResult {
    MotionProfile profile;              ///< commands made (up to the error, if any), with their source lines
    std::optional<ProfileIssue> error;  ///< the first error (code Script*), with its line; empty on success
    QStringList log;                    ///< print()/console.log() lines
    QString source;                     ///< the run's source name, for `error->toString(source)`
    double elapsedS = 0.0;              ///< wall-clock time of the run, s

    /// @brief True when the script ran to its end without error.
    bool ok() const { return !error.has_value(); }
};

/// @brief Runs a profile script.
/// @param source script text
/// @param sourceName name of the script for messages (e.g. its path), returned in `ScriptResult::source`; never
/// used to resolve or read anything
/// @param options limits
ScriptResult runProfileScript(const QString& source, const QString& sourceName,
                              const ScriptOptions& options = ScriptOptions());

/// @brief Reads and runs a script file.
/// @param path file path
/// @param options limits
/// @param log receives the script's print() lines (may be null)
/// @throws engine::InputError "PATH:LINE: error: ..." when the file cannot be read or the script fails
MotionProfile loadProfileScript(const QString& path, const ScriptOptions& options = ScriptOptions(),
                                QStringList* log = nullptr);

/// @brief Loads a profile file: `.js` as a script, anything else as JSON.
/// @param path file path
/// @param options limits of a script
/// @throws engine::InputError naming the file (and the command, key or line) on any problem
MotionProfile loadProfileFile(const QString& path, const ScriptOptions& options = ScriptOptions());

/// @brief Names of the global helpers a script sees.
QStringList scriptHelperNames();

}  // namespace rimu::devices
