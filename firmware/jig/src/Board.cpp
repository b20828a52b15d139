// SPDX-License-Identifier: Apache-2.0
#include "Board.hpp"

#include <avr/interrupt.h>
#include <avr/io.h>

/// Timing fault counters; the simavr tests read them by this symbol name.
extern "C" {
volatile rimu::firmware::jig::PlayerDiagnostics rimu_jig_diagnostics;
}

namespace rimu {
namespace firmware {
namespace jig {
namespace board {

namespace {

constexpr uint8_t kBaseDir = uint8_t(1U << PA0);
constexpr uint8_t kMovingLed = uint8_t(1U << PA1);
constexpr uint8_t kBaseStep = uint8_t(1U << PA2);
constexpr uint8_t kBaseLockLed = uint8_t(1U << PA3);
constexpr uint8_t kBaseReset = uint8_t(1U << PA4);
constexpr uint8_t kBaseEnable = uint8_t(1U << PE3);
constexpr uint8_t kBaseMs3 = uint8_t(1U << PE4);
constexpr uint8_t kBaseMs2 = uint8_t(1U << PE5);
constexpr uint8_t kBaseMs1 = uint8_t(1U << PG5);
constexpr uint8_t kTopDir = uint8_t(1U << PH3);
constexpr uint8_t kTopStep = uint8_t(1U << PH4);
constexpr uint8_t kTopReset = uint8_t(1U << PH5);
constexpr uint8_t kTopMs3 = uint8_t(1U << PH6);
constexpr uint8_t kTopMs2 = uint8_t(1U << PB4);
constexpr uint8_t kTopMs1 = uint8_t(1U << PB5);
constexpr uint8_t kTopEnable = uint8_t(1U << PB6);
constexpr uint8_t kAccelLed = uint8_t(1U << PB7);

// STEP high time: the A4988 needs 1 µs; with the surrounding instructions this holds it about 1.5 µs.
constexpr uint32_t kPulseCycles = 20UL;

RunQueues g_queues;
MotorChannel g_base;
MotorChannel g_top;
TickChannel g_ticks;
CommandChannel g_commands;
volatile uint32_t g_horizon = 0;
volatile bool g_producerDone = false;
volatile bool g_ended = false;
volatile uint8_t g_starts = 0;
volatile uint8_t g_limitReports = 0;
// Compare register value of schedule cycle 0 on each timer (T0 plus the timer's counter offset to Timer 1).
uint16_t g_origin1 = 0;
uint16_t g_origin3 = 0;
uint16_t g_origin4 = 0;
uint16_t g_offset3 = 0;
uint16_t g_offset4 = 0;
// Owned by the ISRs during a run.
int32_t g_basePosition = 0;
uint16_t g_topSteps = 0;
RampSlot g_topCommand;

inline void setBits(volatile uint8_t& reg, uint8_t mask) { reg = uint8_t(reg | mask); }
inline void clearBits(volatile uint8_t& reg, uint8_t mask) { reg = uint8_t(reg & uint8_t(~mask)); }

int32_t absolute(int32_t v) { return v < 0 ? -v : v; }

inline void updateBaseLockLed() {
    if (absolute(g_basePosition) >= core::motion::kBaseTravelLimitSteps) {
        setBits(PORTA, kBaseLockLed);
    } else {
        clearBits(PORTA, kBaseLockLed);
    }
}

// Small signed offset (two's complement byte) as a 16-bit counter difference.
uint16_t signExtend(uint8_t v) { return (v & 0x80U) != 0U ? uint16_t(0xFF00U | v) : uint16_t(v); }

// Counter offsets of Timers 3 and 4 to Timer 1, measured with three reads two cycles apart.
void measureTimerOffsets() {
    uint8_t c1 = 0;
    uint8_t c3 = 0;
    uint8_t c4 = 0;
    __asm__ __volatile__(
        "lds %0, %3\n\t"
        "lds %1, %4\n\t"
        "lds %2, %5\n\t"
        : "=&r"(c1), "=&r"(c3), "=&r"(c4)
        : "n"(_SFR_MEM_ADDR(TCNT1L)), "n"(_SFR_MEM_ADDR(TCNT3L)), "n"(_SFR_MEM_ADDR(TCNT4L)));
    g_offset3 = signExtend(uint8_t(c3 - c1 - 2));
    g_offset4 = signExtend(uint8_t(c4 - c1 - 4));
}

// Elapsed-cycle check after arming: the ISR ran `elapsed` cycles after the compare at `prev`; the armed compare is
// `ahead` cycles after it. A 16-bit difference is enough: compares are at most kDirectReach apart.
inline void checkLate(uint16_t counter, uint16_t previousOcr, uint32_t ahead) {
    const uint16_t elapsed = uint16_t(counter - previousOcr);
    if (uint32_t(elapsed) >= ahead) {
        rimu_jig_diagnostics.late = uint16_t(rimu_jig_diagnostics.late + 1U);
    }
}

inline void countUnderrun() { rimu_jig_diagnostics.underruns = uint16_t(rimu_jig_diagnostics.underruns + 1U); }

}  // namespace

void init() {
    // Outputs: drivers disabled (ENABLE high), RESET high, 1/16 microstep (MS1..3 high), STEP/DIR low, LEDs off.
    PORTA = kBaseReset;
    DDRA = uint8_t(kBaseDir | kMovingLed | kBaseStep | kBaseLockLed | kBaseReset);
    PORTE = uint8_t(kBaseEnable | kBaseMs3 | kBaseMs2);
    DDRE = uint8_t(kBaseEnable | kBaseMs3 | kBaseMs2);
    PORTG = kBaseMs1;
    DDRG = kBaseMs1;
    PORTH = uint8_t(kTopReset | kTopMs3);
    DDRH = uint8_t(kTopDir | kTopStep | kTopReset | kTopMs3);
    PORTB = uint8_t(kTopMs2 | kTopMs1 | kTopEnable);
    DDRB = uint8_t(kTopMs2 | kTopMs1 | kTopEnable | kAccelLed);

    // Timers 1, 3, 4: normal mode, no prescaler, held by the synchronisation mode until all are set, then released
    // together so that their counters stay equal (the measured offsets also cover a simulator without TSM).
    GTCCR = uint8_t((1U << TSM) | (1U << PSRSYNC));
    TIMSK1 = 0;
    TIMSK3 = 0;
    TIMSK4 = 0;
    TCCR1A = 0;
    TCCR3A = 0;
    TCCR4A = 0;
    TCCR1B = uint8_t(1U << CS10);
    TCCR3B = uint8_t(1U << CS30);
    TCCR4B = uint8_t(1U << CS40);
    TCNT1 = 0;
    TCNT3 = 0;
    TCNT4 = 0;
    GTCCR = 0;
    measureTimerOffsets();
}

void setDrivers(bool on) {
    if (on) {
        clearBits(PORTE, kBaseEnable);
        clearBits(PORTB, kTopEnable);
    } else {
        setBits(PORTE, kBaseEnable);
        setBits(PORTB, kTopEnable);
    }
}

void setMovingLed(bool on) {
    if (on) {
        setBits(PORTA, kMovingLed);
    } else {
        clearBits(PORTA, kMovingLed);
    }
}

RunQueues& queues() { return g_queues; }

void resetRun() {
    cli();
    TIMSK1 = 0;
    TIMSK3 = 0;
    TIMSK4 = 0;
    g_queues.base.clear();
    g_queues.top.clear();
    g_queues.ticks.clear();
    g_queues.commands.clear();
    g_horizon = 0;
    g_producerDone = false;
    g_ended = false;
    sei();
}

void publishHorizon(uint32_t horizon) {
    cli();
    g_horizon = horizon;
    sei();
}

void publishDone() { g_producerDone = true; }

void sampleLead() {
    cli();
    const bool active = (TIMSK1 | TIMSK3) != 0U && !g_producerDone;
    const uint32_t horizon = g_horizon;
    const uint32_t base = g_base.cur;
    const uint32_t top = g_top.cur;
    sei();
    if (!active) {
        return;
    }
    const uint32_t later = int32_t(top - base) > 0 ? top : base;
    const int32_t lead = int32_t(horizon - later);
    const uint32_t clamped = lead < 0 ? 0UL : uint32_t(lead);
    if (clamped < rimu_jig_diagnostics.minLeadCycles) {
        rimu_jig_diagnostics.minLeadCycles = clamped;
    }
}

void startRun(int32_t basePosition) {
    cli();
    rimu_jig_diagnostics.minLeadCycles = 0xFFFFFFFFUL;
    g_starts = 0;
    g_limitReports = 0;
    g_ended = false;
    g_basePosition = basePosition;
    g_topSteps = 0;
    g_topCommand = RampSlot();
    const uint16_t t0 = uint16_t(TCNT1 + kStartDelayCycles);
    g_origin1 = t0;
    g_origin3 = uint16_t(t0 + g_offset3);
    g_origin4 = uint16_t(t0 + g_offset4);

    // Command channel: its first compare is the start of command 0 at schedule cycle 0.
    g_commands = CommandChannel();
    if (!g_queues.commands.empty()) {
        g_commands.armed = g_queues.commands.front();
        g_queues.commands.pop();
    }
    OCR4B = g_origin4;
    g_ticks = TickChannel();
    const bool ticking = armNext(g_ticks, g_queues.ticks, g_horizon, g_producerDone) != ArmResult::Finished;
    OCR4A = uint16_t(g_origin4 + uint16_t(g_ticks.cur));
    g_base = MotorChannel();
    if (armNext(g_base, g_queues.base, g_horizon, g_producerDone) != ArmResult::Finished) {
        OCR1A = uint16_t(g_origin1 + uint16_t(g_base.cur));
        TIFR1 = uint8_t(1U << OCF1A);
        TIMSK1 = uint8_t(1U << OCIE1A);
    }
    g_top = MotorChannel();
    if (armNext(g_top, g_queues.top, g_horizon, g_producerDone) != ArmResult::Finished) {
        OCR3A = uint16_t(g_origin3 + uint16_t(g_top.cur));
        TIFR3 = uint8_t(1U << OCF3A);
        TIMSK3 = uint8_t(1U << OCIE3A);
    }
    TIFR4 = uint8_t((1U << OCF4A) | (1U << OCF4B));
    TIMSK4 = ticking ? uint8_t((1U << OCIE4A) | (1U << OCIE4B)) : uint8_t(1U << OCIE4B);
    sei();
}

uint8_t commandStarts() { return g_starts; }

uint8_t limitReports() { return g_limitReports; }

bool runEnded() { return g_ended; }

void sleepUnless(bool (*busy)()) {
    cli();
    if (busy()) {
        sei();
        return;
    }
    SMCR = uint8_t(1U << SE);  // idle mode: the timers and the USART keep running and wake the CPU
    __asm__ __volatile__("sei\n\tsleep" ::: "memory");  // no interrupt can slip in between the two
    SMCR = 0;
}

volatile PlayerDiagnostics& diagnostics() { return rimu_jig_diagnostics; }

}  // namespace board
}  // namespace jig
}  // namespace firmware
}  // namespace rimu

