// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RimuApp.hpp
/// The RIMU application, independent of the board: the three sensor drivers, a fixed-rate scheduler on the board
/// tick, the legacy protocol (reference-hardware.md §2: the 5-byte command, every action code, the packet layouts of
/// core's `RimuStreamEncoder`) and our framed protocol (core's FramedProtocol: Hello → HelloReply, Start/Stop → Ack,
/// one frame per sensor sample stamped with the device's µs clock at sampling and numbered, a heartbeat every second),
/// with an optional on-board Madgwick IMU filter on the LSM6DS33 data sent as FusedOrientation.
///
/// Legacy behaviour: a streaming action (0xA0–0xAA, 0xC0, 0xC1) sends exactly fs·T packets, the first one tick
/// after the command's last byte (0xA8, 0xA9, 0xC1: after PA1 reads high); a duration of 0 sends nothing. 0xB0 and
/// 0xB1 send the 7-byte status reply (echo byte = the action); 0xB2 runs the BNO055 self-test first. 0xEE stops.
/// Any command ends a running stream first. A sample whose sensor read failed keeps that sensor's previous values so
/// that the stream keeps its length; no heartbeat is sent during a legacy stream (it has no framing).

#include "app/BoardIo.hpp"
#include "drivers/Bno055.hpp"
#include "drivers/Lis3mdl.hpp"
#include "drivers/Lsm6ds33.hpp"

#include "rimu/core/fusion/Madgwick.hpp"
#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <stdint.h>

namespace rimu {
namespace firmware {

/// Firmware version reported in HelloReply (major, minor, patch).
constexpr uint8_t kFirmwareVersion[3] = {1U, 0U, 0U};
/// FusedOrientation::filter of the on-board Madgwick IMU filter.
constexpr uint8_t kFusionFilterMadgwickImu = 1U;

/// @brief Options of the application.
struct RimuAppConfig {
    bool fusion = true;               ///< run the Madgwick IMU filter in framed streams with LSM data. Default true
    uint16_t fusionOutputHz = 50U;    ///< FusedOrientation rate (at most the LSM rate), Hz. Default 50
    float fusionBeta = 0.1f;          ///< Madgwick gain, rad/s. Default 0.1
    uint32_t serialNumber = 0U;       ///< reported in HelloReply. Default 0 (unknown)
    uint32_t extraCapabilities = 0U;  ///< FramedCapability bits added to HelloReply (e.g. simulated). Default 0
    uint8_t lsmAddress = lsm6ds33::kAddressHigh;  ///< LSM6DS33 7-bit address. Default 0x6B
    uint8_t lisAddress = lis3mdl::kAddressHigh;   ///< LIS3MDL 7-bit address. Default 0x1E
    uint8_t bnoAddress = bno055::kAddressLow;     ///< BNO055 7-bit address. Default 0x28
};

/// @brief Counters of the application.
struct RimuAppStats {
    uint32_t commands = 0;         ///< legacy commands received
    uint32_t unknownCommands = 0;  ///< legacy commands with a code that does nothing
    uint32_t streams = 0;          ///< streams started (legacy or framed)
    uint32_t stops = 0;            ///< streams ended early (0xEE, Stop, or another command)
    uint32_t statusReplies = 0;    ///< 7-byte status replies sent
    uint32_t packets = 0;          ///< legacy packets sent
    uint32_t packetsDropped = 0;   ///< legacy packets the UART had no room for
    uint32_t frames = 0;           ///< frames sent
    uint32_t framesDropped = 0;    ///< frames the UART had no room for (their sequence numbers are skipped)
    uint32_t samplesLate = 0;      ///< samples taken a whole period or more after their time
    uint32_t sensorErrors = 0;     ///< sensor reads that failed (the previous values were sent)
};

/// State of the application, as the heartbeat reports it.
enum class RimuAppState : uint8_t {
    Idle = 0,            ///< no stream
    Acquiring = 1,       ///< streaming
    WaitingTrigger = 2,  ///< a stream waits for PA1
};

/// @brief The board-independent RIMU firmware.
class RimuApp {
public:
    /// @param io the board @param config options
    explicit RimuApp(const BoardIo& io, const RimuAppConfig& config = RimuAppConfig());
    /// @brief Initialises the three sensors (blocking, about 1 s: the BNO055 boots for 650 ms).
    void init();
    /// @brief One received byte (legacy command parser and framed decoder both see it).
    void receive(uint8_t byte);
    /// @brief One board tick: takes the samples that are due, sends the heartbeat.
    void tick();

