// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file StepPlayer.hpp
/// Board-independent core of the jig firmware: it plays core's exact step schedule (`StepScheduler`'s events, from
/// its 32-bit twin `CompactStepScheduler`) on free-running compare timers.
///
/// Why a player and not the 2018 ISRs: the 2018 firmware changed the step period inside the ramp ISR, so a period
/// boundary that fell between the ramp tick and the ISR's register write (or an ISR that ran late) changed the
/// timing; the prescaler switch took effect mid-period. Here the main loop runs the scheduler ahead of time and
/// puts every event, with its exact cycle, into a small queue per timer; the compare ISRs only arm the
/// next compare at that cycle. So the pulse times are the schedule's, whatever the ISR latency (as long as the
/// player stays ahead, which `PlayerDiagnostics` counts).
///
/// Time base: schedule cycles (16 MHz, 0 = start of the sequence) modulo 2^32. The three timers (1 base, 3 top,
/// 4 ramp) run free at the CPU clock; a compare at schedule cycle t is armed as OCRnA = t + origin + offset_n
/// (mod 2^16). A 16-bit compare reaches at most 65535 cycles ahead, so longer gaps (slow steps, waiting for the other
/// motor) are bridged by intermediate compares ("hops") that do nothing.
///
/// Ramp timer (Timer 4): compare A plays the ramp ticks (every 44444 cycles from each command start, as the model's
/// Timer 4), compare B the command starts and the end of the sequence; two channels, because a start may follow a
/// tick by a few cycles, too soon to re-arm one channel. The speed ramp itself is already in the schedule; the ticks
/// drive the acceleration LED (pin 13), the starts the replies: 'N' at each command start, 'E' at the end.

#include "rimu/core/motion/CompactStepScheduler.hpp"
#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/JigPlanner.hpp"
#include "rimu/core/motion/StepSchedule.hpp"

#include <stdint.h>

namespace rimu {
namespace firmware {
namespace jig {

/// A compare is armed directly when it is at most this many cycles after the previous one of its timer.
constexpr uint32_t kDirectReach = 60000UL;
/// Length of a hop over a longer gap, cycles (the rest is then more than 20000 cycles).
constexpr uint32_t kHopCycles = 40000UL;
/// Minimum distance between two compares of a timer, cycles: bounds the time an ISR has to arm the next one.
constexpr uint32_t kMinLead = 1200UL;
/// A hop while the player has not yet produced the next event ends this many cycles before the player's horizon, so
/// that the event, produced later, is still at least this far ahead of the hop.
constexpr uint32_t kHorizonGuard = 1500UL;
/// Cycles from "St" to the start of the first command (time to arm the three timers).
constexpr uint16_t kStartDelayCycles = 4000U;

/// Flags of a motor compare.
enum MotorSlotFlags : uint8_t {
    kSlotEvent = 0x01U,        ///< a schedule event (Step or WaitTick); 0 for a hop
    kSlotPulse = 0x02U,        ///< emit a STEP pulse
    kSlotDirPositive = 0x04U,  ///< direction of the pulse: DIR high
    kSlotBlocked = 0x08U,      ///< a base step the travel limit suppressed
    kSlotReportLimit = 0x10U,  ///< first suppressed base step of its command: report it to the host
};

/// One compare of a motor timer.
struct MotorSlot {
    uint32_t at = 0;    ///< schedule cycle (mod 2^32)
    uint8_t flags = 0;  ///< MotorSlotFlags
};

/// Kind of a command compare (Timer 4 compare B).
enum class RampKind : uint8_t {
    Hop = 0,  ///< bridging compare, nothing happens
    Start,    ///< a command starts
    End,      ///< the last command ended
};

/// One command start or the sequence end (Timer 4 compare B).
struct RampSlot {
    uint32_t at = 0;                ///< schedule cycle (mod 2^32)
    RampKind kind = RampKind::Hop;  ///< Start or End
    uint16_t command = 0;           ///< index of the starting command
    uint16_t topToCruise = 0;       ///< top plan: accelerating while its step count is ≤ this
    uint16_t topStartBraking = 0;   ///< top plan: braking once its step count is ≥ this
    bool topMoves = false;          ///< the top motor moves in this command
};

/// One ramp tick (Timer 4 compare A).
struct TickSlot {
    uint32_t at = 0;    ///< schedule cycle (mod 2^32)
    bool tick = false;  ///< a tick (false: a hop)
};

/// @brief Single-producer single-consumer ring (main loop → ISR). N is a power of two ≤ 128.
template <typename T, uint8_t N>
class SpscRing {
    static_assert(N >= 2U && N <= 128U && (N & (N - 1U)) == 0U, "N must be a power of two in 2..128");

public:
    /// @brief Empties the ring (only while the consumer is stopped).
    void clear() {
        m_head = 0;
        m_tail = 0;
    }
    /// @brief True when nothing is queued.
    bool empty() const { return m_head == m_tail; }
    /// @brief True when no slot is free.
    bool full() const { return uint8_t(m_tail - m_head) >= N; }
    /// @brief Number of queued items.
    uint8_t size() const { return uint8_t(m_tail - m_head); }
    /// @brief Number of free slots.
    uint8_t room() const { return uint8_t(N - size()); }
    /// @brief Oldest item (ring not empty).
    const T& front() const { return m_items[m_head & (N - 1U)]; }
    /// @brief Drops the oldest item (consumer side).
    void pop() {
        barrier();
        m_head = uint8_t(m_head + 1U);
    }
    /// @brief Appends an item (producer side, ring not full).
    /// @param item item to append
    void push(const T& item) {
        back() = item;
        commit();
    }
    /// @brief The slot the next `commit()` appends (producer side, ring not full): fill it in place.
    T& back() { return m_items[m_tail & (N - 1U)]; }
    /// @brief Appends the slot filled through `back()`.
    void commit() {
        barrier();  // the item is complete before the consumer can see it
        m_tail = uint8_t(m_tail + 1U);
    }

private:
    static void barrier() { __asm__ __volatile__("" ::: "memory"); }

