// SPDX-License-Identifier: Apache-2.0
#include "devices/profile/ProfileTemplates.hpp"

#include "engine/Errors.hpp"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace rimu::devices {

namespace cm = core::motion;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

[[noreturn]] void fail(const QString& message) { throw engine::InputError(message.toStdString()); }

// 0.9° = 8 microsteps: the quantum of the random angles, so that every move and the return are exact.
constexpr double kQuantumDeg = 0.9;
constexpr double kMaxWaitMs = 65535.0;

/// SplitMix64: tiny, fully specified, so equal seeds give equal profiles everywhere (std distributions do not).
class Random {
public:
    explicit Random(uint64_t seed) : m_state(seed) {}
    uint64_t next() {
        uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31U);
    }
    /// Uniform in [0, 1).
    double unit() { return double(next() >> 11U) * (1.0 / 9007199254740992.0); }
    /// Uniform integer in [lo, hi].
    int64_t between(int64_t lo, int64_t hi) {
        const double span = double(hi - lo + 1);
        const int64_t k = int64_t(std::floor(unit() * span));
        return lo + std::min<int64_t>(k, hi - lo);
    }

private:
    uint64_t m_state;
};

void requireRange(double v, double lo, double hi, const char* key) {
    if (!std::isfinite(v) || v < lo || v > hi) {
        fail(tr("random profile: %1 = %2 is outside %3..%4").arg(QLatin1String(key)).arg(v).arg(lo).arg(hi));
    }
}

int waitCommands(const RandomProfileOptions& o) { return (o.startWaitMs > 0.0 ? 1 : 0) + (o.endWaitMs > 0.0 ? 1 : 0); }

QString motorsName(RandomMotors m) {
    switch (m) {
        case RandomMotors::Base:
            return QStringLiteral("base");
        case RandomMotors::Top:
            return QStringLiteral("top");
        case RandomMotors::Both:
            break;
    }
    return QStringLiteral("both");
}

}  // namespace

RandomProfileOptions randomPreset(RandomPreset preset) {
    // Tuned so that the per-axis mean |rate| and the length match the lab's runs (reference kinematics, seeds
    // 1..16): slow 13.1 °/s in 70 s (lab 13.5 °/s, 71 s), mid 43 °/s in 68 s (lab 44, 66 s), fast 70 °/s in 70 s
    // (lab 67, 63 s); speed and angle ranges are those of the lab's lists.
    RandomProfileOptions o;
    switch (preset) {
        case RandomPreset::Slow:
            o.count = 26;
            o.minSpeedDps = 60.0;
            o.maxSpeedDps = 200.0;
            o.minAngleDeg = 10.0;
            o.maxAngleDeg = 80.0;
            o.restProbability = 0.9;
            o.minRestMs = 1000.0;
            o.maxRestMs = 2500.0;
            break;
        case RandomPreset::Mid:
            o.count = 28;
            o.minSpeedDps = 45.0;
            o.maxSpeedDps = 320.0;
            o.minAngleDeg = 15.0;
            o.maxAngleDeg = 300.0;
            o.restProbability = 0.15;
            o.minRestMs = 1000.0;
            o.maxRestMs = 3000.0;
            break;
        case RandomPreset::Fast:
            o.count = 30;
            o.minSpeedDps = 60.0;
            o.maxSpeedDps = 500.0;
            o.minAngleDeg = 15.0;
            o.maxAngleDeg = 450.0;
            o.restProbability = 0.0;
            o.minRestMs = 0.0;
            o.maxRestMs = 0.0;
            break;
    }
    return o;
}

int maxRandomMoves(const RandomProfileOptions& options) {
    const int free = int(cm::kMaxCommands) - waitCommands(options) - 1;  // the return takes one
    return options.restProbability > 0.0 ? free / 2 : free;
}

