// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LinkWorker.hpp
/// DeviceLink's worker-thread half (internal): owns the transport and the decoder, batches, runs the state machine.

#include "devices/link/DeviceLink.hpp"

#include <QTimer>

#include <deque>
#include <mutex>
#include <utility>

namespace rimu::devices::detail {

/// @brief What the worker and the DeviceLink share; guarded by `mutex`.
struct LinkShared {
    mutable std::mutex mutex;     ///< guards everything below
    std::deque<LinkBatch> queue;  ///< batches not yet taken
    std::size_t queuedBytes = 0;  ///< raw bytes in `queue`
    LinkStatistics stats;         ///< the last published counters
};

/// @brief Lives on the link's thread; every slot runs there. See DeviceLink for the behaviour.
class LinkWorker final : public QObject {
    Q_OBJECT
public:
    /// @brief A stopped worker; the factories are called on the worker thread by start().
    LinkWorker(TransportFactory transport, DecoderFactory decoder, LinkOptions options,
               std::shared_ptr<LinkShared> shared);
    ~LinkWorker() override;

    /// @brief Creates the transport and decoder if needed and opens.
    void start();
    /// @brief Delivers what was received, closes, Disconnected.
    void stop();
    /// @brief Writes if open, otherwise counts the bytes as dropped.
    void write(const QByteArray& data);
    /// @brief See DeviceLink::setStreamingExpected().
    void setStreamingExpected(bool expected);
    /// @brief stop(), destroys the transport and decoder, and moves this object to `home` (for its deletion there).
    void shutdown(QThread* home);

signals:
    /// @brief The link state changed.
    void stateChanged(rimu::devices::LinkState state, const QString& message, const QString& port);
    /// @brief A batch was queued.
    void batchesQueued();

private:
    void openTransport();
    void onTransportStateChanged(Transport::State state);
    void processTransportState();
    void onReadyRead();
    void handleChunk(const QByteArray& data, std::int64_t rxNs);
    void drain();
    void flushBatch();
    void onConnected();
    void onTransportFailed();
    void scheduleReconnect(const QString& reason);
    void endRun(LinkState state, const QString& message);
    void tick();
    void publishStats();
    void setState(LinkState state, const QString& message);

    TransportFactory m_transportFactory;
    DecoderFactory m_decoderFactory;
    LinkOptions m_options;
    std::shared_ptr<LinkShared> m_shared;
    std::unique_ptr<Transport> m_transport;
    std::unique_ptr<StreamDecoder> m_decoder;
    QTimer m_batchTimer{this};
    QTimer m_retryTimer{this};
    QTimer m_tickTimer{this};

    LinkState m_state = LinkState::Disconnected;
    QString m_message;
    QString m_port;
    bool m_running = false;
    bool m_reconnecting = false;
    bool m_transportOpened = false;  // the current open() reached Open (so a failure is a loss)
    bool m_processPosted = false;
    bool m_expectStreaming = false;
    bool m_warnedDrop = false;
    int m_attempt = 0;
    std::uint32_t m_connection = 0;
    std::int64_t m_expectSinceNs = 0;

    std::vector<RxChunk> m_pendingChunks;
    std::uint64_t m_pendingBytes = 0;
    std::uint64_t m_pendingOffset = 0;

    LinkStatistics m_stats;
    std::deque<std::pair<std::int64_t, std::uint64_t>> m_rateWindow;  // (rxNs, bytes) per chunk
    std::uint64_t m_windowBytes = 0;
};

}  // namespace rimu::devices::detail
