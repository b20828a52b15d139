// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file DeviceLink.hpp
/// One device connection run on its own worker thread: transport I/O, receive timestamps, the decoder stage,
/// batching to consumers, states with messages (stall, loss, reconnect) and statistics.

#include "devices/link/StreamDecoder.hpp"
#include "devices/link/Transport.hpp"

#include <QByteArray>
#include <QMetaType>
#include <QObject>
#include <QString>
#include <QThread>

#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <vector>

namespace rimu::devices {

/// @brief The state of a DeviceLink.
enum class LinkState {
    Disconnected,  ///< not running: before start(), after stop(), or after a loss when no reconnect is configured
    Connecting,    ///< opening the transport for the first time
    Connected,     ///< open; bytes flow (or may)
    Stalled,       ///< open, streaming expected, but no byte for stallTimeoutMs; back to Connected on the next byte
    Reconnecting,  ///< lost or not yet there; waiting to retry, or retrying (ReconnectPolicy)
    Failed,        ///< gave up: the port cannot be opened, or the reconnect attempts ran out
};

/// @brief A short translated name of `state` ("connected", "stalled", ...).
QString linkStateText(LinkState state);

/// @brief When and how often to reopen a lost link.
struct ReconnectPolicy {
    /// Reopen attempts after a loss; 0: never (the link becomes Disconnected), -1: without limit. Default: 0.
    int maxAttempts = 0;
    int initialDelayMs = 500;    ///< wait before the first attempt (ms). Default: 500
    double backoffFactor = 2.0;  ///< each further wait is this many times longer. Default: 2
    int maxDelayMs = 10000;      ///< longest wait between attempts (ms). Default: 10 s
    /// Retry also when the very first open fails (a device that is being plugged in); otherwise that is Failed at
    /// once. Default: false.
    bool retryInitialOpen = false;
};

/// @brief How a DeviceLink batches, detects stalls and reconnects.
struct LinkOptions {
    int batchIntervalMs = 20;         ///< longest time a received byte waits before its batch is cut (ms). Default: 20
    std::size_t batchMaxItems = 512;  ///< cut a batch when the decoder holds this many items. Default: 512
    std::size_t batchMaxBytes = 64 * 1024;  ///< cut a batch when it holds this many raw bytes. Default: 64 KiB
    bool keepRawChunks = true;  ///< put the raw chunks into the batches (sessions record them). Default: true
    /// Bound of the queue of batches not yet taken (raw bytes); a batch beyond it is dropped and counted in
    /// LinkStatistics::droppedBytes rather than exhausting memory. Default: 256 MiB (≈ 3 h of the fastest RIMU mode).
    std::size_t maxQueuedBytes = std::size_t{256} << 20;
    int stallTimeoutMs = 0;  ///< no byte for this long while streaming is expected → Stalled (ms); 0: off. Default: 0
    bool expectStreaming = false;  ///< initial value of setStreamingExpected(). Default: false
    int rateWindowMs = 2000;       ///< sliding window of LinkStatistics::rateBytesPerSecond (ms). Default: 2 s
    ReconnectPolicy reconnect;     ///< what to do after a loss. Default: no reconnect
};

/// @brief Counters of a DeviceLink since it was created. Timestamps are steadyClockNs() values (ns).
struct LinkStatistics {
    std::uint64_t bytesIn = 0;          ///< bytes received
    std::uint64_t bytesDelivered = 0;   ///< bytes whose batch has been queued for consumers
    std::uint64_t bytesOut = 0;         ///< bytes handed to the operating system
    std::uint64_t writesDropped = 0;    ///< bytes of write() calls that came while the link was not open
    std::uint64_t chunks = 0;           ///< reads from the transport (each a receive timestamp)
    std::uint64_t batches = 0;          ///< batches queued
    std::uint64_t droppedBytes = 0;     ///< raw bytes of batches dropped because the queue was full
    double rateBytesPerSecond = 0.0;    ///< receive rate over the last LinkOptions::rateWindowMs (bytes/s)
    std::int64_t lastByteNs = 0;        ///< when the last byte arrived (0: never)
    std::int64_t connectedSinceNs = 0;  ///< when the current connection opened (0: not connected)
    std::uint32_t connections = 0;      ///< successful opens (the first one and every reconnect)
    std::uint32_t losses = 0;           ///< connections lost (read error, device gone, far end closed)
    DecoderCounters decoder;            ///< the decoder's counters (all zero without a decoder)
    double workerCpuSeconds = 0.0;      ///< CPU time used by the worker thread (s)
};

/// @brief Bytes from one read, with the time they were received.
struct RxChunk {
    std::int64_t rxNs = 0;  ///< receive time, steadyClockNs() (ns), taken when the bytes were read
    QByteArray bytes;       ///< the bytes
};

/// @brief What a DeviceLink hands to consumers: consecutive raw chunks and the items decoded from them.
struct LinkBatch {
    std::uint32_t connection = 0;         ///< which connection (1 = the first open; +1 per reconnect)
    std::uint64_t firstByteOffset = 0;    ///< stream offset (since the link was created) of the batch's first byte
    std::uint64_t byteCount = 0;          ///< raw bytes in this batch (also when keepRawChunks is off)
    std::vector<RxChunk> chunks;          ///< the raw chunks in order (empty when keepRawChunks is off)
    std::unique_ptr<DecodedItems> items;  ///< the decoder's items (null without a decoder or when it had none)

