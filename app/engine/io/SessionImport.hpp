// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SessionImport.hpp
/// Reading our session files (SessionSchema.hpp) as a Recording, also while they are still being written and after a
/// crash (the WAL is recovered by SQLite).

#include "engine/Recording.hpp"

#include <string>

namespace rimu::engine {

/// @brief True when the file starts with the SQLite header (detection by content; the meta table decides the rest).
bool looksLikeSqlite(const std::string& path);

/// @brief Reads a session: the RIMU samples scaled as the lab's scripts scale them (meta `lab_scaling`), the BNO
/// quaternion, temperature, the jig commands and reply times (s since "St" was sent), and every meta value as
/// metadata. Time is the device timestamp when the device sent one, else k/fs as the lab's files have it.
/// @throws InputError naming the file and the table or meta key for a database that is not a session, a newer
///         format version, a missing rate, or inconsistent rows
Recording importSession(const std::string& path);

}  // namespace rimu::engine
