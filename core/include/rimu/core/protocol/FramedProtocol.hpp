// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file FramedProtocol.hpp
/// Our framed protocol, spoken by our firmware (and the simulated devices) alongside the legacy protocols.
///
/// Frame (all integers little-endian):
///
/// | offset | bytes | field |
/// |---|---|---|
/// | 0 | 2 | sync `B6 49` |
/// | 2 | 1 | payload length n, 0..64 |
/// | 3 | 1 | message type (FramedType, FramedMessages.hpp) |
/// | 4 | 2 | sequence number, +1 per frame sent by the same sender (wraps) |
/// | 6 | 4 | sender timestamp, µs of the sender's clock (wraps after 71.6 min) |
/// | 10 | n | payload, as the message table defines it |
/// | 10+n | 2 | CRC-16/CCITT-FALSE of bytes 2 … 9+n (length to end of payload) |
///
/// Overhead: 12 bytes per frame.
///
/// Why a uint32 µs timestamp and not uint64: the RIMU's MCUs (Cortex-M0+/M4F) count µs in a 32-bit timer and read
/// it atomically; 4 more bytes on every sample frame cost 10–25 % of a 230400-baud link; and a host that receives a
/// frame at least every 35 minutes (the heartbeat comes every second) unwraps the value exactly
/// (`TimestampUnwrapper`). Why a uint16 sequence: lost frames are counted exactly for gaps of up to 32767 frames
/// (≥ 10 s at the fastest rate), where a uint8 would alias after 256 frames (85 ms at 3 kHz).
///
/// Sync bytes: B6 49 is no byte of either legacy protocol's headers ('S' = 0x53, 0xAC, 'c', 't', the action
/// codes). The Hello frame sent to detect the protocol holds no 0x53 byte at all (encodeHelloFrame() picks the
/// nonce), so a legacy jig only answers "Header errado" per byte and never enters its receiving state, and a
/// legacy RIMU never sees its command header.
///
/// Handshake: the host sends Hello and waits for HelloReply (`FramedHandshake`); without an answer after
/// `attempts` × `replyTimeoutMs` the device is legacy. The jig resets on port open: the host starts the handshake
/// after kJigResetDelayMs (JigProtocol.hpp).

#include "rimu/core/protocol/FramedMessages.hpp"

#include <stddef.h>
#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

/// First sync byte.
constexpr uint8_t kFramedSync0 = 0xB6U;
/// Second sync byte.
constexpr uint8_t kFramedSync1 = 0x49U;
/// Bytes before the payload: sync, length, type, sequence, timestamp.
constexpr uint8_t kFramedHeaderBytes = 10U;
/// Bytes of the CRC after the payload.
constexpr uint8_t kFramedCrcBytes = 2U;
/// Header + CRC.
constexpr uint8_t kFramedOverheadBytes = 12U;
/// Largest payload, bytes.
constexpr uint8_t kFramedMaxPayload = 64U;
/// Largest frame, bytes.
constexpr uint8_t kFramedMaxFrameBytes = 76U;
/// Protocol version of this implementation, major·256 + minor (1.0).
constexpr uint16_t kFramedProtocolVersion = 0x0100U;

/// @brief Major part of a protocol version (frames of different majors are incompatible).
constexpr uint8_t framedVersionMajor(uint16_t version) { return uint8_t(version >> 8U); }

// ---------------------------------------------------------------------------------------------------------------
// Encoding
// ---------------------------------------------------------------------------------------------------------------

/// @brief Writes a frame around `length` payload bytes.
/// @param type message type id (any byte; known types must have a valid length)
/// @param sequence sequence number
/// @param timestampUs sender timestamp, µs
/// @param payload payload bytes (may be null when `length` is 0)
/// @param length payload length, ≤ kFramedMaxPayload
/// @param out destination
/// @param capacity size of `out`, bytes (length + 12 needed)
/// @return frame length, or 0 when the length is invalid for the type or does not fit
uint16_t encodeFrame(uint8_t type, uint16_t sequence, uint32_t timestampUs, const uint8_t* payload, uint8_t length,
                     uint8_t* out, uint16_t capacity);

