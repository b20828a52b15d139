// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfilePreview.hpp
/// What a command list will do on the jig, from core only: per command its start and duration, the cruise speed
/// the planner really reaches, and the angle and speed of both motors versus time sampled at a chosen rate, for
/// the GUI's preview and `rimu jig preview`.
///
/// Three durations are given, because they answer different questions:
/// - `durationS`: the firmware's step schedule (`core::motion::StepScheduler`, the fixed firmware), 'S' to 'E' — the
///   best prediction of the real run (the stored recordings end 0.1–0.5 s later because of main-loop latency);
/// - `nominalDurationS`: the sum of the continuous trapezoids (`commandDuration`);
/// - `referenceDurationS`: t(end) of `reconstructCinematic.m` (`ReferenceKinematics`), the reference the
///   evaluation compares against (every command but the last is one 1/360 s sample longer there).
/// The curve follows either the step schedule (angles interpolated within each step period, speed = one step per
/// period) or the MATLAB reference (interpolated 360 Hz samples, speed by finite differences).

#include "rimu/core/motion/JigCommand.hpp"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace rimu::devices {

struct MotionProfile;

/// Which core model the curve follows.
enum class PreviewModel : uint8_t {
    Firmware,   ///< `StepScheduler`: the firmware's step timing
    Reference,  ///< `ReferenceKinematics`: MATLAB's reconstructCinematic
};

/// @brief Options of a preview.
struct PreviewOptions {
    double rateHz = 100.0;                        ///< curve sample rate, Hz (> 0, ≤ 100 kHz). Default 100
    PreviewModel model = PreviewModel::Firmware;  ///< curve model. Default Firmware
    bool curve = true;                            ///< compute the curve (false: durations and table only). Default true
    size_t maxSamples = 2000000;                  ///< refuse a curve longer than this. Default 2 000 000
};

/// @brief One motor of one command in the preview table.
struct PreviewMotor {
    int16_t speed = 0;      ///< wire speed, °/s signed (|v| < 10: a wait)
    uint16_t steps = 0;     ///< wire steps, µsteps or ms
    bool wait = true;       ///< the firmware waits
    int16_t cruiseDps = 0;  ///< cruise speed the firmware plans (cut when the move is short), °/s signed
    double startDeg = 0.0;  ///< angle at the command start, ° from the start of the list
    double endDeg = 0.0;    ///< angle at the end, °
};

/// @brief One row of the preview table.
struct PreviewCommand {
    size_t index = 0;         ///< 0-based command index
    double startS = 0.0;      ///< start ('S' or 'N' reply) in the firmware schedule, s
    double durationS = 0.0;   ///< firmware schedule, s
    double nominalS = 0.0;    ///< continuous trapezoid, s
    double referenceS = 0.0;  ///< reconstructCinematic: to the next command's start (the last: to t(end)), s
    PreviewMotor base;        ///< base motor
    PreviewMotor top;         ///< top motor
};

/// @brief One curve sample.
struct PreviewSample {
    double timeS = 0.0;    ///< s since 'S'
    double baseDeg = 0.0;  ///< base angle, ° from the start
    double topDeg = 0.0;   ///< top angle, °
    double baseDps = 0.0;  ///< base speed, °/s signed
    double topDps = 0.0;   ///< top speed, °/s signed
};

/// @brief The preview of a command list.
struct ProfilePreview {
    double durationS = 0.0;                       ///< firmware schedule, 'S' to 'E', s
    double nominalDurationS = 0.0;                ///< sum of the continuous trapezoids, s
    double referenceDurationS = 0.0;              ///< reconstructCinematic's t(end), s
    double endBaseDeg = 0.0;                      ///< base angle at the end, °
    double endTopDeg = 0.0;                       ///< top angle at the end, °
    double maxBaseExcursionDeg = 0.0;             ///< largest |base angle| at any command boundary, °
    double rateHz = 0.0;                          ///< curve rate, Hz
    PreviewModel model = PreviewModel::Firmware;  ///< curve model
    std::vector<PreviewCommand> commands;         ///< per command
    std::vector<PreviewSample> samples;           ///< curve (empty when not requested)
};

/// @brief Previews a jig command list.
/// @param commands command list (the end marker excluded; at most 65535 commands)
/// @param options options
/// @throws engine::InputError for a bad rate or a curve longer than `maxSamples`
ProfilePreview previewCommands(const std::vector<core::motion::JigCommand>& commands,
                               const PreviewOptions& options = PreviewOptions());

/// @brief Previews a profile (through `toJigCommands`).
/// @param profile profile
/// @param options options
/// @throws engine::InputError for a bad rate or a curve longer than `maxSamples`
ProfilePreview previewProfile(const MotionProfile& profile, const PreviewOptions& options = PreviewOptions());

/// @brief "firmware" or "reference".
/// @param model model
QString previewModelName(PreviewModel model);

/// @brief The preview as JSON: {"model", "rate_hz", "commands_count", "duration_s", "nominal_duration_s",
/// "reference_duration_s", "end_deg": {"base", "top"}, "max_base_excursion_deg", "commands": [{"index",
/// "start_s", "duration_s", "nominal_s", "reference_s", "base": {"speed_dps", "steps", "wait", "cruise_dps",
/// "start_deg", "end_deg"}, "top": {...}}], "curve": {"t_s": [...], "base_deg": [...], "top_deg": [...],
/// "base_dps": [...], "top_dps": [...]}}.
/// @param preview preview
QJsonObject previewToJson(const ProfilePreview& preview);

/// @brief The curve as CSV with units in the header: `t [s],base [deg],top [deg],base speed [deg/s],top speed
/// [deg/s]`, one row per sample.
/// @param preview preview
QByteArray previewCurveCsv(const ProfilePreview& preview);

}  // namespace rimu::devices
