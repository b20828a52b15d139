// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Board.hpp
/// The jig's ATmega2560 board (Arduino Mega, reference-hardware.md §1.1), register level: the two A4988 drivers, the
/// LEDs and the three compare timers that play the step schedule (StepPlayer.hpp).
///
/// Pins: base DIR 22 (PA0), STEP 24 (PA2), RESET 26 (PA4), MS3/MS2/MS1 2/3/4 (PE4/PE5/PG5), ENABLE 5 (PE3);
/// top DIR 6 (PH3), STEP 7 (PH4), RESET 8 (PH5), MS3/MS2/MS1 9/10/11 (PH6/PB4/PB5), ENABLE 12 (PB6);
/// LEDs 13 (PB7, top accelerating), 23 (PA1, moving), 25 (PA3, base at its travel limit).
///
/// Timers 1 (base), 3 (top) and 4 (ramp ticks on compare A, command starts on compare B) run free in normal mode at
/// the CPU clock, started together (GTCCR TSM); each compare channel plays its queue. (The 2018 firmware's phase- and
/// frequency-correct modes are not used: a period change then needed a register write between two timer events, which
/// an ISR cannot always make in time.)

#include "StepPlayer.hpp"

#include <stdint.h>

namespace rimu {
namespace firmware {
namespace jig {
namespace board {

/// The queues the main loop fills during a run.
struct RunQueues {
    MotorQueue base;        ///< Timer 1 compare A
    MotorQueue top;         ///< Timer 3 compare A
    TickQueue ticks;        ///< Timer 4 compare A
    CommandQueue commands;  ///< Timer 4 compare B
};

/// @brief Pins, drivers (disabled), LEDs, free-running timers.
void init();

/// @brief Switches both A4988 drivers on (ENABLE low) or off.
/// @param on true: holding torque
void setDrivers(bool on);

/// @brief The "moving" LED (pin 23).
/// @param on lit
void setMovingLed(bool on);

/// @brief The run queues (empty them with `resetRun()` before producing a sequence).
RunQueues& queues();

/// @brief Stops the three timers' interrupts and empties the queues.
void resetRun();

/// @brief Tells the ISRs how far the player is: every event before `horizon` is queued.
/// @param horizon schedule cycle
void publishHorizon(uint32_t horizon);

/// @brief Tells the ISRs that the whole sequence is queued.
void publishDone();

/// @brief Records the player's present lead over the motor timers in the diagnostics (main loop, during a run).
void sampleLead();

/// @brief Starts the run: command 0 starts kStartDelayCycles from now. The queues must hold the first events.
/// @param basePosition base position at the start, µsteps from power-up (for the base-limit LED)
void startRun(int32_t basePosition);

/// @brief Number of command starts since `startRun()` (mod 256), counted by the ramp timer at their exact cycle.
uint8_t commandStarts();

/// @brief Number of base-limit reports since `startRun()` (mod 256).
uint8_t limitReports();

/// @brief The ramp timer has reached the end of the sequence.
bool runEnded();

/// @brief Sleeps (idle mode) until the next interrupt unless `busy()` is true; `busy` runs with interrupts off.
/// @param busy predicate: work is pending
void sleepUnless(bool (*busy)());

/// @brief Diagnostics counters (also read by the simavr tests through the symbol `rimu_jig_diagnostics`).
volatile PlayerDiagnostics& diagnostics();

}  // namespace board
}  // namespace jig
}  // namespace firmware
}  // namespace rimu
