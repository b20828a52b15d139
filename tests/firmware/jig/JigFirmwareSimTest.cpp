// SPDX-License-Identifier: Apache-2.0
// The jig firmware's ELF in simavr against core's models:
// - every compare of the base/top timers at exactly the cycle of core's StepScheduler event (0 cycles off), and
//   every ramp-timer compare at a command start, a ramp tick (44444 cycles apart) or the end;
// - one STEP rising edge per scheduled pulse, a few hundred cycles after its compare (ISR latency), with DIR set;
// - the angle at every command start equal to core's kinematic reference (reconstructCinematic's com_data) within
//   one step; the replies 'S', 'N'…, 'E' at their commands' starts; the limits and the added replies.
#include "JigSimavr.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"
#include "rimu/core/motion/StepSchedule.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace cm = rimu::core::motion;
namespace cp = rimu::core::protocol;
using rimu::test::jig::CompareTimer;
using rimu::test::jig::Edge;
using rimu::test::jig::JigSimavr;
using rimu::test::jig::Pin;

using Commands = std::vector<cm::JigCommand>;

constexpr uint64_t kBootCycles = 32000;          // 2 ms after reset before the host sends
constexpr uint64_t kReplyLatencyCycles = 16000;  // a reply leaves within 1 ms of its event
constexpr uint64_t kMaxStepLatency = 2000;       // STEP edge after its compare (the shortest step period is 2500)
const std::string kBaseLimitText = "Base no limite\r\n";

cm::JigCommand cmd(int16_t baseSpeed, uint16_t baseSteps, int16_t topSpeed, uint16_t topSteps) {
    return cm::JigCommand{cm::MotorCommand{baseSpeed, baseSteps}, cm::MotorCommand{topSpeed, topSteps}};
}

std::vector<uint8_t> sequenceBytes(const Commands& commands) {
    std::vector<uint8_t> bytes(cp::jigSequenceBytes(static_cast<uint16_t>(commands.size())));
    const cp::JigEncodeResult r = cp::encodeJigSequence(commands.data(), static_cast<uint16_t>(commands.size()),
                                                        bytes.data(), static_cast<uint16_t>(bytes.size()));
    EXPECT_TRUE(r.ok());
    return bytes;
}

const std::vector<uint8_t> kStart = {cp::kJigHeader, cp::kJigHeaderStart};

// ---------------------------------------------------------------------------------------------------------------
// Expected behaviour from core
// ---------------------------------------------------------------------------------------------------------------

struct ExpectedEvent {
    uint64_t cycle = 0;
    bool pulse = false;
    int8_t direction = 0;
    bool blocked = false;
    uint16_t command = 0;
};

struct Expected {
    std::vector<ExpectedEvent> motor[2];
    std::vector<uint64_t> starts;  // per command
    uint64_t end = 0;
    std::vector<uint64_t> ramp;  // starts, ramp ticks, end
    int32_t finalBase = 0;
    uint32_t limitReports = 0;
    size_t pulses[2] = {0, 0};
};

// core's schedule; the base limit as core's limitBaseSteps() rule, from `initialBase` (the firmware keeps the
// position across runs; core's scheduler starts at 0, which the caller cross-checks).
Expected expectedRun(const Commands& commands, int32_t initialBase) {
    Expected x;
    cm::StepScheduleParams params;
    params.baseLimit = false;
    cm::StepScheduler scheduler(commands.data(), static_cast<uint16_t>(commands.size()), params);
    int32_t position = initialBase;
    int32_t reportedCommand = -1;
    cm::StepEvent e;
    while (scheduler.next(e)) {
        switch (e.kind) {
            case cm::StepEventKind::CommandStart:
                x.starts.push_back(e.cycle);
                break;
            case cm::StepEventKind::SequenceEnd:
                x.end = e.cycle;
                break;
            case cm::StepEventKind::Step:
            case cm::StepEventKind::WaitTick: {
                ExpectedEvent ev;
                ev.cycle = e.cycle;
                ev.direction = e.direction;
                ev.command = e.commandIndex;
                const size_t m = e.motor == cm::Motor::Base ? 0 : 1;
                if (e.kind == cm::StepEventKind::Step && e.pulse) {
                    ev.pulse = true;
                    if (m == 0) {
                        ev.pulse = e.direction > 0 ? position < cm::kBaseTravelLimitSteps
                                                   : position > -cm::kBaseTravelLimitSteps;
                        if (ev.pulse) {
                            position += e.direction;
                        } else {
                            ev.blocked = true;
                            if (reportedCommand != e.commandIndex) {
                                reportedCommand = e.commandIndex;
                                ++x.limitReports;
                            }
                        }
                    }
                }
                x.pulses[m] += ev.pulse ? 1 : 0;
                x.motor[m].push_back(ev);
                break;
            }
        }
    }
    x.finalBase = position;
    for (size_t k = 0; k < x.starts.size(); ++k) {
        const uint64_t next = k + 1 < x.starts.size() ? x.starts[k + 1] : x.end;
        x.ramp.push_back(x.starts[k]);
        for (uint64_t t = x.starts[k] + cm::kRampTickCycles; t < next; t += cm::kRampTickCycles) {
            x.ramp.push_back(t);
        }
    }
    x.ramp.push_back(x.end);
    return x;
}

