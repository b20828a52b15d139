// SPDX-License-Identifier: Apache-2.0
#include "rimu/core/protocol/JigProtocol.hpp"

#include "rimu/core/protocol/WireBytes.hpp"

namespace rimu {
namespace core {
namespace protocol {

// The end-marker tests must hold whatever the width of int (this file is also built for the ATmega2560).
static_assert(toInt16(0x8000U) == motion::kEndMarkerSpeed, "0x8000 on the wire is -32768");
static_assert(motion::isEndMarkerSpeed(toInt16(0x8000U)), "end marker speed must be recognised");
static_assert(!motion::isEndMarkerSpeed(toInt16(0x80FFU)), "only -32768 ends a motor's list in the executor");
static_assert(motion::isEndMarkerBaseSpeed(toInt16(0x80FFU)), "any high byte 0x80 ends the parsed list");

namespace {

constexpr uint16_t kBufferCommands = motion::kMaxCommands;

// The end marker as the parser sees it, byte by byte.
constexpr uint8_t kMarker[kJigEndMarkerBytes] = {0x00U, 0x80U, 0x00U, 0x00U, 0x00U, 0x80U, 0x00U, 0x00U};

// Reply texts. None of them contains, after its first byte, a byte that starts a reply ('S', 'N', 'E' or the first
// letter of a text): JigReplyDecoder relies on it to resynchronise with one byte of look-back.
const char kTextHeaderError[] = "Header errado\r\n";
const char kTextNotLoaded[] = "Comandos nao enviados\r\n";
const char kTextTooMany[] = "Comandos demais\r\n";
const char kTextEmpty[] = "Lista vazia\r\n";
const char kTextBaseLimit[] = "Base no limite\r\n";
const uint8_t kByteStart = kJigReplyStart;
const uint8_t kByteNext = kJigReplyNext;
const uint8_t kByteEnd = kJigReplyEnd;

struct ReplyText {
    const char* text;
    uint8_t length;
    JigReply kind;
};

constexpr uint8_t kTextCount = 5;
const ReplyText kTexts[kTextCount] = {
    {kTextHeaderError, uint8_t(sizeof(kTextHeaderError) - 1U), JigReply::HeaderError},
    {kTextNotLoaded, uint8_t(sizeof(kTextNotLoaded) - 1U), JigReply::NotLoaded},
    {kTextTooMany, uint8_t(sizeof(kTextTooMany) - 1U), JigReply::TooManyCommands},
    {kTextEmpty, uint8_t(sizeof(kTextEmpty) - 1U), JigReply::EmptySequence},
    {kTextBaseLimit, uint8_t(sizeof(kTextBaseLimit) - 1U), JigReply::BaseLimit},
};

const uint8_t* asBytes(const char* text) { return reinterpret_cast<const uint8_t*>(text); }

bool collides(const motion::JigCommand& c) {
    return motion::isEndMarkerBaseSpeed(c.base.speed) || motion::isEndMarkerSpeed(c.top.speed);
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Encoder
// ---------------------------------------------------------------------------------------------------------------

JigEncodeResult encodeJigSequence(const motion::JigCommand* commands, uint16_t count, uint8_t* out, uint16_t capacity) {
    JigEncodeResult result;
    if (count == 0 || commands == nullptr) {
        result.status = JigEncodeStatus::Empty;
        return result;
    }
    if (count > motion::kMaxCommands) {
        result.status = JigEncodeStatus::TooManyCommands;
        return result;
    }
    for (uint16_t i = 0; i < count; ++i) {
        if (collides(commands[i])) {
            result.status = JigEncodeStatus::EndMarkerCollision;
            result.commandIndex = i;
            return result;
        }
    }
    const uint32_t needed = jigSequenceBytes(count);
    if (out == nullptr || uint32_t(capacity) < needed) {
        result.status = JigEncodeStatus::BufferTooSmall;
        return result;
    }
    out[0] = kJigHeader;
    out[1] = kJigHeaderLoad;
    uint8_t* p = out + kJigHeaderBytes;
    for (uint16_t i = 0; i < count; ++i) {
        motion::encodeCommand(commands[i], p);
        p += motion::kCommandBytes;
    }
    motion::encodeCommand(motion::endMarker(), p);
    result.length = uint16_t(needed);
    return result;
}

uint8_t encodeJigStart(uint8_t* out, uint16_t capacity) {
    if (out == nullptr || capacity < kJigHeaderBytes) {
        return 0;
    }
    out[0] = kJigHeader;
    out[1] = kJigHeaderStart;
    return kJigHeaderBytes;
}

const uint8_t* jigReplyBytes(JigReply reply, uint8_t& length) {
    length = 1;
    switch (reply) {
        case JigReply::Start:
            return &kByteStart;
        case JigReply::Next:
            return &kByteNext;
        case JigReply::End:
            return &kByteEnd;
        case JigReply::HeaderError:
        case JigReply::NotLoaded:
        case JigReply::TooManyCommands:
        case JigReply::EmptySequence:
        case JigReply::BaseLimit:
            for (uint8_t i = 0; i < kTextCount; ++i) {
                if (kTexts[i].kind == reply) {
                    length = kTexts[i].length;
                    return asBytes(kTexts[i].text);
                }
            }
            break;
        case JigReply::None:
        case JigReply::Unrecognised:
            break;
    }
    length = 0;
    return nullptr;
}

// ---------------------------------------------------------------------------------------------------------------
// Reply decoder
// ---------------------------------------------------------------------------------------------------------------

JigReplyDecoder::JigReplyDecoder() { reset(); }

void JigReplyDecoder::reset() {
    m_counters = JigReplyCounters();
    m_textOffset = 0;
    m_matched = 0;
    m_candidates = 0;
}

void JigReplyDecoder::count(const JigReplyEvent& e) {
    switch (e.kind) {
        case JigReply::Start:
            ++m_counters.starts;
            break;
        case JigReply::Next:
            ++m_counters.nexts;
            break;
        case JigReply::End:
            ++m_counters.ends;
            break;
        case JigReply::Unrecognised:
            ++m_counters.unrecognised;
            m_counters.unrecognisedBytes += e.length;
            break;
        case JigReply::HeaderError:
        case JigReply::NotLoaded:
        case JigReply::TooManyCommands:
        case JigReply::EmptySequence:
        case JigReply::BaseLimit:
            ++m_counters.texts;
            break;
        case JigReply::None:
            break;
    }
}

uint8_t JigReplyDecoder::decodeFresh(uint8_t byte, uint32_t offset, JigReplyEvent* events) {
    JigReplyEvent e;
    e.offset = offset;
    e.length = 1;
    if (byte == kJigReplyStart) {
        e.kind = JigReply::Start;
    } else if (byte == kJigReplyNext) {
        e.kind = JigReply::Next;
    } else if (byte == kJigReplyEnd) {
        e.kind = JigReply::End;
    } else {
        uint8_t candidates = 0;
        for (uint8_t i = 0; i < kTextCount; ++i) {
            if (asBytes(kTexts[i].text)[0] == byte) {
                candidates = uint8_t(candidates | (1U << i));
            }
        }
        if (candidates != 0) {  // every text is longer than one byte: wait for the rest
            m_candidates = candidates;
            m_matched = 1;
            m_textOffset = offset;
            return 0;
        }
        e.kind = JigReply::Unrecognised;
    }
    events[0] = e;
    count(e);
    return 1;
}

uint8_t JigReplyDecoder::push(uint8_t byte, JigReplyEvent* events) {
    const uint32_t offset = m_counters.bytes;
    ++m_counters.bytes;
    if (m_matched == 0) {
        return decodeFresh(byte, offset, events);
    }
    uint8_t still = 0;
    for (uint8_t i = 0; i < kTextCount; ++i) {
        if ((m_candidates & (1U << i)) != 0 && kTexts[i].length > m_matched &&
            asBytes(kTexts[i].text)[m_matched] == byte) {
            still = uint8_t(still | (1U << i));
        }
    }
    if (still != 0) {
        ++m_matched;
        m_candidates = still;
        for (uint8_t i = 0; i < kTextCount; ++i) {
            if ((still & (1U << i)) != 0 && kTexts[i].length == m_matched) {
                JigReplyEvent e;
                e.kind = kTexts[i].kind;
                e.offset = m_textOffset;
                e.length = m_matched;
                m_matched = 0;
                m_candidates = 0;
                events[0] = e;
                count(e);
                return 1;
            }
        }
        return 0;
    }
    // The pending bytes are not a text. None of them can start a reply (see kTexts), so only this byte is decoded
    // again.
    const uint8_t n = flush(events);
    return uint8_t(n + decodeFresh(byte, offset, events + n));
}

uint8_t JigReplyDecoder::flush(JigReplyEvent* events) {
    if (m_matched == 0) {
        return 0;
    }
    JigReplyEvent e;
    e.kind = JigReply::Unrecognised;
    e.offset = m_textOffset;
    e.length = m_matched;
    m_matched = 0;
    m_candidates = 0;
    events[0] = e;
    count(e);
    return 1;
}

// ---------------------------------------------------------------------------------------------------------------
// Device parser
// ---------------------------------------------------------------------------------------------------------------

JigDeviceParser::JigDeviceParser() { reset(); }

void JigDeviceParser::reset() {
    for (uint16_t i = 0; i < uint16_t(sizeof(m_buffer)); ++i) {
        m_buffer[i] = 0;
    }
    m_commands = 0;
    m_count = 0;
    m_rejectedCount = 0;
    m_stage = JigParserStage::WaitHeader;
    m_phase = 0;
    m_markerSeen = 0;
    m_previous = 0;
    m_markerCanonical = false;
    m_loaded = false;
    m_running = false;
}

void JigDeviceParser::endRun() {
    m_running = false;
    m_loaded = false;
}

motion::JigCommand JigDeviceParser::command(uint16_t index) const {
    if (index >= commandCount()) {
        return motion::endMarker();
    }
    return motion::decodeCommand(m_buffer + uint16_t(index * motion::kCommandBytes));
}

JigDeviceResult JigDeviceParser::push(uint8_t byte) {
    JigDeviceResult r;
    if (m_running) {
        r.event = JigDeviceEvent::Discarded;
        return r;
    }
    switch (m_stage) {
        case JigParserStage::WaitHeader:
            if (byte == kJigHeader) {
                m_stage = JigParserStage::WaitSecond;
            } else {
                r.event = JigDeviceEvent::HeaderError;
                r.reply = JigReply::HeaderError;
            }
            break;
        case JigParserStage::WaitSecond:
            m_stage = JigParserStage::WaitHeader;
            if (byte == kJigHeaderLoad) {
                // The buffer is about to be overwritten: whatever was loaded is gone.
                m_stage = JigParserStage::Receiving;
                m_loaded = false;
                m_commands = 0;
                m_phase = 0;
                m_markerSeen = 0;
            } else if (byte == kJigHeaderStart) {
                if (m_loaded) {
                    m_loaded = false;
                    m_running = true;
                    r.event = JigDeviceEvent::StartAccepted;
                    r.reply = JigReply::Start;
                } else {
                    r.event = JigDeviceEvent::StartWithoutSequence;
                    r.reply = JigReply::NotLoaded;
                }
            } else {
                r.event = JigDeviceEvent::HeaderError;
                r.reply = JigReply::HeaderError;
            }
            break;
        case JigParserStage::Receiving:
            r = receive(byte);
            break;
    }
    m_previous = byte;
    return r;
}

JigDeviceResult JigDeviceParser::receive(uint8_t byte) {
    JigDeviceResult r;
    if (m_markerSeen == 0) {
        if (m_phase == 1U && byte == kJigEndMarkerHighByte) {
            // The firmware's test: a base speed whose high byte is 0x80 starts the end marker.
            m_markerSeen = 2;
            m_markerCanonical = m_previous == kMarker[0];
        } else if (m_commands < kBufferCommands) {
            m_buffer[uint16_t(m_commands * motion::kCommandBytes + m_phase)] = byte;
        }
        // (bytes of command 250 and later are counted but not stored: the buffer is never overrun)
    } else {
        if (byte != kMarker[m_markerSeen]) {
            m_markerCanonical = false;
        }
        ++m_markerSeen;
        if (m_markerSeen == kJigEndMarkerBytes) {
            m_stage = JigParserStage::WaitHeader;
            m_markerSeen = 0;
            m_phase = 0;
            if (m_commands == 0) {
                m_rejectedCount = 0;
                r.event = JigDeviceEvent::SequenceRejected;
                r.reply = JigReply::EmptySequence;
            } else if (m_commands > motion::kMaxCommands) {
                m_rejectedCount = m_commands;
                r.event = JigDeviceEvent::SequenceRejected;
                r.reply = JigReply::TooManyCommands;
            } else {
                m_count = m_commands;
                m_loaded = true;
                r.event = JigDeviceEvent::SequenceLoaded;
            }
            return r;
        }
    }
    m_phase = uint8_t((m_phase + 1U) & 7U);
    if (m_phase == 0 && m_markerSeen == 0 && m_commands < 65535U) {
        ++m_commands;
    }
    return r;
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
