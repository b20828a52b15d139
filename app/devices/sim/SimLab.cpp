// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimLab.hpp"

namespace rimu::devices::sim {

SimLab::SimLab(const SimLabParams& params, uint64_t seed)
    : m_jig(params.jig, deriveSeed(seed, 1)), m_rimu(params.rimu, deriveSeed(seed, 2)) {
    m_rimu.setMotion([this](double t) { return m_jig.stateAt(t); });
}

void SimLab::advanceTo(double t) {
    m_jig.advanceTo(t);
    m_rimu.advanceTo(t);
}

}  // namespace rimu::devices::sim