MotionProfile randomProfile(const RandomProfileOptions& o) {
    const int maxMoves = maxRandomMoves(o);
    if (o.count < 1 || o.count > maxMoves) {
        fail(tr("random profile: count = %1 is outside 1..%2 (the jig holds %3 commands)")
                 .arg(o.count)
                 .arg(maxMoves)
                 .arg(cm::kMaxCommands));
    }
    requireRange(o.minSpeedDps, cm::kMinSpeed, cm::kMaxSpeed, "minSpeed");
    requireRange(o.maxSpeedDps, o.minSpeedDps, cm::kMaxSpeed, "maxSpeed");
    requireRange(o.minAngleDeg, kQuantumDeg, 720.0, "minAngle");
    requireRange(o.maxAngleDeg, o.minAngleDeg, 7372.8, "maxAngle");
    requireRange(o.maxExcursionDeg, o.minAngleDeg, 720.0, "maxExcursion");
    requireRange(o.bothProbability, 0.0, 1.0, "bothProbability");
    requireRange(o.restProbability, 0.0, 1.0, "restProbability");
    requireRange(o.minRestMs, 0.0, kMaxWaitMs, "minRestMs");
    requireRange(o.maxRestMs, o.minRestMs, kMaxWaitMs, "maxRestMs");
    requireRange(o.startWaitMs, 0.0, kMaxWaitMs, "startWaitMs");
    requireRange(o.endWaitMs, 0.0, kMaxWaitMs, "endWaitMs");

    const int64_t qMin = std::max<int64_t>(1, int64_t(std::ceil(o.minAngleDeg / kQuantumDeg - 1e-9)));
    const int64_t qMax = std::max<int64_t>(qMin, int64_t(std::floor(o.maxAngleDeg / kQuantumDeg + 1e-9)));
    const int64_t qLimit = int64_t(std::floor(o.maxExcursionDeg / kQuantumDeg + 1e-9));
    const int64_t vMin = int64_t(std::ceil(o.minSpeedDps));
    const int64_t vMax = std::max<int64_t>(vMin, int64_t(std::floor(o.maxSpeedDps)));
    const int64_t restMin = int64_t(std::ceil(o.minRestMs));
    const int64_t restMax = std::max<int64_t>(restMin, int64_t(std::floor(o.maxRestMs)));

    Random rng(o.seed);
    int64_t position[2] = {0, 0};  // in 0.9° quanta
    const auto draw = [&](int m) {
        int64_t k = rng.between(qMin, qMax);
        int64_t sign = (rng.next() & 1U) != 0 ? 1 : -1;
        if (std::llabs(position[m] + sign * k) > qLimit) {
            sign = -sign;
        }
        if (std::llabs(position[m] + sign * k) > qLimit) {  // too far either way: head back, shortened
            sign = position[m] > 0 ? -1 : 1;
            k = std::min<int64_t>(k, qLimit + std::llabs(position[m]));
        }
        position[m] += sign * k;
        const double angle = double(sign * k * 9) / 10.0;
        return MotorPart::move(angle, double(rng.between(vMin, vMax)));
    };

    MotionProfile p;
    if (o.startWaitMs > 0.0) {
        p.commands.push_back(ProfileCommand::wait(std::round(o.startWaitMs)));
    }
    for (int i = 0; i < o.count; ++i) {
        bool moveBase = o.motors != RandomMotors::Top;
        bool moveTop = o.motors != RandomMotors::Base;
        if (o.motors == RandomMotors::Both && rng.unit() >= o.bothProbability) {
            moveBase = (rng.next() & 1U) != 0;
            moveTop = !moveBase;
        }
        const MotorPart base = moveBase ? draw(0) : MotorPart::still();
        const MotorPart top = moveTop ? draw(1) : MotorPart::still();
        p.commands.push_back(ProfileCommand::move(base, top));
        if (o.restProbability > 0.0 && rng.unit() < o.restProbability) {
            p.commands.push_back(ProfileCommand::wait(double(rng.between(restMin, restMax))));
        }
    }
    if (position[0] != 0 || position[1] != 0) {
        const auto back = [&](int m) {
            return position[m] == 0 ? MotorPart::still()
                                    : MotorPart::move(double(-position[m] * 9) / 10.0, double(rng.between(vMin, vMax)));
        };
        const MotorPart base = back(0);
        const MotorPart top = back(1);
        p.commands.push_back(ProfileCommand::move(base, top));
    }
    if (o.endWaitMs > 0.0) {
        p.commands.push_back(ProfileCommand::wait(std::round(o.endWaitMs)));
    }
    p.notes = tr("Random profile, seed %1: %2 moves of %3..%4° at %5..%6 °/s (%7), rests %8..%9 ms with "
                 "probability %10; returns to the start.")
                  .arg(o.seed)
                  .arg(o.count)
                  .arg(o.minAngleDeg)
                  .arg(o.maxAngleDeg)
                  .arg(o.minSpeedDps)
                  .arg(o.maxSpeedDps)
                  .arg(motorsName(o.motors))
                  .arg(o.minRestMs)
                  .arg(o.maxRestMs)
                  .arg(o.restProbability);
    return p;
}

