// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimClock.hpp"

namespace rimu::devices::sim {

SimClock SimClock::realTime(double speed) { return SimClock(Mode::RealTime, speed > 0.0 ? speed : 1.0); }

SimClock SimClock::stepped() { return SimClock(Mode::Stepped, 1.0); }

void SimClock::start() {
    m_origin = std::chrono::steady_clock::now();
    m_stepped = 0.0;
}

double SimClock::now() const {
    if (m_mode == Mode::Stepped) {
        return m_stepped;
    }
    const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - m_origin;
    return elapsed.count() * m_speed;
}

void SimClock::stepTo(double t) {
    if (m_mode == Mode::Stepped && t > m_stepped) {
        m_stepped = t;
    }
}

}  // namespace rimu::devices::sim
