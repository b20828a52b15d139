// SPDX-License-Identifier: Apache-2.0
#include "devices/acquire/RimuConnector.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QJsonArray>

#include <algorithm>

namespace rimu::devices {

namespace cp = core::protocol;

const char* rimuProtocolName(RimuProtocol protocol) {
    switch (protocol) {
        case RimuProtocol::Legacy:
            return "legacy";
        case RimuProtocol::Framed:
            return "framed";
        case RimuProtocol::Unknown:
            break;
    }
    return "unknown";
}

namespace {

cp::FramedHandshakeParams handshakeParams(const RimuConnectorOptions& o) {
    cp::FramedHandshakeParams p;
    p.replyTimeoutMs = static_cast<uint16_t>(std::clamp(o.handshakeTimeoutMs, 1, 60000));
    p.attempts = static_cast<uint8_t>(std::clamp(o.handshakeAttempts, 1, 20));
    return p;
}

}  // namespace

RimuConnector::RimuConnector(TransportFactory transport, uint8_t action, RimuConnectorOptions options, QObject* parent)
    : QObject(parent),
      m_action(action),
      m_options(options),
      m_mode(makeRimuWireModeSwitch(options.handshakeAttempts > 0 ? RimuWireMode::Framed : RimuWireMode::Legacy)),
      m_handshake(handshakeParams(options)) {
    qRegisterMetaType<rimu::devices::RimuProtocol>();
    LinkOptions linkOptions;
    linkOptions.stallTimeoutMs = options.stallTimeoutMs;
    RimuWireModeSwitch mode = m_mode;
    m_link = std::make_unique<DeviceLink>(
        std::move(transport), [action, mode] { return std::make_unique<RimuWireDecoder>(action, mode); }, linkOptions);
    connect(m_link.get(), &DeviceLink::batchesReady, this, &RimuConnector::onBatches);
    connect(m_link.get(), &DeviceLink::stateChanged, this, &RimuConnector::onLinkState);
    m_poll.setInterval(10);
    connect(&m_poll, &QTimer::timeout, this, &RimuConnector::pollHandshake);
}

RimuConnector::~RimuConnector() = default;

uint32_t RimuConnector::nowMs() { return static_cast<uint32_t>((steadyClockNs() / 1'000'000) & 0xFFFFFFFF); }

void RimuConnector::start() { m_link->start(); }

void RimuConnector::stop() {
    m_poll.stop();
    m_link->stop();
}

void RimuConnector::send(const QByteArray& bytes) {
    m_link->write(bytes);
    emit bytesSent(bytes);
}

void RimuConnector::onLinkState(LinkState state, const QString& message) {
    if (state == LinkState::Connected && m_protocol == RimuProtocol::Unknown && !m_poll.isActive()) {
        if (m_options.handshakeAttempts <= 0) {
            decide(RimuProtocol::Legacy, tr("the framed handshake is off: legacy protocol"));
        } else {
            uint8_t hello[32];
            const uint16_t n =
                m_handshake.start(nowMs(), static_cast<uint16_t>(steadyClockNs() & 0xFFFF), hello, sizeof hello);
            send(QByteArray(reinterpret_cast<const char*>(hello), n));
            m_poll.start();
        }
    }
    if (state == LinkState::Failed || state == LinkState::Disconnected) {
        m_poll.stop();
    }
    emit stateChanged(state, message);
}

void RimuConnector::pollHandshake() {
    if (m_protocol != RimuProtocol::Unknown) {
        m_poll.stop();
        return;
    }
    uint8_t hello[32];
    const uint16_t n = m_handshake.poll(nowMs(), hello, sizeof hello);
    if (n > 0) {
        send(QByteArray(reinterpret_cast<const char*>(hello), n));
    }
    if (m_handshake.state() == cp::FramedHandshakeState::Legacy) {
        decide(RimuProtocol::Legacy, tr("no reply to the framed handshake within %1 × %2 ms: legacy protocol")
                                         .arg(m_options.handshakeAttempts)
                                         .arg(m_options.handshakeTimeoutMs));
    }
}

void RimuConnector::decide(RimuProtocol protocol, const QString& reason) {
    m_poll.stop();
    // Set before any command is written: every byte of the board's answer is decoded in the protocol chosen.
    m_mode->store(protocol == RimuProtocol::Framed ? RimuWireMode::Framed : RimuWireMode::Legacy);
    m_protocol = protocol;
    m_reason = reason;
    emit ready(protocol, reason);
}

void RimuConnector::onBatches() {
    bool any = false;
    for (LinkBatch& batch : m_link->takeBatches()) {
        for (RxChunk& chunk : batch.chunks) {
            m_incoming.chunks.push_back(std::move(chunk));
            any = true;
        }
        const auto* items = batch.itemsAs<RimuWireItem>();
        if (items == nullptr) {
            continue;
        }
        for (const RimuWireItem& item : *items) {
            if (m_protocol == RimuProtocol::Unknown && item.kind == RimuWireItemKind::Frame &&
                m_handshake.state() == cp::FramedHandshakeState::AwaitingReply) {
                if (m_handshake.onFrame(item.frame.view())) {
                    if (!m_handshake.versionCompatible() || !m_handshake.schemaMatches()) {
                        const cp::HelloReplyMessage& r = m_handshake.reply();
                        decide(RimuProtocol::Legacy,
                               tr("the board answered the framed handshake with protocol %1.%2, message table "
                                  "%3 (ours: %4.%5, %6): legacy protocol")
                                   .arg(r.protocolVersion >> 8)
                                   .arg(r.protocolVersion & 0xFF)
                                   .arg(r.schemaHash, 8, 16, QLatin1Char('0'))
                                   .arg(cp::kFramedProtocolVersion >> 8)
                                   .arg(cp::kFramedProtocolVersion & 0xFF)
                                   .arg(cp::kFramedSchemaHash, 8, 16, QLatin1Char('0')));
                    } else {
                        decide(RimuProtocol::Framed, tr("the board answered the framed handshake: framed protocol"));
                    }
                }
                continue;  // anything else before the decision is noise of the handshake
            }
            if (m_protocol == RimuProtocol::Unknown && item.kind != RimuWireItemKind::Frame) {
                continue;  // garbage while waiting: resyncs of the framed decoder, nothing to record as data
            }
            m_incoming.items.push_back(item);
            any = true;
        }
    }
    if (any) {
        emit dataReady();
    }
}

QByteArray RimuConnector::startAcquisition(uint16_t durationS) {
    QByteArray bytes;
    if (m_protocol == RimuProtocol::Legacy) {
        uint8_t command[cp::kRimuCommandBytes];
        cp::encodeRimuCommand(cp::RimuCommand{m_action, durationS}, command);
        bytes = QByteArray(reinterpret_cast<const char*>(command), sizeof command);
    } else if (m_protocol == RimuProtocol::Framed) {
        // A board may still be streaming for an earlier connection (it answers a Start with Busy): Stop first.
        cp::StopMessage stop;
        uint8_t frame[cp::kFramedMaxFrameBytes];
        uint16_t n = m_sender.encode(stop, nowMs() * 1000U, frame, sizeof frame);
        bytes = QByteArray(reinterpret_cast<const char*>(frame), n);
        cp::StartMessage start;
        start.action = m_action;
        start.durationMs = uint32_t{durationS} * 1000U;
        n = m_sender.encode(start, nowMs() * 1000U, frame, sizeof frame);
        bytes += QByteArray(reinterpret_cast<const char*>(frame), n);
    }
    if (!bytes.isEmpty()) {
        send(bytes);
        m_link->setStreamingExpected(true);
    }
    return bytes;
}

QByteArray RimuConnector::stopAcquisition(bool abort) {
    QByteArray bytes;
    if (m_protocol == RimuProtocol::Legacy) {
        uint8_t stop[cp::kRimuCommandBytes];
        cp::encodeRimuCommand(cp::RimuCommand{static_cast<uint8_t>(cp::RimuAction::Stop), 0}, stop);
        bytes = QByteArray(reinterpret_cast<const char*>(stop), sizeof stop);
    } else if (m_protocol == RimuProtocol::Framed) {
        cp::StopMessage stop;
        stop.reason = abort ? 1 : 0;
        uint8_t frame[cp::kFramedMaxFrameBytes];
        const uint16_t n = m_sender.encode(stop, nowMs() * 1000U, frame, sizeof frame);
        bytes = QByteArray(reinterpret_cast<const char*>(frame), n);
    }
    if (!bytes.isEmpty()) {
        m_link->setStreamingExpected(false);
        send(bytes);
    }
    return bytes;
}

RimuIncoming RimuConnector::take() {
    RimuIncoming out;
    std::swap(out, m_incoming);
    return out;
}

QJsonObject RimuConnector::deviceInfoJson() const {
    QJsonObject o{{"protocol", QString::fromLatin1(rimuProtocolName(m_protocol))}, {"protocol_reason", m_reason}};
    if (m_protocol == RimuProtocol::Framed) {
        const cp::HelloReplyMessage& r = m_handshake.reply();
        o.insert(
            "firmware",
            QStringLiteral("%1.%2.%3").arg(r.firmwareVersion[0]).arg(r.firmwareVersion[1]).arg(r.firmwareVersion[2]));
        o.insert("protocol_version", QStringLiteral("%1.%2").arg(r.protocolVersion >> 8).arg(r.protocolVersion & 0xFF));
        o.insert("serial_number", static_cast<qint64>(r.serialNumber));
        o.insert("capabilities", static_cast<qint64>(r.capabilities));
        o.insert("simulated", (r.capabilities & cp::kFramedCapSimulated) != 0);
        o.insert("lsm_gyro_range_dps", r.lsmGyroRangeDps);
        o.insert("lsm_acc_range_g", r.lsmAccRangeG);
        o.insert("lis_mag_range_gauss", r.lisMagRangeGauss);
    }
    return o;
}

}  // namespace rimu::devices
