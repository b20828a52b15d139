// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes into the framed-protocol decoder (FramedDecoder), fed in chunks (byte 0 selects
// the chunk size), every frame also offered to the handshake.
//
// Invariants checked on every input:
// 1. counters: bytes = frameBytes + discardedBytes + buffered() after every call; frames counted = frames seen.
// 2. frames: payload length ≤ 64, frameBytes() = length + 12, the frame bytes are the input bytes at its offset,
//    frames do not overlap and come in stream order.
// 3. Re-encoding a decoded frame (encodeFrame with its type, sequence, timestamp and payload) gives the same bytes;
//    for a type of the table, the payload decodes and re-encodes to the same payload bytes.
#include "ProtocolFuzzSupport.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"

#include <cstdint>
#include <cstring>

namespace {

namespace protocol = rimu::core::protocol;
using rimu::fuzz::require;
using namespace rimu::core::protocol;

template <typename Message>
void reencodePayload(const protocol::FramedFrame& f) {
    Message m;
    require(f.decode(m));
    uint8_t out[protocol::kFramedMaxPayload];
    require(encodePayload(m, out) == f.length);
    require(std::memcmp(out, f.payload, f.length) == 0);
}

void checkPayload(const protocol::FramedFrame& f) {
    switch (f.type) {
#define RIMU_FUZZ_CASE(Name, id, dir, doc) \
    case id:                               \
        reencodePayload<Name##Message>(f); \
        break;
        RIMU_FRAMED_MESSAGES(RIMU_FUZZ_CASE)
#undef RIMU_FUZZ_CASE
        default:
            require(protocol::framedMessageInfo(f.type) == nullptr);
            break;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) {
        return 0;
    }
    const size_t chunk = rimu::fuzz::chunkOf(data[0]);
    const uint8_t* stream = data + 1;
    const size_t n = size - 1;
    protocol::FramedDecoder d;
    protocol::FramedHandshake handshake;
    uint8_t hello[32];
    handshake.start(0, 1, hello, sizeof(hello));
    uint64_t end = 0;
    uint32_t frames = 0;
    auto sink = [&](const protocol::FramedFrame& f) {
        require(f.length <= protocol::kFramedMaxPayload && f.frameBytes() == f.length + 12u);
        require(f.offset >= end && uint64_t(f.offset) + f.frameBytes() <= n);
        require(std::memcmp(f.bytes, stream + f.offset, f.frameBytes()) == 0);
        require(f.payload == f.bytes + protocol::kFramedHeaderBytes);
        uint8_t again[protocol::kFramedMaxFrameBytes];
        require(protocol::encodeFrame(f.type, f.sequence, f.timestampUs, f.payload, f.length, again, sizeof(again)) ==
                f.frameBytes());
        require(std::memcmp(again, f.bytes, f.frameBytes()) == 0);
        checkPayload(f);
        handshake.onFrame(f);
        end = uint64_t(f.offset) + f.frameBytes();
        ++frames;
    };
    for (size_t at = 0; at < n; at += chunk) {
        d.feed(stream + at, n - at < chunk ? n - at : chunk, sink);
        const auto& c = d.counters();
        require(c.bytes == c.frameBytes + c.discardedBytes + d.buffered());
        require(c.frames == frames && c.resyncs <= c.frames && c.unknownTypes <= c.frames);
        require(d.buffered() <= protocol::FramedDecoder::kWindowBytes);
    }
    require(d.counters().bytes == n);
    return 0;
}
