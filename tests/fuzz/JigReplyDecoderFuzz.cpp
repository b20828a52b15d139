// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes into the host-side jig reply decoder (JigReplyDecoder).
//
// Invariants checked on every input:
// 1. Events tile the stream: each starts where the previous one ended, has 1..23 bytes and a kind other than
//    None; counters().bytes = covered bytes + pendingBytes() after every byte, and pendingBytes() = 0 after flush.
// 2. A recognised reply's bytes are exactly jigReplyBytes() of its kind.
// 3. The events do not depend on how the stream is cut: decoding a copy of the state from byte `split` gives the
//    same events.
#include "ProtocolFuzzSupport.hpp"

#include "rimu/core/protocol/JigProtocol.hpp"

#include <cstdint>
#include <cstring>
#include <vector>

namespace {

namespace protocol = rimu::core::protocol;
using rimu::fuzz::require;

std::vector<protocol::JigReplyEvent> run(protocol::JigReplyDecoder& d, const uint8_t* data, size_t size,
                                         uint32_t& covered, const uint8_t* stream) {
    std::vector<protocol::JigReplyEvent> out;
    protocol::JigReplyEvent ev[protocol::JigReplyDecoder::kMaxEventsPerByte];
    for (size_t i = 0; i < size; ++i) {
        const uint8_t n = d.push(data[i], ev);
        require(n <= protocol::JigReplyDecoder::kMaxEventsPerByte);
        for (uint8_t k = 0; k < n; ++k) {
            const auto& e = ev[k];
            require(e.kind != protocol::JigReply::None);
            require(e.offset == covered && e.length >= 1 && e.length <= 23);
            if (e.kind != protocol::JigReply::Unrecognised) {
                uint8_t len = 0;
                const uint8_t* bytes = protocol::jigReplyBytes(e.kind, len);
                require(len == e.length && std::memcmp(bytes, stream + e.offset, len) == 0);
            }
            covered += e.length;
            out.push_back(e);
        }
        require(d.counters().bytes == covered + d.pendingBytes());
    }
    return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) {
        return 0;
    }
    const size_t split = data[0] % size;
    const uint8_t* stream = data + 1;
    const size_t n = size - 1;
    protocol::JigReplyDecoder whole;
    uint32_t covered = 0;
    auto events = run(whole, stream, n, covered, stream);
    protocol::JigReplyEvent ev[1];
    if (whole.flush(ev) == 1) {
        require(ev[0].kind == protocol::JigReply::Unrecognised && ev[0].offset == covered);
        covered += ev[0].length;
    }
    require(whole.pendingBytes() == 0 && covered == n);

    protocol::JigReplyDecoder first;
    uint32_t c2 = 0;
    const size_t cut = split < n ? split : n;
    auto a = run(first, stream, cut, c2, stream);
    protocol::JigReplyDecoder second = first;
    auto b = run(second, stream + cut, n - cut, c2, stream);
    a.insert(a.end(), b.begin(), b.end());
    require(a.size() == events.size());
    for (size_t i = 0; i < a.size(); ++i) {
        require(a[i].kind == events[i].kind && a[i].offset == events[i].offset && a[i].length == events[i].length);
    }
    return 0;
}
