// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file JigCommand.hpp
/// Command model of the 2-DoF test jig (reference-hardware.md §1): constants, the 8-byte wire command, constructors
/// from angle/speed and from a wait, the MATLAB builder rules (`createComVector.m`), the nominal duration of a
/// command, and validation of a command list against every limit of the firmware with a reason code.
///
/// Conventions: angles in degrees, speeds in °/s (integers on the wire, as the firmware speaks them), times in
/// seconds unless a name says ms or cycles. A positive speed turns the motor in `DIR_POSITIVE` (DIR pin HIGH, "CCW"),
/// a negative one in the other direction. Everything here builds for the ATmega2560 (C++14, 16-bit int).

#include <stdint.h>

namespace rimu {
namespace core {
namespace motion {

// ---------------------------------------------------------------------------------------------------------------
// Constants of §1.1
// ---------------------------------------------------------------------------------------------------------------

/// Microstepping of both A4988 drivers (MS1 = MS2 = MS3 = HIGH).
constexpr uint8_t kMicrostepping = 16;
/// Full steps per motor revolution.
constexpr uint16_t kFullStepsPerRev = 200;
/// Microsteps per revolution of either motor (direct drive, no gear): 3200.
constexpr uint16_t kStepsPerRev = 3200;
/// Minimum (initial and final) speed of a move, °/s. |speed| below it on the wire means "wait".
constexpr int16_t kMinSpeed = 10;
/// Maximum speed, °/s.
constexpr int16_t kMaxSpeed = 720;
/// Acceleration and braking, °/s², fixed in the firmware (+1 °/s per ramp tick).
constexpr int16_t kAcceleration = 360;
/// Base travel limit in microsteps from the power-up position (±720°). The top has no limit.
constexpr int32_t kBaseTravelLimitSteps = 6400;
/// Size of the firmware's command buffer, bytes.
constexpr uint16_t kCommandBufferBytes = 2000;
/// Bytes per command on the wire.
constexpr uint8_t kCommandBytes = 8;
/// Maximum number of commands of one sequence (the buffer also holds the 8-byte end marker).
constexpr uint16_t kMaxCommands = 249;
/// Speed of the end marker, `0x8000` on the wire.
constexpr int16_t kEndMarkerSpeed = -32767 - 1;
/// CPU clock of the jig (Arduino Mega), Hz.
constexpr uint32_t kCpuHz = 16000000UL;
/// TOP (ICR4) of the ramp timer (Timer 4, phase- and frequency-correct mode, no prescaler).
constexpr uint16_t kRampTimerTop = 22222;
/// CPU cycles per ramp tick: 2·22222 = 44444 (2.77775 ms).
constexpr uint32_t kRampTickCycles = 44444UL;
/// CPU cycles of one wait period (timer entry 0: OCR 1000, prescaler 8, i.e. 1 ms).
constexpr uint32_t kWaitPeriodCycles = 16000UL;

/// @brief Angle of one microstep, d_theta = 360/3200 = 0.1125° (exact ratio 9/80).
template <typename T>
constexpr T degPerStep() {
    return T(9) / T(80);
}

/// @brief Ramp tick rate, 16e6/(2·22222) = 360.0036 Hz.
template <typename T>
constexpr T rampTickHz() {
    return T(16000000) / T(44444);
}

/// @brief Nominal acceleration of the MATLAB model and of the speed ramp, 360 °/s².
template <typename T>
constexpr T acceleration() {
    return T(360);
}

// ---------------------------------------------------------------------------------------------------------------
// Command model
// ---------------------------------------------------------------------------------------------------------------

/// Which motor of the jig.
enum class Motor : uint8_t {
    Base = 0,  ///< yaw axis (Timer 1); limited to ±6400 µsteps
    Top = 1,   ///< pitch axis (Timer 3); unlimited
    None = 2,  ///< no motor: a whole-program event or violation
};

/// @brief One motor's part of a command, exactly the two wire fields.
///
/// |speed| ≥ 10: move `steps` microsteps at cruise speed |speed| °/s in the direction of the sign.
/// |speed| < 10: hold still for `steps` milliseconds (the firmware counts 1 ms timer periods).
struct MotorCommand {
    int16_t speed = 0;   ///< cruise speed, °/s, signed by direction; |speed| < 10 is a wait. Default 0 (wait)
    uint16_t steps = 0;  ///< microsteps of a move, or milliseconds of a wait. Default 0

    /// @brief True when the firmware treats this as a wait (|speed| < 10, including the MATLAB-only 1..9 °/s).
    constexpr bool isWait() const { return speed > -kMinSpeed && speed < kMinSpeed; }
    /// @brief True when the firmware moves the motor (|speed| ≥ 10).
    constexpr bool isMove() const { return !isWait(); }
    /// @brief Direction of a move: +1 (DIR_POSITIVE, CCW), −1 (CW), 0 for a wait.
    constexpr int8_t direction() const { return isWait() ? int8_t(0) : (speed > 0 ? int8_t(1) : int8_t(-1)); }
    /// @brief Signed displacement in microsteps (0 for a wait).
    constexpr int32_t signedSteps() const {
        return isWait() ? int32_t(0) : (speed > 0 ? int32_t(steps) : -int32_t(steps));
    }

