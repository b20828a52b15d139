// SPDX-License-Identifier: Apache-2.0
#include "devices/profile/ProfilePreview.hpp"

#include "devices/profile/MotionProfile.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/motion/JigPlanner.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"
#include "rimu/core/motion/StepSchedule.hpp"

#include <QCoreApplication>
#include <QJsonArray>
#include <QLocale>

#include <algorithm>
#include <cmath>

namespace rimu::devices {

namespace cm = core::motion;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

constexpr double kDegPerStep = cm::degPerStep<double>();
constexpr double kCpuHz = double(cm::kCpuHz);

double seconds(uint64_t cycles) { return double(cycles) / kCpuHz; }

/// Follows one motor through its own copy of the step schedule: position after the last step, and the step period
/// in progress (the period of the next step event), for sampling at increasing times.
class MotorTrack {
public:
    MotorTrack(const std::vector<cm::JigCommand>& commands, cm::Motor motor)
        : m_scheduler(commands.data(), uint16_t(commands.size())), m_motor(motor) {
        fetch();
    }

    void sample(uint64_t cycle, double& deg, double& dps) {
        while (m_hasNext && m_next.cycle <= cycle) {
            if (m_next.pulse) {
                m_position += m_next.direction;
            }
            fetch();
        }
        if (m_hasNext && m_next.pulse && m_next.periodCycles > 0U) {
            const uint64_t periodStart = m_next.cycle - m_next.periodCycles;
            if (cycle >= periodStart) {
                const double period = double(m_next.periodCycles);
                const double frac = double(cycle - periodStart) / period;
                deg = (double(m_position) + double(m_next.direction) * frac) * kDegPerStep;
                dps = double(m_next.direction) * kDegPerStep * kCpuHz / period;
                return;
            }
        }
        deg = stepsToDegrees(m_position);
        dps = 0.0;
    }

private:
    void fetch() {
        cm::StepEvent e;
        while (m_scheduler.next(e)) {
            if (e.kind == cm::StepEventKind::Step && e.motor == m_motor) {
                m_next = e;
                m_hasNext = true;
                return;
            }
        }
        m_hasNext = false;
    }

    cm::StepScheduler m_scheduler;
    cm::Motor m_motor;
    cm::StepEvent m_next;
    bool m_hasNext = false;
    int64_t m_position = 0;
};

PreviewMotor motorRow(const cm::MotorCommand& c) {
    PreviewMotor m;
    m.speed = c.speed;
    m.steps = c.steps;
    m.wait = c.isWait();
    m.cruiseDps = m.wait ? int16_t(0) : cm::planMotor(c, cm::CutRounding::Firmware).cruiseSpeed;
    return m;
}

size_t sampleCount(double durationS, double rateHz, size_t maxSamples) {
    const double n = std::floor(durationS * rateHz + 1e-9) + 1.0;
    if (n > double(maxSamples)) {
        throw engine::InputError(tr("a %1 s profile at %2 Hz makes %3 samples, more than the limit of %4: lower "
                                    "the rate")
                                     .arg(durationS, 0, 'f', 3)
                                     .arg(rateHz)
                                     .arg(n, 0, 'f', 0)
                                     .arg(maxSamples)
                                     .toStdString());
    }
    return size_t(n);
}

void firmwareCurve(const std::vector<cm::JigCommand>& commands, ProfilePreview& p, size_t count) {
    MotorTrack base(commands, cm::Motor::Base);
    MotorTrack top(commands, cm::Motor::Top);
    p.samples.resize(count);
    for (size_t k = 0; k < count; ++k) {
        PreviewSample& s = p.samples[k];
        s.timeS = double(k) / p.rateHz;
        const uint64_t cycle = uint64_t(std::llround(s.timeS * kCpuHz));
        base.sample(cycle, s.baseDeg, s.baseDps);
        top.sample(cycle, s.topDeg, s.topDps);
    }
}

void referenceCurve(const std::vector<cm::JigCommand>& commands, ProfilePreview& p, size_t count) {
    cm::ReferenceKinematics<double> gen(commands.data(), uint16_t(commands.size()));
    cm::ReferenceSample<double> a;
    cm::ReferenceSample<double> b;
    bool haveB = gen.next(a) && gen.next(b);
    if (!haveB) {
        b = a;
    }
    p.samples.resize(count);
    for (size_t k = 0; k < count; ++k) {
        PreviewSample& s = p.samples[k];
        s.timeS = double(k) / p.rateHz;
        while (haveB && b.time < s.timeS) {
            a = b;
            haveB = gen.next(b);
        }
        if (!haveB || b.time <= a.time) {  // past the last sample: hold
            const cm::ReferenceSample<double>& last = haveB ? b : a;
            s.baseDeg = last.base;
            s.topDeg = last.top;
            continue;
        }
        const double span = b.time - a.time;
        const double f = std::clamp((s.timeS - a.time) / span, 0.0, 1.0);
        s.baseDeg = a.base + f * (b.base - a.base);
        s.topDeg = a.top + f * (b.top - a.top);
        s.baseDps = (b.base - a.base) / span;
        s.topDps = (b.top - a.top) / span;
    }
}

QJsonObject motorJson(const PreviewMotor& m) {
    QJsonObject o;
    o[QStringLiteral("speed_dps")] = int(m.speed);
    o[QStringLiteral("steps")] = int(m.steps);
    o[QStringLiteral("wait")] = m.wait;
    o[QStringLiteral("cruise_dps")] = int(m.cruiseDps);
    o[QStringLiteral("start_deg")] = m.startDeg;
    o[QStringLiteral("end_deg")] = m.endDeg;
    return o;
}

}  // namespace

