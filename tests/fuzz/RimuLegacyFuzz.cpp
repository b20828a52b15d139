// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes into the RIMU legacy stream decoder (RimuStreamDecoder) of any streaming
// action, fed in chunks; byte 0 selects the action, byte 1 the chunk size (ProtocolFuzzSupport.hpp).
//
// Invariants checked on every input:
// 1. counters: bytes = packetBytes + discardedBytes + buffered() after every call; resyncs ≤ slips;
//    implausiblePackets ≤ packets; at the end everything is delivered or discarded (buffered() = 0) and the
//    bytes discarded equal the slips' discarded bytes plus the incomplete tail.
// 2. samples: indices strictly increase, offsets increase by at least the previous packet, every packet lies
//    inside the input, its fields are those of a packet of the action's cycle, and re-encoding the sample gives
//    exactly the input bytes at its offset.
// 3. slips: offset ≤ resumeOffset = offset + discardedBytes; a LostSync discards nothing.
#include "ProtocolFuzzSupport.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cstdint>
#include <cstring>

namespace {

namespace protocol = rimu::core::protocol;
using rimu::fuzz::require;

struct State {
    const uint8_t* stream = nullptr;
    size_t size = 0;
    const protocol::RimuStreamLayout* layout = nullptr;
    bool haveSample = false;
    uint32_t lastIndex = 0;
    uint32_t nextOffset = 0;
    uint32_t slipDiscarded = 0;
};

void check(State& st, const protocol::RimuStreamItem& item) {
    if (item.kind != protocol::RimuStreamItemKind::Sample) {
        const auto& s = item.slip;
        require(s.offset <= s.resumeOffset && s.resumeOffset == s.offset + s.discardedBytes);
        require(item.kind == protocol::RimuStreamItemKind::Slip || s.discardedBytes == 0);
        require(s.offset >= st.nextOffset && s.resumeOffset <= st.size);
        st.slipDiscarded += s.discardedBytes;
        st.nextOffset = s.resumeOffset;
        return;
    }
    const auto& s = item.sample;
    require(!st.haveSample || s.index > st.lastIndex);
    require(s.offset >= st.nextOffset && uint64_t(s.offset) + s.packetBytes <= st.size);
    bool matched = false;
    for (uint8_t i = 0; i < st.layout->cycleLength && !matched; ++i) {
        const protocol::RimuPacket p = st.layout->cycle[i];
        const auto& l = protocol::rimuPacketLayout(p);
        uint16_t fields = 0;
        for (uint8_t f = 0; f < l.fieldCount; ++f) {
            fields = uint16_t(fields | protocol::rimuFieldBit(l.fields[f]));
        }
        if (l.bytes == s.packetBytes && fields == s.fields) {
            uint8_t out[protocol::kRimuMaxPacketBytes];
            require(protocol::encodeRimuPacket(p, s, out) == l.bytes);
            require(std::memcmp(out, st.stream + s.offset, l.bytes) == 0);
            matched = true;
        }
    }
    require(matched);
    require(((s.flags & protocol::kRimuSampleImplausible) != 0) == (s.failedChecks != 0));
    st.haveSample = true;
    st.lastIndex = s.index;
    st.nextOffset = s.offset + s.packetBytes;
}

void checkCounters(const protocol::RimuStreamDecoder& d) {
    const auto& c = d.counters();
    require(c.bytes == c.packetBytes + c.discardedBytes + d.buffered());
    require(c.resyncs <= c.slips && c.implausiblePackets <= c.packets);
    require(d.buffered() <= protocol::RimuStreamDecoder::kWindowBytes);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size < 2) {
        return 0;
    }
    const uint8_t action = rimu::fuzz::kStreamingActions[data[0] % rimu::fuzz::kStreamingActionCount];
    const size_t chunk = rimu::fuzz::chunkOf(data[1]);
    State st;
    st.stream = data + 2;
    st.size = size - 2;
    protocol::RimuStreamDecoder d(action);
    st.layout = d.layout();
    require(st.layout != nullptr);
    auto sink = [&](const protocol::RimuStreamItem& item) { check(st, item); };
    for (size_t at = 0; at < st.size; at += chunk) {
        d.feed(st.stream + at, st.size - at < chunk ? st.size - at : chunk, sink);
        checkCounters(d);
    }
    d.finish();
    protocol::RimuStreamItem item;
    while (d.next(item)) {
        check(st, item);
        checkCounters(d);
    }
    checkCounters(d);
    require(d.buffered() == 0 && d.counters().bytes == st.size);
    // Discarded = skipped by slips + the incomplete tail (after the last delivered or skipped byte).
    require(d.counters().discardedBytes == st.slipDiscarded + (st.size - st.nextOffset));
    return 0;
}