/// @brief Writes the header and CRC of a frame whose `length` payload bytes are already at out + 10.
/// @return frame length (length + 12)
uint16_t finishFrame(uint8_t type, uint16_t sequence, uint32_t timestampUs, uint8_t length, uint8_t* out);

/// @brief Writes one message as a frame.
/// @param message payload struct of FramedMessages.hpp
/// @param sequence sequence number
/// @param timestampUs sender timestamp, µs
/// @param out destination
/// @param capacity size of `out`, bytes (Message::kMaxPayload + 12 always suffice)
/// @return frame length, or 0 when it does not fit
template <typename Message>
uint16_t encodeMessage(const Message& message, uint16_t sequence, uint32_t timestampUs, uint8_t* out,
                       uint16_t capacity) {
    if (out == nullptr || capacity < uint16_t(Message::kMaxPayload + kFramedOverheadBytes)) {
        return 0;
    }
    const uint8_t length = encodePayload(message, out + kFramedHeaderBytes);
    return finishFrame(Message::kTypeId, sequence, timestampUs, length, out);
}

/// @brief A sender: numbers its frames 0, 1, 2, … (wrapping).
class FramedSender {
public:
    /// @brief Starts at sequence number `first`.
    explicit FramedSender(uint16_t first = 0) : m_sequence(first) {}
    /// @brief Writes `message` as the next frame.
    /// @return frame length, or 0 when it does not fit (the sequence number is then not used)
    template <typename Message>
    uint16_t encode(const Message& message, uint32_t timestampUs, uint8_t* out, uint16_t capacity) {
        const uint16_t n = encodeMessage(message, m_sequence, timestampUs, out, capacity);
        if (n != 0) {
            ++m_sequence;
        }
        return n;
    }
    /// @brief Sequence number of the next frame.
    uint16_t nextSequence() const { return m_sequence; }

private:
    uint16_t m_sequence;
};

// ---------------------------------------------------------------------------------------------------------------
// Decoding
// ---------------------------------------------------------------------------------------------------------------

/// A decoded frame. The pointers refer to the decoder's window and stay valid until its next write() or reset().
struct FramedFrame {
    uint8_t type = 0;                  ///< message type id. Default 0
    uint8_t length = 0;                ///< payload length. Default 0
    uint16_t sequence = 0;             ///< sequence number. Default 0
    uint32_t timestampUs = 0;          ///< sender timestamp, µs. Default 0
    uint32_t offset = 0;               ///< stream offset of the frame's first sync byte. Default 0
    const uint8_t* payload = nullptr;  ///< `length` payload bytes. Default null
    const uint8_t* bytes = nullptr;    ///< the whole frame, `frameBytes()` bytes. Default null

    /// @brief Bytes of the whole frame.
    uint16_t frameBytes() const { return uint16_t(length + kFramedOverheadBytes); }
    /// @brief True when the frame has the type of `Message`.
    template <typename Message>
    bool is() const {
        return type == Message::kTypeId;
    }
    /// @brief Decodes the payload as `Message`.
    /// @return false when the type differs or the payload length is invalid
    template <typename Message>
    bool decode(Message& message) const {
        return is<Message>() && decodePayload(payload, length, message);
    }
};

/// Counters of a FramedDecoder. Invariant: bytes = frameBytes + discardedBytes + buffered().
struct FramedCounters {
    uint32_t bytes = 0;           ///< bytes accepted by write(). Default 0
    uint32_t frames = 0;          ///< valid frames delivered. Default 0
    uint32_t frameBytes = 0;      ///< bytes of the delivered frames. Default 0
    uint32_t discardedBytes = 0;  ///< bytes that are no part of a valid frame. Default 0
    uint32_t crcErrors = 0;       ///< candidate frames with a wrong CRC. Default 0
    uint32_t headerErrors = 0;    ///< candidate frames with an invalid length for their type. Default 0
    uint32_t resyncs = 0;         ///< valid frames preceded by discarded bytes (sync regained). Default 0
    uint32_t sequenceGaps = 0;    ///< frames whose sequence number skipped forward. Default 0
    uint32_t lostFrames = 0;      ///< sum of the forward skips (frames never received). Default 0
    uint32_t sequenceErrors = 0;  ///< frames whose number went backwards or repeated (device restart). Default 0
    uint32_t unknownTypes = 0;    ///< valid frames of a type not in the table (delivered anyway). Default 0
};