    /// @brief The items as DecodedVector<T>, or null when there are none of that type.
    template <typename T>
    const std::vector<T>* itemsAs() const {
        const auto* v = dynamic_cast<const DecodedVector<T>*>(items.get());
        return v != nullptr ? &v->items : nullptr;
    }
};

namespace detail {
class LinkWorker;
struct LinkShared;
}  // namespace detail

/// @brief A device connection on a worker thread (the QGC worker pattern).
///
/// The transport and the decoder are created by their factories on the worker thread and used only there; no I/O
/// ever runs on the caller's thread. Each read is timestamped on receipt, fed to the decoder, and cut into batches
/// (every batchIntervalMs, or at batchMaxItems / batchMaxBytes) that wait in a thread-safe queue: batchesReady()
/// announces them, takeBatches() takes them. write() is queued to the worker.
///
/// A loss (cable pulled, tty gone, far end closed) first delivers every byte read so far, then changes the state
/// (Reconnecting or Disconnected) with a message naming the port; the link never hangs. Signals are emitted on the
/// thread that owns the DeviceLink; batchesReady() for a batch always comes before the stateChanged() that
/// follows it.
class DeviceLink final : public QObject {
    Q_OBJECT
public:
    /// @brief A stopped link; nothing is created until start().
    /// @param transport creates the transport (called on the worker thread, once)
    /// @param decoder creates the decoder (called on the worker thread, once); may be empty for raw bytes only
    /// @param options batching, stall and reconnect settings
    DeviceLink(TransportFactory transport, DecoderFactory decoder = DecoderFactory(),
               LinkOptions options = LinkOptions(), QObject* parent = nullptr);
    /// @brief Stops the link and its thread (bounded wait).
    ~DeviceLink() override;

    /// @brief Opens the transport (asynchronously); Connecting, then Connected or Failed.
    void start();
    /// @brief Closes the transport after delivering what was received; the state becomes Disconnected.
    void stop();
    /// @brief Queues `data` to be written on the worker. Bytes written while not open are dropped (writesDropped).
    void write(const QByteArray& data);
    /// @brief Whether data should be streaming now (enables stall detection); e.g. after the RIMU's start command.
    void setStreamingExpected(bool expected);

    /// @brief The state as last announced by stateChanged().
    LinkState state() const { return m_state; }
    /// @brief The message of the last state change (translated, names the port).
    QString message() const { return m_message; }
    /// @brief The transport's name (the port), known once started.
    QString portName() const { return m_port; }
    /// @brief A snapshot of the counters (thread-safe; updated at each batch and every 250 ms).
    LinkStatistics statistics() const;
    /// @brief Takes the queued batches, oldest first (thread-safe).
    std::vector<LinkBatch> takeBatches();
    /// @brief True if batches wait in the queue (thread-safe).
    bool hasBatches() const;

    /// @brief Runs the caller's event loop until `done()` is true or `timeoutMs` has passed; never blocks the loop.
    /// `done` is checked after each state change and batch, and every 10 ms. Returns `done()`.
    bool waitFor(const std::function<bool()>& done, int timeoutMs);
    /// @brief waitFor() one of `states`. Returns true if the link is in one of them.
    bool waitForState(std::initializer_list<LinkState> states, int timeoutMs);
    /// @brief waitFor() until at least `totalBytes` bytes (since the link was created) have been delivered.
    bool waitForBytes(std::uint64_t totalBytes, int timeoutMs);
    /// @brief waitFor() until a batch is queued.
    bool waitForBatches(int timeoutMs);

signals:
    /// @brief The state changed; `message` is translated and names the port.
    void stateChanged(rimu::devices::LinkState state, const QString& message);
    /// @brief New batches wait in the queue (one signal may announce several).
    void batchesReady();

private:
    void onWorkerState(rimu::devices::LinkState state, const QString& message, const QString& port);

    std::shared_ptr<detail::LinkShared> m_shared;
    QThread m_thread;
    std::unique_ptr<detail::LinkWorker> m_worker;
    LinkState m_state = LinkState::Disconnected;
    QString m_message;
    QString m_port;
};

}  // namespace rimu::devices

Q_DECLARE_METATYPE(rimu::devices::LinkState)
