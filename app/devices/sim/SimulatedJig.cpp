// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimulatedJig.hpp"

#include <algorithm>

namespace rimu::devices::sim {

namespace proto = core::protocol;
namespace motion = core::motion;

namespace {

constexpr double kCpuHz = 16000000.0;
constexpr double kDegPerStep = 9.0 / 80.0;
// Generate the schedule this far beyond a query: a step's motion starts one timer period (≤ 11.25 ms at 10 °/s)
// before its pulse, so a query must see the pulses that follow it.
constexpr double kLookahead = 0.02;
// Motion history kept behind the device's time for late queries (the RIMU samples at most a few ms behind); older
// queries see the position after the dropped steps.
constexpr double kHistory = 2.0;

}  // namespace

struct SimulatedJig::Run {
    struct PendingReply {
        double time;
        proto::JigReply reply;
    };
    Run(const motion::JigCommand* commands, uint16_t count, const motion::StepScheduleParams& p)
        : scheduler(commands, count, p) {}
    motion::StepScheduler scheduler;
    std::deque<PendingReply> replies;
    double generated = 0.0;  // time of the last generated event
    bool done = false;       // SequenceEnd generated
};

SimulatedJig::SimulatedJig(const SimJigParams& params, uint64_t seed)
    : SimDevice(params.link, seed), m_params(params) {}

SimulatedJig::~SimulatedJig() = default;

double SimulatedJig::cycleTime(uint64_t cycle) const { return m_runStart + static_cast<double>(cycle) / kCpuHz; }

void SimulatedJig::reply(proto::JigReply r, double t) {
    uint8_t length = 0;
    const uint8_t* bytes = proto::jigReplyBytes(r, length);
    if (bytes != nullptr && length > 0) {
        send(t, QByteArray(reinterpret_cast<const char*>(bytes), length));
    }
}

void SimulatedJig::receiveByte(uint8_t byte, double t) {
    if (t < m_bootUntil) {
        ++m_stats.bytesLost;
        return;
    }
    const proto::JigDeviceResult r = m_parser.push(byte);
    switch (r.event) {
        case proto::JigDeviceEvent::SequenceLoaded:
            ++m_stats.sequencesLoaded;
            // The firmware enables the drivers as soon as a sequence is parsed, before "St".
            if (!(m_driversEnabled && m_driversOff < m_driversOn)) {
                m_driversOn = t;
            }
            m_driversEnabled = true;
            m_driversOff = -1.0;
            break;
        case proto::JigDeviceEvent::SequenceRejected:
            ++m_stats.sequencesRejected;
            ++m_stats.errors;
            break;
        case proto::JigDeviceEvent::StartWithoutSequence:
        case proto::JigDeviceEvent::HeaderError:
            ++m_stats.errors;
            break;
        case proto::JigDeviceEvent::StartAccepted:
        case proto::JigDeviceEvent::None:
        case proto::JigDeviceEvent::Discarded:
            break;
    }
    reply(r.reply, t);
    if (r.event == proto::JigDeviceEvent::StartAccepted) {
        startRun(t);
    }
}

void SimulatedJig::startRun(double t) {
    m_run.reset();
    const uint16_t n = m_parser.commandCount();
    m_commands.clear();
    m_commands.reserve(n);
    for (uint16_t i = 0; i < n; ++i) {
        m_commands.push_back(m_parser.command(i));
    }
    m_runStart = t;
    m_run = std::make_unique<Run>(m_commands.data(), n, m_params.schedule);
    m_run->generated = t;
    ++m_stats.runs;
}

void SimulatedJig::generateUntil(double t) {
    if (!m_run) {
        return;
    }
    motion::StepEvent e;
    while (!m_run->done && m_run->generated <= t) {
        if (!m_run->scheduler.next(e)) {
            m_run->done = true;
            break;
        }
        const double at = cycleTime(e.cycle);
        m_run->generated = at;
        switch (e.kind) {
            case motion::StepEventKind::CommandStart:
                if (e.commandIndex > 0) {
                    m_run->replies.push_back(Run::PendingReply{at, proto::JigReply::Next});
                }
                break;
            case motion::StepEventKind::Step:
                if (e.pulse) {
                    const auto m = static_cast<size_t>(e.motor == motion::Motor::Top ? 1 : 0);
                    const double t0 = at - static_cast<double>(e.periodCycles) / kCpuHz;
                    m_segments[m].push_back(Segment{t0, at, m_position[m], e.direction});
                    m_position[m] += e.direction;
                }
                break;
            case motion::StepEventKind::WaitTick:
                break;
            case motion::StepEventKind::SequenceEnd:
                m_run->replies.push_back(Run::PendingReply{at, proto::JigReply::End});
                m_run->done = true;
                // The drivers are switched off at 'E': no holding torque while idle.
                m_driversOff = at;
                break;
        }
    }
}

void SimulatedJig::emitUntil(double t) {
    if (!m_run) {
        return;
    }
    while (!m_run->replies.empty() && m_run->replies.front().time <= t) {
        const Run::PendingReply r = m_run->replies.front();
        m_run->replies.pop_front();
        reply(r.reply, r.time);
        if (r.reply == proto::JigReply::End) {
            m_parser.endRun();
            ++m_stats.completedRuns;
            m_run.reset();
            return;
        }
    }
}

void SimulatedJig::runEventsUntil(double t) {
    generateUntil(t);
    emitUntil(t);
    dropHistory(t - kHistory);
}

void SimulatedJig::dropHistory(double before) {
    for (size_t m = 0; m < 2; ++m) {
        while (!m_segments[m].empty() && m_segments[m].front().t1 < before) {
            m_held[m] = m_segments[m].front().from + m_segments[m].front().dir;
            m_segments[m].pop_front();
        }
    }
}

JigMotionState SimulatedJig::stateAt(double t) {
    generateUntil(t + kLookahead);
    JigMotionState s;
    double steps[2] = {0.0, 0.0};
    double rate[2] = {0.0, 0.0};
    for (size_t m = 0; m < 2; ++m) {
        std::deque<Segment>& q = m_segments[m];
        while (!q.empty() && q.front().t1 <= t) {
            m_held[m] = q.front().from + q.front().dir;
            q.pop_front();
        }
        steps[m] = m_held[m];
        if (!q.empty() && q.front().t0 <= t) {
            // Within a step: the rotor moves linearly to the next µstep during the timer period.
            const Segment& g = q.front();
            const double span = g.t1 - g.t0;
            const double f = span > 0.0 ? (t - g.t0) / span : 1.0;
            steps[m] = g.from + g.dir * f;
            rate[m] = span > 0.0 ? g.dir * kDegPerStep / span : 0.0;
        }
    }
    s.baseSteps = steps[0];
    s.topSteps = steps[1];
    s.baseDeg = steps[0] * kDegPerStep;
    s.topDeg = steps[1] * kDegPerStep;
    s.baseRateDps = rate[0];
    s.topRateDps = rate[1];
    s.driversEnabled = m_driversEnabled && t >= m_driversOn && !(m_driversOff >= m_driversOn && t >= m_driversOff);
    return s;
}

void SimulatedJig::hostOpened() {
    if (!m_params.resetOnOpen) {
        return;
    }
    const double t = now();
    // The motors stop where they are: pulses generated ahead of now never happen.
    for (size_t m = 0; m < 2; ++m) {
        std::deque<Segment>& q = m_segments[m];
        while (!q.empty() && q.back().t0 >= t) {
            m_position[m] = q.back().from;
            q.pop_back();
        }
    }
    m_run.reset();
    m_parser.reset();
    if (m_driversEnabled && !(m_driversOff >= m_driversOn)) {
        m_driversOff = t;
    }
    m_bootUntil = t + m_params.bootTime;
    dropIncoming();
    ++m_stats.resets;
}

}  // namespace rimu::devices::sim