/// @brief The frame decoder: a state machine over one fixed window that never reads past it.
///
/// `write()` bytes (it takes what fits), then call `next()` until it returns false. A candidate frame is a sync
/// pair, a length valid for its type (≤ 64 for an unknown type) and a matching CRC. When a candidate fails, only its
/// first byte is discarded and the search resumes at the next byte, so a valid frame that begins inside garbage or
/// inside a false candidate is found: the decoder is back in sync at the first valid frame after any garbage.
/// Frames of unknown types are delivered (and counted) so that newer firmware stays readable.
class FramedDecoder {
public:
    /// Bytes of the window (more than three of the largest frames).
    static constexpr uint16_t kWindowBytes = 256U;

    FramedDecoder();

    /// @brief Forgets everything, including the counters.
    void reset();
    /// @brief Appends bytes to the window.
    /// @param data bytes
    /// @param length number of bytes
    /// @return bytes accepted (less than `length` when the window is full: call next() and write the rest)
    uint16_t write(const uint8_t* data, uint16_t length);
    /// @brief The next valid frame, if the bytes written so far hold one.
    /// @param frame destination
    /// @return false when more bytes are needed
    bool next(FramedFrame& frame);
    /// @brief Writes `length` bytes and calls `sink(const FramedFrame&)` for every frame.
    template <typename Sink>
    void feed(const uint8_t* data, size_t length, Sink&& sink);

    /// @brief Bytes written but not yet delivered or discarded.
    uint16_t buffered() const { return uint16_t(m_tail - m_head); }
    /// @brief The counters.
    const FramedCounters& counters() const { return m_counters; }

private:
    void discard(uint16_t n);
    void compact();

    uint8_t m_buf[kWindowBytes];
    FramedCounters m_counters;
    uint32_t m_offset;  // stream offset of m_buf[m_head]
    uint16_t m_head;
    uint16_t m_tail;
    uint16_t m_lastSequence;
    bool m_haveSequence;
    bool m_discarding;  // bytes were discarded since the last valid frame
};

