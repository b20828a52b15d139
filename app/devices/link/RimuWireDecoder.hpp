// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RimuWireDecoder.hpp
/// The RIMU's receive path for both of its protocols: a DeviceLink decoder stage that decodes our framed protocol
/// (while the host waits for the handshake reply, and for a framed run) or the legacy stream of one action, as the
/// host switches it. Framed sample frames that belong to one sampling instant (same device timestamp: RawLsm6ds33,
/// RawLis3mdl, RawBno055, BnoQuaternion, Temperature, sent in rising type order) are assembled into one
/// core::protocol::RimuSample with the device time, so that consumers see the same samples from both protocols.

#include "devices/link/StreamDecoder.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <memory>

namespace rimu::devices {

/// @brief Which protocol the RIMU decoder stage decodes.
enum class RimuWireMode : std::uint8_t {
    Framed,  ///< our framed protocol (the handshake, and framed runs)
    Legacy,  ///< the legacy stream of the configured action (no framing)
};

/// @brief The switch shared by the host (which decides) and the decoder stage on the link's worker thread.
/// The host sets the mode before it writes the bytes that make the device change protocol, so every byte the
/// device sends in the new protocol is decoded in it (the link keeps the order of writes and reads).
using RimuWireModeSwitch = std::shared_ptr<std::atomic<RimuWireMode>>;

/// @brief What an item of the RIMU stage is.
enum class RimuWireItemKind : std::uint8_t {
    Sample,    ///< a sample (legacy packet or assembled framed frames); `sample`, and `deviceUs` when framed
    Slip,      ///< legacy: a byte slip, detected and repaired (`slip`)
    LostSync,  ///< legacy: no plausible alignment (`slip`)
    Frame,     ///< framed: a frame that is no sample part (HelloReply, Ack, Heartbeat, Log, ...); `frame`
    Resync,    ///< framed: bytes discarded before a valid frame (`count` bytes: garbage, a CRC error)
    Gap,       ///< framed: the sequence number skipped `count` frames (frames lost on the link)
};

/// @brief A copy of a decoded frame (the core decoder's frame points into its window).
struct RimuFrameCopy {
    std::uint8_t type = 0;                                                  ///< message type id
    std::uint8_t length = 0;                                                ///< payload length, bytes
    std::uint16_t sequence = 0;                                             ///< sequence number
    std::uint32_t timestampUs = 0;                                          ///< device timestamp, µs (wrapping)
    std::array<std::uint8_t, core::protocol::kFramedMaxPayload> payload{};  ///< `length` bytes used

    /// @brief A core FramedFrame view of the copy (valid while the copy lives), e.g. for FramedHandshake.
    core::protocol::FramedFrame view() const;
    /// @brief Decodes the payload as `Message`; false when the type or the length does not match.
    template <typename Message>
    bool decode(Message& message) const {
        return type == Message::kTypeId && core::protocol::decodePayload(payload.data(), length, message);
    }
};

/// @brief One item of the RIMU stage and when the chunk that completed it was received.
struct RimuWireItem {
    std::int64_t rxNs = 0;                             ///< receive time (steadyClockNs(), ns)
    RimuWireItemKind kind = RimuWireItemKind::Sample;  ///< which members are valid
    core::protocol::RimuSample sample;                 ///< Sample
    std::int64_t deviceUs = -1;                        ///< Sample (framed): device time, µs, unwrapped; else −1
    std::int64_t sequence = -1;     ///< Sample: framed sequence number of its first frame (unwrapped); legacy −1
    core::protocol::RimuSlip slip;  ///< Slip, LostSync
    RimuFrameCopy frame;            ///< Frame
    std::uint32_t count = 0;        ///< Resync: bytes discarded; Gap: frames lost
};

/// @brief The RIMU decoder stage of both protocols (see the file comment).
class RimuWireDecoder final : public BasicStreamDecoder<RimuWireItem> {
public:
    /// @param action streaming action code of the run (the legacy stream's layout; the framed assembly's frame set)
    /// @param mode the host's switch (created by makeRimuWireModeSwitch())
    /// @param params plausibility thresholds of the legacy decoder
    RimuWireDecoder(std::uint8_t action, RimuWireModeSwitch mode,
                    const core::protocol::RimuPlausibilityParams& params = {});
    void restart() override;
    void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) override;
    DecoderCounters counters() const override;

private:
    void feedFramed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs);
    void takeFrame(const core::protocol::FramedFrame& frame, std::int64_t rxNs);
    void flushSample(std::int64_t rxNs);
    void switchTo(RimuWireMode mode);

    std::uint8_t m_action;
    RimuWireModeSwitch m_mode;
    RimuWireMode m_active;
    core::protocol::RimuPlausibilityParams m_params;
    core::protocol::RimuStreamDecoder m_legacy;
    core::protocol::FramedDecoder m_framed;
    core::protocol::TimestampUnwrapper m_clock;
    std::uint8_t m_lastSampleType = 0;  // highest sample frame type id of the action: a sample is complete with it
    // The sample being assembled from frames.
    bool m_pending = false;
    core::protocol::RimuSample m_sample;
    std::uint32_t m_pendingStamp = 0;
    std::uint8_t m_pendingLastType = 0;
    std::int64_t m_pendingSequence = -1;
    std::uint32_t m_samples = 0;
    std::int64_t m_sequenceBase = 0;  // unwrapping of the 16-bit sequence numbers
    std::uint16_t m_lastSequence = 0;
    bool m_haveSequence = false;
    std::uint32_t m_reportedDiscarded = 0;  // discarded bytes already reported as Resync items
    DecoderCounters m_previous;             // of earlier connections and of the other protocol's decoder
};

/// @brief A new switch, initially Framed (the host starts with the handshake).
RimuWireModeSwitch makeRimuWireModeSwitch(RimuWireMode initial = RimuWireMode::Framed);

}  // namespace rimu::devices
