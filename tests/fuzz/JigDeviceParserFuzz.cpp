// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes into the jig's device-side parser (JigDeviceParser), as the firmware and the
// simulated jig receive them; byte 0 says how often the executor ends a run.
//
// Invariants checked on every input:
// 1. commandCount() ≤ 249; a SequenceLoaded event has 1..249 commands and leaves sequenceLoaded() true.
// 2. Every reply has bytes; the reply matches the event (Start for StartAccepted, …); StartAccepted makes the parser
//    run, and only a running parser discards.
// 3. A loaded sequence re-encoded by the host encoder (when it accepts it) parses back to the same commands with a
//    canonical end marker.
#include "ProtocolFuzzSupport.hpp"

#include "rimu/core/protocol/JigProtocol.hpp"

#include <cstdint>
#include <vector>

namespace {

namespace protocol = rimu::core::protocol;
namespace motion = rimu::core::motion;
using rimu::fuzz::require;

bool same(const motion::JigCommand& a, const motion::JigCommand& b) {
    return a.base.speed == b.base.speed && a.base.steps == b.base.steps && a.top.speed == b.top.speed &&
           a.top.steps == b.top.steps;
}

void checkReencode(const protocol::JigDeviceParser& p) {
    const uint16_t n = p.commandCount();
    std::vector<motion::JigCommand> c(n);
    for (uint16_t i = 0; i < n; ++i) {
        c[i] = p.command(i);
    }
    std::vector<uint8_t> bytes(protocol::kJigMaxSequenceBytes);
    const auto r = protocol::encodeJigSequence(c.data(), n, bytes.data(), uint16_t(bytes.size()));
    if (!r.ok()) {
        // The parser stops at the first base speed with high byte 0x80, so only a top speed of -32768 can collide.
        require(r.status == protocol::JigEncodeStatus::EndMarkerCollision);
        require(motion::isEndMarkerSpeed(c[r.commandIndex].top.speed));
        return;
    }
    require(r.length == protocol::jigSequenceBytes(n));
    protocol::JigDeviceParser again;
    protocol::JigDeviceResult last;
    for (uint16_t i = 0; i < r.length; ++i) {
        last = again.push(bytes[i]);
        require(i + 1 == r.length || last.event == protocol::JigDeviceEvent::None);
    }
    require(last.event == protocol::JigDeviceEvent::SequenceLoaded);
    require(again.commandCount() == n && again.endMarkerCanonical());
    for (uint16_t i = 0; i < n; ++i) {
        require(same(again.command(i), c[i]));
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size == 0) {
        return 0;
    }
    const size_t endEvery = 1u + data[0] % 64u;
    protocol::JigDeviceParser parser;
    for (size_t i = 1; i < size; ++i) {
        const bool wasRunning = parser.running();
        const auto r = parser.push(data[i]);
        uint8_t n = 0;
        const uint8_t* bytes = protocol::jigReplyBytes(r.reply, n);
        require((r.reply == protocol::JigReply::None) == (bytes == nullptr));
        require(r.reply == protocol::JigReply::None || n > 0);
        require(parser.commandCount() <= motion::kMaxCommands);
        switch (r.event) {
            case protocol::JigDeviceEvent::SequenceLoaded:
                require(parser.sequenceLoaded() && parser.commandCount() >= 1 && r.reply == protocol::JigReply::None);
                checkReencode(parser);
                break;
            case protocol::JigDeviceEvent::SequenceRejected:
                require(!parser.hasCommands());
                require(r.reply == protocol::JigReply::TooManyCommands || r.reply == protocol::JigReply::EmptySequence);
                require((r.reply == protocol::JigReply::EmptySequence) == (parser.rejectedCount() == 0));
                break;
            case protocol::JigDeviceEvent::StartAccepted:
                require(parser.running() && parser.commandCount() >= 1 && r.reply == protocol::JigReply::Start);
                break;
            case protocol::JigDeviceEvent::StartWithoutSequence:
                require(r.reply == protocol::JigReply::NotLoaded && !parser.running());
                break;
            case protocol::JigDeviceEvent::HeaderError:
                require(r.reply == protocol::JigReply::HeaderError);
                break;
            case protocol::JigDeviceEvent::Discarded:
                require(wasRunning && r.reply == protocol::JigReply::None);
                break;
            case protocol::JigDeviceEvent::None:
                require(r.reply == protocol::JigReply::None);
                break;
        }
        require(r.event == protocol::JigDeviceEvent::Discarded || !wasRunning);
        if (parser.running() && i % endEvery == 0) {
            parser.endRun();
            require(!parser.hasCommands());
        }
    }
    return 0;
}