    /// @brief The state.
    RimuAppState state() const;
    /// @brief Counters.
    const RimuAppStats& stats() const { return m_stats; }
    /// @brief Ticks since power-up.
    uint32_t ticks() const { return m_tick; }
    /// @brief True once a host has said Hello.
    bool framedMode() const { return m_framedMode; }
    /// @brief Results of the sensor initialisation.
    SensorStatus lsmStatus() const { return m_lsmStatus; }
    /// @brief Result of the LIS3MDL initialisation.
    SensorStatus lisStatus() const { return m_lisStatus; }
    /// @brief Result of the BNO055 initialisation.
    SensorStatus bnoStatus() const { return m_bnoStatus; }
    /// @brief The drivers (diagnostics and tests).
    const Lsm6ds33& lsm() const { return m_lsm; }
    /// @brief The LIS3MDL driver.
    const Lis3mdl& lis() const { return m_lis; }
    /// @brief The BNO055 driver.
    const Bno055& bno() const { return m_bno; }
    /// @brief The on-board filter's orientation (body → earth, NWU-like).
    const core::Quaternion<float>& fusedOrientation() const { return m_fusion.quaternion(); }

private:
    struct Stream {
        const core::protocol::RimuStreamLayout* layout = nullptr;
        bool active = false;
        bool framed = false;
        bool waiting = false;
        uint32_t total = 0;  // samples to send; 0: until stopped (framed only)
        uint32_t sent = 0;
        uint32_t periodTicks = 0;
        uint32_t nextTick = 0;
        uint32_t startUs = 0;      // device time of the first sample
        uint32_t fusionEvery = 1;  // samples per FusedOrientation
    };

    void handleLegacy(const core::protocol::RimuCommand& command);
    void handleFrame(const core::protocol::FramedFrame& frame);
    void startStream(uint8_t action, uint32_t total, bool framed, bool wait);
    void endStream(bool early);
    void takeSample();
    void sendStatus(uint8_t echo);
    void sendHeartbeat();
    void runFusion(uint32_t stamp);
    void ack(const core::protocol::FramedFrame& frame, core::protocol::FramedAckStatus status);
    bool send(const uint8_t* data, uint16_t length);
    template <typename Message>
    void sendFrame(const Message& message, uint32_t stampUs);
    uint32_t micros() const { return m_io.clock.micros(m_io.clock.context); }

    BoardIo m_io;
    RimuAppConfig m_config;
    Lsm6ds33 m_lsm;
    Lis3mdl m_lis;
    Bno055 m_bno;
    SensorStatus m_lsmStatus;
    SensorStatus m_lisStatus;
    SensorStatus m_bnoStatus;
    core::protocol::RimuCommandParser m_parser;
    core::protocol::FramedDecoder m_rx;
    core::protocol::FramedSender m_tx;
    core::protocol::RimuStreamEncoder m_encoder;
    core::protocol::RimuSample m_sample;  // the latest counts of every sensor
    Bno055Sample m_bnoSample;
    core::fusion::Madgwick<float> m_fusion;
    Stream m_stream;
    RimuAppStats m_stats;
    uint32_t m_tick;
    uint32_t m_nextBeat;
    uint32_t m_fusionSamples;
    bool m_lsmFresh;  // the current sample's LSM read succeeded
    bool m_framedMode;
};

}  // namespace firmware
}  // namespace rimu