// ---------------------------------------------------------------------------------------------------------------
// Measurements
// ---------------------------------------------------------------------------------------------------------------

struct Diagnostics {
    uint16_t underruns = 0;
    uint16_t late = 0;
    uint16_t rxOverflows = 0;
    uint32_t minLeadCycles = 0;
};

Diagnostics readDiagnostics(const JigSimavr& sim) {
    Diagnostics d;
    const auto address = sim.dataSymbol("rimu_jig_diagnostics");
    EXPECT_TRUE(address.has_value()) << "the ELF has no symbol rimu_jig_diagnostics";
    if (address) {
        d.underruns = sim.sram16(*address);
        d.late = sim.sram16(static_cast<uint16_t>(*address + 2U));
        d.rxOverflows = sim.sram16(static_cast<uint16_t>(*address + 4U));
        d.minLeadCycles = uint32_t(sim.sram16(static_cast<uint16_t>(*address + 8U))) |
                          (uint32_t(sim.sram16(static_cast<uint16_t>(*address + 10U))) << 16U);
    }
    return d;
}

struct MatchStats {
    size_t expected = 0;
    size_t exact = 0;
    size_t extra = 0;         // compares that are no schedule event: the firmware's hops over long gaps
    int64_t maxAbsDelta = 0;  // worst distance from a scheduled cycle to the nearest compare
};

MatchStats matchCycles(const std::vector<uint64_t>& expected, const std::vector<uint64_t>& actual) {
    MatchStats s;
    s.expected = expected.size();
    for (const uint64_t e : expected) {
        const auto it = std::lower_bound(actual.begin(), actual.end(), e);
        int64_t best = INT64_MAX;
        if (it != actual.end()) {
            best = static_cast<int64_t>(*it - e);
        }
        if (it != actual.begin()) {
            best = std::min(best, static_cast<int64_t>(e - *(it - 1)));
        }
        if (best == 0) {
            ++s.exact;
        }
        s.maxAbsDelta = std::max(s.maxAbsDelta, best);
    }
    s.extra = actual.size() >= s.exact ? actual.size() - s.exact : 0;
    return s;
}

bool levelAt(const std::vector<Edge>& edges, uint64_t cycle) {
    bool level = false;
    for (const Edge& e : edges) {
        if (e.cycle > cycle) {
            break;
        }
        level = e.high;
    }
    return level;
}

std::vector<uint64_t> risingEdges(const std::vector<Edge>& edges, uint64_t from, uint64_t to) {
    std::vector<uint64_t> out;
    for (const Edge& e : edges) {
        if (e.high && e.cycle >= from && e.cycle <= to) {
            out.push_back(e.cycle);
        }
    }
    return out;
}

std::vector<uint64_t> comparesIn(const std::vector<uint64_t>& all, uint64_t from, uint64_t to) {
    std::vector<uint64_t> out;
    for (const uint64_t c : all) {
        if (c >= from && c <= to) {
            out.push_back(c);
        }
    }
    return out;
}

struct Decoded {
    cp::JigReply kind;
    uint64_t cycle;
};

std::vector<Decoded> decodeReplies(const JigSimavr& sim, size_t fromByte) {
    cp::JigReplyDecoder decoder;
    std::vector<Decoded> out;
    const auto& bytes = sim.replies();
    for (size_t i = fromByte; i < bytes.size(); ++i) {
        cp::JigReplyEvent events[cp::JigReplyDecoder::kMaxEventsPerByte];
        const uint8_t n = decoder.push(bytes[i].value, events);
        for (uint8_t k = 0; k < n; ++k) {
            // the cycle of the event's first byte
            out.push_back(Decoded{events[k].kind, bytes[fromByte + (events[k].offset)].cycle});
        }
    }
    return out;
}

