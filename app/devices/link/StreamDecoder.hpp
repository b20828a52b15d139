// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file StreamDecoder.hpp
/// The decoder stage of a DeviceLink: received bytes go in on the worker thread, decoded items come out in batches.
/// The protocol decoders of core/protocol plug in through a thin adapter deriving from BasicStreamDecoder.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace rimu::devices {

/// @brief Now on the steady (monotonic) clock, in ns. All receive timestamps of the links use this clock.
std::int64_t steadyClockNs();

/// @brief What a decoder counts; DeviceLink forwards it in LinkStatistics.
struct DecoderCounters {
    std::uint64_t bytes = 0;         ///< bytes fed
    std::uint64_t frames = 0;        ///< complete frames or packets decoded
    std::uint64_t errors = 0;        ///< frames rejected (CRC, implausible values, unknown type)
    std::uint64_t resyncs = 0;       ///< times the decoder lost and regained the framing
    std::uint64_t gaps = 0;          ///< missing frames detected (sequence-number jumps)
    std::uint64_t skippedBytes = 0;  ///< bytes discarded while resynchronising
};

/// @brief A batch of decoded items of some type; see DecodedVector.
class DecodedItems {
public:
    virtual ~DecodedItems();
    /// @brief Number of items.
    virtual std::size_t size() const = 0;
};

/// @brief Decoded items of type T, in stream order.
template <typename T>
class DecodedVector final : public DecodedItems {
public:
    std::size_t size() const override { return items.size(); }
    std::vector<T> items;  ///< the items, oldest first
};

/// @brief The decoder stage. DeviceLink creates it on its worker thread and calls it only from there.
class StreamDecoder {
public:
    virtual ~StreamDecoder();
    /// @brief The link is about to (re)open: forget any partial frame, the stream starts afresh. Counters keep going.
    virtual void restart() {}
    /// @brief Decodes the next received bytes.
    /// @param data the bytes, in stream order (chunks come in order without gaps, except across restart())
    /// @param size number of bytes
    /// @param rxNs when the chunk was received (steadyClockNs(), ns); items take their timestamp from it
    virtual void feed(const std::uint8_t* data, std::size_t size, std::int64_t rxNs) = 0;
    /// @brief Number of items decoded and not yet taken (DeviceLink cuts a batch when it reaches batchMaxItems).
    virtual std::size_t pendingItems() const = 0;
    /// @brief Takes the items decoded since the last call; null or empty when there are none.
    virtual std::unique_ptr<DecodedItems> takeItems() = 0;
    /// @brief The counters so far.
    virtual DecoderCounters counters() const = 0;
};

/// @brief A StreamDecoder that collects items of type T; a concrete decoder calls emitItem() from feed().
template <typename T>
class BasicStreamDecoder : public StreamDecoder {
public:
    std::size_t pendingItems() const override { return m_pending ? m_pending->items.size() : 0; }
    std::unique_ptr<DecodedItems> takeItems() override { return std::move(m_pending); }
    DecoderCounters counters() const override { return m_counters; }

protected:
    /// @brief Appends one decoded item to the current batch.
    void emitItem(T item) {
        if (!m_pending) {
            m_pending = std::make_unique<DecodedVector<T>>();
        }
        m_pending->items.push_back(std::move(item));
    }
    /// @brief The counters, for the concrete decoder to update.
    DecoderCounters& mutableCounters() { return m_counters; }

private:
    std::unique_ptr<DecodedVector<T>> m_pending;
    DecoderCounters m_counters;
};

/// @brief Creates a decoder; DeviceLink calls it on its worker thread.
using DecoderFactory = std::function<std::unique_ptr<StreamDecoder>()>;

}  // namespace rimu::devices
