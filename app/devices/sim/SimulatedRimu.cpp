// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimulatedRimu.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::devices::sim {

namespace proto = core::protocol;

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

// Which framed messages carry a legacy packet's fields.
struct FrameSet {
    bool lsm = false, lis = false, bno = false, quat = false, temp = false;
};

FrameSet framesOf(proto::RimuPacket packet) {
    FrameSet s;
    const proto::RimuPacketLayout& l = proto::rimuPacketLayout(packet);
    for (uint8_t i = 0; i < l.fieldCount; ++i) {
        switch (l.fields[i]) {
            case proto::RimuField::LsmGyro:
            case proto::RimuField::LsmAcc:
                s.lsm = true;
                break;
            case proto::RimuField::LisMag:
                s.lis = true;
                break;
            case proto::RimuField::BnoAcc:
            case proto::RimuField::BnoMag:
            case proto::RimuField::BnoGyro:
                s.bno = true;
                break;
            case proto::RimuField::BnoQuat:
                s.quat = true;
                break;
            case proto::RimuField::LsmTemp:
                s.temp = true;
                break;
            case proto::RimuField::BnoLinAcc:  // no framed message carries it
                break;
        }
    }
    return s;
}

}  // namespace

SimulatedRimu::SimulatedRimu(const SimRimuParams& params, uint64_t seed, MotionSource motion)
    : SimDevice(params.link, deriveSeed(seed, 100)),
      m_params(params),
      m_model(params.model, deriveSeed(seed, 101)),
      m_board(params.model.mount, params.model.vibration, params.model.magnetic, deriveSeed(seed, 102)),
      m_motion(std::move(motion)) {}

SimulatedRimu::~SimulatedRimu() = default;

uint64_t SimulatedRimu::deviceMicros(double t) const {
    const double device = std::max(0.0, t) / (1.0 + m_params.clockDriftPpm * 1e-6);
    return static_cast<uint64_t>(std::llround(device * 1e6));
}

double SimulatedRimu::sampleTime(const Stream& s, uint32_t k) const {
    const double device = s.deviceStart + static_cast<double>(k) / static_cast<double>(s.layout->rateHz);
    return device * (1.0 + m_params.clockDriftPpm * 1e-6);
}

void SimulatedRimu::receiveByte(uint8_t byte, double t) {
    if (m_parser.push(byte) == proto::RimuCommandEvent::Command) {
        handleLegacy(m_parser.command(), t);
    }
    if (m_params.framed) {
        m_framedIn.write(&byte, 1);
        proto::FramedFrame frame;
        while (m_framedIn.next(frame)) {
            handleFrame(frame, t);
        }
    }
}

void SimulatedRimu::startStream(uint8_t action, double durationS, bool framed, double t) {
    const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(action);
    m_stream.reset();
    if (layout == nullptr || !m_encoder.reset(action)) {
        return;
    }
    Stream s;
    s.layout = layout;
    s.framed = framed;
    // The trigger actions (0xA8, 0xA9, 0xC1) wait for PA1; the simulated trigger fires at once.
    s.deviceStart = (t + m_params.startDelay) / (1.0 + m_params.clockDriftPpm * 1e-6);
    s.total = durationS > 0.0 ? static_cast<uint32_t>(std::llround(durationS * layout->rateHz)) : 0U;
    if (s.total == 0 && !framed) {
        return;  // a legacy stream of 0 s sends nothing
    }
    m_stream = s;
    m_lastAction = action;
    ++m_stats.streams;
}

void SimulatedRimu::handleLegacy(const proto::RimuCommand& command, double t) {
    ++m_stats.commands;
    if (proto::rimuStreamLayout(command.action) != nullptr) {
        startStream(command.action, command.durationS, false, t);
        return;
    }
    switch (static_cast<proto::RimuAction>(command.action)) {
        case proto::RimuAction::BnoStatus:
            m_pendingStatus = t + m_params.statusDelay;
            break;
        case proto::RimuAction::Stop:
            if (m_stream) {
                ++m_stats.stops;
            }
            m_stream.reset();
            break;
        default:
            // 0xB1/0xB2 have no known reply; unknown codes do nothing (as far as the host scripts tell).
            ++m_stats.unknownCommands;
            break;
    }
}

template <typename Message>
void SimulatedRimu::sendFrame(const Message& message, double t) {
    uint8_t buf[proto::kFramedMaxFrameBytes];
    const auto stamp = static_cast<uint32_t>(deviceMicros(t) & 0xFFFFFFFFULL);
    const uint16_t n = m_framedOut.encode(message, stamp, buf, sizeof buf);
    if (n > 0) {
        send(t, QByteArray(reinterpret_cast<const char*>(buf), n));
        ++m_stats.frames;
        m_stats.bytes += n;
    }
}

