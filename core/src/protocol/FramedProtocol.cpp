// SPDX-License-Identifier: Apache-2.0
#include "rimu/core/protocol/FramedProtocol.hpp"

#include "rimu/core/protocol/Crc16.hpp"
#include "rimu/core/protocol/WireBytes.hpp"

namespace rimu {
namespace core {
namespace protocol {

namespace detail {

// The wire type of a field's C type (an unsupported type in the table fails to link).
template <typename T>
constexpr FramedFieldType fieldTypeOf();
template <>
constexpr FramedFieldType fieldTypeOf<uint8_t>() {
    return FramedFieldType::U8;
}
template <>
constexpr FramedFieldType fieldTypeOf<int8_t>() {
    return FramedFieldType::I8;
}
template <>
constexpr FramedFieldType fieldTypeOf<uint16_t>() {
    return FramedFieldType::U16;
}
template <>
constexpr FramedFieldType fieldTypeOf<int16_t>() {
    return FramedFieldType::I16;
}
template <>
constexpr FramedFieldType fieldTypeOf<uint32_t>() {
    return FramedFieldType::U32;
}
template <>
constexpr FramedFieldType fieldTypeOf<int32_t>() {
    return FramedFieldType::I32;
}

}  // namespace detail

// ---------------------------------------------------------------------------------------------------------------
// Payload codec, generated from the table
// ---------------------------------------------------------------------------------------------------------------

namespace {

class Writer {
public:
    explicit Writer(uint8_t* out) : m_p(out), m_n(0) {}
    void put(uint8_t v) { m_p[m_n++] = v; }
    void put(int8_t v) { m_p[m_n++] = uint8_t(v); }
    void put(uint16_t v) {
        putU16(m_p + m_n, v);
        m_n = uint8_t(m_n + 2U);
    }
    void put(int16_t v) {
        putI16(m_p + m_n, v);
        m_n = uint8_t(m_n + 2U);
    }
    void put(uint32_t v) {
        putU32(m_p + m_n, v);
        m_n = uint8_t(m_n + 4U);
    }
    void put(int32_t v) {
        putI32(m_p + m_n, v);
        m_n = uint8_t(m_n + 4U);
    }
    void tail(const uint8_t* bytes, uint8_t length, uint8_t max) {
        const uint8_t n = length < max ? length : max;
        for (uint8_t i = 0; i < n; ++i) {
            m_p[m_n++] = bytes[i];
        }
    }
    uint8_t length() const { return m_n; }

private:
    uint8_t* m_p;
    uint8_t m_n;
};

class Reader {
public:
    explicit Reader(const uint8_t* in) : m_p(in), m_n(0) {}
    void get(uint8_t& v) { v = m_p[m_n++]; }
    void get(int8_t& v) {
        const uint8_t u = m_p[m_n++];
        v = u < 0x80U ? int8_t(u) : int8_t(int16_t(u) - 256);
    }
    void get(uint16_t& v) {
        v = getU16(m_p + m_n);
        m_n = uint8_t(m_n + 2U);
    }
    void get(int16_t& v) {
        v = getI16(m_p + m_n);
        m_n = uint8_t(m_n + 2U);
    }
    void get(uint32_t& v) {
        v = getU32(m_p + m_n);
        m_n = uint8_t(m_n + 4U);
    }
    void get(int32_t& v) {
        v = getI32(m_p + m_n);
        m_n = uint8_t(m_n + 4U);
    }
    void tail(uint8_t* bytes, uint8_t& length, uint8_t total) {
        length = uint8_t(total - m_n);
        for (uint8_t i = 0; i < length; ++i) {
            bytes[i] = m_p[m_n + i];
        }
    }

private:
    const uint8_t* m_p;
    uint8_t m_n;
};

}  // namespace

#define RIMU_FRAMED_ENC_S(type, name, doc) w.put(message.name);
#define RIMU_FRAMED_ENC_A(type, name, count, doc)  \
    for (uint8_t i = 0; i < uint8_t(count); ++i) { \
        w.put(message.name[i]);                    \
    }
#define RIMU_FRAMED_ENC_T(name, max, doc) w.tail(message.name, message.name##Length, uint8_t(max));
#define RIMU_FRAMED_DEC_S(type, name, doc) r.get(message.name);
#define RIMU_FRAMED_DEC_A(type, name, count, doc)  \
    for (uint8_t i = 0; i < uint8_t(count); ++i) { \
        r.get(message.name[i]);                    \
    }
#define RIMU_FRAMED_DEC_T(name, max, doc) r.tail(message.name, message.name##Length, length);
#define RIMU_FRAMED_CODEC(Name, id, dir, doc)                                                                 \
    static_assert(Name##Message::kMaxPayload <= kFramedMaxPayload, "payload of " #Name " too long");          \
    static_assert(uint8_t(Name##Message::type()) == Name##Message::kTypeId, "id of " #Name);                  \
    uint8_t encodePayload(const Name##Message& message, uint8_t* out) {                                       \
        Writer w(out);                                                                                        \
        RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_ENC_S, RIMU_FRAMED_ENC_A, RIMU_FRAMED_ENC_T) return w.length(); \
    }                                                                                                         \
    bool decodePayload(const uint8_t* in, uint8_t length, Name##Message& message) {                           \
        if (length < Name##Message::kMinPayload || length > Name##Message::kMaxPayload) {                     \
            return false;                                                                                     \
        }                                                                                                     \
        Reader r(in);                                                                                         \
        RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_DEC_S, RIMU_FRAMED_DEC_A, RIMU_FRAMED_DEC_T) return true;       \
    }
RIMU_FRAMED_MESSAGES(RIMU_FRAMED_CODEC)
#undef RIMU_FRAMED_CODEC

// The run-time description.
#define RIMU_FRAMED_INFO_S(type, name, doc) {#name, detail::fieldTypeOf<type>(), 1U, doc},
#define RIMU_FRAMED_INFO_A(type, name, count, doc) {#name, detail::fieldTypeOf<type>(), uint8_t(count), doc},
#define RIMU_FRAMED_INFO_T(name, max, doc) {#name, FramedFieldType::Bytes, uint8_t(max), doc},
#define RIMU_FRAMED_FIELD_TABLE(Name, id, dir, doc) \
    const FramedFieldInfo kFields##Name[] = {       \
        RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_INFO_S, RIMU_FRAMED_INFO_A, RIMU_FRAMED_INFO_T)};
namespace {
RIMU_FRAMED_MESSAGES(RIMU_FRAMED_FIELD_TABLE)
}  // namespace
#undef RIMU_FRAMED_FIELD_TABLE

#define RIMU_FRAMED_INFO_ROW(Name, id, dir, doc)                \
    {FramedType::Name,                                          \
     #Name,                                                     \
     FramedDirection::dir,                                      \
     uint8_t(Name##Message::kMinPayload),                       \
     uint8_t(Name##Message::kMaxPayload),                       \
     uint8_t(sizeof(kFields##Name) / sizeof(kFields##Name[0])), \
     kFields##Name,                                             \
     doc},
const FramedMessageInfo kFramedMessages[] = {RIMU_FRAMED_MESSAGES(RIMU_FRAMED_INFO_ROW)};
#undef RIMU_FRAMED_INFO_ROW
#undef RIMU_FRAMED_INFO_T
#undef RIMU_FRAMED_INFO_A
#undef RIMU_FRAMED_INFO_S
#undef RIMU_FRAMED_DEC_T
#undef RIMU_FRAMED_DEC_A
#undef RIMU_FRAMED_DEC_S
#undef RIMU_FRAMED_ENC_T
#undef RIMU_FRAMED_ENC_A
#undef RIMU_FRAMED_ENC_S

static_assert(sizeof(kFramedMessages) / sizeof(kFramedMessages[0]) == kFramedMessageCount, "one row per type");
static_assert(kFramedMaxFrameBytes == kFramedMaxPayload + kFramedOverheadBytes, "frame size");
static_assert(kFramedSync0 != 0x53U && kFramedSync1 != 0x53U, "sync bytes must not look like a legacy header");

const FramedMessageInfo* framedMessageInfo(uint8_t type) {
    for (uint8_t i = 0; i < kFramedMessageCount; ++i) {
        if (uint8_t(kFramedMessages[i].type) == type) {
            return &kFramedMessages[i];
        }
    }
    return nullptr;
}

// ---------------------------------------------------------------------------------------------------------------
// Frames
// ---------------------------------------------------------------------------------------------------------------

namespace {

bool lengthValid(uint8_t type, uint8_t length) {
    if (length > kFramedMaxPayload) {
        return false;
    }
    const FramedMessageInfo* info = framedMessageInfo(type);
    return info == nullptr || (length >= info->minPayload && length <= info->maxPayload);
}

}  // namespace

uint16_t finishFrame(uint8_t type, uint16_t sequence, uint32_t timestampUs, uint8_t length, uint8_t* out) {
    out[0] = kFramedSync0;
    out[1] = kFramedSync1;
    out[2] = length;
    out[3] = type;
    putU16(out + 4, sequence);
    putU32(out + 6, timestampUs);
    const uint16_t crcAt = uint16_t(kFramedHeaderBytes + length);
    putU16(out + crcAt, crc16(out + 2, size_t(crcAt - 2U)));
    return uint16_t(crcAt + kFramedCrcBytes);
}

uint16_t encodeFrame(uint8_t type, uint16_t sequence, uint32_t timestampUs, const uint8_t* payload, uint8_t length,
                     uint8_t* out, uint16_t capacity) {
    if (out == nullptr || !lengthValid(type, length) || capacity < uint16_t(length + kFramedOverheadBytes) ||
        (payload == nullptr && length != 0)) {
        return 0;
    }
    for (uint8_t i = 0; i < length; ++i) {
        out[kFramedHeaderBytes + i] = payload[i];
    }
    return finishFrame(type, sequence, timestampUs, length, out);
}

// ---------------------------------------------------------------------------------------------------------------
// Decoder
// ---------------------------------------------------------------------------------------------------------------

FramedDecoder::FramedDecoder() { reset(); }

void FramedDecoder::reset() {
    m_counters = FramedCounters();
    m_offset = 0;
    m_head = 0;
    m_tail = 0;
    m_lastSequence = 0;
    m_haveSequence = false;
    m_discarding = false;
}

void FramedDecoder::compact() {
    const uint16_t n = buffered();
    for (uint16_t i = 0; i < n; ++i) {
        m_buf[i] = m_buf[m_head + i];
    }
    m_head = 0;
    m_tail = n;
}

uint16_t FramedDecoder::write(const uint8_t* data, uint16_t length) {
    if (uint32_t(m_tail) + length > kWindowBytes && m_head > 0) {
        compact();
    }
    const uint16_t room = uint16_t(kWindowBytes - m_tail);
    const uint16_t n = length < room ? length : room;
    for (uint16_t i = 0; i < n; ++i) {
        m_buf[m_tail + i] = data[i];
    }
    m_tail = uint16_t(m_tail + n);
    m_counters.bytes += n;
    return n;
}

void FramedDecoder::discard(uint16_t n) {
    m_head = uint16_t(m_head + n);
    m_offset += n;
    m_counters.discardedBytes += n;
    m_discarding = true;
}

bool FramedDecoder::next(FramedFrame& frame) {
    for (;;) {
        // Hunt for the first sync byte.
        uint16_t skip = 0;
        while (skip < buffered() && m_buf[m_head + skip] != kFramedSync0) {
            ++skip;
        }
        if (skip != 0) {
            discard(skip);
        }
        const uint16_t n = buffered();
        if (n < 2U) {
            return false;
        }
        const uint8_t* p = m_buf + m_head;
        if (p[1] != kFramedSync1) {
            discard(1);
            continue;
        }
        if (n < kFramedHeaderBytes) {
            return false;
        }
        const uint8_t length = p[2];
        const uint8_t type = p[3];
        if (!lengthValid(type, length)) {
            ++m_counters.headerErrors;
            discard(1);
            continue;
        }
        const uint16_t total = uint16_t(length + kFramedOverheadBytes);
        if (n < total) {
            return false;
        }
        const uint16_t crcAt = uint16_t(kFramedHeaderBytes + length);
        if (crc16(p + 2, size_t(crcAt - 2U)) != getU16(p + crcAt)) {
            ++m_counters.crcErrors;
            discard(1);
            continue;
        }

        frame.type = type;
        frame.length = length;
        frame.sequence = getU16(p + 4);
        frame.timestampUs = getU32(p + 6);
        frame.offset = m_offset;
        frame.payload = p + kFramedHeaderBytes;
        frame.bytes = p;
        if (m_discarding) {
            ++m_counters.resyncs;
            m_discarding = false;
        }
        if (m_haveSequence) {
            const uint16_t step = uint16_t(frame.sequence - uint16_t(m_lastSequence + 1U));
            if (step != 0 && step < 0x8000U) {
                ++m_counters.sequenceGaps;
                m_counters.lostFrames += step;
            } else if (step != 0) {
                ++m_counters.sequenceErrors;
            }
        }
        m_lastSequence = frame.sequence;
        m_haveSequence = true;
        if (framedMessageInfo(type) == nullptr) {
            ++m_counters.unknownTypes;
        }
        ++m_counters.frames;
        m_counters.frameBytes += total;
        m_head = uint16_t(m_head + total);
        m_offset += total;
        return true;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// Handshake
// ---------------------------------------------------------------------------------------------------------------

uint16_t encodeHelloFrame(uint16_t nonce, uint8_t* out, uint16_t capacity, uint16_t& usedNonce) {
    HelloMessage hello;
    hello.protocolVersion = kFramedProtocolVersion;
    uint16_t n = 0;
    // About 95 % of nonces give a frame without 0x53; the bound only guards the loop.
    for (uint16_t attempt = 0; attempt < 256U; ++attempt) {
        hello.nonce = uint16_t(nonce + attempt);
        n = encodeMessage(hello, 0, 0, out, capacity);
        if (n == 0) {
            return 0;
        }
        bool clean = true;
        for (uint16_t i = 0; i < n; ++i) {
            clean = clean && out[i] != 0x53U;
        }
        if (clean) {
            break;
        }
    }
    usedNonce = hello.nonce;
    return n;
}

void prepareHelloReply(const HelloMessage& request, HelloReplyMessage& reply) {
    reply.protocolVersion = kFramedProtocolVersion;
    reply.nonce = request.nonce;
    reply.schemaHash = kFramedSchemaHash;
}

FramedHandshake::FramedHandshake(const FramedHandshakeParams& params)
    : m_params(params), m_sentAtMs(0), m_nonce(0), m_nextNonce(0), m_attempts(0), m_state(FramedHandshakeState::Idle) {
    if (m_params.attempts < 1U) {
        m_params.attempts = 1;
    }
}

uint16_t FramedHandshake::sendHello(uint32_t nowMs, uint8_t* out, uint16_t capacity) {
    const uint16_t n = encodeHelloFrame(m_nextNonce, out, capacity, m_nonce);
    if (n != 0) {
        m_nextNonce = uint16_t(m_nonce + 1U);  // a late reply to an earlier attempt is not mistaken for this one
        m_sentAtMs = nowMs;
        ++m_attempts;
    }
    return n;
}

uint16_t FramedHandshake::start(uint32_t nowMs, uint16_t nonce, uint8_t* out, uint16_t capacity) {
    m_reply = HelloReplyMessage();
    m_attempts = 0;
    m_nextNonce = nonce;
    m_state = FramedHandshakeState::Idle;
    const uint16_t n = sendHello(nowMs, out, capacity);
    if (n != 0) {
        m_state = FramedHandshakeState::AwaitingReply;
    }
    return n;
}

bool FramedHandshake::onFrame(const FramedFrame& frame) {
    if (m_state != FramedHandshakeState::AwaitingReply) {
        return false;
    }
    HelloReplyMessage reply;
    if (!frame.decode(reply) || reply.nonce != m_nonce) {
        return false;
    }
    m_reply = reply;
    m_state = FramedHandshakeState::Framed;
    return true;
}

uint16_t FramedHandshake::poll(uint32_t nowMs, uint8_t* out, uint16_t capacity) {
    if (m_state != FramedHandshakeState::AwaitingReply || uint32_t(nowMs - m_sentAtMs) < m_params.replyTimeoutMs) {
        return 0;
    }
    if (m_attempts >= m_params.attempts) {
        m_state = FramedHandshakeState::Legacy;
        return 0;
    }
    return sendHello(nowMs, out, capacity);
}

// ---------------------------------------------------------------------------------------------------------------
// Timestamps
// ---------------------------------------------------------------------------------------------------------------

uint64_t TimestampUnwrapper::unwrap(uint32_t timestampUs) {
    if (!m_have) {
        m_have = true;
        m_last = timestampUs;
        return m_last;
    }
    const uint32_t step = uint32_t(timestampUs - uint32_t(m_last & 0xFFFFFFFFULL));
    if (step < 0x80000000UL) {
        m_last += step;
    } else {
        const uint32_t back = uint32_t(0UL - step);
        m_last = m_last > back ? m_last - back : 0U;  // older than the first timestamp: clamp at 0
    }
    return m_last;
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
