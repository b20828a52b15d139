// SPDX-License-Identifier: Apache-2.0
#include "StepPlayer.hpp"

namespace rimu {
namespace firmware {
namespace jig {

namespace cm = core::motion;

// The producer applies the base limit itself (the position survives a run); the scheduler only suppresses the pulse
// of a 0-step move.
StepProducer::StepProducer() : m_scheduler(nullptr, 0) {}

void StepProducer::load(cm::JigCommandSource commands, uint16_t count, int32_t basePosition) {
    m_scheduler = cm::CompactStepScheduler(commands, count);
    m_commands = commands;
    m_count = count;
    m_basePosition = basePosition;
    m_horizon = 0;
    m_nextTick = 0;
    m_reportedCommand = 0xFFFFU;
    m_hasPending = false;
    m_inCommand = false;
    m_done = count == 0U;
}

bool StepProducer::emitTicksBefore(uint32_t at, TickQueue& ticks) {
    while (m_inCommand && int32_t(m_nextTick - at) < 0) {
        if (ticks.full()) {
            return false;
        }
        TickSlot& s = ticks.back();
        s.at = m_nextTick;
        s.tick = true;
        ticks.commit();
        m_nextTick += cm::kRampTickCycles;
    }
    return true;
}

bool StepProducer::emitCommandEvent(const cm::CompactStepEvent& e, CommandQueue& commands) {
    if (commands.full()) {
        return false;
    }
    RampSlot& s = commands.back();
    s = RampSlot();
    s.at = e.cycle;
    s.command = e.commandIndex;
    if (e.kind == cm::StepEventKind::CommandStart) {
        s.kind = RampKind::Start;
        if (e.commandIndex < m_count) {
            const cm::MotorPlan plan = cm::planMotor(m_commands.get(m_commands.context, e.commandIndex).top);
            s.topMoves = !plan.wait;
            s.topToCruise = plan.stepsToCruise;
            s.topStartBraking = plan.startBraking;
        }
        m_inCommand = true;
        m_nextTick = e.cycle + cm::kRampTickCycles;  // the ramp timer restarts with every command
    } else {
        s.kind = RampKind::End;
        m_inCommand = false;
        m_done = true;
    }
    commands.commit();
    return true;
}

bool StepProducer::blocked(const MotorQueue& base, const MotorQueue& top, const TickQueue& ticks,
                           const CommandQueue& commands, uint8_t room) const {
    if (m_done) {
        return true;
    }
    if (!m_hasPending) {
        return false;
    }
    const cm::CompactStepEvent& e = m_pending;
    if (m_inCommand && int32_t(m_nextTick - e.cycle) < 0 && ticks.room() < room) {
        return true;
    }
    if (e.kind == cm::StepEventKind::Step || e.kind == cm::StepEventKind::WaitTick) {
        return (e.motor == cm::Motor::Base ? base : top).room() < room;
    }
    return commands.full();
}

bool StepProducer::produce(MotorQueue& base, MotorQueue& top, TickQueue& ticks, CommandQueue& commands) {
    if (m_done) {
        return false;
    }
    if (!m_hasPending) {
        if (!m_scheduler.next(m_pending)) {
            m_done = true;
            return false;
        }
        m_hasPending = true;
    }
    const cm::CompactStepEvent& e = m_pending;
    const uint32_t at = e.cycle;
    if (m_inCommand && int32_t(m_nextTick - at) < 0 && !emitTicksBefore(at, ticks)) {
        return false;
    }
    if (e.kind == cm::StepEventKind::Step || e.kind == cm::StepEventKind::WaitTick) {
        const bool isBase = e.motor == cm::Motor::Base;
        MotorQueue& q = isBase ? base : top;
        if (q.full()) {
            return false;
        }
        uint8_t flags = e.direction > 0 ? uint8_t(kSlotEvent | kSlotDirPositive) : uint8_t(kSlotEvent);
        if (e.pulse) {
            if (!isBase) {
                flags = uint8_t(flags | kSlotPulse);
            } else if (e.direction > 0 ? m_basePosition < cm::kBaseTravelLimitSteps
                                       : m_basePosition > -cm::kBaseTravelLimitSteps) {
                // limitBaseSteps(): the counter follows the physical position and stops at ±6400
                m_basePosition += e.direction;
                flags = uint8_t(flags | kSlotPulse);
            } else {
                flags = uint8_t(flags | kSlotBlocked);
                if (m_reportedCommand != e.commandIndex) {
                    m_reportedCommand = e.commandIndex;
                    flags = uint8_t(flags | kSlotReportLimit);
                }
            }
        }
        MotorSlot& slot = q.back();
        slot.at = at;
        slot.flags = flags;
        q.commit();
    } else if (!emitCommandEvent(e, commands)) {
        return false;
    }
    m_horizon = at;
    m_hasPending = false;
    return true;
}

}  // namespace jig
}  // namespace firmware
}  // namespace rimu
