// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfileJson.hpp
/// Profile files in the JSON format of product.md:
///
///     {"version": 1, "name": "...", "notes": "...", "commands": [C, ...]}
///
/// where each C is `{"wait_ms": N}` (both motors wait) or `{"base": PART, "top": PART}` and each PART is
/// `[ANGLE_DEG, SPEED_DPS]` (relative move, speed magnitude; `[0, 0]` = stay still) or `{"wait_ms": N}` (that
/// motor alone waits N ms; an addition to product.md's format that lets every list of the lab's MATLAB builder be
/// written down). "name" and "notes" are optional. Parsing is strict: an unknown version, a wrong type, a missing or
/// unknown key and anything after the document are errors that name the file, the command index and the key. The
/// writer puts one command per line and numbers in their shortest exact form, so that load(save(p)) == p.

#include "devices/profile/MotionProfile.hpp"

#include <QByteArray>
#include <QJsonValue>
#include <QString>

namespace rimu::devices {

/// The format version this program reads and writes.
constexpr int kProfileFormatVersion = 1;

/// @brief Parses the bytes of a profile file.
/// @param bytes file contents (UTF-8 JSON)
/// @param source file name used in messages
/// @throws engine::InputError "SOURCE[:LINE:COLUMN]: commands[K]: key "base": ..." for anything malformed
MotionProfile parseProfileJson(const QByteArray& bytes, const QString& source);

/// @brief Parses one command in the file format (`{"wait_ms": N}` or `{"base": PART, "top": PART}`).
/// @param value the command
/// @param where location used in messages, e.g. "FILE: commands[3]"
/// @throws engine::InputError "WHERE: key "base": ..." when malformed
ProfileCommand parseProfileCommand(const QJsonValue& value, const QString& where);

/// @brief Reads and parses a profile file.
/// @param path file path
/// @throws engine::InputError when the file cannot be read or is malformed
MotionProfile loadProfileJson(const QString& path);

/// @brief The JSON text of a profile (one command per line, trailing newline).
/// @param profile profile; its numbers must be finite
/// @throws engine::InputError naming the command when a number is NaN or infinite (JSON cannot hold it)
QByteArray profileToJson(const MotionProfile& profile);

/// @brief Writes a profile file atomically (a failure leaves no half-written file).
/// @param profile profile
/// @param path destination
/// @throws engine::InputError when the file cannot be written or a number is not finite
void saveProfileJson(const MotionProfile& profile, const QString& path);

}  // namespace rimu::devices