std::string replyText(const JigSimavr& sim, size_t fromByte) {
    std::string s;
    for (size_t i = fromByte; i < sim.replies().size(); ++i) {
        s.push_back(static_cast<char>(sim.replies()[i].value));
    }
    return s;
}

size_t countOf(const std::string& haystack, const std::string& needle) {
    size_t n = 0;
    for (size_t p = haystack.find(needle); p != std::string::npos; p = haystack.find(needle, p + 1)) {
        ++n;
    }
    return n;
}

// Summary of one checked run, printed for the report.
struct RunReport {
    std::string name;
    size_t commands = 0;
    size_t motorEvents = 0;
    size_t rampEvents = 0;
    size_t pulses = 0;
    size_t hops = 0;
    int64_t maxCompareDelta = 0;
    uint64_t minStepLatency = UINT64_MAX;
    uint64_t maxStepLatency = 0;
    uint64_t maxReplyLatency = 0;
    bool anglesChecked = false;         // false when the base limit makes the reference inapplicable
    double maxBoundaryStepError = 0.0;  // |firmware − reference| at the command starts, steps
    double maxMotionStepError = 0.0;    // same at every reference sample (information only)
    double simSeconds = 0.0;
    double wallSeconds = 0.0;
    uint32_t minLeadCycles = 0;
};

void print(const RunReport& r) {
    std::cout << "[jig-simavr] " << r.name << ": " << r.commands << " commands, " << r.motorEvents
              << " step/wait events, " << r.rampEvents << " ramp events, " << r.pulses << " STEP pulses, " << r.hops
              << " hops; max |compare - schedule| = " << r.maxCompareDelta << " cycles; STEP edge " << r.minStepLatency
              << ".." << r.maxStepLatency << " cycles after its compare (jitter "
              << (r.maxStepLatency >= r.minStepLatency ? r.maxStepLatency - r.minStepLatency : 0)
              << "); reply latency <= " << r.maxReplyLatency << " cycles; ";
    if (r.anglesChecked) {
        std::cout << "angle at command starts within " << r.maxBoundaryStepError
                  << " steps of the reference (in motion " << r.maxMotionStepError << "); ";
    } else {
        std::cout << "angles not compared (base limit); ";
    }
    std::cout << "player lead >= " << r.minLeadCycles << " cycles; " << r.simSeconds << " s emulated in "
              << r.wallSeconds << " s\n";
}

// ---------------------------------------------------------------------------------------------------------------
// Fixture
// ---------------------------------------------------------------------------------------------------------------

class JigFirmwareSim : public ::testing::Test {
protected:
    void SetUp() override {
        const char* elf = std::getenv("RIMU_JIG_ELF");
        ASSERT_NE(elf, nullptr) << "RIMU_JIG_ELF must name the firmware ELF (ctest sets it)";
        std::string error;
        m_sim = JigSimavr::load(elf, &error);
        ASSERT_TRUE(m_sim) << error;
        // The host waits for the boot (3 s in MATLAB); here: until USART0 receives (UCSR0B.RXEN0), then 2 ms.
        ASSERT_TRUE(m_sim->runUntil([&] { return (m_sim->sram(0xC1) & 0x10U) != 0U; }, 16000000U, 1000U));
        ASSERT_TRUE(m_sim->run(kBootCycles));
    }

    JigSimavr& sim() { return *m_sim; }

    // Sends bytes and runs until they are delivered plus `extra` cycles.
    void sendAndSettle(const std::vector<uint8_t>& bytes, uint64_t extra = 100000) {
        sim().send(bytes);
        ASSERT_TRUE(sim().runUntil([&] { return sim().inputDrained(); }, bytes.size() * 4000 + 100000));
        ASSERT_TRUE(sim().run(extra));
    }

