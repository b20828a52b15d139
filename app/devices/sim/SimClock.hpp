// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimClock.hpp
/// Simulated time for the simulated devices: real time (optionally scaled, `rimu sim --speed`) for the
/// pseudo-terminal server, or stepped by the caller (tests, the in-process acquisition, faster than real time).

#include <chrono>

namespace rimu::devices::sim {

/// @brief A source of simulated time, s since start().
class SimClock {
public:
    /// How the clock advances.
    enum class Mode {
        RealTime,  ///< follows the steady clock, times `speed`
        Stepped,   ///< only moves when the caller calls stepTo()
    };

    /// @brief A real-time clock (not started: now() is 0 until start()).
    /// @param speed simulated seconds per real second (> 0; 1 = real time)
    static SimClock realTime(double speed = 1.0);
    /// @brief A stepped clock at 0.
    static SimClock stepped();

    /// @brief Restarts the clock at 0 (real time: from this instant).
    void start();
    /// @brief Current simulated time, s.
    double now() const;
    /// @brief Moves a stepped clock to `t` (s; earlier times are ignored). No effect in real time.
    void stepTo(double t);
    /// @brief The mode.
    Mode mode() const { return m_mode; }
    /// @brief Simulated seconds per real second (1 for a stepped clock).
    double speed() const { return m_speed; }

private:
    SimClock(Mode mode, double speed) : m_mode(mode), m_speed(speed) {}

    Mode m_mode;
    double m_speed;
    double m_stepped = 0.0;
    std::chrono::steady_clock::time_point m_origin = std::chrono::steady_clock::now();
};

}  // namespace rimu::devices::sim
