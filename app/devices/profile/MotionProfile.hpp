// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file MotionProfile.hpp
/// A jig motion profile as the operator writes it (product.md "Motion profiles"): an ordered list of commands, each
/// either a wait of both motors or a relative move of the base and the top (angle in °, speed magnitude in °/s), plus
/// a name and notes. It converts to core's jig command list exactly as the lab's MATLAB builder (`createComVector.m`,
/// reference-hardware.md §1.4) would for the same moves, converts back, and is validated against every limit of the
/// jig in core (`validateCommands`, `checkMoveRequest`, `checkWaitRequest`) with the command index, the source line
/// (scripts), a translated reason and a severity.
///
/// Conventions: angles in degrees, relative to the position before the command, positive = DIR_POSITIVE ("CCW");
/// speeds are magnitudes in °/s (the direction is the angle's sign); waits in ms. Command indices are 0-based (the
/// index into "commands" of the JSON file and into the jig command list).

#include "rimu/core/motion/JigCommand.hpp"

#include <QString>

#include <cstdint>
#include <vector>

namespace rimu::devices {

/// @brief One motor's part of a move command: a relative move, or a wait of that motor alone.
///
/// A motor that should stay still is a move of angle 0 at speed 0 (the JSON `[0, 0]`); the MATLAB builder turns it
/// into a 0 ms wait. A per-motor wait (JSON `{"wait_ms": N}`) holds that motor for N ms while the other one may move;
/// the command lasts the longer of the two, as on the jig.
struct MotorPart {
    /// What the motor does.
    enum class Kind : uint8_t {
        Move,  ///< relative move of `angleDeg` at `speedDps`
        Wait,  ///< hold still for `waitMs`
    };
    Kind kind = Kind::Move;  ///< Default Move (with angle and speed 0: still)
    double angleDeg = 0.0;   ///< Move: relative angle, °; the sign gives the direction. Default 0
    double speedDps = 0.0;   ///< Move: cruise speed magnitude, °/s (10..720, an integer on the wire). Default 0
    double waitMs = 0.0;     ///< Wait: hold time, ms (0..65535, an integer on the wire). Default 0

    /// @brief A relative move.
    /// @param angleDeg angle, ° (sign = direction)
    /// @param speedDps cruise speed magnitude, °/s
    static MotorPart move(double angleDeg, double speedDps);
    /// @brief The motor stays still (angle 0, speed 0).
    static MotorPart still() { return MotorPart(); }
    /// @brief A wait of this motor alone.
    /// @param ms hold time, ms
    static MotorPart wait(double ms);
    /// @brief True for a move of angle 0 at speed 0 (or a wait of 0 ms): the motor does nothing.
    bool isStill() const;
    /// @brief Same kind and same numbers (bit for bit; −0 and +0 are equal).
    bool operator==(const MotorPart& other) const;
    /// @brief Negation of ==.
    bool operator!=(const MotorPart& other) const { return !(*this == other); }
};

/// @brief One command of a profile: a wait of both motors or a move of both (started together; the command lasts
/// until both have finished).
struct ProfileCommand {
    /// What the command is.
    enum class Kind : uint8_t {
        Wait,  ///< both motors hold for `waitMs` (JSON `{"wait_ms": N}`)
        Move,  ///< `base` and `top` (JSON `{"base": [...], "top": [...]}`)
    };
    Kind kind = Kind::Wait;  ///< Default Wait
    double waitMs = 0.0;     ///< Wait: ms. Default 0
    MotorPart base;          ///< Move: the base (yaw) motor. Default still
    MotorPart top;           ///< Move: the top (pitch) motor. Default still
    int sourceLine = 0;      ///< 1-based line of the script statement that made it; 0 when unknown (JSON). Default 0

