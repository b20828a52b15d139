// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RimuConnector.hpp
/// Opens the RIMU link and finds out which protocol the board speaks: it sends core's framed Hello and waits a short,
/// bounded time for the HelloReply. A reply (of a compatible version and message table) means the framed protocol:
/// device timestamps and sequence numbers, Start/Stop frames. No reply, or garbage, means a legacy board (the lab's
/// real one is silent to the Hello, which holds no byte of its command header): the 5-byte command. Used by LabRun
/// and the GUI; the consumer records what take() hands out.

#include "devices/link/DeviceLink.hpp"
#include "devices/link/RimuWireDecoder.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"

#include <QByteArray>
#include <QJsonObject>
#include <QObject>
#include <QString>
#include <QTimer>

#include <cstdint>
#include <memory>
#include <vector>

namespace rimu::devices {

/// @brief The protocol a RIMU was found to speak.
enum class RimuProtocol : std::uint8_t {
    Unknown,  ///< not decided yet (connecting, handshake in progress)
    Legacy,   ///< the 2018 firmware's protocol: 5-byte command, unframed packets
    Framed,   ///< our framed protocol (FramedProtocol.hpp)
};

/// @brief "legacy", "framed" or "unknown" (the session's meta value; untranslated).
const char* rimuProtocolName(RimuProtocol protocol);

/// @brief Options of a RimuConnector.
struct RimuConnectorOptions {
    /// Wait for the HelloReply after each Hello, ms. Default 300 (a Bluetooth SPP round trip is 20–60 ms)
    int handshakeTimeoutMs = 300;
    /// Hello frames sent before deciding "legacy"; 0: do not ask, the board is legacy. Default 2
    int handshakeAttempts = 2;
    /// No byte for this long while streaming → the link is Stalled, ms. Default 1000
    int stallTimeoutMs = 1000;
};

/// @brief What the RIMU sent since the last take(): the raw chunks and the decoded items, in order.
struct RimuIncoming {
    std::vector<RxChunk> chunks;      ///< raw bytes with their receive times
    std::vector<RimuWireItem> items;  ///< samples, slips, gaps, resyncs and the frames that are no sample parts
};

/// @brief The RIMU's link with protocol detection.
class RimuConnector final : public QObject {
    Q_OBJECT
public:
    /// @param transport opens the port (DeviceLink's factory)
    /// @param action the streaming action of the run (the legacy decoder's layout)
    /// @param options handshake and stall timing
    RimuConnector(TransportFactory transport, std::uint8_t action, RimuConnectorOptions options = {},
                  QObject* parent = nullptr);
    ~RimuConnector() override;

    /// @brief Opens the link; once it is connected the handshake runs, then ready() is emitted.
    void start();
    /// @brief Closes the link after delivering what was received.
    void stop();

    /// @brief Starts the acquisition in the detected protocol (the legacy command or a framed Start).
    /// @param durationS acquisition time, s (1..65279)
    /// @return the bytes written (for the session's raw tx record); empty before ready()
    QByteArray startAcquisition(std::uint16_t durationS);
    /// @brief Stops the acquisition (legacy 0xEE command or a framed Stop). @return the bytes written
    /// @param abort true when the operator aborts (framed Stop reason 1)
    QByteArray stopAcquisition(bool abort);

    /// @brief The protocol found (Unknown until ready()).
    RimuProtocol protocol() const { return m_protocol; }
    /// @brief True once the protocol is known.
    bool isReady() const { return m_protocol != RimuProtocol::Unknown; }
    /// @brief Why the protocol was chosen (translated), e.g. "no reply to the framed handshake within 600 ms".
    QString protocolReason() const { return m_reason; }
    /// @brief The board's HelloReply (valid when protocol() is Framed).
    const core::protocol::HelloReplyMessage& deviceInfo() const { return m_handshake.reply(); }
    /// @brief What the session's `devices` meta records about the board (protocol, firmware, serial, ranges).
    QJsonObject deviceInfoJson() const;
    /// @brief Takes what arrived since the last call.
    RimuIncoming take();
    /// @brief The link (state, message, statistics).
    DeviceLink& link() { return *m_link; }
    /// @brief The link's state.
    LinkState state() const { return m_link->state(); }

signals:
    /// @brief The protocol has been decided (once per connection).
    void ready(rimu::devices::RimuProtocol protocol, const QString& reason);
    /// @brief take() has something.
    void dataReady();
    /// @brief The link's state changed (forwarded from DeviceLink).
    void stateChanged(rimu::devices::LinkState state, const QString& message);
    /// @brief Bytes were written to the board (handshake, commands), for the session's raw tx record.
    void bytesSent(const QByteArray& bytes);

private:
    void onLinkState(LinkState state, const QString& message);
    void onBatches();
    void pollHandshake();
    void decide(RimuProtocol protocol, const QString& reason);
    void send(const QByteArray& bytes);
    static std::uint32_t nowMs();

    std::uint8_t m_action;
    RimuConnectorOptions m_options;
    RimuWireModeSwitch m_mode;
    std::unique_ptr<DeviceLink> m_link;
    core::protocol::FramedHandshake m_handshake;
    core::protocol::FramedSender m_sender{1};  // Hello frames stand alone with sequence 0
    QTimer m_poll;
    RimuProtocol m_protocol = RimuProtocol::Unknown;
    QString m_reason;
    RimuIncoming m_incoming;
};

}  // namespace rimu::devices

Q_DECLARE_METATYPE(rimu::devices::RimuProtocol)