MotionProfile alignmentSteps(cm::Motor axis, const AlignmentStepOptions& o) {
    if (axis == cm::Motor::None) {
        fail(tr("alignment steps: the axis must be the base or the top"));
    }
    if (o.steps < 1 || 2 * o.steps + (o.startWaitMs > 0.0 ? 1 : 0) > int(cm::kMaxCommands)) {
        fail(tr("alignment steps: %1 steps do not fit the jig's %2 commands").arg(o.steps).arg(cm::kMaxCommands));
    }
    MotionProfile p;
    p.name = axis == cm::Motor::Base ? QStringLiteral("yaw alignment steps") : QStringLiteral("pitch alignment steps");
    p.notes = tr("%1 × (+%2° on the %3 at %4 °/s, %5 ms rest) after a %6 ms static period, as yaw_compensation.m / "
                 "pitch_compensation.m")
                  .arg(o.steps)
                  .arg(o.angleDeg)
                  .arg(motorName(axis))
                  .arg(o.speedDps)
                  .arg(o.restMs)
                  .arg(o.startWaitMs);
    if (o.startWaitMs > 0.0) {
        p.commands.push_back(ProfileCommand::wait(o.startWaitMs));
    }
    const MotorPart move = MotorPart::move(o.angleDeg, o.speedDps);
    const MotorPart rest = MotorPart::wait(o.restMs);
    for (int i = 0; i < o.steps; ++i) {
        if (axis == cm::Motor::Base) {
            p.commands.push_back(ProfileCommand::move(move, MotorPart::still()));
            p.commands.push_back(ProfileCommand::move(rest, MotorPart::still()));
        } else {
            p.commands.push_back(ProfileCommand::move(MotorPart::still(), move));
            p.commands.push_back(ProfileCommand::move(MotorPart::still(), rest));
        }
    }
    return p;
}

MotionProfile gyroSpeedSteps(const GyroStepOptions& o) {
    if (o.speedsDps.empty() || o.speedsDps.size() + (o.startWaitMs > 0.0 ? 1U : 0U) > cm::kMaxCommands) {
        fail(tr("gyro speed steps: give 1..%1 speeds").arg(cm::kMaxCommands));
    }
    if (!std::isfinite(o.holdS) || o.holdS <= 0.0) {
        fail(tr("gyro speed steps: the hold time %1 s must be positive").arg(o.holdS));
    }
    if (!std::isfinite(o.maxAngleDeg) || o.maxAngleDeg <= 0.0 || o.maxAngleDeg > 65535.0 * 0.1125) {
        fail(tr("gyro speed steps: the angle cap %1° is outside (0, 7372.8]").arg(o.maxAngleDeg));
    }
    MotionProfile p;
    p.name = QStringLiteral("gyro speed steps");
    QStringList speeds;
    for (double v : o.speedsDps) {
        speeds << QString::number(o.negative ? -v : v);
    }
    p.notes = tr("Top motor at constant speeds %1 °/s, each for min(speed × %2 s, %3°), the base still, as "
                 "giro_test_filt2")
                  .arg(speeds.join(QStringLiteral(", ")))
                  .arg(o.holdS)
                  .arg(o.maxAngleDeg);
    if (o.startWaitMs > 0.0) {
        p.commands.push_back(ProfileCommand::wait(o.startWaitMs));
    }
    for (double v : o.speedsDps) {
        const double angle = std::min(std::fabs(v) * o.holdS, o.maxAngleDeg);
        p.commands.push_back(
            ProfileCommand::move(MotorPart::still(), MotorPart::move(o.negative ? -angle : angle, std::fabs(v))));
    }
    return p;
}