    T m_items[N];
    volatile uint8_t m_head = 0;
    volatile uint8_t m_tail = 0;
};

/// Queue depth of each motor timer.
constexpr uint8_t kMotorQueueSize = 64U;
/// Queue depth of the ramp ticks (Timer 4 compare A).
constexpr uint8_t kTickQueueSize = 32U;
/// Queue depth of the command starts and the end (Timer 4 compare B).
constexpr uint8_t kCommandQueueSize = 8U;

using MotorQueue = SpscRing<MotorSlot, kMotorQueueSize>;
using TickQueue = SpscRing<TickSlot, kTickQueueSize>;
using CommandQueue = SpscRing<RampSlot, kCommandQueueSize>;

/// Counters of timing faults (all must stay 0: the tests read them from the running firmware).
struct PlayerDiagnostics {
    uint16_t underruns = 0;    ///< a timer needed its next compare before the player had produced it
    uint16_t late = 0;         ///< a compare was armed after its cycle had passed
    uint16_t rxOverflows = 0;  ///< received bytes lost because the receive ring was full
    uint8_t version = 1;       ///< layout version of this struct
    uint8_t reserved = 0;      ///< padding
    /// Smallest lead of the player over the motor timers during the last run, cycles (the player's horizon minus the
    /// later armed motor compare, sampled by the main loop; 0xFFFFFFFF before the first). The margin left to the CPU.
    uint32_t minLeadCycles = 0xFFFFFFFFUL;
};

/// @brief The producer: runs core's (compact) scheduler and fills the three queues.
///
/// The ramp ticks are queued too: a tick at S + j·44444 of the command started at S is certain once an event after
/// it has come out of the scheduler (a command start at the tick's cycle replaces the tick, as in the model).
///
/// The base travel limit (±6400 µsteps from power-up, `limitBaseSteps()`) is applied here, with the base position
/// kept across runs as the 2018 firmware keeps its counter until reset; a suppressed step keeps its timing and is
/// reported once per command.
class StepProducer {
public:
    StepProducer();

    /// @brief Prepares a run of `count` commands (the source must stay valid during the run).
    /// @param commands where the commands are read (each once, at its start)
    /// @param count number of commands (1..249)
    /// @param basePosition base position at the start, µsteps from power-up
    void load(core::motion::JigCommandSource commands, uint16_t count, int32_t basePosition);

