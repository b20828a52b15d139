// SPDX-License-Identifier: Apache-2.0
#include "app/RimuApp.hpp"

#include <math.h>

namespace rimu {
namespace firmware {

namespace proto = core::protocol;

namespace {

/// What one packet of the legacy cycle needs from the sensors.
struct Needs {
    bool lsm = false;
    bool lis = false;
    uint8_t bnoBlocks = 0;
    bool temperature = false;
};

Needs needsOf(proto::RimuPacket packet) {
    Needs n;
    const proto::RimuPacketLayout& l = proto::rimuPacketLayout(packet);
    for (uint8_t i = 0; i < l.fieldCount; ++i) {
        switch (l.fields[i]) {
            case proto::RimuField::LsmGyro:
            case proto::RimuField::LsmAcc:
                n.lsm = true;
                break;
            case proto::RimuField::LsmTemp:
                n.lsm = true;
                n.temperature = true;
                break;
            case proto::RimuField::LisMag:
                n.lis = true;
                break;
            case proto::RimuField::BnoAcc:
            case proto::RimuField::BnoMag:
            case proto::RimuField::BnoGyro:
                n.bnoBlocks = static_cast<uint8_t>(n.bnoBlocks | kBnoRaw);
                break;
            case proto::RimuField::BnoQuat:
                n.bnoBlocks = static_cast<uint8_t>(n.bnoBlocks | kBnoQuat);
                break;
            case proto::RimuField::BnoLinAcc:
                n.bnoBlocks = static_cast<uint8_t>(n.bnoBlocks | kBnoLinAcc);
                break;
        }
    }
    return n;
}

bool waitsForTrigger(uint8_t action) {
    return action == static_cast<uint8_t>(proto::RimuAction::AcquireImu500HzWait) ||
           action == static_cast<uint8_t>(proto::RimuAction::AcquireBothRawFusion100HzWait) ||
           action == static_cast<uint8_t>(proto::RimuAction::Tug100HzWait);
}

/// LIS3MDL reads per second in the stream of `layout`.
uint16_t lisRate(const proto::RimuStreamLayout& layout) {
    uint32_t withLis = 0;
    for (uint8_t i = 0; i < layout.cycleLength; ++i) {
        if (needsOf(layout.cycle[i]).lis) {
            ++withLis;
        }
    }
    return static_cast<uint16_t>(uint32_t(layout.rateHz) * withLis / layout.cycleLength);
}

void copy3(const int16_t* from, int16_t* to) {
    to[0] = from[0];
    to[1] = from[1];
    to[2] = from[2];
}

constexpr float kPi = 3.14159265358979f;
/// LSM6DS33 rate count → rad/s at ±1000 °/s.
constexpr float kLsmRadPerCount = kPi / 180.0f / proto::kLsmGyroLsbPerDps;
/// Quaternion component → FusedOrientation count (2^30 = 1).
constexpr float kFusedQuatScale = 1073741824.0f;

int32_t quatCount(float v) {
    const float c = v * kFusedQuatScale;
    if (c >= 2147483520.0f) {
        return 2147483520L;
    }
    if (c <= -2147483520.0f) {
        return -2147483520L;
    }
    return static_cast<int32_t>(lroundf(c));
}

}  // namespace

RimuApp::RimuApp(const BoardIo& io, const RimuAppConfig& config)
    : m_io(io),
      m_config(config),
      m_lsm(io.i2c, io.clock, config.lsmAddress),
      m_lis(io.i2c, io.clock, config.lisAddress),
      m_bno(io.i2c, io.clock, config.bnoAddress),
      m_lsmStatus(SensorStatus::NotFound),
      m_lisStatus(SensorStatus::NotFound),
      m_bnoStatus(SensorStatus::NotFound),
      m_fusion(core::fusion::MadgwickParams<float>{config.fusionBeta, false}),
      m_tick(0),
      m_nextBeat(0),
      m_fusionSamples(0),
      m_lsmFresh(false),
      m_framedMode(false) {}

void RimuApp::init() {
    // The BNO055 first: its boot (650 ms after power-up) is the longest wait.
    m_bnoStatus = m_bno.init();
    m_lsmStatus = m_lsm.init();
    m_lisStatus = m_lis.init();
}

RimuAppState RimuApp::state() const {
    if (!m_stream.active) {
        return RimuAppState::Idle;
    }
    return m_stream.waiting ? RimuAppState::WaitingTrigger : RimuAppState::Acquiring;
}

bool RimuApp::send(const uint8_t* data, uint16_t length) { return m_io.uartWrite(m_io.context, data, length); }

template <typename Message>
void RimuApp::sendFrame(const Message& message, uint32_t stampUs) {
    uint8_t buf[proto::kFramedMaxFrameBytes];
    const uint16_t n = m_tx.encode(message, stampUs, buf, sizeof buf);
    if (n == 0) {
        return;
    }
    if (send(buf, n)) {
        ++m_stats.frames;
    } else {
        ++m_stats.framesDropped;
    }
}

void RimuApp::receive(uint8_t byte) {
    if (m_parser.push(byte) == proto::RimuCommandEvent::Command) {
        handleLegacy(m_parser.command());
    }
    m_rx.write(&byte, 1U);
    proto::FramedFrame frame;
    while (m_rx.next(frame)) {
        handleFrame(frame);
    }
}

void RimuApp::handleLegacy(const proto::RimuCommand& command) {
    ++m_stats.commands;
    const bool wasStreaming = m_stream.active;
    if (wasStreaming) {
        endStream(true);
    }
    const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(command.action);
    if (layout != nullptr) {
        const uint32_t total = uint32_t(command.durationS) * layout->rateHz;
        if (total != 0U) {
            startStream(command.action, total, false, waitsForTrigger(command.action));
        }
        return;
    }
    switch (static_cast<proto::RimuAction>(command.action)) {
        case proto::RimuAction::BnoStatus:
        case proto::RimuAction::ReadCalibration:
            sendStatus(command.action);
            break;
        case proto::RimuAction::TriggerSelfTest:
            if (m_bno.present()) {
                m_bno.runSelfTest();
            }
            sendStatus(command.action);
            break;
        case proto::RimuAction::Stop:
            break;  // the stream, if any, has ended above
        default:
            ++m_stats.unknownCommands;
            break;
    }
}

void RimuApp::ack(const proto::FramedFrame& frame, proto::FramedAckStatus status) {
    proto::AckMessage a;
    a.messageType = frame.type;
    a.sequence = frame.sequence;
    a.status = static_cast<uint8_t>(status);
    sendFrame(a, micros());
}

void RimuApp::handleFrame(const proto::FramedFrame& frame) {
    proto::HelloMessage hello;
    proto::StartMessage start;
    proto::StopMessage stop;
    if (frame.decode(hello)) {
        proto::HelloReplyMessage reply;
        proto::prepareHelloReply(hello, reply);
        reply.deviceKind = static_cast<uint8_t>(proto::FramedDeviceKind::Rimu);
        reply.firmwareVersion[0] = kFirmwareVersion[0];
        reply.firmwareVersion[1] = kFirmwareVersion[1];
        reply.firmwareVersion[2] = kFirmwareVersion[2];
        uint32_t caps = proto::kFramedCapTrigger | m_config.extraCapabilities;
        if (m_lsm.present()) {
            caps |= proto::kFramedCapLsm6ds33 | proto::kFramedCapTemperature;
            if (m_config.fusion) {
                caps |= proto::kFramedCapFusedOrientation;
            }
        }
        if (m_lis.present()) {
            caps |= proto::kFramedCapLis3mdl;
        }
        if (m_bno.present()) {
            caps |= proto::kFramedCapBno055 | proto::kFramedCapBnoQuaternion;
        }
        reply.capabilities = caps;
        reply.serialNumber = m_config.serialNumber;
        reply.maxRateHz = 750U;
        reply.lsmGyroRangeDps = 1000U;
        reply.lsmAccRangeG = 8U;
        reply.lisMagRangeGauss = 4U;
        sendFrame(reply, micros());
        if (!m_framedMode) {
            m_nextBeat = m_tick + kTickHz;
        }
        m_framedMode = true;
    } else if (frame.decode(start)) {
        const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(start.action);
        if (layout == nullptr || (start.rateHz != 0U && start.rateHz != layout->rateHz)) {
            ack(frame, proto::FramedAckStatus::Unsupported);
        } else if (m_stream.active) {
            ack(frame, proto::FramedAckStatus::Busy);
        } else {
            ack(frame, proto::FramedAckStatus::Ok);
            const uint64_t samples = (uint64_t(start.durationMs) * layout->rateHz + 500U) / 1000U;
            const uint32_t total = samples > 0xFFFFFFFFULL ? 0xFFFFFFFFUL : static_cast<uint32_t>(samples);
            if (start.durationMs == 0U || total != 0U) {
                startStream(start.action, total, true, (start.flags & 1U) != 0U || waitsForTrigger(start.action));
            }
        }
    } else if (frame.decode(stop)) {
        if (m_stream.active) {
            endStream(true);
        }
        ack(frame, proto::FramedAckStatus::Ok);
    } else if (frame.type == static_cast<uint8_t>(proto::FramedType::Hello) ||
               frame.type == static_cast<uint8_t>(proto::FramedType::Start) ||
               frame.type == static_cast<uint8_t>(proto::FramedType::Stop)) {
        ack(frame, proto::FramedAckStatus::BadPayload);
    } else {
        ack(frame, proto::FramedAckStatus::UnknownType);
    }
}

void RimuApp::startStream(uint8_t action, uint32_t total, bool framed, bool wait) {
    const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(action);
    if (layout == nullptr || !m_encoder.reset(action)) {
        return;
    }
    if (m_lis.present()) {
        m_lis.configureRate(lisRate(*layout));
    }
    m_stream = Stream();
    m_stream.layout = layout;
    m_stream.active = true;
    m_stream.framed = framed;
    m_stream.waiting = wait;
    m_stream.total = total;
    m_stream.periodTicks = kTickHz / layout->rateHz;
    // receive() runs before the tick of its loop iteration: + 2 is the next tick boundary, so that the configuration
    // above does not shift the first sample.
    m_stream.nextTick = m_tick + 2U;
    const uint16_t out = m_config.fusionOutputHz == 0U ? 1U : m_config.fusionOutputHz;
    m_stream.fusionEvery = layout->rateHz > out ? uint32_t(layout->rateHz) / out : 1U;
    m_fusionSamples = 0;
    ++m_stats.streams;
}

void RimuApp::endStream(bool early) {
    if (early && m_stream.active) {
        ++m_stats.stops;
    }
    if (m_stream.active && !m_stream.framed) {
        // No frame right behind a legacy stream: a legacy reader may still be counting packets.
        m_nextBeat = m_tick + kTickHz;
    }
    m_stream.active = false;
    m_stream.waiting = false;
}

void RimuApp::tick() {
    ++m_tick;
    if (m_stream.active) {
        if (m_stream.waiting && m_io.triggerLevel(m_io.context)) {
            m_stream.waiting = false;
            m_stream.nextTick = m_tick;
        }
        if (!m_stream.waiting && static_cast<int32_t>(m_tick - m_stream.nextTick) >= 0) {
            // Late means late on the clock: the board may be catching up on ticks that piled up meanwhile.
            const uint32_t now = micros();
            if (m_stream.sent == 0U) {
                m_stream.startUs = now;
            } else {
                const uint32_t due = m_stream.startUs + static_cast<uint32_t>(uint64_t(m_stream.sent) * 1000000ULL /
                                                                              m_stream.layout->rateHz);
                if (static_cast<int32_t>(now - due) >= static_cast<int32_t>(1000000UL / m_stream.layout->rateHz)) {
                    ++m_stats.samplesLate;
                }
            }
            takeSample();
            ++m_stream.sent;
            m_stream.nextTick += m_stream.periodTicks;
            if (m_stream.total != 0U && m_stream.sent >= m_stream.total) {
                endStream(false);
            }
        }
    }
    const bool legacyStreaming = m_stream.active && !m_stream.framed;
    if (m_framedMode && !legacyStreaming && static_cast<int32_t>(m_tick - m_nextBeat) >= 0) {
        sendHeartbeat();
        m_nextBeat += kTickHz;
    }
}

void RimuApp::takeSample() {
    const proto::RimuPacket packet = m_encoder.nextPacket();
    const Needs needs = needsOf(packet);
    const uint32_t stamp = micros();
    m_lsmFresh = false;
    if (needs.lsm && m_lsm.present()) {
        Lsm6ds33Sample s;
        if (m_lsm.read(s) == I2cStatus::Ok) {
            copy3(s.gyro, m_sample.lsmGyro);
            copy3(s.acc, m_sample.lsmAcc);
            m_sample.lsmTemp = s.temperature;
            m_lsmFresh = true;
        } else {
            ++m_stats.sensorErrors;
        }
    }
    if (needs.lis && m_lis.present()) {
        Lis3mdlSample s;
        if (m_lis.read(s) == I2cStatus::Ok) {
            copy3(s.mag, m_sample.lisMag);
        } else {
            ++m_stats.sensorErrors;
        }
    }
    if (needs.bnoBlocks != 0U && m_bno.present()) {
        if (m_bno.read(needs.bnoBlocks, m_bnoSample) == I2cStatus::Ok) {
            copy3(m_bnoSample.acc, m_sample.bnoAcc);
            copy3(m_bnoSample.mag, m_sample.bnoMag);
            copy3(m_bnoSample.gyro, m_sample.bnoGyro);
            for (uint8_t i = 0; i < 4U; ++i) {
                m_sample.bnoQuat[i] = m_bnoSample.quat[i];
            }
            copy3(m_bnoSample.linAcc, m_sample.bnoLinAcc);
        } else {
            ++m_stats.sensorErrors;
        }
    }
    uint8_t packetBytes[proto::kRimuMaxPacketBytes];
    const uint8_t n = m_encoder.encode(m_sample, packetBytes, sizeof packetBytes);  // advances the cycle
    if (!m_stream.framed) {
        if (send(packetBytes, n)) {
            ++m_stats.packets;
        } else {
            ++m_stats.packetsDropped;
        }
        return;
    }
    if (needs.lsm) {
        proto::RawLsm6ds33Message m;
        copy3(m_sample.lsmGyro, m.gyro);
        copy3(m_sample.lsmAcc, m.acc);
        sendFrame(m, stamp);
    }
    if (needs.lis) {
        proto::RawLis3mdlMessage m;
        copy3(m_sample.lisMag, m.mag);
        sendFrame(m, stamp);
    }
    if ((needs.bnoBlocks & kBnoRaw) != 0U) {
        proto::RawBno055Message m;
        copy3(m_sample.bnoAcc, m.acc);
        copy3(m_sample.bnoMag, m.mag);
        copy3(m_sample.bnoGyro, m.gyro);
        sendFrame(m, stamp);
    }
    if ((needs.bnoBlocks & kBnoQuat) != 0U) {
        proto::BnoQuaternionMessage m;
        for (uint8_t i = 0; i < 4U; ++i) {
            m.quat[i] = m_sample.bnoQuat[i];
        }
        sendFrame(m, stamp);
    }
    if (needs.temperature) {
        proto::TemperatureMessage m;
        m.sensor = static_cast<uint8_t>(proto::FramedSensor::Lsm6ds33);
        // 16 LSB/°C, 0 at 25 °C → 0.01 °C: raw·100/16 + 2500 (at most ±2048·100/16 + 2500: fits int16).
        m.centiCelsius = static_cast<int16_t>(int32_t(m_sample.lsmTemp) * 25 / 4 + 2500);
        sendFrame(m, stamp);
    }
    if (needs.lsm && m_lsmFresh && m_config.fusion) {
        runFusion(stamp);
    }
}

void RimuApp::runFusion(uint32_t stamp) {
    const core::Vector3<float> gyr{float(m_sample.lsmGyro[0]) * kLsmRadPerCount,
                                   float(m_sample.lsmGyro[1]) * kLsmRadPerCount,
                                   float(m_sample.lsmGyro[2]) * kLsmRadPerCount};
    const core::Vector3<float> acc{float(m_sample.lsmAcc[0]), float(m_sample.lsmAcc[1]), float(m_sample.lsmAcc[2])};
    if (m_fusionSamples == 0U) {
        // Start level with gravity: the rotation taking the measured acceleration to +z, q ∝ [1 + a_z, a_y, −a_x, 0].
        const float norm = sqrtf(acc.x * acc.x + acc.y * acc.y + acc.z * acc.z);
        if (norm > 0.0f) {
            const core::Quaternion<float> q0{1.0f + acc.z / norm, acc.y / norm, -acc.x / norm, 0.0f};
            m_fusion.reset(q0);
        } else {
            m_fusion.reset();
        }
    } else {
        // Every packet of an action with LSM data carries it: one filter step per sample period.
        const float dt = float(m_stream.periodTicks) / float(kTickHz);
        m_fusion.updateImu(gyr, acc, dt);
    }
    ++m_fusionSamples;
    if (m_fusionSamples % m_stream.fusionEvery != 0U) {
        return;
    }
    proto::FusedOrientationMessage m;
    m.filter = kFusionFilterMadgwickImu;
    const uint32_t converged = uint32_t(m_stream.layout->rateHz);  // one second of samples
    m.flags = m_fusionSamples >= converged ? 2U : 0U;
    const core::Quaternion<float>& q = m_fusion.quaternion();
    m.quat[0] = quatCount(q.w);
    m.quat[1] = quatCount(q.x);
    m.quat[2] = quatCount(q.y);
    m.quat[3] = quatCount(q.z);
    sendFrame(m, stamp);
}

void RimuApp::sendStatus(uint8_t echo) {
    proto::BnoStatus status;
    status.echo = echo;
    Bno055Status registers;
    if (m_bno.present() && m_bno.readStatus(registers) == I2cStatus::Ok) {
        status.calibStat = registers.calibStat;
        status.selfTest = registers.selfTest;
        status.sysStatus = registers.sysStatus;
        status.sysClkStatus = registers.sysClkStatus;
    } else {
        status.sysStatus = static_cast<uint8_t>(proto::BnoSystemStatus::SystemError);
    }
    uint8_t reply[proto::kBnoStatusBytes];
    proto::encodeBnoStatus(status, reply);
    if (send(reply, proto::kBnoStatusBytes)) {
        ++m_stats.statusReplies;
    }
}

void RimuApp::sendHeartbeat() {
    const uint32_t now = micros();
    proto::HeartbeatMessage h;
    h.uptimeMs = static_cast<uint32_t>(uint64_t(m_tick) * 1000U / kTickHz);
    h.framesSent = m_stats.frames;
    h.framesDropped = m_stats.framesDropped;
    h.samplesDropped = m_stats.samplesLate;
    h.rxFrames = static_cast<uint16_t>(m_rx.counters().frames & 0xFFFFU);
    h.rxErrors = static_cast<uint16_t>((m_rx.counters().crcErrors + m_rx.counters().headerErrors) & 0xFFFFU);
    h.cpuLoadPercent = 0U;
    h.state = static_cast<uint8_t>(state());
    sendFrame(h, now);
    if (m_bno.present()) {
        Bno055Status registers;
        if (m_bno.readStatus(registers) == I2cStatus::Ok) {
            proto::BnoCalibrationMessage c;
            c.calibStat = registers.calibStat;
            c.selfTest = registers.selfTest;
            c.sysStatus = registers.sysStatus;
            c.sysError = registers.sysError;
            sendFrame(c, now);
        }
    }
}

}  // namespace firmware
}  // namespace rimu
