// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ProtocolDecoders.hpp
/// The core/protocol decoders as DeviceLink decoder stages: each received chunk goes through the core decoder on the
/// link's worker thread, and every item carries the chunk's receive time.

#include "devices/link/StreamDecoder.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cstdint>

namespace rimu::devices {

/// @brief A decoded item of the legacy RIMU stream (a sample, a slip or a loss of sync) and when its last byte came.
struct RimuLegacyItem {
    std::int64_t rxNs = 0;                ///< receive time of the chunk that completed it (steadyClockNs(), ns)
    core::protocol::RimuStreamItem item;  ///< the core decoder's item
};

/// @brief The legacy RIMU stream of one action code through core's slip-detecting decoder.
class RimuLegacyStreamDecoder final : public BasicStreamDecoder<RimuLegacyItem> {
public:
    /// @param action streaming action code (0xA0–0xAA, 0xC0, 0xC1)
    /// @param params plausibility thresholds
    explicit RimuLegacyStreamDecoder(std::uint8_t action, const core::protocol::RimuPlausibilityParams& params = {});
    void restart() override;
    void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) override;
    DecoderCounters counters() const override;

private:
    std::uint8_t m_action;
    core::protocol::RimuPlausibilityParams m_params;
    core::protocol::RimuStreamDecoder m_decoder;
    DecoderCounters m_previous;  // counters of the connections before the last restart
};

/// @brief A reply of the jig and when it was received.
struct JigReplyItem {
    std::int64_t rxNs = 0;                ///< receive time (steadyClockNs(), ns)
    core::protocol::JigReplyEvent event;  ///< which reply, its stream offset and length
};

/// @brief The jig's replies ('S', 'N', 'E', error texts) through core's reply decoder.
class JigReplyStreamDecoder final : public BasicStreamDecoder<JigReplyItem> {
public:
    JigReplyStreamDecoder();
    void restart() override;
    void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) override;
    DecoderCounters counters() const override;

private:
    core::protocol::JigReplyDecoder m_decoder;
    DecoderCounters m_previous;
};

/// @brief A short text for a jig reply kind ("S", "N", "E", "Header errado", ...); untranslated protocol words.
const char* jigReplyName(core::protocol::JigReply reply);

}  // namespace rimu::devices