ProfilePreview previewCommands(const std::vector<cm::JigCommand>& commands, const PreviewOptions& options) {
    if (!std::isfinite(options.rateHz) || options.rateHz <= 0.0 || options.rateHz > 100000.0) {
        throw engine::InputError(tr("the preview rate %1 Hz is outside (0, 100000]").arg(options.rateHz).toStdString());
    }
    if (commands.size() > 65535U) {
        throw engine::InputError(
            tr("%1 commands are more than a preview can take (65535)").arg(commands.size()).toStdString());
    }
    ProfilePreview p;
    p.rateHz = options.rateHz;
    p.model = options.model;
    const uint16_t n = uint16_t(commands.size());
    p.commands.resize(n);

    // firmware schedule: starts, durations, physical positions at the command boundaries
    std::vector<uint64_t> starts;
    std::vector<int32_t> baseAt;
    std::vector<int32_t> topAt;
    uint64_t end = 0;
    cm::StepScheduler schedule(commands.data(), n);
    cm::StepEvent e;
    while (schedule.next(e)) {
        if (e.kind == cm::StepEventKind::CommandStart) {
            starts.push_back(e.cycle);
            baseAt.push_back(schedule.basePosition());
            topAt.push_back(schedule.topPosition());
        } else if (e.kind == cm::StepEventKind::SequenceEnd) {
            end = e.cycle;
        }
    }
    baseAt.push_back(schedule.basePosition());
    topAt.push_back(schedule.topPosition());
    p.durationS = seconds(end);

    // reference: per-command start times of reconstructCinematic, and its last sample t(end)
    cm::ReferenceKinematics<double> reference(commands.data(), n);
    std::vector<double> referenceStart(size_t(n) + 1U, 0.0);
    for (uint16_t i = 0; i < n; ++i) {
        referenceStart[i] = reference.commandStart().time;
        if (i + 1U < n) {
            reference.skipCommand();
        }
    }
    if (n > 0U) {
        cm::ReferenceSample<double> last;
        for (uint32_t k = reference.commandSampleCount(); k > 0U && reference.next(last); --k) {
        }
        referenceStart[n] = last.time;
    }
    p.referenceDurationS = referenceStart[n];

    for (uint16_t i = 0; i < n; ++i) {
        PreviewCommand& row = p.commands[i];
        row.index = i;
        row.startS = seconds(starts[i]);
        row.durationS = seconds((i + 1U < n ? starts[i + 1U] : end) - starts[i]);
        row.nominalS = cm::commandDuration<double>(commands[i]);
        row.referenceS = referenceStart[i + 1U] - referenceStart[i];
        row.base = motorRow(commands[i].base);
        row.top = motorRow(commands[i].top);
        row.base.startDeg = stepsToDegrees(baseAt[i]);
        row.base.endDeg = stepsToDegrees(baseAt[i + 1U]);
        row.top.startDeg = stepsToDegrees(topAt[i]);
        row.top.endDeg = stepsToDegrees(topAt[i + 1U]);
        p.nominalDurationS += row.nominalS;
    }
    for (int32_t b : baseAt) {
        p.maxBaseExcursionDeg = std::max(p.maxBaseExcursionDeg, std::fabs(stepsToDegrees(b)));
    }
    p.endBaseDeg = stepsToDegrees(baseAt.back());
    p.endTopDeg = stepsToDegrees(topAt.back());

    if (options.curve && n > 0U) {
        const double span = options.model == PreviewModel::Firmware ? p.durationS : p.referenceDurationS;
        const size_t count = sampleCount(span, options.rateHz, options.maxSamples);
        if (options.model == PreviewModel::Firmware) {
            firmwareCurve(commands, p, count);
        } else {
            referenceCurve(commands, p, count);
        }
    }
    return p;
}