using namespace rimu::firmware::jig;
using namespace rimu::firmware::jig::board;

// Base motor: Timer 1 compare A.
ISR(TIMER1_COMPA_vect) {
    const uint8_t flags = g_base.armed.flags;
    if ((flags & kSlotPulse) != 0U) {
        setBits(PORTA, kBaseStep);
        __builtin_avr_delay_cycles(kPulseCycles);
        clearBits(PORTA, kBaseStep);
        g_basePosition += (flags & kSlotDirPositive) != 0U ? 1 : -1;
        updateBaseLockLed();
    } else if ((flags & kSlotBlocked) != 0U) {
        updateBaseLockLed();
    }
    if ((flags & kSlotReportLimit) != 0U) {
        g_limitReports = uint8_t(g_limitReports + 1U);
    }
    const uint32_t previous = g_base.cur;
    const ArmResult r = armNext(g_base, g_queues.base, g_horizon, g_producerDone);
    if (r == ArmResult::Finished) {
        TIMSK1 = 0;
        return;
    }
    if (r == ArmResult::Underrun) {
        countUnderrun();
    }
    OCR1A = uint16_t(g_origin1 + uint16_t(g_base.cur));
    if ((g_base.armed.flags & kSlotPulse) != 0U) {
        if ((g_base.armed.flags & kSlotDirPositive) != 0U) {
            setBits(PORTA, kBaseDir);
        } else {
            clearBits(PORTA, kBaseDir);
        }
    }
    checkLate(TCNT1, uint16_t(g_origin1 + uint16_t(previous)), g_base.cur - previous);
}

