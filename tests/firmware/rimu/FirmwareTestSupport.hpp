// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file FirmwareTestSupport.hpp
/// What the RIMU firmware tests share: a host firmware with its UART captured in process, the legacy command, and
/// the decoders of the app (legacy) and of core (framed).

#include "board/host/HostBoard.hpp"
#include "devices/link/ProtocolDecoders.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cmath>
#include <cstdint>
#include <memory>
#include <vector>

namespace rimu::firmware::test {

namespace proto = core::protocol;
namespace sim = devices::sim;

/// @brief A moving board: the jig's base at 40 °/s, the top swinging ±60° with a 5 s period (so every axis of every
/// sensor changes and a swapped field or byte shows).
inline sim::JigMotionState movingJig(double t) {
    constexpr double kPi = 3.14159265358979323846;
    sim::JigMotionState s;
    s.baseDeg = 40.0 * t;
    s.baseRateDps = 40.0;
    s.topDeg = 60.0 * std::sin(2.0 * kPi * t / 5.0);
    s.topRateDps = 60.0 * 2.0 * kPi / 5.0 * std::cos(2.0 * kPi * t / 5.0);
    s.baseSteps = s.baseDeg / 360.0 * 3200.0;
    s.topSteps = s.topDeg / 360.0 * 3200.0;
    s.driversEnabled = true;
    return s;
}

/// @brief Bytes the firmware sent, with the time each chunk's last byte left.
struct Capture {
    std::vector<std::uint8_t> bytes;
    std::vector<std::pair<std::size_t, std::uint64_t>> chunks;  ///< (end offset, time ns)
    void clear() {
        bytes.clear();
        chunks.clear();
    }
};

/// @brief A powered-up host firmware whose UART output lands in `capture`.
struct Rig {
    std::unique_ptr<host::HostFirmware> fw;
    Capture capture;

    explicit Rig(const host::HostBoardParams& board = host::HostBoardParams(), const RimuAppConfig& config = {},
                 sim::MotionSource motion = movingJig) {
        fw = std::make_unique<host::HostFirmware>(board, config, std::move(motion));
        fw->board().setTxSink([this](const std::uint8_t* d, std::size_t n, std::uint64_t t) {
            capture.bytes.insert(capture.bytes.end(), d, d + n);
            capture.chunks.emplace_back(capture.bytes.size(), t);
        });
        fw->powerUp();
    }
    /// Sends the legacy command `53 AC action T_hi T_lo`.
    void command(std::uint8_t action, std::uint16_t seconds) {
        std::uint8_t c[proto::kRimuCommandBytes];
        proto::encodeRimuCommand(proto::RimuCommand{action, seconds}, c);
        fw->hostWrite(c, sizeof c);
    }
    /// Sends a framed message from the host.
    template <typename Message>
    void frame(const Message& m, std::uint16_t sequence = 0) {
        std::uint8_t buf[proto::kFramedMaxFrameBytes];
        const std::uint16_t n = proto::encodeMessage(m, sequence, 0, buf, sizeof buf);
        fw->hostWrite(buf, n);
    }
    void run(double seconds) { fw->runFor(seconds); }
};

/// @brief The app's legacy stream decoder over `bytes`: its items (samples, slips).
inline std::vector<proto::RimuStreamItem> decodeLegacy(std::uint8_t action, const std::vector<std::uint8_t>& bytes) {
    devices::RimuLegacyStreamDecoder decoder(action);
    decoder.feed(bytes.data(), bytes.size(), 0);
    std::vector<proto::RimuStreamItem> out;
    std::unique_ptr<devices::DecodedItems> items = decoder.takeItems();
    if (const auto* v = dynamic_cast<const devices::DecodedVector<devices::RimuLegacyItem>*>(items.get())) {
        for (const devices::RimuLegacyItem& i : v->items) {
            out.push_back(i.item);
        }
    }
    return out;
}

/// @brief A decoded frame with its payload copied.
struct Frame {
    std::uint8_t type = 0;
    std::uint16_t sequence = 0;
    std::uint32_t timestampUs = 0;
    std::vector<std::uint8_t> payload;
    template <typename Message>
    bool decode(Message& m) const {
        return type == Message::kTypeId &&
               proto::decodePayload(payload.data(), static_cast<std::uint8_t>(payload.size()), m);
    }
};

/// @brief Every frame of `bytes` (core's framed decoder), and its counters.
inline std::vector<Frame> decodeFrames(const std::vector<std::uint8_t>& bytes,
                                       proto::FramedCounters* counters = nullptr) {
    proto::FramedDecoder decoder;
    std::vector<Frame> out;
    decoder.feed(bytes.data(), bytes.size(), [&](const proto::FramedFrame& f) {
        out.push_back(
            Frame{f.type, f.sequence, f.timestampUs, std::vector<std::uint8_t>(f.payload, f.payload + f.length)});
    });
    if (counters != nullptr) {
        *counters = decoder.counters();
    }
    return out;
}

/// @brief Frames of one type.
inline std::vector<Frame> ofType(const std::vector<Frame>& frames, proto::FramedType type) {
    std::vector<Frame> out;
    for (const Frame& f : frames) {
        if (f.type == static_cast<std::uint8_t>(type)) {
            out.push_back(f);
        }
    }
    return out;
}

}  // namespace rimu::firmware::test
