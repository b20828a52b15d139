// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimulatedJig.hpp
/// The 2-DoF test jig in simulated time: the firmware's command parser from core (`JigDeviceParser`) receives the
/// host's bytes; "St" runs the loaded sequence with core's exact step schedule (`StepScheduler`), and the replies
/// 'S', 'N', 'E' and the firmware's texts go out at their times (reference-hardware.md §1.3, §1.6). The true base and
/// top angles and rates follow the step pulses, for the RIMU mounted on the jig.

#include "devices/sim/SensorModels.hpp"
#include "devices/sim/SimDevice.hpp"

#include "rimu/core/motion/StepSchedule.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"

#include <deque>
#include <memory>
#include <optional>
#include <vector>

namespace rimu::devices::sim {

/// @brief Options of the simulated jig.
struct SimJigParams {
    /// Step schedule options (default: our firmware; `legacy` = the 2018 firmware's quirks; `interCommandCycles`
    /// for the main loop's time between commands).
    core::motion::StepScheduleParams schedule;
    /// The USB-UART link: 57600 baud, 2 ms latency, 1 ms jitter (the jig's replies reach the lab's host within a few
    /// ms; the 19–27 ms spread of the recordings is mostly the RIMU's Bluetooth side).
    SimLinkParams link{57600.0, 0.002, 0.001};
    /// Opening the port resets the Arduino (DTR): the run is aborted, the parser and the base limit restart, and bytes
    /// arriving during `bootTime` are lost. Default false here, so that in-process hosts and tests need not wait;
    /// `rimu sim` turns it on (`--no-reset` off), as the real jig does it.
    bool resetOnOpen = false;
    double bootTime = 1.0;  ///< s, bootloader time after a reset. Default 1.0 (the lab's host waits 3 s)
};

/// @brief Counters of the simulated jig (for the demo and the tests).
struct SimJigStats {
    uint32_t sequencesLoaded = 0;    ///< accepted "Sc" … end marker
    uint32_t sequencesRejected = 0;  ///< too many or no commands
    uint32_t runs = 0;               ///< accepted "St"
    uint32_t completedRuns = 0;      ///< runs that reached 'E'
    uint32_t errors = 0;             ///< text replies (header error, not loaded, ...)
    uint32_t resets = 0;             ///< Arduino resets (port openings)
    uint32_t bytesLost = 0;          ///< bytes received while booting
};

/// @brief The simulated jig. Times are simulated seconds; see SimDevice for the byte interface.
class SimulatedJig final : public SimDevice {
public:
    /// @param params options @param seed link jitter seed
    explicit SimulatedJig(const SimJigParams& params = SimJigParams(), uint64_t seed = 1);
    ~SimulatedJig() override;

    /// @brief The true motion at time `t` (s). Calls must be non-decreasing in `t`, at most 2 s behind now() and not
    /// far ahead of it (a later "St" could change the future); the lab advances the jig first, then samples the RIMU.
    JigMotionState stateAt(double t);
    /// @brief True while a sequence runs.
    bool running() const { return m_run != nullptr; }
    /// @brief Time of the last accepted "St", s (the schedule's cycle 0).
    double runStartTime() const { return m_runStart; }
    /// @brief The commands of the running or last run.
    const std::vector<core::motion::JigCommand>& commands() const { return m_commands; }
    /// @brief Counters.
    const SimJigStats& stats() const { return m_stats; }
    /// @brief The parser's state (for tests).
    const core::protocol::JigDeviceParser& parser() const { return m_parser; }
    /// @brief Arduino reset (when `resetOnOpen`).
    void hostOpened() override;

protected:
    void receiveByte(uint8_t byte, double t) override;
    void runEventsUntil(double t) override;

private:
    struct Segment {
        double t0;     // start of the step's timer period (the rotor starts moving towards the next µstep)
        double t1;     // the pulse
        int32_t from;  // µsteps before
        int8_t dir;
    };
    struct Run;

    void reply(core::protocol::JigReply r, double t);
    void startRun(double t);
    void generateUntil(double t);
    void emitUntil(double t);
    void dropHistory(double before);
    double cycleTime(uint64_t cycle) const;

    SimJigParams m_params;
    core::protocol::JigDeviceParser m_parser;
    std::vector<core::motion::JigCommand> m_commands;
    std::unique_ptr<Run> m_run;
    double m_runStart = 0.0;
    double m_driversOn = 0.0;
    double m_driversOff = -1.0;  // < m_driversOn: not switched off yet
    bool m_driversEnabled = false;
    double m_bootUntil = -1.0;
    int32_t m_position[2] = {0, 0};  // µsteps since power-up, after the generated pulses
    std::deque<Segment> m_segments[2];
    int32_t m_held[2] = {0, 0};  // position after the segments already dropped
    SimJigStats m_stats;
};

}  // namespace rimu::devices::sim
