// SPDX-License-Identifier: Apache-2.0
// Shared by the protocol fuzz targets and the corpus generator: the input formats and an invariant check that
// aborts (libFuzzer reports an abort as a crash, with the input).
#pragma once

#include <cstdint>
#include <cstdlib>

namespace rimu::fuzz {

/// Aborts when `ok` is false.
inline void require(bool ok) {
    if (!ok) {
        std::abort();
    }
}

/// RimuLegacyFuzz input: byte 0 selects the action (index into kStreamingActions, modulo), byte 1 the chunk size
/// (1 + byte % 97), the rest is the stream.
inline constexpr uint8_t kStreamingActions[] = {0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6,
                                                0xA7, 0xA8, 0xA9, 0xAA, 0xC0, 0xC1};
inline constexpr size_t kStreamingActionCount = sizeof(kStreamingActions);

/// FramedDecoderFuzz and JigReplyDecoderFuzz inputs: byte 0 selects the chunk size (1 + byte % 97), the rest is
/// the stream. JigDeviceParserFuzz: byte 0 is how often the executor ends a run (every 1 + byte % 64 bytes).
inline size_t chunkOf(uint8_t b) { return 1u + b % 97u; }

}  // namespace rimu::fuzz