ProfilePreview previewProfile(const MotionProfile& profile, const PreviewOptions& options) {
    return previewCommands(toJigCommands(profile), options);
}

QString previewModelName(PreviewModel model) {
    return model == PreviewModel::Reference ? QStringLiteral("reference") : QStringLiteral("firmware");
}

QJsonObject previewToJson(const ProfilePreview& p) {
    QJsonObject o;
    o[QStringLiteral("model")] = previewModelName(p.model);
    o[QStringLiteral("rate_hz")] = p.rateHz;
    o[QStringLiteral("commands_count")] = int(p.commands.size());
    o[QStringLiteral("duration_s")] = p.durationS;
    o[QStringLiteral("nominal_duration_s")] = p.nominalDurationS;
    o[QStringLiteral("reference_duration_s")] = p.referenceDurationS;
    o[QStringLiteral("end_deg")] =
        QJsonObject{{QStringLiteral("base"), p.endBaseDeg}, {QStringLiteral("top"), p.endTopDeg}};
    o[QStringLiteral("max_base_excursion_deg")] = p.maxBaseExcursionDeg;
    QJsonArray rows;
    for (const PreviewCommand& c : p.commands) {
        QJsonObject r;
        r[QStringLiteral("index")] = int(c.index);
        r[QStringLiteral("start_s")] = c.startS;
        r[QStringLiteral("duration_s")] = c.durationS;
        r[QStringLiteral("nominal_s")] = c.nominalS;
        r[QStringLiteral("reference_s")] = c.referenceS;
        r[QStringLiteral("base")] = motorJson(c.base);
        r[QStringLiteral("top")] = motorJson(c.top);
        rows.append(r);
    }
    o[QStringLiteral("commands")] = rows;
    QJsonArray t;
    QJsonArray b;
    QJsonArray tp;
    QJsonArray bs;
    QJsonArray ts;
    for (const PreviewSample& s : p.samples) {
        t.append(s.timeS);
        b.append(s.baseDeg);
        tp.append(s.topDeg);
        bs.append(s.baseDps);
        ts.append(s.topDps);
    }
    o[QStringLiteral("curve")] = QJsonObject{{QStringLiteral("t_s"), t},
                                             {QStringLiteral("base_deg"), b},
                                             {QStringLiteral("top_deg"), tp},
                                             {QStringLiteral("base_dps"), bs},
                                             {QStringLiteral("top_dps"), ts}};
    return o;
}

QByteArray previewCurveCsv(const ProfilePreview& p) {
    QByteArray out = "t [s],base [deg],top [deg],base speed [deg/s],top speed [deg/s]\n";
    out.reserve(out.size() + qsizetype(p.samples.size()) * 60);
    const auto num = [](double v) { return QByteArray::number(v, 'g', QLocale::FloatingPointShortest); };
    for (const PreviewSample& s : p.samples) {
        out += num(s.timeS) + ',' + num(s.baseDeg) + ',' + num(s.topDeg) + ',' + num(s.baseDps) + ',' + num(s.topDps) +
               '\n';
    }
    return out;
}

}  // namespace rimu::devices