    /// @brief A wait of `ms` milliseconds (speed 0).
    static constexpr MotorCommand wait(uint16_t ms) { return MotorCommand{0, ms}; }

    /// @brief A move by `angleDeg` at cruise speed |speedDegPerSec|.
    ///
    /// Definition: steps = round(|angleDeg|/0.1125) (half away from zero, as MATLAB `round`), saturated at 65535;
    /// the speed magnitude is round(|speedDegPerSec|), saturated at 32767; its sign is the sign of `angleDeg`
    /// (0° counts as positive). The sign of `speedDegPerSec` is ignored. A magnitude that rounds to 0 is stored as 1
    /// so that it is reported as `SpeedTooLow` by validation instead of silently becoming a wait. Use
    /// `checkMoveRequest()` to learn whether the request had to be saturated.
    /// @param angleDeg displacement, ° (positive = CCW / DIR_POSITIVE)
    /// @param speedDegPerSec cruise speed, °/s (magnitude used; valid range 10..720)
    template <typename T>
    static MotorCommand move(T angleDeg, T speedDegPerSec);
};

/// @brief One jig command: both motors start together; the command lasts until both have finished.
struct JigCommand {
    MotorCommand base;  ///< base (yaw) motor part. Default: wait 0 ms
    MotorCommand top;   ///< top (pitch) motor part. Default: wait 0 ms

    /// @brief Both motors wait `ms` milliseconds.
    static constexpr JigCommand wait(uint16_t ms) { return JigCommand{MotorCommand::wait(ms), MotorCommand::wait(ms)}; }
    /// @brief Part of `motor` (Base or Top).
    const MotorCommand& motor(Motor m) const { return m == Motor::Top ? top : base; }
};

/// @brief The MATLAB builder's rule for one list element (`createComVector.m`, §1.4).
///
/// Speeds > 720 are clipped to 720 (speeds below −720 are not, as in MATLAB). Speed 0 makes a wait of
/// `angle` ms (rounded as `int32()` does, clipped to 0..65535); any other speed, including 1..9 °/s, makes a move of
/// round(angle/0.1125) steps clipped at 65535. The speed goes on the wire as the low 16 bits of `int32(speed)`.
/// @param angle angle, ° (or ms when `speed` is 0); MATLAB expects it non-negative, the direction is the speed sign
/// @param speed cruise speed, °/s, signed
template <typename T>
MotorCommand matlabMotorCommand(T angle, T speed);

/// @brief `createComVector`: builds the command list from per-motor angle/speed lists; the shorter list is padded
/// with (speed 0, 0 ms) commands. MATLAB's other truncations (to 248 commands, to the shorter of angle and speed
/// lists) are not reproduced: each motor has one length and the caller sees the count.
/// @param baseAngle base angles, ° (or ms for speed 0), `baseCount` values
/// @param baseSpeed base speeds, °/s, `baseCount` values
/// @param baseCount number of base commands
/// @param topAngle top angles, ° (or ms), `topCount` values
/// @param topSpeed top speeds, °/s, `topCount` values
/// @param topCount number of top commands
/// @param out destination, `capacity` commands
/// @param capacity size of `out`
/// @return number of commands, max(baseCount, topCount); nothing is written when it exceeds `capacity`
template <typename T>
uint16_t buildMatlabCommands(const T* baseAngle, const T* baseSpeed, uint16_t baseCount, const T* topAngle,
                             const T* topSpeed, uint16_t topCount, JigCommand* out, uint16_t capacity);

// ---------------------------------------------------------------------------------------------------------------
// Wire format of one command (§1.2)
// ---------------------------------------------------------------------------------------------------------------

/// @brief Writes the 8 little-endian bytes of `command`: base speed int16, base steps uint16, top speed, top steps.
/// @param command command to encode
/// @param out destination, 8 bytes
void encodeCommand(const JigCommand& command, uint8_t* out);

/// @brief Reads a command from its 8 little-endian bytes.
/// @param in source, 8 bytes
JigCommand decodeCommand(const uint8_t* in);

/// @brief The end marker `00 80 00 00 00 80 00 00` as a command (speeds −32768, steps 0).
constexpr JigCommand endMarker() {
    return JigCommand{MotorCommand{kEndMarkerSpeed, 0}, MotorCommand{kEndMarkerSpeed, 0}};
}

/// @brief True when the receiver takes a base speed as the start of the end marker: its high byte is 0x80
/// (−32768 … −32513). Compare as int16, never as `== 0x8000` (that only works with a 16-bit int).
constexpr bool isEndMarkerBaseSpeed(int16_t speed) { return speed <= int16_t(-32513); }

/// @brief True when a speed is the end marker's −32768 (`0x8000` on the wire): the firmware's end-of-list test
/// `prog_speed == 0x8000` in `processCommands()`, for either motor. The original comparison only matches where
/// `int` is 16 bits (§1.6 quirk 1); comparing as int16 gives the same answer on every target.
constexpr bool isEndMarkerSpeed(int16_t speed) { return speed == kEndMarkerSpeed; }

// ---------------------------------------------------------------------------------------------------------------
// Duration
// ---------------------------------------------------------------------------------------------------------------

/// @brief Nominal duration of one motor's part, s: the continuous trapezoid of the firmware plan (start and end at
/// 10 °/s, ±360 °/s², steps per phase of `planMotor()` with the firmware's truncation), or steps·1 ms for a wait.
/// Ignores the period quantisation and the ramp staircase (see `StepScheduler` for the exact times).
/// @param command motor command
template <typename T>
T motorDuration(const MotorCommand& command);

/// @brief Nominal duration of a command, s: max of the two motors (the firmware synchronises every command).
/// @param command jig command
template <typename T>
T commandDuration(const JigCommand& command);

// ---------------------------------------------------------------------------------------------------------------
// Validation (§1.1–§1.6)
// ---------------------------------------------------------------------------------------------------------------

/// Why a command list or a request breaks a limit of the jig. No strings in the core: the app maps each code to a
/// translated text.
enum class JigLimitViolation : uint8_t {
    None = 0,            ///< no violation
    EmptyProfile,        ///< the list has no command ("Sc" + end marker only)
    TooManyCommands,     ///< more than 249 commands: the firmware clamps its buffer index and corrupts the list
    SpeedTooLow,         ///< |speed| 1..9 °/s: MATLAB models a move, the firmware waits `steps` ms
    SpeedTooHigh,        ///< |speed| > 720 °/s (beyond the period table)
    StepsOverflow,       ///< a request needs more than 65535 steps or ms (only `checkMoveRequest`/`checkWaitRequest`)
    EndMarkerCollision,  ///< base speed with high byte 0x80, or top speed −32768: taken as the end of the list
    BaseTravelExceeded,  ///< the base would go beyond ±6400 µsteps from the start: it stalls silently
    ZeroStepMove,        ///< a move of 0 steps: the firmware still makes one step, the reference divides by zero
};

/// One violation found in a command list.
struct JigViolation {
    JigLimitViolation reason = JigLimitViolation::None;  ///< what is wrong. Default None
    Motor motor = Motor::None;  ///< offending motor, or None for a whole-list violation. Default None
    uint16_t commandIndex = 0;  ///< 0-based index of the offending command (249 for TooManyCommands). Default 0
};

/// Result of `validateCommands()`: the first violation and how many there are.
struct JigValidationResult {
    JigViolation first;  ///< first violation in list order (reason None when the list is valid)
    uint16_t count = 0;  ///< number of violations (saturates at 65535). Default 0