    /// @brief A wait of both motors.
    /// @param ms hold time, ms
    /// @param line source line, 0 if none
    static ProfileCommand wait(double ms, int line = 0);
    /// @brief A move of both motors.
    /// @param base base part
    /// @param top top part
    /// @param line source line, 0 if none
    static ProfileCommand move(const MotorPart& base, const MotorPart& top, int line = 0);
    /// @brief Same motion (kind and numbers); `sourceLine` is ignored.
    bool operator==(const ProfileCommand& other) const;
    /// @brief Negation of ==.
    bool operator!=(const ProfileCommand& other) const { return !(*this == other); }
};

/// @brief A named, ordered list of commands.
struct MotionProfile {
    QString name;                          ///< short title (JSON "name"); may be empty
    QString notes;                         ///< free text (JSON "notes"); may be empty
    std::vector<ProfileCommand> commands;  ///< in execution order

    /// @brief Same name, notes and commands (source lines ignored).
    bool operator==(const MotionProfile& other) const;
    /// @brief Negation of ==.
    bool operator!=(const MotionProfile& other) const { return !(*this == other); }
};

// ---------------------------------------------------------------------------------------------------------------
// Conversion to and from the jig command list
// ---------------------------------------------------------------------------------------------------------------

/// @brief The wire command of one motor part, by the MATLAB builder's rule (`core::motion::matlabMotorCommand`):
/// a move gives speed = ±round(speed) (sign of the angle) and steps = round(|angle|/0.1125) clipped at 65535; a wait
/// (and a move at speed 0, as MATLAB reads it) gives speed 0 and steps = round(ms).
/// @param part motor part
core::motion::MotorCommand toMotorCommand(const MotorPart& part);

/// @brief The jig command of one profile command (a wait gives the same wait on both motors).
/// @param command profile command
core::motion::JigCommand toJigCommand(const ProfileCommand& command);

/// @brief The jig command list of a profile, one jig command per profile command (no end marker, no truncation).
/// @param profile profile
std::vector<core::motion::JigCommand> toJigCommands(const MotionProfile& profile);

/// @brief The 8 wire bytes of each command in order (no "Sc" header, no end marker): what follows "Sc" on the wire.
/// @param commands jig command list
std::vector<uint8_t> commandBytes(const std::vector<core::motion::JigCommand>& commands);

/// @brief A profile from a jig command list (e.g. a recording's): a part with speed 0 becomes a wait of `steps` ms
/// (or still when 0), any other speed a move of ±steps·0.1125° at |speed|; a command whose two parts wait the same
/// non-zero time becomes a wait of both. `toJigCommands(fromJigCommands(c)) == c` for every list whose speeds lie
/// within ±720 °/s (MATLAB clips faster speeds).
/// @param commands jig command list
/// @param name profile name
MotionProfile fromJigCommands(const std::vector<core::motion::JigCommand>& commands, const QString& name = QString());

/// @brief `createComVector` on the lab's four lists (angles in ° or, where the speed is 0, ms; speeds signed by
/// direction), through core's `buildMatlabCommands`, returned as a profile. The shorter motor list is padded with
/// (speed 0, 0 ms); mismatched angle/speed lengths are an error.
/// @param baseAngle base angles, ° (ms for speed 0)
/// @param baseSpeed base speeds, °/s, signed
/// @param topAngle top angles, ° (ms for speed 0)
/// @param topSpeed top speeds, °/s, signed
/// @param error receives a translated message for mismatched lengths or more than 65535 commands (may be null)
/// @return the profile (empty on error)
MotionProfile fromMatlabLists(const std::vector<double>& baseAngle, const std::vector<double>& baseSpeed,
                              const std::vector<double>& topAngle, const std::vector<double>& topSpeed,
                              QString* error = nullptr);

// ---------------------------------------------------------------------------------------------------------------
// Validation
// ---------------------------------------------------------------------------------------------------------------

/// How serious a problem is.
enum class IssueSeverity : uint8_t {
    Warning,  ///< the jig runs it, but not exactly as written (quantisation, a cut cruise speed, ...)
    Error,    ///< the jig would not run it as meant (a limit of the jig or of the file/script is broken)
};

/// What a problem is. The first block mirrors `core::motion::JigLimitViolation`.
enum class IssueCode : uint8_t {
    EmptyProfile,        ///< no command at all
    TooManyCommands,     ///< more than 249 commands
    SpeedTooLow,         ///< speed below 10 °/s (the firmware would wait instead of moving)
    SpeedTooHigh,        ///< speed above 720 °/s
    StepsOverflow,       ///< a move longer than 65535 microsteps (7372.8°) or a wait longer than 65535 ms
    EndMarkerCollision,  ///< a speed the firmware takes for the end of the list
    BaseTravelExceeded,  ///< the base would go beyond ±720° from the start
    ZeroStepMove,        ///< a move that rounds to 0 microsteps
    NotFinite,           ///< an angle, speed or time that is NaN or infinite
    NegativeSpeed,       ///< a negative speed (speeds are magnitudes; the angle's sign gives the direction)
    MissingSpeed,        ///< a non-zero angle at speed 0 (MATLAB would wait |angle| ms)
    NegativeWait,        ///< a negative wait time
    AngleQuantised,      ///< warning: the angle is not a whole number of 0.1125° microsteps
    SpeedRounded,        ///< warning: the speed is not an integer °/s
    WaitRounded,         ///< warning: the wait is not an integer ms
    SpeedCut,            ///< warning: the move is too short to reach its cruise speed at 360 °/s²
    EmptyCommand,        ///< warning: the command does nothing (the firmware still spends ~1 ms on it)
    ScriptSyntax,        ///< the script does not parse
    ScriptRuntime,       ///< the script threw an exception
    ScriptArgument,      ///< a helper of the script was called with bad arguments
    ScriptTimeLimit,     ///< the script ran longer than its time limit
    ScriptTooLarge,      ///< the script produced an unreasonable number of commands
};

/// @brief One problem found in a profile or in its source.
struct ProfileIssue {
    IssueSeverity severity = IssueSeverity::Error;          ///< Default Error
    IssueCode code = IssueCode::EmptyProfile;               ///< what is wrong
    int commandIndex = -1;                                  ///< 0-based command index; −1 for the whole profile
    core::motion::Motor motor = core::motion::Motor::None;  ///< offending motor, None for a whole command
    int line = 0;                                           ///< 1-based source line (scripts); 0 when unknown
    QString message;                                        ///< translated reason, without the location

