// SPDX-License-Identifier: Apache-2.0
#include "rimu/core/motion/CompactStepScheduler.hpp"

namespace rimu {
namespace core {
namespace motion {

namespace {

uint16_t magnitude(int16_t speed) {
    const int32_t s = speed;
    return uint16_t(s < 0 ? -s : s);
}

JigCommand arrayCommand(const void* context, uint16_t index) { return static_cast<const JigCommand*>(context)[index]; }

JigCommandSource arraySource(const JigCommand* commands) {
    JigCommandSource s;
    if (commands != nullptr) {
        s.get = &arrayCommand;
        s.context = commands;
    }
    return s;
}

}  // namespace

CompactStepScheduler::CompactStepScheduler(const JigCommand* commands, uint16_t count)
    : CompactStepScheduler(arraySource(commands), count) {}

CompactStepScheduler::CompactStepScheduler(JigCommandSource source, uint16_t count)
    : m_source(source), m_count(source.get == nullptr ? uint16_t(0) : count) {
    reset();
}

void CompactStepScheduler::reset() {
    m_command = 0;
    m_phase = 0;
    m_nextTick = 0;
    m_lastFinish = 0;
    for (uint8_t m = 0; m < 2U; ++m) {
        m_motors[m] = MotorState();
    }
}

uint32_t CompactStepScheduler::periodOf(uint16_t speed) {
    const TimerSetting s = stepTimerSetting(speed);
    // 2·OCR·prescaler with the prescaler 1 or 8 as a shift
    return s.prescaler == 8U ? uint32_t(s.ocr) << 4U : uint32_t(s.ocr) << 1U;
}

void CompactStepScheduler::startCommand(uint32_t start) {
    m_nextTick = start + kRampTickCycles;  // TCNT4 = 0 at every start
    const JigCommand c = m_source.get(m_source.context, m_command);
    for (uint8_t m = 0; m < 2U; ++m) {
        MotorState& s = m_motors[m];
        const MotorPlan plan = planMotor(m == 0U ? c.base : c.top, CutRounding::Firmware);
        s.wait = plan.wait;
        s.direction = plan.direction;
        s.steps = plan.steps;
        s.stepsToCruise = plan.stepsToCruise;
        s.startBraking = plan.startBraking;
        s.cruiseSpeed = magnitude(plan.cruiseSpeed);
        s.stepsMade = 0;
        s.speed = plan.wait ? uint16_t(0) : uint16_t(kMinSpeed);
        s.done = false;
        s.activePeriod = periodOf(s.speed);  // every command starts with its own period (10 °/s or 1 ms)
        s.pendingPeriod = s.activePeriod;
        s.nextBottom = start + s.activePeriod;  // TCNT = 0: one full period to the first step
    }
}

void CompactStepScheduler::rampTick() {
    const uint16_t upper = uint16_t(kMaxSpeed);
    const uint16_t lower = uint16_t(kMinSpeed);
    for (uint8_t m = 0; m < 2U; ++m) {
        MotorState& s = m_motors[m];
        if (s.done) {
            continue;
        }
        uint16_t load = 0;  // a wait reloads the 1 ms period
        if (!s.wait) {
            const uint16_t base = s.speed < lower ? lower : s.speed;
            if (s.stepsMade <= s.stepsToCruise) {
                s.speed = base + 1U > upper ? upper : uint16_t(base + 1U);
                load = s.speed;
            } else if (s.stepsMade >= s.startBraking) {
                const uint16_t lowered = base - 1U < lower ? lower : uint16_t(base - 1U);
                s.speed = lowered > upper ? upper : lowered;
                load = s.speed;
            } else {
                load = s.cruiseSpeed;  // `speed` itself is not updated in this branch
            }
        }
        s.pendingPeriod = periodOf(load > upper ? upper : load);
    }
}

bool CompactStepScheduler::next(CompactStepEvent& event) {
    for (;;) {
        if (m_phase == 2U) {
            return false;
        }
        if (m_phase == 0U) {
            if (m_count == 0U) {
                m_phase = 2;
                return false;
            }
            m_phase = 1;
            m_command = 0;
            startCommand(0);
            event = CompactStepEvent();
            return true;
        }
        MotorState& b = m_motors[0];
        MotorState& t = m_motors[1];
        if (b.done && t.done) {
            // the command ends with the motor that finished last (in event order, hence in time)
            ++m_command;
            event = CompactStepEvent();
            event.cycle = m_lastFinish;
            event.commandIndex = m_command;
            if (m_command >= m_count) {
                m_phase = 2;
                event.kind = StepEventKind::SequenceEnd;
                event.commandIndex = m_count;
                return true;
            }
            startCommand(m_lastFinish);
            return true;
        }
        uint8_t m = 0;
        if (b.done || (!t.done && int32_t(t.nextBottom - b.nextBottom) < 0)) {
            m = 1;  // on a tie the base goes first
        }
        MotorState& s = m_motors[m];
        if (int32_t(s.nextBottom - m_nextTick) <= 0) {
            // a step at the tick's cycle comes before the ramp tick
            const uint32_t at = s.nextBottom;
            ++s.stepsMade;
            event.cycle = at;
            event.commandIndex = m_command;
            event.motor = m == 0U ? Motor::Base : Motor::Top;
            if (s.wait) {
                event.kind = StepEventKind::WaitTick;
                event.direction = 0;
                event.pulse = false;
            } else {
                event.kind = StepEventKind::Step;
                event.direction = s.direction;
                event.pulse = s.steps != 0U;
            }
            if (s.stepsMade >= s.steps) {
                s.done = true;
                m_lastFinish = at;
            } else {
                // BOTTOM: the period written during the running one takes effect now
                s.activePeriod = s.pendingPeriod;
                s.nextBottom = at + s.activePeriod;
            }
            return true;
        }
        rampTick();
        m_nextTick += kRampTickCycles;
    }
}

}  // namespace motion
}  // namespace core
}  // namespace rimu
