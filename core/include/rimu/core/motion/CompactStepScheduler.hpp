// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file CompactStepScheduler.hpp
/// `StepScheduler`'s event sequence for a microcontroller: the same model, the same events in the same order, with
/// the cycle times held modulo 2^32 and nothing wider than 32 bits in the loop.
///
/// The jig firmware runs the schedule in real time, up to 12800 events per second with both motors at 720 °/s; on
/// the 8-bit ATmega2560 the 64-bit `StepScheduler` needs about 1000 cycles per event, this one a fraction of it.
/// It models the fixed firmware only: `StepScheduleParams` defaults except `baseLimit` = false (the caller applies
/// the base travel limit, whose position outlives one sequence), i.e. no legacy quirks and no inter-command latency.
///
/// Times modulo 2^32 (268 s at 16 MHz) are enough for a player: consecutive events of a motor are at most one step
/// period (≤ 180000 cycles) apart, so differences of nearby times are exact as int32. The end of a command is the
/// finish of the motor that finishes last in event order, never a comparison of two distant times.
/// `StepScheduleTest`-style agreement with `StepScheduler` is checked event by event by the firmware tests.

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/motion/JigPlanner.hpp"
#include "rimu/core/motion/StepSchedule.hpp"

#include <stdint.h>

namespace rimu {
namespace core {
namespace motion {

/// @brief One event of the compact schedule (the fields of `StepEvent` a player needs).
struct CompactStepEvent {
    uint32_t cycle = 0;         ///< time in CPU cycles since the start of the sequence, modulo 2^32. Default 0
    uint16_t commandIndex = 0;  ///< 0-based command index (the count of commands for SequenceEnd). Default 0
    StepEventKind kind = StepEventKind::CommandStart;  ///< what happened. Default CommandStart
    Motor motor = Motor::None;  ///< motor of a Step/WaitTick, None for command events. Default None
    int8_t direction = 0;       ///< +1 / −1 for a Step, 0 otherwise. Default 0
    bool pulse = false;         ///< a STEP pulse goes out (false for waits and for a 0-step move). Default false
};

/// @brief Where a scheduler reads its commands: `get(context, index)` returns command `index` (< the count). Lets a
/// firmware schedule straight from its receive buffer (e.g. `JigDeviceParser::command()`) without a second copy.
struct JigCommandSource {
    JigCommand (*get)(const void* context, uint16_t index) = nullptr;  ///< accessor. Default none
    const void* context = nullptr;                                     ///< its first argument. Default null
};

/// @brief `StepScheduler` (fixed firmware, no base limit) with 32-bit times; see the file comment.
class CompactStepScheduler {
public:
    /// @brief Schedules `count` commands (the end marker excluded).
    /// @param commands command list; must stay valid while the scheduler is used (may be null when `count` is 0)
    /// @param count number of commands
    CompactStepScheduler(const JigCommand* commands, uint16_t count);

    /// @brief Schedules `count` commands read through `source` (each command is read once, at its start).
    /// @param source command accessor; must stay valid while the scheduler is used (no accessor: no command)
    /// @param count number of commands
    CompactStepScheduler(JigCommandSource source, uint16_t count);

    /// @brief Restarts from the beginning of the list.
    void reset();

    /// @brief Next event in time order (the order of `StepScheduler::next()`).
    /// @param event receives the event
    /// @return false once the SequenceEnd event has been returned (or for an empty list)
    bool next(CompactStepEvent& event);

private:
    struct MotorState {
        uint32_t nextBottom = 0;     // end of the running period
        uint32_t activePeriod = 0;   // cycles of the running period
        uint32_t pendingPeriod = 0;  // latched at the next BOTTOM
        uint32_t finished = 0;       // cycle of the last period's end once done
        uint16_t stepsMade = 0;
        uint16_t steps = 0;
        uint16_t stepsToCruise = 0;
        uint16_t startBraking = 0;
        uint16_t cruiseSpeed = 0;  // |prog_speed| after the cut
        uint16_t speed = 0;        // the firmware's `speed`
        int8_t direction = 0;
        bool wait = true;
        bool done = true;
    };

    void startCommand(uint32_t start);
    void rampTick();
    static uint32_t periodOf(uint16_t speed);

    JigCommandSource m_source;
    uint16_t m_count;
    MotorState m_motors[2];
    uint32_t m_nextTick = 0;
    uint32_t m_lastFinish = 0;
    uint16_t m_command = 0;
    uint8_t m_phase = 0;  // 0 before the first event, 1 running, 2 after SequenceEnd
};

}  // namespace motion
}  // namespace core
}  // namespace rimu
