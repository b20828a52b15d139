// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimLab.hpp
/// The simulated lab: a SimulatedRimu mounted on a SimulatedJig (the RIMU's sensors see the jig's true motion),
/// advanced together in simulated time. In-process users (tests, the acquisition's simulated mode) step it with
/// advanceTo(); `SimServer` serves its two devices on pseudo-terminals.

#include "devices/sim/SimulatedJig.hpp"
#include "devices/sim/SimulatedRimu.hpp"

#include <cstdint>
#include <vector>

namespace rimu::devices::sim {

/// @brief Options of the simulated lab.
struct SimLabParams {
    SimJigParams jig;    ///< the jig
    SimRimuParams rimu;  ///< the RIMU on it
};

/// @brief The jig with the RIMU mounted on it.
class SimLab {
public:
    /// @param params options @param seed master seed (the jig and the RIMU derive their own)
    explicit SimLab(const SimLabParams& params = SimLabParams(), uint64_t seed = 1);

    /// @brief The jig.
    SimulatedJig& jig() { return m_jig; }
    /// @brief The RIMU.
    SimulatedRimu& rimu() { return m_rimu; }
    /// @brief Advances the jig, then the RIMU (which samples the jig's motion), to time `t` (s).
    void advanceTo(double t);
    /// @brief Both devices in the order they must be advanced (jig first).
    std::vector<SimDevice*> devices() { return {&m_jig, &m_rimu}; }

private:
    SimulatedJig m_jig;
    SimulatedRimu m_rimu;
};

}  // namespace rimu::devices::sim
