// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimulatedRimu.hpp
/// The RIMU board in simulated time. It answers the legacy 5-byte command (core's `RimuCommandParser`): a streaming
/// action sends fs·T packets of the action's layout (core's `RimuStreamEncoder`) on the device's own clock, 0xB0
/// sends the BNO055 status, 0xEE stops (reference-hardware.md §2). It also speaks our framed protocol
/// (FramedProtocol.hpp): Hello → HelloReply, Start/Stop → Ack, sample frames with device timestamps and sequence
/// numbers, and a heartbeat every second once a host has said Hello.
///
/// The sensors (SensorModels.hpp) see the board's true motion: mounted on a SimulatedJig through a motion source,
/// or still (or a scripted motion) stand-alone. The device clock runs slow by `clockDriftPpm`: n samples take
/// n/fs·(1 + drift) s of host time.

#include "devices/sim/SensorModels.hpp"
#include "devices/sim/SimDevice.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <functional>
#include <memory>
#include <optional>

namespace rimu::devices::sim {

/// @brief The true motion of whatever carries the board, at simulated time t (s).
using MotionSource = std::function<JigMotionState(double t)>;

/// @brief Options of the simulated RIMU.
struct SimRimuParams {
    RimuModelParams model;  ///< the sensors
    /// The link: a Bluetooth SPP serial port (230400 baud), 12 ms latency, 6 ms jitter scale (the lab's recordings
    /// show 19–27 ms spread per reply, mostly this side).
    SimLinkParams link{230400.0, 0.012, 0.006};
    /// Device clock error, ppm: positive = slow, n samples take n/fs·(1 + ppm·1e-6) s. Default 2500: the lab's board
    /// covered 61.15 s of jig motion in 60.99 s of nominal sample time on the slow-range run (≈ 0.25 %; the board's
    /// clock is not a crystal-grade one)
    double clockDriftPpm = 2500.0;
    /// s from the command's last byte to the first sample (the firmware starts the sensors). Default 0.005
    double startDelay = 0.005;
    /// s from a status request to its reply (the firmware reads the BNO055 registers). Default 0.002
    double statusDelay = 0.002;
    /// Reply of action 0xB0: fully calibrated, self-test passed, fusion running.
    core::protocol::BnoStatus status{0xB0U, 0xFFU, 0x0FU, 5U, 0U};
    bool framed = true;  ///< answer our framed protocol's Hello (the legacy commands always work). Default true
    uint32_t serialNumber = 0x51u;  ///< reported in HelloReply. Default 0x51
};

/// @brief Counters of the simulated RIMU.
struct SimRimuStats {
    uint32_t commands = 0;         ///< legacy commands received
    uint32_t unknownCommands = 0;  ///< legacy commands with an action that does nothing here
    uint32_t streams = 0;          ///< streams started (legacy or framed)
    uint32_t statusReplies = 0;    ///< 0xB0 replies
    uint32_t stops = 0;            ///< streams stopped early (0xEE or Stop)
    uint64_t packets = 0;          ///< legacy packets sent
    uint64_t frames = 0;           ///< framed frames sent
    uint64_t bytes = 0;            ///< bytes sent
};

/// @brief The simulated RIMU. Times are simulated seconds; see SimDevice for the byte interface.
class SimulatedRimu final : public SimDevice {
public:
    /// @param params options @param seed sensor and link seed @param motion true motion (default: still, drivers off)
    explicit SimulatedRimu(const SimRimuParams& params = SimRimuParams(), uint64_t seed = 1,
                           MotionSource motion = MotionSource());
    ~SimulatedRimu() override;

    /// @brief Replaces the motion source (empty: still).
    void setMotion(MotionSource motion) { m_motion = std::move(motion); }
    /// @brief Called with every reading the device sends (tests, the demo); empty to stop.
    void setReadingObserver(std::function<void(const RimuReading&)> observer) { m_observer = std::move(observer); }
    /// @brief True while streaming.
    bool streaming() const { return m_stream.has_value(); }
    /// @brief Action of the running or last stream.
    uint8_t lastAction() const { return m_lastAction; }
    /// @brief True once a host has completed the framed handshake (Hello answered).
    bool framedMode() const { return m_framedMode; }
    /// @brief Device clock at host time `t`: µs since power-up (before wrapping to 32 bits).
    uint64_t deviceMicros(double t) const;
    /// @brief Counters.
    const SimRimuStats& stats() const { return m_stats; }
    /// @brief The sensor model (its parameters, for tests).
    const RimuSensorModel& model() const { return m_model; }

protected:
    void receiveByte(uint8_t byte, double t) override;
    void runEventsUntil(double t) override;

private:
    struct Stream {
        const core::protocol::RimuStreamLayout* layout = nullptr;
        bool framed = false;
        double deviceStart = 0.0;  // s of device time of sample 0
        uint32_t total = 0;        // samples to send (0: until stopped, framed only)
        uint32_t sent = 0;
    };

    void handleLegacy(const core::protocol::RimuCommand& command, double t);
    void handleFrame(const core::protocol::FramedFrame& frame, double t);
    void startStream(uint8_t action, double durationS, bool framed, double t);
    double sampleTime(const Stream& s, uint32_t k) const;
    void sendSample(double t);
    template <typename Message>
    void sendFrame(const Message& message, double t);

    SimRimuParams m_params;
    RimuSensorModel m_model;
    BoardKinematics m_board;
    MotionSource m_motion;
    std::function<void(const RimuReading&)> m_observer;
    core::protocol::RimuCommandParser m_parser;
    core::protocol::FramedDecoder m_framedIn;
    core::protocol::FramedSender m_framedOut;
    core::protocol::RimuStreamEncoder m_encoder;
    std::optional<Stream> m_stream;
    std::optional<double> m_pendingStatus;  // host time of a status reply to send
    double m_nextHeartbeat = 0.0;
    bool m_framedMode = false;
    uint8_t m_lastAction = 0;
    SimRimuStats m_stats;
};

}  // namespace rimu::devices::sim