    /// @brief "SOURCE:LINE: command N (base): error: MESSAGE" (parts that are unknown are left out).
    /// @param source file name to put first (may be empty)
    QString toString(const QString& source = QString()) const;
};

/// @brief Checks a profile against every limit of the jig (core) and reports what the jig will do differently from
/// what is written. Issues come in command order; within a command base before top; profile-wide ones first.
/// @param profile profile
std::vector<ProfileIssue> validateProfile(const MotionProfile& profile);

/// @brief Checks a raw jig command list (e.g. from a recording) with core's `validateCommands` only.
/// @param commands jig command list
std::vector<ProfileIssue> validateJigCommands(const std::vector<core::motion::JigCommand>& commands);

/// @brief True when any issue is an error.
/// @param issues issues
bool hasErrors(const std::vector<ProfileIssue>& issues);

/// @brief Number of issues of a severity.
/// @param issues issues
/// @param severity severity to count
int countIssues(const std::vector<ProfileIssue>& issues, IssueSeverity severity);

/// @brief Translated name of a motor ("base", "top"), empty for None.
/// @param motor motor
QString motorName(core::motion::Motor motor);

/// @brief Final positions of both motors after the list, in microsteps from the start (waits and 1..9 °/s
/// "moves" do not move; the base limit of the firmware is not applied).
struct MotorPositions {
    int64_t baseSteps = 0;  ///< base, µsteps (0.1125° each)
    int64_t topSteps = 0;   ///< top, µsteps
};

/// @brief Angle of a whole number of microsteps, °: the double nearest steps·0.1125 (computed as steps·9/80, so
/// that 89 µsteps print as 10.0125).
/// @param steps microsteps
double stepsToDegrees(int64_t steps);

/// @brief Where the motors end up after `commands` (sum of the signed steps of the moves).
/// @param commands jig command list
MotorPositions endPositions(const std::vector<core::motion::JigCommand>& commands);

}  // namespace rimu::devices