template <typename Sink>
void FramedDecoder::feed(const uint8_t* data, size_t length, Sink&& sink) {
    FramedFrame frame;
    for (;;) {
        while (next(frame)) {
            sink(static_cast<const FramedFrame&>(frame));
        }
        if (length == 0) {
            return;
        }
        const uint16_t chunk = length > 0xFFFFU ? uint16_t(0xFFFFU) : uint16_t(length);
        const uint16_t taken = write(data, chunk);
        if (taken == 0) {
            return;  // nothing accepted (after finish()): stop rather than spin
        }
        data += taken;
        length -= taken;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Handshake
// ---------------------------------------------------------------------------------------------------------------

/// @brief Writes a Hello frame that holds no 0x53 byte: sequence number 0, timestamp 0, and, starting at `nonce`,
/// the first nonce that gives such a frame. (Hello frames stand alone; the reply is matched by its nonce.)
/// @param nonce first nonce to try
/// @param out destination
/// @param capacity size of `out`, bytes (20 needed)
/// @param usedNonce receives the nonce in the frame
/// @return frame length (20), or 0 when it does not fit
uint16_t encodeHelloFrame(uint16_t nonce, uint8_t* out, uint16_t capacity, uint16_t& usedNonce);

/// @brief Device side: fills the protocol fields of a HelloReply for `request` (protocolVersion, nonce,
/// schemaHash); the caller fills identity, capabilities and ranges.
/// @param request the Hello received
/// @param reply the reply to complete
void prepareHelloReply(const HelloMessage& request, HelloReplyMessage& reply);

/// State of a FramedHandshake.
enum class FramedHandshakeState : uint8_t {
    Idle = 0,       ///< not started
    AwaitingReply,  ///< Hello sent, waiting
    Framed,         ///< a HelloReply with our nonce arrived: the device speaks the framed protocol
    Legacy,         ///< no reply after every attempt: treat the device as legacy
};

/// Timing of a FramedHandshake.
struct FramedHandshakeParams {
    uint16_t replyTimeoutMs = 300;  ///< wait per attempt, ms. Default 300
    uint8_t attempts = 3;           ///< Hello frames sent before giving up. Default 3
};

/// @brief Host side of the capability/version handshake, driven by the caller's clock (no waiting inside).
///
/// `start()` gives the first Hello to send; feed every decoded frame to `onFrame()`; call `poll()` regularly: it
/// gives a repeated Hello after each timeout and ends in Legacy after the last. Whether a Framed device is usable
/// is the caller's decision (`versionCompatible()`, `schemaMatches()`).
class FramedHandshake {
public:
    /// @brief A handshake with the given timing (attempts is at least 1).
    explicit FramedHandshake(const FramedHandshakeParams& params = FramedHandshakeParams());

    /// @brief Starts (or restarts) the handshake.
    /// @param nowMs caller's clock, ms (wraps)
    /// @param nonce first nonce to try (e.g. from the clock), see encodeHelloFrame()
    /// @param out destination of the Hello frame
    /// @param capacity size of `out` (20 bytes needed)
    /// @return bytes to send (0 when `out` is too small; the state is then Idle)
    uint16_t start(uint32_t nowMs, uint16_t nonce, uint8_t* out, uint16_t capacity);
    /// @brief Looks at a decoded frame from the device.
    /// @return true when it was the awaited HelloReply (state Framed)
    bool onFrame(const FramedFrame& frame);
    /// @brief Advances time.
    /// @param nowMs caller's clock, ms (wraps)
    /// @param out destination of a repeated Hello
    /// @param capacity size of `out`
    /// @return bytes to send now (a repeated Hello), or 0
    uint16_t poll(uint32_t nowMs, uint8_t* out, uint16_t capacity);

    /// @brief Current state.
    FramedHandshakeState state() const { return m_state; }
    /// @brief The device's reply (valid in state Framed).
    const HelloReplyMessage& reply() const { return m_reply; }
    /// @brief Hello frames sent so far.
    uint8_t attemptsMade() const { return m_attempts; }
    /// @brief True when the device's protocol major version equals ours.
    bool versionCompatible() const {
        return framedVersionMajor(m_reply.protocolVersion) == framedVersionMajor(kFramedProtocolVersion);
    }
    /// @brief True when the device's message table hash equals ours.
    bool schemaMatches() const { return m_reply.schemaHash == kFramedSchemaHash; }

private:
    uint16_t sendHello(uint32_t nowMs, uint8_t* out, uint16_t capacity);

    FramedHandshakeParams m_params;
    HelloReplyMessage m_reply;
    uint32_t m_sentAtMs;
    uint16_t m_nonce;
    uint16_t m_nextNonce;
    uint8_t m_attempts;
    FramedHandshakeState m_state;
};

// ---------------------------------------------------------------------------------------------------------------
// Timestamps
// ---------------------------------------------------------------------------------------------------------------

/// @brief Extends the wrapping uint32 µs timestamps of one sender to 64 bits. Exact as long as consecutive
/// timestamps differ by less than 2^31 µs (35.8 min); a timestamp slightly older than the previous one (reordered
/// sensors) maps just below it (never below 0).
class TimestampUnwrapper {
public:
    TimestampUnwrapper() : m_last(0), m_have(false) {}
    /// @brief Forgets the history (e.g. after a device restart).
    void reset() {
        m_last = 0;
        m_have = false;
    }
    /// @brief The 64-bit µs value of `timestampUs`; the first call returns `timestampUs` itself.
    uint64_t unwrap(uint32_t timestampUs);

private:
    uint64_t m_last;
    bool m_have;
};

}  // namespace protocol
}  // namespace core
}  // namespace rimu