    /// @brief Produces one schedule event (and the ramp ticks before it) into the queues.
    /// @return false when a queue has no room, or after the end of the sequence
    bool produce(MotorQueue& base, MotorQueue& top, TickQueue& ticks, CommandQueue& commands);

    /// @brief True when the next event (or a tick before it) finds fewer than `room` free slots in its queue, or the
    /// sequence is done. With room 1: `produce()` would make no progress now. The main loop sleeps until a quarter of
    /// a queue is free, so that each wake-up produces a batch.
    /// @param room free slots needed in a motor or tick queue (the command queue needs one)
    bool blocked(const MotorQueue& base, const MotorQueue& top, const TickQueue& ticks, const CommandQueue& commands,
                 uint8_t room) const;

    /// @brief Every event before this schedule cycle has been produced.
    uint32_t horizon() const { return m_horizon; }
    /// @brief The whole sequence has been produced.
    bool done() const { return m_done; }
    /// @brief Base position after the produced steps, µsteps from power-up.
    int32_t basePosition() const { return m_basePosition; }

private:
    bool emitTicksBefore(uint32_t at, TickQueue& ticks);
    bool emitCommandEvent(const core::motion::CompactStepEvent& e, CommandQueue& commands);

    core::motion::CompactStepScheduler m_scheduler;
    core::motion::JigCommandSource m_commands;
    core::motion::CompactStepEvent m_pending;  // fetched from the scheduler, not yet queued
    uint16_t m_count = 0;
    int32_t m_basePosition = 0;
    uint32_t m_horizon = 0;
    uint32_t m_nextTick = 0;  // next ramp tick of the running command
    uint16_t m_reportedCommand = 0xFFFFU;
    bool m_hasPending = false;
    bool m_inCommand = false;
    bool m_done = true;
};

/// Outcome of arming the next compare of a timer.
enum class ArmResult : uint8_t {
    Armed = 0,  ///< `cur` holds the next compare
    Finished,   ///< nothing follows: stop this compare channel
    Underrun,   ///< the player is behind: the compare was armed kMinLead after the previous one (timing lost)
};

/// @brief State of one compare channel during a run (owned by its ISR).
template <typename Slot>
struct CompareChannel {
    uint32_t cur = 0;  ///< schedule cycle of the armed compare
    Slot armed;        ///< what the armed compare does (a default Slot is a hop)
};

using MotorChannel = CompareChannel<MotorSlot>;
using TickChannel = CompareChannel<TickSlot>;
using CommandChannel = CompareChannel<RampSlot>;

/// @brief Chooses the compare that follows `ch.cur` on a channel (inline: it runs in the compare ISRs): the queue's
/// front when it is at most kDirectReach ahead, else a hop of kHopCycles; with an empty queue a hop that ends
/// kHorizonGuard before the player's horizon (every event the player will still produce is at or after it).
/// @param ch channel (updated)
/// @param queue the channel's queue (its front is consumed when armed)
/// @param horizon the player's horizon
/// @param producerDone the whole sequence has been produced
template <typename Slot, uint8_t N>
inline ArmResult armNext(CompareChannel<Slot>& ch, SpscRing<Slot, N>& queue, uint32_t horizon, bool producerDone) {
    if (!queue.empty()) {
        const Slot& s = queue.front();
        const int32_t d = int32_t(s.at - ch.cur);
        if (d < int32_t(kMinLead)) {
            ch.cur += kMinLead;
            ch.armed = s;
            queue.pop();
            return ArmResult::Underrun;
        }
        if (uint32_t(d) <= kDirectReach) {
            ch.cur = s.at;
            ch.armed = s;
            queue.pop();
            return ArmResult::Armed;
        }
        ch.cur += kHopCycles;
        ch.armed = Slot();
        return ArmResult::Armed;
    }
    ch.armed = Slot();
    if (producerDone) {
        return ArmResult::Finished;
    }
    const int32_t room = int32_t(horizon - kHorizonGuard - ch.cur);
    if (room < int32_t(kMinLead)) {
        ch.cur += kMinLead;
        return ArmResult::Underrun;
    }
    ch.cur += uint32_t(room) > kHopCycles ? kHopCycles : uint32_t(room);
    return ArmResult::Armed;
}

}  // namespace jig
}  // namespace firmware
}  // namespace rimu