    // Loads and runs a sequence, checks everything against core; returns the report.
    RunReport runAndCheck(const std::string& name, const Commands& commands, int32_t initialBase = 0) {
        RunReport rep;
        rep.name = name;
        rep.commands = commands.size();
        const Expected x = expectedRun(commands, initialBase);
        if (initialBase == 0) {
            // the base-limit rule above is core's: same pulses as StepScheduler's own baseLimit
            cm::StepScheduler core(commands.data(), static_cast<uint16_t>(commands.size()));
            cm::StepEvent e;
            size_t i = 0;
            while (core.next(e)) {
                if (e.motor == cm::Motor::Base &&
                    (e.kind == cm::StepEventKind::Step || e.kind == cm::StepEventKind::WaitTick)) {
                    EXPECT_LT(i, x.motor[0].size());
                    if (i < x.motor[0].size()) {
                        EXPECT_EQ(e.cycle, x.motor[0][i].cycle);
                        EXPECT_EQ(e.pulse, x.motor[0][i].pulse) << "base event " << i;
                    }
                    ++i;
                }
            }
        }

        const size_t replyFrom = sim().replies().size();
        const uint64_t runFrom = sim().cycle();
        const auto wall0 = std::chrono::steady_clock::now();
        std::vector<uint8_t> bytes = sequenceBytes(commands);
        bytes.insert(bytes.end(), kStart.begin(), kStart.end());
        sim().send(bytes);
        const uint64_t budget = bytes.size() * 4000 + x.end + 4000000;
        const bool ended = sim().runUntil(
            [&] {
                for (const Decoded& d : decodeReplies(sim(), replyFrom)) {
                    if (d.kind == cp::JigReply::End) {
                        return true;
                    }
                }
                return false;
            },
            budget, 400000);
        EXPECT_TRUE(ended) << name << ": no 'E' within " << budget << " cycles";
        sim().run(64000);  // let the last edges and bytes out
        rep.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
        rep.simSeconds = double(sim().cycle() - runFrom) / double(rimu::test::jig::kCpuHz);
        if (!ended) {
            std::cout << "replies:";
            for (size_t i = replyFrom; i < sim().replies().size(); ++i) {
                std::cout << ' ' << std::hex << int(sim().replies()[i].value) << std::dec << '@'
                          << sim().replies()[i].cycle;
            }
            std::cout << "\ncompares base/top/ramp: " << sim().compares(CompareTimer::Base).size() << ' '
                      << sim().compares(CompareTimer::Top).size() << ' ' << sim().compares(CompareTimer::Ramp).size()
                      << " base steps " << sim().edges(Pin::BaseStep).size() << " enable "
                      << sim().edges(Pin::BaseEnable).size() << " input drained " << sim().inputDrained() << "\n";
            const Diagnostics d = readDiagnostics(sim());
            std::cout << "diag " << d.underruns << ' ' << d.late << ' ' << d.rxOverflows << "\n";
            return rep;
        }

        // T0: the ramp timer's first compare of the run is the start of command 0 (schedule cycle 0).
        const auto& ramp = sim().compares(CompareTimer::Ramp);
        const auto firstRamp = std::lower_bound(ramp.begin(), ramp.end(), runFrom);
        EXPECT_NE(firstRamp, ramp.end());
        if (firstRamp == ramp.end()) {
            return rep;
        }
        const uint64_t t0 = *firstRamp;
        const uint64_t runEnd = t0 + x.end;

        // Timer compares against the schedule, exact.
        const CompareTimer timers[2] = {CompareTimer::Base, CompareTimer::Top};
        for (size_t m = 0; m < 2; ++m) {
            std::vector<uint64_t> expected;
            for (const ExpectedEvent& ev : x.motor[m]) {
                expected.push_back(t0 + ev.cycle);
            }
            const auto actual = comparesIn(sim().compares(timers[m]), t0, runEnd);
            const MatchStats s = matchCycles(expected, actual);
            EXPECT_EQ(s.exact, s.expected)
                << name << " motor " << m << ": events off the schedule, worst by " << s.maxAbsDelta << " cycles";
            rep.maxCompareDelta = std::max(rep.maxCompareDelta, s.maxAbsDelta);
            rep.motorEvents += s.expected;
            rep.hops += s.extra;
        }
        {
            std::vector<uint64_t> expected;
            for (const uint64_t c : x.ramp) {
                expected.push_back(t0 + c);
            }
            const auto actual = comparesIn(ramp, t0, runEnd);
            const MatchStats s = matchCycles(expected, actual);
            EXPECT_EQ(s.exact, s.expected) << name << " ramp: compares off the schedule, worst by " << s.maxAbsDelta;
            rep.maxCompareDelta = std::max(rep.maxCompareDelta, s.maxAbsDelta);
            rep.rampEvents = s.expected;
            rep.hops += s.extra;
        }

        // STEP pulses: one per scheduled pulse, shortly after its compare, DIR already in place.
        const Pin steps[2] = {Pin::BaseStep, Pin::TopStep};
        const Pin dirs[2] = {Pin::BaseDir, Pin::TopDir};
        double positions[2] = {0.0, 0.0};
        std::vector<std::vector<std::pair<uint64_t, int8_t>>> pulseTrain(2);
        for (size_t m = 0; m < 2; ++m) {
            const auto edges = risingEdges(sim().edges(steps[m]), t0, runEnd + kMaxStepLatency);
            std::vector<const ExpectedEvent*> pulses;
            for (const ExpectedEvent& ev : x.motor[m]) {
                if (ev.pulse) {
                    pulses.push_back(&ev);
                }
            }
            EXPECT_EQ(edges.size(), pulses.size()) << name << " motor " << m << ": STEP pulses";
            const size_t n = std::min(edges.size(), pulses.size());
            for (size_t i = 0; i < n; ++i) {
                const uint64_t due = t0 + pulses[i]->cycle;
                const uint64_t latency = edges[i] >= due ? edges[i] - due : UINT64_MAX;
                if (latency > kMaxStepLatency) {
                    ADD_FAILURE() << name << " motor " << m << " pulse " << i << " at " << edges[i] << " due " << due;
                    break;
                }
                rep.minStepLatency = std::min(rep.minStepLatency, latency);
                rep.maxStepLatency = std::max(rep.maxStepLatency, latency);
                const bool dirHigh = levelAt(sim().edges(dirs[m]), edges[i]);
                EXPECT_EQ(dirHigh, pulses[i]->direction > 0) << name << " motor " << m << " pulse " << i << ": DIR";
                pulseTrain[m].emplace_back(edges[i], pulses[i]->direction);
            }
            rep.pulses += edges.size();
        }

        // Angles: at every command start the pulses so far equal the commanded angle of core's reference
        // (reconstructCinematic's com_data), within one step; in motion the difference is only reported.
        const bool limited = x.limitReports > 0 || initialBase != 0;
        rep.anglesChecked = !limited;
        if (!limited) {
            std::vector<cm::ReferenceSample<double>> starts(commands.size());
            cm::referenceCommandStarts<double>(commands.data(), static_cast<uint16_t>(commands.size()), starts.data(),
                                               static_cast<uint16_t>(starts.size()));
            auto positionAt = [&](size_t m, uint64_t cycle) {
                double p = 0.0;
                for (const auto& [c, d] : pulseTrain[m]) {
                    if (c >= cycle) {
                        break;
                    }
                    p += d;
                }
                return p;
            };
            const double dTheta = cm::degPerStep<double>();
            for (size_t k = 0; k < commands.size(); ++k) {
                // (the last step of the previous command is pulsed just after the start, within the latency)
                const uint64_t at = t0 + x.starts[k] + kMaxStepLatency;
                const double eb = std::abs(positionAt(0, at) - starts[k].base / dTheta);
                const double et = std::abs(positionAt(1, at) - starts[k].top / dTheta);
                rep.maxBoundaryStepError = std::max({rep.maxBoundaryStepError, eb, et});
                EXPECT_LE(eb, 1.0 + 1e-9) << name << ": base angle at the start of command " << k;
                EXPECT_LE(et, 1.0 + 1e-9) << name << ": top angle at the start of command " << k;
            }
            // final angle: the sum of all commanded moves
            double finalRef[2] = {0.0, 0.0};
            for (const auto& c : commands) {
                finalRef[0] += c.base.signedSteps();
                finalRef[1] += c.top.signedSteps();
            }
            positions[0] = positionAt(0, runEnd + kMaxStepLatency + 1);
            positions[1] = positionAt(1, runEnd + kMaxStepLatency + 1);
            EXPECT_EQ(positions[0], finalRef[0]) << name << ": final base position";
            EXPECT_EQ(positions[1], finalRef[1]) << name << ": final top position";
            // in motion: firmware angle at the reference's sample times, per command from its start
            cm::ReferenceKinematics<double> ref(commands.data(), static_cast<uint16_t>(commands.size()));
            cm::ReferenceSample<double> s;
            size_t cursor[2] = {0, 0};
            double pos[2] = {0.0, 0.0};
            while (ref.next(s)) {
                const uint16_t k = ref.commandIndex();
                const double inCommand = s.time - ref.commandStart().time;
                const uint64_t at = t0 + x.starts[k] + static_cast<uint64_t>(std::llround(inCommand * 16e6));
                for (size_t m = 0; m < 2; ++m) {
                    while (cursor[m] < pulseTrain[m].size() && pulseTrain[m][cursor[m]].first < at) {
                        pos[m] += pulseTrain[m][cursor[m]].second;
                        ++cursor[m];
                    }
                }
                rep.maxMotionStepError = std::max(
                    {rep.maxMotionStepError, std::abs(pos[0] - s.base / dTheta), std::abs(pos[1] - s.top / dTheta)});
            }
        }

        // Replies: 'S' at "St" (before command 0 starts), 'N' at each further command start, 'E' at the end.
        const auto replies = decodeReplies(sim(), replyFrom);
        std::vector<Decoded> sne;
        uint32_t limitReplies = 0;
        for (const Decoded& d : replies) {
            if (d.kind == cp::JigReply::Start || d.kind == cp::JigReply::Next || d.kind == cp::JigReply::End) {
                sne.push_back(d);
            } else if (d.kind == cp::JigReply::BaseLimit) {
                ++limitReplies;  // the host decodes the addition as its own reply
            } else {
                ADD_FAILURE() << name << ": unexpected reply " << int(d.kind);
            }
        }
        EXPECT_EQ(limitReplies, x.limitReports) << name << ": decoded limit reports";
        EXPECT_EQ(sne.size(), commands.size() + 1) << name << ": replies";
        if (sne.size() == commands.size() + 1) {
            EXPECT_EQ(sne[0].kind, cp::JigReply::Start);
            EXPECT_LT(sne[0].cycle, t0);
            for (size_t k = 1; k <= commands.size(); ++k) {
                const bool last = k == commands.size();
                EXPECT_EQ(sne[k].kind, last ? cp::JigReply::End : cp::JigReply::Next) << name << " reply " << k;
                const uint64_t due = t0 + (last ? x.end : x.starts[k]);
                EXPECT_GE(sne[k].cycle, due) << name << " reply " << k;
                const uint64_t latency = sne[k].cycle >= due ? sne[k].cycle - due : 0;
                EXPECT_LE(latency, kReplyLatencyCycles) << name << " reply " << k;
                rep.maxReplyLatency = std::max(rep.maxReplyLatency, latency);
            }
        }
        EXPECT_EQ(countOf(replyText(sim(), replyFrom), kBaseLimitText), x.limitReports) << name << ": limit reports";

        // The drivers are off again and no timing fault happened.
        EXPECT_TRUE(sim().level(Pin::BaseEnable));
        EXPECT_TRUE(sim().level(Pin::TopEnable));
        EXPECT_FALSE(sim().level(Pin::MovingLed));
        const Diagnostics d = readDiagnostics(sim());
        EXPECT_EQ(d.underruns, 0) << name;
        EXPECT_EQ(d.late, 0) << name;
        EXPECT_EQ(d.rxOverflows, 0) << name;
        rep.minLeadCycles = d.minLeadCycles;
        print(rep);
        return rep;
    }

