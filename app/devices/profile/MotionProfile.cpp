// SPDX-License-Identifier: Apache-2.0
#include "devices/profile/MotionProfile.hpp"

#include "rimu/core/motion/JigPlanner.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <array>
#include <cmath>

namespace rimu::devices {

namespace cm = core::motion;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

QString num(double v) { return QString::number(v, 'g', 12); }

bool sameNumber(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

constexpr double kDegPerStep = cm::degPerStep<double>();

int motorRank(cm::Motor m) {
    switch (m) {
        case cm::Motor::Base:
            return 0;
        case cm::Motor::Top:
            return 1;
        case cm::Motor::None:
            break;
    }
    return 2;
}

ProfileIssue makeIssue(IssueSeverity severity, IssueCode code, int index, cm::Motor motor, int line,
                       const QString& message) {
    ProfileIssue issue;
    issue.severity = severity;
    issue.code = code;
    issue.commandIndex = index;
    issue.motor = motor;
    issue.line = line;
    issue.message = message;
    return issue;
}

IssueCode codeOf(cm::JigLimitViolation v) {
    switch (v) {
        case cm::JigLimitViolation::EmptyProfile:
            return IssueCode::EmptyProfile;
        case cm::JigLimitViolation::TooManyCommands:
            return IssueCode::TooManyCommands;
        case cm::JigLimitViolation::SpeedTooLow:
            return IssueCode::SpeedTooLow;
        case cm::JigLimitViolation::SpeedTooHigh:
            return IssueCode::SpeedTooHigh;
        case cm::JigLimitViolation::StepsOverflow:
            return IssueCode::StepsOverflow;
        case cm::JigLimitViolation::EndMarkerCollision:
            return IssueCode::EndMarkerCollision;
        case cm::JigLimitViolation::BaseTravelExceeded:
            return IssueCode::BaseTravelExceeded;
        case cm::JigLimitViolation::ZeroStepMove:
        case cm::JigLimitViolation::None:
            break;
    }
    return IssueCode::ZeroStepMove;
}

// Text of a core violation found on the converted list; `c` is the offending command (unused for list-wide ones)
// and `basePosition` the cumulative base position after it, µsteps.
QString coreViolationText(cm::JigLimitViolation v, const cm::JigCommand* c, cm::Motor motor, size_t count,
                          int64_t basePosition) {
    const cm::MotorCommand part = c == nullptr ? cm::MotorCommand() : c->motor(motor);
    switch (v) {
        case cm::JigLimitViolation::EmptyProfile:
            return tr("the profile has no command");
        case cm::JigLimitViolation::TooManyCommands:
            return tr("%1 commands: the jig holds at most %2, this is the first one beyond")
                .arg(count)
                .arg(cm::kMaxCommands);
        case cm::JigLimitViolation::SpeedTooLow:
            return tr("speed %1 °/s is below the jig's minimum of %2 °/s (the firmware waits %3 ms instead of moving)")
                .arg(part.speed)
                .arg(cm::kMinSpeed)
                .arg(part.steps);
        case cm::JigLimitViolation::SpeedTooHigh:
            return tr("speed %1 °/s is above the jig's maximum of %2 °/s").arg(part.speed).arg(cm::kMaxSpeed);
        case cm::JigLimitViolation::StepsOverflow:
            return tr("more than 65535 microsteps or milliseconds in one command");
        case cm::JigLimitViolation::EndMarkerCollision:
            return tr("speed %1 is what the firmware takes for the end of the list").arg(part.speed);
        case cm::JigLimitViolation::BaseTravelExceeded:
            return tr("the base would end at %1° from the start, beyond the ±%2° limit (the firmware stops the base "
                      "silently there)")
                .arg(num(stepsToDegrees(basePosition)))
                .arg(num(double(cm::kBaseTravelLimitSteps) * kDegPerStep));
        case cm::JigLimitViolation::ZeroStepMove:
            return tr("a move of 0 microsteps (the firmware still makes one step)");
        case cm::JigLimitViolation::None:
            break;
    }
    return QString();
}

// Core's checks of a converted list, reported with their texts; `lines` gives the source line per command.
void addCoreViolations(const std::vector<cm::JigCommand>& commands, const std::vector<int>& lines,
                       std::vector<ProfileIssue>& issues) {
    const size_t n = std::min<size_t>(commands.size(), 65535U);
    const uint16_t count = uint16_t(n);
    const cm::JigValidationResult first = cm::validateCommands(commands.data(), count, nullptr, 0);
    if (first.ok()) {
        if (commands.size() > n) {  // beyond what core can count: still one violation
            issues.push_back(makeIssue(IssueSeverity::Error, IssueCode::TooManyCommands, int(cm::kMaxCommands),
                                       cm::Motor::None, lines.size() > cm::kMaxCommands ? lines[cm::kMaxCommands] : 0,
                                       coreViolationText(cm::JigLimitViolation::TooManyCommands, nullptr,
                                                         cm::Motor::None, commands.size(), 0)));
        }
        return;
    }
    std::vector<cm::JigViolation> found(first.count);
    cm::validateCommands(commands.data(), count, found.data(), first.count);
    // cumulative base position after each command, for the travel message
    std::vector<int64_t> basePosition(n, 0);
    int64_t position = 0;
    for (size_t i = 0; i < n; ++i) {
        position += commands[i].base.signedSteps();
        basePosition[i] = position;
    }
    for (const cm::JigViolation& v : found) {
        const size_t index = v.commandIndex;
        const cm::JigCommand* c = index < n ? &commands[index] : nullptr;
        const int line = index < lines.size() ? lines[index] : 0;
        const bool wholeList = v.reason == cm::JigLimitViolation::EmptyProfile;
        issues.push_back(makeIssue(
            IssueSeverity::Error, codeOf(v.reason), wholeList ? -1 : int(index), v.motor, wholeList ? 0 : line,
            coreViolationText(v.reason, c, v.motor, commands.size(), index < n ? basePosition[index] : 0)));
    }
}

// Checks a wait time; returns true when it is an error.
bool checkWait(double ms, int index, cm::Motor motor, int line, std::vector<ProfileIssue>& issues) {
    if (!std::isfinite(ms)) {
        issues.push_back(makeIssue(IssueSeverity::Error, IssueCode::NotFinite, index, motor, line,
                                   tr("the wait time %1 ms is not a finite number").arg(num(ms))));
        return true;
    }
    if (ms < 0.0) {
        issues.push_back(makeIssue(IssueSeverity::Error, IssueCode::NegativeWait, index, motor, line,
                                   tr("the wait time %1 ms is negative").arg(num(ms))));
        return true;
    }
    if (cm::checkWaitRequest(ms) != cm::JigLimitViolation::None) {
        issues.push_back(
            makeIssue(IssueSeverity::Error, IssueCode::StepsOverflow, index, motor, line,
                      tr("a wait of %1 ms is longer than the 65535 ms one command can hold: split it").arg(num(ms))));
        return true;
    }
    if (ms != std::round(ms)) {
        issues.push_back(makeIssue(
            IssueSeverity::Warning, IssueCode::WaitRounded, index, motor, line,
            tr("%1 ms waits %2 ms (the jig counts whole milliseconds)").arg(num(ms)).arg(num(std::round(ms)))));
    }
    return false;
}

// Checks a move part; returns true when it is an error.
bool checkMove(const MotorPart& p, int index, cm::Motor motor, int line, std::vector<ProfileIssue>& issues) {
    const auto error = [&](IssueCode code, const QString& text) {
        issues.push_back(makeIssue(IssueSeverity::Error, code, index, motor, line, text));
        return true;
    };
    const auto warning = [&](IssueCode code, const QString& text) {
        issues.push_back(makeIssue(IssueSeverity::Warning, code, index, motor, line, text));
    };
    if (!std::isfinite(p.angleDeg)) {
        return error(IssueCode::NotFinite, tr("the angle %1° is not a finite number").arg(num(p.angleDeg)));
    }
    if (!std::isfinite(p.speedDps)) {
        return error(IssueCode::NotFinite, tr("the speed %1 °/s is not a finite number").arg(num(p.speedDps)));
    }
    if (p.speedDps < 0.0) {
        return error(IssueCode::NegativeSpeed,
                     tr("the speed %1 °/s is negative: speeds are magnitudes, the sign of the angle gives the "
                        "direction")
                         .arg(num(p.speedDps)));
    }
    if (p.speedDps == 0.0) {
        if (p.angleDeg == 0.0) {
            return false;  // still
        }
        return error(IssueCode::MissingSpeed,
                     tr("%1° at speed 0: give a speed of %2..%3 °/s (the lab's MATLAB builder would wait %4 ms "
                        "instead), or use {\"wait_ms\": N} to wait")
                         .arg(num(p.angleDeg))
                         .arg(cm::kMinSpeed)
                         .arg(cm::kMaxSpeed)
                         .arg(num(std::round(std::fabs(p.angleDeg)))));
    }
    const double steps = std::round(std::fabs(p.angleDeg) / kDegPerStep);
    switch (cm::checkMoveRequest(p.angleDeg, p.speedDps)) {
        case cm::JigLimitViolation::StepsOverflow:
            return error(IssueCode::StepsOverflow,
                         tr("%1° is %2 microsteps, more than the 65535 (%3°) one command can hold: split the move")
                             .arg(num(p.angleDeg))
                             .arg(num(steps))
                             .arg(num(65535.0 * kDegPerStep)));
        case cm::JigLimitViolation::ZeroStepMove:
            return error(IssueCode::ZeroStepMove,
                         p.angleDeg == 0.0
                             ? tr("a move of 0° at %1 °/s (the firmware still makes one step): use [0, 0] to keep "
                                  "the motor still")
                                   .arg(num(p.speedDps))
                             : tr("%1° rounds to 0 microsteps of 0.1125° (the firmware still makes one step)")
                                   .arg(num(p.angleDeg)));
        case cm::JigLimitViolation::SpeedTooLow:
            return error(IssueCode::SpeedTooLow,
                         tr("speed %1 °/s is below the jig's minimum of %2 °/s (the firmware would wait instead of "
                            "moving)")
                             .arg(num(p.speedDps))
                             .arg(cm::kMinSpeed));
        case cm::JigLimitViolation::SpeedTooHigh:
            return error(
                IssueCode::SpeedTooHigh,
                tr("speed %1 °/s is above the jig's maximum of %2 °/s").arg(num(p.speedDps)).arg(cm::kMaxSpeed));
        default:
            break;
    }
    if (p.speedDps != std::round(p.speedDps)) {
        warning(IssueCode::SpeedRounded, tr("%1 °/s runs at %2 °/s (the jig takes whole °/s)")
                                             .arg(num(p.speedDps))
                                             .arg(num(std::round(p.speedDps))));
    }
    const double turned = stepsToDegrees(int64_t(steps));
    if (std::fabs(turned - std::fabs(p.angleDeg)) > 1e-9) {
        warning(IssueCode::AngleQuantised, tr("%1° is %2 microsteps of 0.1125°: the motor turns %3°")
                                               .arg(num(p.angleDeg))
                                               .arg(num(steps))
                                               .arg(num(std::signbit(p.angleDeg) ? -turned : turned)));
    }
    const cm::MotorPlan plan = cm::planMotor(toMotorCommand(p), cm::CutRounding::Firmware);
    if (plan.speedCut) {
        const int peak = std::abs(int(plan.cruiseSpeed));
        warning(IssueCode::SpeedCut, tr("%1° is too short to reach %2 °/s at %3 °/s²: the motor peaks at %4 °/s")
                                         .arg(num(p.angleDeg))
                                         .arg(num(std::round(p.speedDps)))
                                         .arg(cm::kAcceleration)
                                         .arg(peak));
    }
    return false;
}

bool checkPart(const MotorPart& p, int index, cm::Motor motor, int line, std::vector<ProfileIssue>& issues) {
    if (p.kind == MotorPart::Kind::Wait) {
        return checkWait(p.waitMs, index, motor, line, issues);
    }
    return checkMove(p, index, motor, line, issues);
}

void sortIssues(std::vector<ProfileIssue>& issues) {
    std::stable_sort(issues.begin(), issues.end(), [](const ProfileIssue& a, const ProfileIssue& b) {
        if (a.commandIndex != b.commandIndex) {
            return a.commandIndex < b.commandIndex;
        }
        return motorRank(a.motor) < motorRank(b.motor);
    });
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------

MotorPart MotorPart::move(double angleDeg, double speedDps) {
    MotorPart p;
    p.kind = Kind::Move;
    p.angleDeg = angleDeg;
    p.speedDps = speedDps;
    return p;
}

MotorPart MotorPart::wait(double ms) {
    MotorPart p;
    p.kind = Kind::Wait;
    p.waitMs = ms;
    return p;
}

bool MotorPart::isStill() const {
    if (kind == Kind::Wait) {
        return waitMs == 0.0;
    }
    return angleDeg == 0.0 && speedDps == 0.0;
}

bool MotorPart::operator==(const MotorPart& other) const {
    if (kind != other.kind) {
        return false;
    }
    if (kind == Kind::Wait) {
        return sameNumber(waitMs, other.waitMs);
    }
    return sameNumber(angleDeg, other.angleDeg) && sameNumber(speedDps, other.speedDps);
}

ProfileCommand ProfileCommand::wait(double ms, int line) {
    ProfileCommand c;
    c.kind = Kind::Wait;
    c.waitMs = ms;
    c.sourceLine = line;
    return c;
}

ProfileCommand ProfileCommand::move(const MotorPart& base, const MotorPart& top, int line) {
    ProfileCommand c;
    c.kind = Kind::Move;
    c.base = base;
    c.top = top;
    c.sourceLine = line;
    return c;
}

bool ProfileCommand::operator==(const ProfileCommand& other) const {
    if (kind != other.kind) {
        return false;
    }
    if (kind == Kind::Wait) {
        return sameNumber(waitMs, other.waitMs);
    }
    return base == other.base && top == other.top;
}

bool MotionProfile::operator==(const MotionProfile& other) const {
    return name == other.name && notes == other.notes && commands == other.commands;
}

// ---------------------------------------------------------------------------------------------------------------

cm::MotorCommand toMotorCommand(const MotorPart& part) {
    if (part.kind == MotorPart::Kind::Wait) {
        return cm::matlabMotorCommand(part.waitMs, 0.0);
    }
    // MATLAB takes the angle as a magnitude and the direction from the speed's sign
    const double magnitude = std::fabs(part.speedDps);
    return cm::matlabMotorCommand(std::fabs(part.angleDeg), std::signbit(part.angleDeg) ? -magnitude : magnitude);
}

cm::JigCommand toJigCommand(const ProfileCommand& command) {
    cm::JigCommand c;
    if (command.kind == ProfileCommand::Kind::Wait) {
        c.base = cm::matlabMotorCommand(command.waitMs, 0.0);
        c.top = c.base;
        return c;
    }
    c.base = toMotorCommand(command.base);
    c.top = toMotorCommand(command.top);
    return c;
}

std::vector<cm::JigCommand> toJigCommands(const MotionProfile& profile) {
    std::vector<cm::JigCommand> out;
    out.reserve(profile.commands.size());
    for (const ProfileCommand& c : profile.commands) {
        out.push_back(toJigCommand(c));
    }
    return out;
}

std::vector<uint8_t> commandBytes(const std::vector<cm::JigCommand>& commands) {
    std::vector<uint8_t> bytes(commands.size() * cm::kCommandBytes);
    for (size_t i = 0; i < commands.size(); ++i) {
        cm::encodeCommand(commands[i], bytes.data() + i * cm::kCommandBytes);
    }
    return bytes;
}

namespace {

MotorPart partFrom(const cm::MotorCommand& c) {
    if (c.speed == 0) {
        return c.steps == 0 ? MotorPart::still() : MotorPart::wait(double(c.steps));
    }
    const double angle = stepsToDegrees(c.steps);  // prints as "20.025", not 20.025000000000002
    const double speed = std::fabs(double(c.speed));
    return MotorPart::move(c.speed < 0 ? -angle : angle, speed);  // −0.0 keeps the direction of a 0-step move
}

}  // namespace

MotionProfile fromJigCommands(const std::vector<cm::JigCommand>& commands, const QString& name) {
    MotionProfile p;
    p.name = name;
    p.commands.reserve(commands.size());
    for (const cm::JigCommand& c : commands) {
        if (c.base.speed == 0 && c.top.speed == 0 && c.base.steps == c.top.steps && c.base.steps != 0) {
            p.commands.push_back(ProfileCommand::wait(double(c.base.steps)));
        } else {
            p.commands.push_back(ProfileCommand::move(partFrom(c.base), partFrom(c.top)));
        }
    }
    return p;
}

MotionProfile fromMatlabLists(const std::vector<double>& baseAngle, const std::vector<double>& baseSpeed,
                              const std::vector<double>& topAngle, const std::vector<double>& topSpeed,
                              QString* error) {
    const auto fail = [error](const QString& text) {
        if (error != nullptr) {
            *error = text;
        }
        return MotionProfile();
    };
    if (baseAngle.size() != baseSpeed.size()) {
        return fail(tr("the base has %1 angles but %2 speeds").arg(baseAngle.size()).arg(baseSpeed.size()));
    }
    if (topAngle.size() != topSpeed.size()) {
        return fail(tr("the top has %1 angles but %2 speeds").arg(topAngle.size()).arg(topSpeed.size()));
    }
    if (baseAngle.size() > 65535U || topAngle.size() > 65535U) {
        return fail(tr("more than 65535 commands"));
    }
    const uint16_t nb = uint16_t(baseAngle.size());
    const uint16_t nt = uint16_t(topAngle.size());
    const uint16_t count = std::max(nb, nt);
    std::vector<cm::JigCommand> commands(count);
    cm::buildMatlabCommands(baseAngle.data(), baseSpeed.data(), nb, topAngle.data(), topSpeed.data(), nt,
                            commands.data(), count);
    if (error != nullptr) {
        error->clear();
    }
    // Keep the lab's numbers (20° stays 20°, not the 20.025° the jig turns) wherever they give the same wire
    // command; anything else (negative angles, which MATLAB does not expect) is taken from the built list.
    MotionProfile p;
    p.commands.reserve(count);
    const auto part = [](const std::vector<double>& angle, const std::vector<double>& speed, size_t i) {
        if (i >= angle.size()) {
            return MotorPart::still();  // MATLAB's zero padding
        }
        const double a = angle[i];
        const double v = speed[i] > double(cm::kMaxSpeed) ? double(cm::kMaxSpeed) : speed[i];
        if (v == 0.0) {
            return a == 0.0 ? MotorPart::still() : MotorPart::wait(a);
        }
        return MotorPart::move(v < 0.0 ? -a : a, std::fabs(v));
    };
    for (size_t i = 0; i < count; ++i) {
        const MotorPart base = part(baseAngle, baseSpeed, i);
        const MotorPart top = part(topAngle, topSpeed, i);
        ProfileCommand c =
            base.kind == MotorPart::Kind::Wait && top.kind == MotorPart::Kind::Wait && base.waitMs == top.waitMs
                ? ProfileCommand::wait(base.waitMs)
                : ProfileCommand::move(base, top);
        const cm::JigCommand built = toJigCommand(c);
        const cm::JigCommand& expected = commands[i];
        if (built.base.speed != expected.base.speed || built.base.steps != expected.base.steps ||
            built.top.speed != expected.top.speed || built.top.steps != expected.top.steps) {
            c = fromJigCommands({expected}).commands.front();
        }
        p.commands.push_back(c);
    }
    return p;
}

// ---------------------------------------------------------------------------------------------------------------

QString ProfileIssue::toString(const QString& source) const {
    QString s;
    if (!source.isEmpty()) {
        s += source;
        if (line > 0) {
            s += QStringLiteral(":%1").arg(line);
        }
        s += QStringLiteral(": ");
    } else if (line > 0) {
        s += tr("line %1: ").arg(line);
    }
    if (commandIndex >= 0) {
        s += motor == cm::Motor::None ? tr("command %1: ").arg(commandIndex)
                                      : tr("command %1 (%2): ").arg(commandIndex).arg(motorName(motor));
    }
    s += severity == IssueSeverity::Error ? tr("error: ") : tr("warning: ");
    s += message;
    return s;
}

QString motorName(cm::Motor motor) {
    switch (motor) {
        case cm::Motor::Base:
            return tr("base");
        case cm::Motor::Top:
            return tr("top");
        case cm::Motor::None:
            break;
    }
    return QString();
}

std::vector<ProfileIssue> validateProfile(const MotionProfile& profile) {
    std::vector<ProfileIssue> issues;
    std::vector<int> lines;
    lines.reserve(profile.commands.size());
    // (index, motor) pairs whose request already failed: core's per-motor findings there are consequences
    std::vector<std::array<bool, 2>> failed(profile.commands.size(), {false, false});
    for (size_t i = 0; i < profile.commands.size(); ++i) {
        const ProfileCommand& c = profile.commands[i];
        const int index = int(i);
        lines.push_back(c.sourceLine);
        if (c.kind == ProfileCommand::Kind::Wait) {
            const bool bad = checkWait(c.waitMs, index, cm::Motor::None, c.sourceLine, issues);
            failed[i] = {bad, bad};
            if (!bad && std::round(c.waitMs) == 0.0) {
                issues.push_back(makeIssue(IssueSeverity::Warning, IssueCode::EmptyCommand, index, cm::Motor::None,
                                           c.sourceLine,
                                           tr("the command does nothing (the jig still spends about 1 ms on it)")));
            }
            continue;
        }
        failed[i][0] = checkPart(c.base, index, cm::Motor::Base, c.sourceLine, issues);
        failed[i][1] = checkPart(c.top, index, cm::Motor::Top, c.sourceLine, issues);
        const cm::JigCommand j = toJigCommand(c);
        if (!failed[i][0] && !failed[i][1] && j.base.isWait() && j.top.isWait() && j.base.steps == 0 &&
            j.top.steps == 0) {
            issues.push_back(makeIssue(IssueSeverity::Warning, IssueCode::EmptyCommand, index, cm::Motor::None,
                                       c.sourceLine,
                                       tr("the command does nothing (the jig still spends about 1 ms on it)")));
        }
    }
    std::vector<ProfileIssue> fromCore;
    addCoreViolations(toJigCommands(profile), lines, fromCore);
    for (ProfileIssue& v : fromCore) {
        // a clipped or substituted part (already an error) also puts the base anywhere: do not report that too
        const bool perMotor = v.code == IssueCode::SpeedTooLow || v.code == IssueCode::SpeedTooHigh ||
                              v.code == IssueCode::ZeroStepMove || v.code == IssueCode::EndMarkerCollision ||
                              v.code == IssueCode::BaseTravelExceeded;
        if (perMotor && v.commandIndex >= 0 && size_t(v.commandIndex) < failed.size() && v.motor != cm::Motor::None &&
            failed[size_t(v.commandIndex)][size_t(motorRank(v.motor))]) {
            continue;
        }
        issues.push_back(std::move(v));
    }
    sortIssues(issues);
    return issues;
}

std::vector<ProfileIssue> validateJigCommands(const std::vector<cm::JigCommand>& commands) {
    std::vector<ProfileIssue> issues;
    addCoreViolations(commands, std::vector<int>(), issues);
    sortIssues(issues);
    return issues;
}

bool hasErrors(const std::vector<ProfileIssue>& issues) {
    return std::any_of(issues.begin(), issues.end(),
                       [](const ProfileIssue& i) { return i.severity == IssueSeverity::Error; });
}

int countIssues(const std::vector<ProfileIssue>& issues, IssueSeverity severity) {
    return int(std::count_if(issues.begin(), issues.end(),
                             [severity](const ProfileIssue& i) { return i.severity == severity; }));
}

double stepsToDegrees(int64_t steps) { return double(steps * 9) / 80.0; }

MotorPositions endPositions(const std::vector<cm::JigCommand>& commands) {
    MotorPositions p;
    for (const cm::JigCommand& c : commands) {
        p.baseSteps += c.base.signedSteps();
        p.topSteps += c.top.signedSteps();
    }
    return p;
}

}  // namespace rimu::devices