    /// @brief True when the list breaks no limit.
    constexpr bool ok() const { return count == 0; }
};

/// @brief Checks a command list against every limit of §1.
///
/// Order of the report: EmptyProfile / TooManyCommands first, then per command, base before top, the per-motor
/// checks (EndMarkerCollision, SpeedTooLow, SpeedTooHigh, ZeroStepMove), then BaseTravelExceeded for each base move
/// that ends beyond ±6400 µsteps of the cumulative position (starting at 0). The list excludes the end marker.
/// @param commands command list (may be null when `count` is 0)
/// @param count number of commands
/// @param violations optional destination of every violation, in report order (may be null)
/// @param capacity size of `violations`; further violations are counted but not stored
/// @return first violation and the total count
JigValidationResult validateCommands(const JigCommand* commands, uint16_t count, JigViolation* violations = nullptr,
                                     uint16_t capacity = 0);

/// @brief Checks one motor part on its own (EndMarkerCollision for the base rule, SpeedTooLow, SpeedTooHigh,
/// ZeroStepMove); the first violation or None.
/// @param command motor command
/// @param motor which motor (the end-marker rule differs)
JigLimitViolation checkMotorCommand(const MotorCommand& command, Motor motor);

/// @brief Checks an angle/speed request before `MotorCommand::move()`: StepsOverflow when round(|angle|/0.1125)
/// exceeds 65535, SpeedTooLow for |speed| < 10 (after rounding), SpeedTooHigh above 720, or None.
/// @param angleDeg displacement, °
/// @param speedDegPerSec cruise speed, °/s
template <typename T>
JigLimitViolation checkMoveRequest(T angleDeg, T speedDegPerSec);

/// @brief Checks a wait request: StepsOverflow when round(ms) exceeds 65535 (or is negative), else None.
/// @param ms wait time, ms
template <typename T>
JigLimitViolation checkWaitRequest(T ms);

}  // namespace motion
}  // namespace core
}  // namespace rimu