// Top motor: Timer 3 compare A.
ISR(TIMER3_COMPA_vect) {
    const uint8_t flags = g_top.armed.flags;
    if ((flags & kSlotPulse) != 0U) {
        setBits(PORTH, kTopStep);
        __builtin_avr_delay_cycles(kPulseCycles);
        clearBits(PORTH, kTopStep);
    }
    if ((flags & kSlotEvent) != 0U) {
        g_topSteps = uint16_t(g_topSteps + 1U);
    }
    const uint32_t previous = g_top.cur;
    const ArmResult r = armNext(g_top, g_queues.top, g_horizon, g_producerDone);
    if (r == ArmResult::Finished) {
        TIMSK3 = 0;
        return;
    }
    if (r == ArmResult::Underrun) {
        countUnderrun();
    }
    OCR3A = uint16_t(g_origin3 + uint16_t(g_top.cur));
    if ((g_top.armed.flags & kSlotPulse) != 0U) {
        if ((g_top.armed.flags & kSlotDirPositive) != 0U) {
            setBits(PORTH, kTopDir);
        } else {
            clearBits(PORTH, kTopDir);
        }
    }
    checkLate(TCNT3, uint16_t(g_origin3 + uint16_t(previous)), g_top.cur - previous);
}

// Ramp ticks: Timer 4 compare A. The steps of a tick's cycle have run before (Timers 1 and 3 have the higher
// interrupt priority), as in the model.
ISR(TIMER4_COMPA_vect) {
    if (g_ticks.armed.tick && g_topCommand.topMoves) {
        // LED 13 as in 2018: set while the top accelerates, cleared while it brakes
        if (g_topSteps <= g_topCommand.topToCruise) {
            setBits(PORTB, kAccelLed);
        } else if (g_topSteps >= g_topCommand.topStartBraking) {
            clearBits(PORTB, kAccelLed);
        }
    }
    const uint32_t previous = g_ticks.cur;
    const ArmResult r = armNext(g_ticks, g_queues.ticks, g_horizon, g_producerDone);
    if (r == ArmResult::Finished) {
        TIMSK4 = uint8_t(TIMSK4 & uint8_t(~(1U << OCIE4A)));
        return;
    }
    if (r == ArmResult::Underrun) {
        countUnderrun();
    }
    OCR4A = uint16_t(g_origin4 + uint16_t(g_ticks.cur));
    checkLate(TCNT4, uint16_t(g_origin4 + uint16_t(previous)), g_ticks.cur - previous);
}