    std::unique_ptr<JigSimavr> m_sim;
};

// ---------------------------------------------------------------------------------------------------------------
// Profiles
// ---------------------------------------------------------------------------------------------------------------

TEST_F(JigFirmwareSim, ShortCutSpeedMovesBothDirections) {
    // Too few steps to reach the speed: cut cruise speed, odd counts (the firmware's truncation), 1- and 2-step
    // moves, a 0-step move (no pulse, one period), both directions on both motors.
    const Commands c = {
        cmd(720, 41, -600, 33), cmd(-150, 101, 400, 7),   cmd(10, 1, -10, 2),
        cmd(100, 0, 0, 3),      cmd(-720, 250, 720, 251), cmd(30, 12, -45, 13),
    };
    runAndCheck("short cut-speed moves", c);
}

TEST_F(JigFirmwareSim, LongCruisesBothMotorsAt720) {
    // Full ramps to 720 °/s on both motors at once (12800 steps/s: the player's worst load; the base from one end of
    // its ±720° travel to the other), mid-speed cruises against a slow one, and the slow range across the old
    // 15/16 °/s prescaler switch.
    const Commands c = {
        cmd(-360, 6400, 0, 100),
        cmd(720, 12800, -720, 16000),
        cmd(-360, 6400, 90, 1600),
        cmd(15, 120, -16, 120),
    };
    runAndCheck("long cruises", c);
}

