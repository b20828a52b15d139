// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SessionSchema.hpp
/// The session file (issue 4, "Acquisition and sessions"): one SQLite database in WAL mode, written in the background
/// during a run by devices::SessionWriter and read back as a Recording by importSession. One schema, one place.
///
/// Tables (all times are host steady-clock nanoseconds since the session's t0, `rx_ns`, taken at receipt):
/// - `meta(key, value)`: format, versions, profile JSON, device info, calibrations, parameters, action code, ...
/// - `raw(id, device, rx_ns, bytes)`: every byte received or sent, as chunks, before any decoding
/// - `samples(id, device, rx_ns, device_us, seq, present, flags, <one int16 column per field>)`: decoded RIMU
///   samples in raw counts, NULL where the packet has no such field; `seq` counts lost packets (t = seq/fs), `flags`
///   are core::protocol::RimuSampleFlag bits (implausible, first after a resync)
/// - `jig(id, rx_ns, kind, command_index, text)`: jig replies ('S', 'N', 'E', error texts) and what was sent
/// - `events(id, rx_ns, device, kind, message)`: link states, byte slips, resyncs, decoder errors
/// - `notes(id, wall_utc, text)`: operator notes

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cstdint>

namespace rimu::engine::session {

/// `meta.format`: identifies our files among SQLite databases (detection is by content).
inline constexpr const char* kFormatName = "rimu-session";
/// `meta.format_version`: bumped on incompatible schema changes; readers reject newer versions.
inline constexpr int kFormatVersion = 1;

/// @brief The decoded-sample fields in column order: raw int16 counts as the RIMU sends them (reference-hardware.md
/// §2.2). Groups of three are x, y, z; the quaternion is w, x, y, z (2^14 = 1).
// clang-format off: one sensor per line
enum class Field : uint8_t {
    LsmGyrX,
    LsmGyrY,
    LsmGyrZ,
    LsmAccX,
    LsmAccY,
    LsmAccZ,
    LisMagX,
    LisMagY,
    LisMagZ,
    BnoAccX,
    BnoAccY,
    BnoAccZ,
    BnoMagX,
    BnoMagY,
    BnoMagZ,
    BnoGyrX,
    BnoGyrY,
    BnoGyrZ,
    QuatW,
    QuatX,
    QuatY,
    QuatZ,
    LsmTemp,
    BnoLinAccX,
    BnoLinAccY,
    BnoLinAccZ,
    Count
};
// clang-format on

/// Number of decoded-sample fields.
inline constexpr int kFieldCount = static_cast<int>(Field::Count);

/// Column names of `samples`, in `Field` order.
inline constexpr const char* kFieldColumns[kFieldCount] = {
    "lsm_gyr_x", "lsm_gyr_y", "lsm_gyr_z", "lsm_acc_x", "lsm_acc_y", "lsm_acc_z", "lis_mag_x", "lis_mag_y", "lis_mag_z",
    "bno_acc_x", "bno_acc_y", "bno_acc_z", "bno_mag_x", "bno_mag_y", "bno_mag_z", "bno_gyr_x", "bno_gyr_y", "bno_gyr_z",
    "quat_w",    "quat_x",    "quat_y",    "quat_z",    "lsm_temp",  "bno_lin_x", "bno_lin_y", "bno_lin_z"};

/// Field groups (a bit each in `samples.present`): the fields of the legacy packets, one concept with the wire.
using Group = core::protocol::RimuField;
/// Number of groups.
inline constexpr int kGroupCount = core::protocol::kRimuFieldCount;

/// First field and field count of a group.
struct GroupSpan {
    Field first;
    uint8_t count;
};

/// Fields of each group, in `Group` order.
inline constexpr GroupSpan kGroupFields[kGroupCount] = {
    {Field::LsmGyrX, 3}, {Field::LsmAccX, 3}, {Field::LisMagX, 3}, {Field::BnoAccX, 3},   {Field::BnoMagX, 3},
    {Field::BnoGyrX, 3}, {Field::QuatW, 4},   {Field::LsmTemp, 1}, {Field::BnoLinAccX, 3}};

/// Bit of a group in `samples.present`.
constexpr uint16_t groupBit(Group g) { return core::protocol::rimuFieldBit(g); }

/// `jig.kind` values.
namespace jigkind {
inline constexpr const char* kSent = "sent";        ///< bytes sent to the jig (text = hex)
inline constexpr const char* kStartSent = "start";  ///< "St" sent: time zero of the reply times
inline constexpr const char* kReplyS = "S";         ///< motion started
inline constexpr const char* kReplyN = "N";         ///< next command
inline constexpr const char* kReplyE = "E";         ///< end of the sequence
inline constexpr const char* kError = "error";      ///< an ASCII error text from the firmware
inline constexpr const char* kAbort = "abort";      ///< the host aborted the run
}  // namespace jigkind

/// Well-known `meta` keys.
namespace metakey {
inline constexpr const char* kFormat = "format";
inline constexpr const char* kFormatVersion = "format_version";
inline constexpr const char* kSoftwareVersion = "software_version";
inline constexpr const char* kCreatedUtc = "created_utc";
inline constexpr const char* kClosedUtc = "closed_utc";      ///< absent when the writer did not close (crash)
inline constexpr const char* kProfile = "profile";           ///< the profile JSON (product.md format)
inline constexpr const char* kJigCommands = "jig_commands";  ///< JSON array of [b_speed, b_steps, t_speed, t_steps]
inline constexpr const char* kRimuAction = "rimu_action";    ///< action code, decimal
inline constexpr const char* kRimuRateHz = "rimu_rate_hz";   ///< nominal sample rate of the action
inline constexpr const char* kRimuDurationS = "rimu_duration_s";  ///< acquisition time sent in the command
inline constexpr const char* kRimuProtocol = "rimu_protocol";     ///< "legacy" or "framed"
inline constexpr const char* kDevices = "devices";                ///< JSON: ports, names, firmware versions
inline constexpr const char* kCalibrations = "calibrations";      ///< JSON: calibrations in use
inline constexpr const char* kParameters = "parameters";          ///< JSON: filter parameters in use
inline constexpr const char* kLabScaling = "lab_scaling";         ///< "jig_run" or "aquire_bno4" (LIS/BNO mag scales)
inline constexpr const char* kEndReason = "end_reason";           ///< "completed", "aborted", "link_lost: ..."
}  // namespace metakey

}  // namespace rimu::engine::session