// Command starts and the end of the sequence: Timer 4 compare B.
ISR(TIMER4_COMPB_vect) {
    switch (g_commands.armed.kind) {
        case RampKind::Start:
            g_topCommand = g_commands.armed;
            g_topSteps = 0;
            if (g_topCommand.topMoves) {
                setBits(PORTB, kAccelLed);
            } else {
                clearBits(PORTB, kAccelLed);
            }
            g_starts = uint8_t(g_starts + 1U);
            break;
        case RampKind::End:
            clearBits(PORTB, kAccelLed);
            g_ended = true;
            TIMSK4 = 0;
            return;
        case RampKind::Hop:
            break;
    }
    const uint32_t previous = g_commands.cur;
    const ArmResult r = armNext(g_commands, g_queues.commands, g_horizon, g_producerDone);
    if (r == ArmResult::Finished) {
        TIMSK4 = uint8_t(TIMSK4 & uint8_t(~(1U << OCIE4B)));  // (the End slot always comes first)
        return;
    }
    if (r == ArmResult::Underrun) {
        countUnderrun();
    }
    OCR4B = uint16_t(g_origin4 + uint16_t(g_commands.cur));
    checkLate(TCNT4, uint16_t(g_origin4 + uint16_t(previous)), g_commands.cur - previous);
}