TEST_F(JigFirmwareSim, Waits) {
    const Commands c = {
        cm::JigCommand::wait(1500), cmd(0, 10, 70, 800),  // base waits 10 ms while the top moves 90°
        cmd(-70, 800, 0, 2000),                           // and the other way round, the wait outlasting the move
        cm::JigCommand::wait(0),    cmd(5, 20, -3, 7),    // |v| < 10 are waits (MATLAB's 1..9 °/s)
    };
    runAndCheck("waits", c);
}

// The slow-range run of the dissertation (resources/profiles/slow-range.json, `slow_range_data.mat`) through core's
// MATLAB builder: [angle speed] per motor, speed 0 = wait of `angle` ms.
TEST_F(JigFirmwareSim, SlowRangeProfile) {
    struct Item {
        double baseAngle, baseSpeed, topAngle, topSpeed;
    };
    const Item items[] = {
        {5000, 0, 5000, 0},  {10, 0, 90, 70},       {10, 0, 2000, 0},    {10, 0, 90, 70},      {10, 0, 2000, 0},
        {10, 0, 90, 70},     {10, 0, 2000, 0},      {90, 70, 10, 0},     {2000, 0, 10, 0},     {90, 70, 10, 0},
        {2000, 0, 10, 0},    {90, 70, 10, 0},       {2000, 0, 20, 100},  {30, -100, 30, -100}, {20, -90, 1000, 0},
        {1000, 0, 30, -100}, {30, -100, 1000, 0},   {1000, 0, 30, -100}, {30, -100, 1000, 0},  {1000, 0, 30, -100},
        {30, -150, 1000, 0}, {1000, 0, 30, -150},   {90, -150, 1000, 0}, {1000, 0, 15, 200},   {30, -150, 500, 0},
        {1000, 0, 15, 200},  {15, 200, 500, 0},     {500, 0, 15, 200},   {15, 200, 500, 0},    {500, 0, 15, 200},
        {0, 0, 500, 0},      {15, 200, 15, 200},    {20, 300, 35, -120}, {15, -200, 1500, 0},  {35, 0, 45, -130},
        {15, -200, 1500, 0}, {22, -120, 120, -100}, {1500, 0, 1500, 0},  {120, -130, 10, 100}, {1500, 0, 20, 75},
        {10, -100, 10, 100}, {30, 100, 1500, 0},    {10, -100, 10, 100}, {1000, 0, 1500, 0},   {10, -100, 10, 100},
        {10, -100, 1500, 0}, {1000, 0, 10, 100},    {10, -100, 1500, 0}, {1000, 0, 10, 100},   {10, 100, 1500, 0},
        {1000, 0, 10, 100},  {10, 100, 1500, 0},    {1000, 0, 10, 100},  {20, 90, 10, 100},    {77, 90, 125, -100},
        {5000, 0, 5000, 0},
    };
    constexpr size_t n = sizeof(items) / sizeof(items[0]);
    std::vector<double> ba(n), bs(n), ta(n), ts(n);
    for (size_t i = 0; i < n; ++i) {
        ba[i] = items[i].baseAngle;
        bs[i] = items[i].baseSpeed;
        ta[i] = items[i].topAngle;
        ts[i] = items[i].topSpeed;
    }
    Commands c(n);
    ASSERT_EQ(cm::buildMatlabCommands<double>(ba.data(), bs.data(), static_cast<uint16_t>(n), ta.data(), ts.data(),
                                              static_cast<uint16_t>(n), c.data(), static_cast<uint16_t>(n)),
              n);
    ASSERT_TRUE(cm::validateCommands(c.data(), static_cast<uint16_t>(n)).ok());
    const RunReport r = runAndCheck("slow range (56 commands)", c);
    EXPECT_GT(r.simSeconds, 70.0);
}