MotionProfile staticProfile(double durationS) {
    constexpr double kChunkMs = 60000.0;
    const double maxS = double(cm::kMaxCommands) * kMaxWaitMs / 1000.0;
    if (!std::isfinite(durationS) || durationS <= 0.0 || durationS > maxS) {
        fail(tr("static profile: the duration %1 s is outside (0, %2] s").arg(durationS).arg(maxS));
    }
    MotionProfile p;
    p.name = QStringLiteral("static");
    p.notes = tr("Both motors still for %1 s").arg(durationS);
    double left = std::round(durationS * 1000.0);
    // chunks of 60 s (of 65.535 s when that is what it takes to fit 249 commands), the remainder last
    const double chunk = left / kChunkMs <= double(cm::kMaxCommands) ? kChunkMs : kMaxWaitMs;
    while (left > 0.0) {
        const double ms = std::min(left, chunk);
        p.commands.push_back(ProfileCommand::wait(ms));
        left -= ms;
    }
    return p;
}

QStringList templateNames() {
    return {QStringLiteral("slow"),      QStringLiteral("mid"),         QStringLiteral("fast"),
            QStringLiteral("yaw-steps"), QStringLiteral("pitch-steps"), QStringLiteral("gyro-steps"),
            QStringLiteral("static")};
}

QString templateDescription(const QString& name) {
    if (name == QLatin1String("slow")) {
        return tr(
            "random slow-range profile (10..80° at 60..200 °/s, long rests; ≈ 13 °/s mean), returns to the start");
    }
    if (name == QLatin1String("mid")) {
        return tr("random mid-range profile (15..300° at 45..320 °/s; ≈ 43 °/s mean), returns to the start");
    }
    if (name == QLatin1String("fast")) {
        return tr("random fast-range profile (15..450° at 60..500 °/s, no rests; ≈ 70 °/s mean), returns to the start");
    }
    if (name == QLatin1String("yaw-steps")) {
        return tr("36 base moves of +10° at 60 °/s with 5 s rests (yaw alignment run)");
    }
    if (name == QLatin1String("pitch-steps")) {
        return tr("36 top moves of +10° at 60 °/s with 5 s rests (pitch alignment run)");
    }
    if (name == QLatin1String("gyro-steps")) {
        return tr("top motor at constant −60 … −720 °/s (gyro gain run, giro_test_filt2)");
    }
    if (name == QLatin1String("static")) {
        return tr("both motors still (60 s unless a duration is given)");
    }
    return QString();
}

MotionProfile makeTemplate(const QString& name, const TemplateParams& params) {
    const auto random = [&](RandomPreset preset, const char* title) {
        RandomProfileOptions o = randomPreset(preset);
        o.seed = params.seed;
        if (params.count > 0) {
            o.count = params.count;
        }
        MotionProfile p = randomProfile(o);
        p.name = QStringLiteral("%1 (seed %2)").arg(QLatin1String(title)).arg(params.seed);
        return p;
    };
    if (name == QLatin1String("slow")) {
        return random(RandomPreset::Slow, "random slow range");
    }
    if (name == QLatin1String("mid")) {
        return random(RandomPreset::Mid, "random mid range");
    }
    if (name == QLatin1String("fast")) {
        return random(RandomPreset::Fast, "random fast range");
    }
    if (name == QLatin1String("yaw-steps") || name == QLatin1String("pitch-steps")) {
        AlignmentStepOptions o;
        if (params.count > 0) {
            o.steps = params.count;
        }
        return alignmentSteps(name.startsWith(QLatin1String("yaw")) ? cm::Motor::Base : cm::Motor::Top, o);
    }
    if (name == QLatin1String("gyro-steps")) {
        return gyroSpeedSteps();
    }
    if (name == QLatin1String("static")) {
        return staticProfile(params.durationS > 0.0 ? params.durationS : 60.0);
    }
    fail(tr("unknown template '%1' (known: %2)").arg(name, templateNames().join(QStringLiteral(", "))));
}

}  // namespace rimu::devices
