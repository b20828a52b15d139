// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimulatedLabRun.hpp
/// The lab run of LabRun against the simulated lab in simulated time, in-process and as fast as the computer goes:
/// the same bytes on the wire (jig sequence, the RIMU's handshake and command, "St"), the same decoders, the same
/// session rows, with receive times from the simulated clock instead of a pty's. For the evaluation of the
/// simulated devices (an 80-s profile in seconds) and for tests; LabRun over ptys remains the real-time check.

#include "devices/acquire/LabRun.hpp"
#include "devices/sim/SimLab.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace rimu::devices {

/// @brief What a simulated lab run needs.
struct SimulatedLabRunConfig {
    sim::SimLabParams lab;                           ///< the simulated jig and RIMU
    uint64_t seed = 1;                               ///< SimLab's master seed
    std::vector<core::motion::JigCommand> commands;  ///< the jig sequence (1..249 commands)
    std::string profileJson;                         ///< recorded as meta `profile`
    uint8_t action = 0xA5;                           ///< RIMU streaming action
    uint16_t durationS = 0;       ///< RIMU acquisition time, s; 0: the planner's duration rounded up + 2 s (as LabRun)
    bool framed = true;           ///< try the framed handshake (a legacy board then falls back). Default true
    std::string sessionPath;      ///< the session to create (must not exist)
    std::string softwareVersion;  ///< recorded in the session
    double stepS = 0.002;         ///< host polling period of the simulated clock, s (a pty server's tick). Default 2 ms
};

/// @brief Runs the simulated lab to the end of the sequence and the RIMU's stream, recording the session.
/// @return the result as LabRun gives it (Completed, or Failed with a message naming the problem)
LabRunResult runSimulatedLab(const SimulatedLabRunConfig& config);

}  // namespace rimu::devices
