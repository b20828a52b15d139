// SPDX-License-Identifier: Apache-2.0
#include "devices/link/ProtocolDecoders.hpp"

#include <algorithm>

namespace rimu::devices {

namespace cp = core::protocol;

namespace {

DecoderCounters operator+(const DecoderCounters& a, const DecoderCounters& b) {
    DecoderCounters s;
    s.bytes = a.bytes + b.bytes;
    s.frames = a.frames + b.frames;
    s.errors = a.errors + b.errors;
    s.resyncs = a.resyncs + b.resyncs;
    s.gaps = a.gaps + b.gaps;
    s.skippedBytes = a.skippedBytes + b.skippedBytes;
    return s;
}

}  // namespace

RimuLegacyStreamDecoder::RimuLegacyStreamDecoder(std::uint8_t action, const cp::RimuPlausibilityParams& params)
    : m_action(action), m_params(params), m_decoder(action, params) {}

void RimuLegacyStreamDecoder::restart() {
    m_previous = counters();
    m_decoder.reset(m_action, m_params);
}

void RimuLegacyStreamDecoder::feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) {
    m_decoder.feed(data, size, [&](const cp::RimuStreamItem& item) { emitItem(RimuLegacyItem{rxNs, item}); });
}

DecoderCounters RimuLegacyStreamDecoder::counters() const {
    const cp::RimuStreamCounters& c = m_decoder.counters();
    DecoderCounters d;
    d.bytes = c.bytes;
    d.frames = c.packets;
    d.errors = c.implausiblePackets;
    d.resyncs = c.resyncs;
    d.gaps = c.lostSamples;
    d.skippedBytes = c.discardedBytes;
    return m_previous + d;
}

JigReplyStreamDecoder::JigReplyStreamDecoder() = default;

void JigReplyStreamDecoder::restart() {
    m_previous = counters();
    m_decoder.reset();
}

void JigReplyStreamDecoder::feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) {
    cp::JigReplyEvent events[cp::JigReplyDecoder::kMaxEventsPerByte];
    for (std::size_t i = 0; i < size; ++i) {
        const std::uint8_t n = m_decoder.push(data[i], events);
        for (std::uint8_t k = 0; k < n; ++k) {
            emitItem(JigReplyItem{rxNs, events[k]});
        }
    }
}

DecoderCounters JigReplyStreamDecoder::counters() const {
    const cp::JigReplyCounters& c = m_decoder.counters();
    DecoderCounters d;
    d.bytes = c.bytes;
    d.frames = c.starts + c.nexts + c.ends + c.texts;
    d.errors = c.unrecognised;
    d.skippedBytes = c.unrecognisedBytes;
    return m_previous + d;
}

const char* jigReplyName(cp::JigReply reply) {
    switch (reply) {
        case cp::JigReply::Start:
            return "S";
        case cp::JigReply::Next:
            return "N";
        case cp::JigReply::End:
            return "E";
        case cp::JigReply::HeaderError:
            return "Header errado";
        case cp::JigReply::NotLoaded:
            return "Comandos nao enviados";
        case cp::JigReply::TooManyCommands:
            return "Comandos demais";
        case cp::JigReply::EmptySequence:
            return "Lista vazia";
        case cp::JigReply::BaseLimit:
            return "Base no limite";
        case cp::JigReply::Unrecognised:
            return "unrecognised bytes";
        case cp::JigReply::None:
            break;
    }
    return "";
}

}  // namespace rimu::devices