// The example of comandos.txt, byte for byte as MATLAB sends it: 180° at 180 °/s, 1 s wait, back.
TEST_F(JigFirmwareSim, MatlabExampleBytes) {
    const std::vector<uint8_t> bytes = {0x53, 0x63, 0xB4, 0x00, 0x40, 0x06, 0xB4, 0x00, 0x40, 0x06, 0x00, 0x00,
                                        0xE8, 0x03, 0x00, 0x00, 0xE8, 0x03, 0x4C, 0xFF, 0x40, 0x06, 0x4C, 0xFF,
                                        0x40, 0x06, 0x00, 0x80, 0x00, 0x00, 0x00, 0x80, 0x00, 0x00};
    const Commands c = {cmd(180, 1600, 180, 1600), cm::JigCommand::wait(1000), cmd(-180, 1600, -180, 1600)};
    EXPECT_EQ(sequenceBytes(c), bytes);
    runAndCheck("comandos.txt example", c);
}

// ---------------------------------------------------------------------------------------------------------------
// Limits and the replies of §1.3
// ---------------------------------------------------------------------------------------------------------------

TEST_F(JigFirmwareSim, OverLongSequenceIsRejectedWithAReply) {
    Commands c(250, cmd(100, 10, 100, 10));
    std::vector<uint8_t> bytes(2);
    bytes[0] = cp::kJigHeader;
    bytes[1] = cp::kJigHeaderLoad;
    for (const auto& k : c) {
        uint8_t b[8];
        cm::encodeCommand(k, b);
        bytes.insert(bytes.end(), b, b + 8);
    }
    const uint8_t marker[8] = {0x00, 0x80, 0x00, 0x00, 0x00, 0x80, 0x00, 0x00};
    bytes.insert(bytes.end(), marker, marker + 8);
    const size_t from = sim().replies().size();
    sendAndSettle(bytes);
    EXPECT_EQ(replyText(sim(), from), "Comandos demais\r\n");
    EXPECT_TRUE(sim().level(Pin::BaseEnable)) << "nothing loaded: drivers stay off";
    sendAndSettle(kStart);
    EXPECT_EQ(replyText(sim(), from), "Comandos demais\r\nComandos nao enviados\r\n");
    EXPECT_TRUE(sim().edges(Pin::BaseStep).empty());
    EXPECT_TRUE(sim().edges(Pin::TopStep).empty());
    // and the firmware still works: 249 commands are accepted and run
    runAndCheck("249 commands after a rejected 250", Commands(249, cmd(720, 2, -720, 3)));
}