void SimulatedRimu::handleFrame(const proto::FramedFrame& frame, double t) {
    proto::HelloMessage hello;
    proto::StartMessage start;
    proto::StopMessage stop;
    auto ack = [&](proto::FramedAckStatus status) {
        proto::AckMessage a;
        a.messageType = frame.type;
        a.sequence = frame.sequence;
        a.status = static_cast<uint8_t>(status);
        sendFrame(a, t);
    };
    if (frame.decode(hello)) {
        proto::HelloReplyMessage reply;
        proto::prepareHelloReply(hello, reply);
        reply.deviceKind = static_cast<uint8_t>(proto::FramedDeviceKind::Rimu);
        reply.firmwareVersion[0] = 0;
        reply.firmwareVersion[1] = 4;
        reply.firmwareVersion[2] = 0;
        reply.capabilities = proto::kFramedCapLsm6ds33 | proto::kFramedCapLis3mdl | proto::kFramedCapBno055 |
                             proto::kFramedCapBnoQuaternion | proto::kFramedCapTemperature | proto::kFramedCapTrigger |
                             proto::kFramedCapSimulated;
        reply.serialNumber = m_params.serialNumber;
        reply.maxRateHz = 750;
        reply.lsmGyroRangeDps = 1000;
        reply.lsmAccRangeG = 8;
        reply.lisMagRangeGauss = 4;
        sendFrame(reply, t);
        if (!m_framedMode) {
            m_nextHeartbeat = t + 1.0;
        }
        m_framedMode = true;
    } else if (frame.decode(start)) {
        const proto::RimuStreamLayout* layout = proto::rimuStreamLayout(start.action);
        if (layout == nullptr || (start.rateHz != 0 && start.rateHz != layout->rateHz)) {
            ack(proto::FramedAckStatus::Unsupported);
        } else if (m_stream) {
            ack(proto::FramedAckStatus::Busy);
        } else {
            ack(proto::FramedAckStatus::Ok);
            startStream(start.action, static_cast<double>(start.durationMs) / 1000.0, true, t);
        }
    } else if (frame.decode(stop)) {
        if (m_stream) {
            ++m_stats.stops;
        }
        m_stream.reset();
        ack(proto::FramedAckStatus::Ok);
    } else if (frame.type == static_cast<uint8_t>(proto::FramedType::Hello) ||
               frame.type == static_cast<uint8_t>(proto::FramedType::Start) ||
               frame.type == static_cast<uint8_t>(proto::FramedType::Stop)) {
        ack(proto::FramedAckStatus::BadPayload);
    } else {
        ack(proto::FramedAckStatus::UnknownType);
    }
}

void SimulatedRimu::sendSample(double t) {
    Stream& s = *m_stream;
    const JigMotionState motion = m_motion ? m_motion(t) : JigMotionState();
    const RimuReading reading = m_model.read(m_board.truth(motion, t), t);
    if (m_observer) {
        m_observer(reading);
    }
    const proto::RimuPacket packet = m_encoder.nextPacket();
    uint8_t buf[proto::kRimuMaxPacketBytes];
    const uint8_t n = m_encoder.encode(reading.raw, buf, sizeof buf);
    if (!s.framed) {
        send(t, QByteArray(reinterpret_cast<const char*>(buf), n));
        ++m_stats.packets;
        m_stats.bytes += n;
    } else {
        const FrameSet f = framesOf(packet);
        const proto::RimuSample& r = reading.raw;
        if (f.lsm) {
            proto::RawLsm6ds33Message m;
            std::copy(r.lsmGyro, r.lsmGyro + 3, m.gyro);
            std::copy(r.lsmAcc, r.lsmAcc + 3, m.acc);
            sendFrame(m, t);
        }
        if (f.lis) {
            proto::RawLis3mdlMessage m;
            std::copy(r.lisMag, r.lisMag + 3, m.mag);
            sendFrame(m, t);
        }
        if (f.bno) {
            proto::RawBno055Message m;
            std::copy(r.bnoAcc, r.bnoAcc + 3, m.acc);
            std::copy(r.bnoMag, r.bnoMag + 3, m.mag);
            std::copy(r.bnoGyro, r.bnoGyro + 3, m.gyro);
            sendFrame(m, t);
        }
        if (f.quat) {
            proto::BnoQuaternionMessage m;
            std::copy(r.bnoQuat, r.bnoQuat + 4, m.quat);
            sendFrame(m, t);
        }
        if (f.temp) {
            proto::TemperatureMessage m;
            m.sensor = static_cast<uint8_t>(proto::FramedSensor::Lsm6ds33);
            m.centiCelsius =
                static_cast<int16_t>(std::clamp(std::round(reading.temperature * 100.0), -32768.0, 32767.0));
            sendFrame(m, t);
        }
    }
    ++s.sent;
    if (s.total != 0 && s.sent >= s.total) {
        m_stream.reset();
    }
}

void SimulatedRimu::runEventsUntil(double t) {
    for (;;) {
        const double sample = m_stream ? sampleTime(*m_stream, m_stream->sent) : kNever;
        const double status = m_pendingStatus ? *m_pendingStatus : kNever;
        // No heartbeat inside a legacy stream: it has no framing, a frame would shift every later field.
        const bool legacyStreaming = m_stream && !m_stream->framed;
        const double beat = m_framedMode && !legacyStreaming ? m_nextHeartbeat : kNever;
        const double next = std::min({sample, status, beat});
        if (!(next <= t)) {
            return;
        }
        if (next == status) {
            uint8_t buf[proto::kBnoStatusBytes];
            proto::encodeBnoStatus(m_params.status, buf);
            send(status, QByteArray(reinterpret_cast<const char*>(buf), proto::kBnoStatusBytes));
            m_stats.bytes += proto::kBnoStatusBytes;
            ++m_stats.statusReplies;
            m_pendingStatus.reset();
        } else if (next == beat) {
            proto::HeartbeatMessage h;
            h.uptimeMs = static_cast<uint32_t>((deviceMicros(beat) / 1000U) & 0xFFFFFFFFULL);
            h.framesSent = static_cast<uint32_t>(m_stats.frames);
            h.rxFrames = static_cast<uint16_t>(m_framedIn.counters().frames & 0xFFFFU);
            h.rxErrors =
                static_cast<uint16_t>((m_framedIn.counters().crcErrors + m_framedIn.counters().headerErrors) & 0xFFFFU);
            h.cpuLoadPercent = 10;
            h.state = m_stream ? 1 : 0;
            sendFrame(h, beat);
            m_nextHeartbeat = beat + 1.0;
        } else {
            sendSample(sample);
        }
    }
}

}  // namespace rimu::devices::sim
