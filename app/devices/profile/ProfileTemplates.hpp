// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProfileTemplates.hpp
/// Ready-made profiles (product.md "Motion profiles"), also callable from profile scripts:
/// - seeded random profiles in the speed ranges of the dissertation's slow, mid and fast runs, each starting with
///   the 5 s static period of every lab experiment and returning both motors exactly to the start;
/// - the 10° alignment steps of `yaw_compensation.m`/`pitch_compensation.m` (36 moves of +10° at 60 °/s with 5 s
///   rests, on the base or on the top), byte for byte the command list of the stored yaw/pitch runs;
/// - the gyro speed steps of `giro_test_filt2` (top motor at constant −60 … −720 °/s), byte for byte;
/// - a static profile (waits only).

#include "devices/profile/MotionProfile.hpp"

#include <QString>
#include <QStringList>

#include <cstdint>
#include <vector>

namespace rimu::devices {

/// Speed range of a random profile.
enum class RandomPreset : uint8_t {
    Slow,  ///< like the dissertation's slow range: per-axis mean |rate| ≈ 13 °/s, 26 moves, long rests, ≈ 70 s
    Mid,   ///< like the mid range: ≈ 43 °/s, 28 moves, ≈ 68 s
    Fast,  ///< like the fast range: ≈ 70 °/s, 30 moves, no rests, ≈ 70 s
};

/// Which motors a random profile moves.
enum class RandomMotors : uint8_t {
    Both,  ///< base and top (one or both per command)
    Base,  ///< base only
    Top,   ///< top only
};

/// @brief Parameters of a random profile. Angles are drawn in multiples of 0.9° (8 microsteps), so every move is
/// exact and the profile returns to the start to the microstep.
struct RandomProfileOptions {
    uint64_t seed = 1;                         ///< seed; equal seeds give equal profiles on every platform. Default 1
    int count = 40;                            ///< random move commands (rests and the return come on top). Default 40
    double minSpeedDps = 60.0;                 ///< slowest cruise speed, °/s (≥ 10). Default 60
    double maxSpeedDps = 200.0;                ///< fastest cruise speed, °/s (≤ 720). Default 200
    double minAngleDeg = 10.0;                 ///< smallest move, ° (≥ 0.9). Default 10
    double maxAngleDeg = 120.0;                ///< largest move, °. Default 120
    double bothProbability = 1.0 / 3.0;        ///< chance that both motors move in one command (Both only). Default 1/3
    double restProbability = 0.5;              ///< chance of a rest after a move. Default 0.5
    double minRestMs = 500.0;                  ///< shortest rest, ms. Default 500
    double maxRestMs = 2000.0;                 ///< longest rest, ms. Default 2000
    double maxExcursionDeg = 360.0;            ///< each motor stays within ± this of the start (≤ 720). Default 360
    double startWaitMs = 5000.0;               ///< static period first (0 = none), ms. Default 5000
    double endWaitMs = 5000.0;                 ///< static period last (0 = none), ms. Default 5000
    RandomMotors motors = RandomMotors::Both;  ///< Default Both
};

/// @brief The parameters of a preset (seed 1).
/// @param preset speed range
RandomProfileOptions randomPreset(RandomPreset preset);

/// @brief Largest `count` whose worst case fits the jig's 249 commands with these options (rests, waits, return).
/// @param options options (only the waits count)
int maxRandomMoves(const RandomProfileOptions& options);

/// @brief A seeded random profile that returns both motors to where it started.
/// @param options parameters
/// @throws engine::InputError naming the parameter when an option is out of range or inconsistent
MotionProfile randomProfile(const RandomProfileOptions& options);

/// @brief Parameters of the alignment steps. Defaults are the lab's.
struct AlignmentStepOptions {
    int steps = 36;               ///< number of moves. Default 36
    double angleDeg = 10.0;       ///< each move, ° (the jig turns 89 µsteps = 10.0125°). Default 10
    double speedDps = 60.0;       ///< cruise speed, °/s. Default 60
    double restMs = 5000.0;       ///< rest of the moving motor after each move, ms. Default 5000
    double startWaitMs = 5000.0;  ///< static period of both motors first, ms (0 = none). Default 5000
};

/// @brief Alignment steps on one axis: a static period, then `steps` × (move, rest). The rest is a wait of the
/// moving motor alone (the other one stays still), as the lab's lists have it.
/// @param axis Base (yaw run) or Top (pitch run)
/// @param options parameters
/// @throws engine::InputError for axis None or parameters out of range
MotionProfile alignmentSteps(core::motion::Motor axis, const AlignmentStepOptions& options = AlignmentStepOptions());

/// @brief Parameters of the gyro speed steps. Defaults are the lab's `giro_test_filt2`.
struct GyroStepOptions {
    std::vector<double> speedsDps = {60.0, 120.0, 180.0, 240.0, 360.0, 540.0, 720.0};  ///< one command each, °/s
    double holdS = 18.0;          ///< angle of a step = speed × holdS (before the cap), s. Default 18
    double maxAngleDeg = 6840.0;  ///< cap of one step's angle, ° (≤ 7372.8, one command). Default 6840
    bool negative = true;         ///< turn in the negative direction (CW), as the lab did. Default true
    double startWaitMs = 0.0;     ///< static period first, ms (the lab had none). Default 0
};

/// @brief The top motor at a sequence of constant speeds, the base still.
/// @param options parameters
/// @throws engine::InputError for parameters out of range
MotionProfile gyroSpeedSteps(const GyroStepOptions& options = GyroStepOptions());

/// @brief A static profile: waits of at most 60 s each, `durationS` in total.
/// @param durationS total time, s (> 0, at most 249 × 65.535 s)
/// @throws engine::InputError when the duration is out of range
MotionProfile staticProfile(double durationS);

/// @brief Parameters of `makeTemplate()`; 0 means the template's default.
struct TemplateParams {
    uint64_t seed = 1;       ///< random templates: seed. Default 1
    int count = 0;           ///< random: moves; steps: moves. Default 0 (template default)
    double durationS = 0.0;  ///< static: duration, s. Default 0 (60 s)
};

/// @brief Names of the templates: slow, mid, fast, yaw-steps, pitch-steps, gyro-steps, static.
QStringList templateNames();

/// @brief One-line translated description of a template (empty for an unknown name).
/// @param name template name
QString templateDescription(const QString& name);

/// @brief Builds a template by name.
/// @param name one of `templateNames()`
/// @param params parameters
/// @throws engine::InputError for an unknown name (listing the known ones) or bad parameters
MotionProfile makeTemplate(const QString& name, const TemplateParams& params = TemplateParams());

}  // namespace rimu::devices