TEST_F(JigFirmwareSim, ErrorTextsOfTheOldFirmware) {
    const size_t from = sim().replies().size();
    sendAndSettle({0x41});                                                        // not 'S'
    sendAndSettle({0x53, 0x78});                                                  // 'S' + neither 'c' nor 't'
    sendAndSettle(kStart);                                                        // nothing loaded
    sendAndSettle({0x53, 0x63, 0x00, 0x80, 0x00, 0x00, 0x00, 0x80, 0x00, 0x00});  // no command (added)
    EXPECT_EQ(replyText(sim(), from), "Header errado\r\nHeader errado\r\nComandos nao enviados\r\nLista vazia\r\n");
}

TEST_F(JigFirmwareSim, EndMarkerAnyHighByte0x80) {
    // Only the 0x80 at position 8k+1 ends the list; the other marker bytes are not checked (as in 2018), and no int
    // comparison is involved.
    const Commands c = {cmd(200, 300, -200, 300)};
    std::vector<uint8_t> bytes = sequenceBytes(c);
    const uint8_t odd[8] = {0x12, 0x80, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE};
    std::copy(odd, odd + 8, bytes.end() - 8);
    const size_t from = sim().replies().size();
    sendAndSettle(bytes);
    EXPECT_TRUE(replyText(sim(), from).empty());
    EXPECT_FALSE(sim().level(Pin::BaseEnable)) << "sequence loaded: drivers on";
    sendAndSettle(kStart, 16000000);
    EXPECT_EQ(replyText(sim(), from), "SE");
    EXPECT_EQ(risingEdges(sim().edges(Pin::BaseStep), 0, UINT64_MAX).size(), 300u);
}

TEST_F(JigFirmwareSim, BaseLimitIsReportedAndKeptAcrossRuns) {
    // +720° reaches the limit exactly; the next +100 steps are suppressed (timing kept) and reported once; the
    // return run starts from the limit.
    const Commands first = {cmd(720, 6400, 0, 10), cmd(100, 100, -100, 100), cmd(-100, 50, 0, 5)};
    const RunReport r1 = runAndCheck("base limit, run 1", first);
    EXPECT_FALSE(sim().level(Pin::BaseLockLed)) << "back inside the limit";
    bool lit = false;
    for (const Edge& e : sim().edges(Pin::BaseLockLed)) {
        lit = lit || e.high;
    }
    EXPECT_TRUE(lit) << "the base-lock LED was lit at the limit";
    // the base is now at 6350: the next run's first 50 steps pulse, the other 50 are suppressed and reported
    const Commands second = {cmd(100, 100, 50, 20)};
    runAndCheck("base limit, run 2 (from 6350 µsteps)", second, 6350);
    EXPECT_TRUE(sim().level(Pin::BaseLockLed));
    (void)r1;
}

}  // namespace
