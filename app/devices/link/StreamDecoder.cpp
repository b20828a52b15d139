// SPDX-License-Identifier: Apache-2.0
#include "devices/link/StreamDecoder.hpp"

#include <chrono>

namespace rimu::devices {

std::int64_t steadyClockNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

DecodedItems::~DecodedItems() = default;

StreamDecoder::~StreamDecoder() = default;

}  // namespace rimu::devices
