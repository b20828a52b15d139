// SPDX-License-Identifier: Apache-2.0
#include "devices/link/LinkWorker.hpp"

#include <QLoggingCategory>

#include <time.h>

#include <algorithm>
#include <cmath>

namespace rimu::devices::detail {

namespace {

Q_LOGGING_CATEGORY(lcLink, "rimu.devices.link", QtWarningMsg)

constexpr int kTickMs = 250;
constexpr std::int64_t kNsPerMs = 1000000;

QString seconds(double ms) { return QString::number(ms / 1000.0, 'g', 3); }

double threadCpuSeconds() {
    timespec ts{};
    if (::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts) != 0) {
        return 0.0;
    }
    return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

}  // namespace

LinkWorker::LinkWorker(TransportFactory transport, DecoderFactory decoder, LinkOptions options,
                       std::shared_ptr<LinkShared> shared)
    : m_transportFactory(std::move(transport)),
      m_decoderFactory(std::move(decoder)),
      m_options(options),
      m_shared(std::move(shared)),
      m_expectStreaming(options.expectStreaming) {
    m_batchTimer.setSingleShot(true);
    connect(&m_batchTimer, &QTimer::timeout, this, &LinkWorker::flushBatch);
    m_retryTimer.setSingleShot(true);
    connect(&m_retryTimer, &QTimer::timeout, this, [this] {
        if (m_running) {
            openTransport();
        }
    });
    int tick = kTickMs;
    if (m_options.stallTimeoutMs > 0) {
        tick = std::clamp(m_options.stallTimeoutMs / 4, 10, kTickMs);
    }
    m_tickTimer.setInterval(tick);
    connect(&m_tickTimer, &QTimer::timeout, this, &LinkWorker::tick);
}

LinkWorker::~LinkWorker() = default;

void LinkWorker::start() {
    if (m_running) {
        return;
    }
    if (!m_transport) {
        m_transport = m_transportFactory ? m_transportFactory() : nullptr;
        if (!m_transport) {
            setState(LinkState::Failed, tr("no transport to open"));
            return;
        }
        connect(m_transport.get(), &Transport::stateChanged, this, &LinkWorker::onTransportStateChanged);
        connect(m_transport.get(), &Transport::readyRead, this, &LinkWorker::onReadyRead);
        connect(m_transport.get(), &Transport::bytesWritten, this,
                [this](qint64 n) { m_stats.bytesOut += static_cast<std::uint64_t>(n); });
    }
    if (!m_decoder && m_decoderFactory) {
        m_decoder = m_decoderFactory();
    }
    m_port = m_transport->name();
    m_running = true;
    m_reconnecting = false;
    m_attempt = 0;
    m_expectSinceNs = steadyClockNs();
    setState(LinkState::Connecting, tr("connecting to %1").arg(m_port));
    m_tickTimer.start();
    openTransport();
}

void LinkWorker::openTransport() {
    flushBatch();  // a batch never spans two connections
    m_transportOpened = false;
    if (m_decoder) {
        m_decoder->restart();
    }
    m_transport->open();
}

void LinkWorker::onTransportStateChanged(Transport::State state) {
    if (state == Transport::State::Open && !m_transportOpened) {
        // Bytes can be read before the queued processing below; they belong to the new connection.
        m_transportOpened = true;
        ++m_connection;
    }
    // The state machine runs in a fresh call stack, never inside the transport's own signal.
    if (!m_processPosted) {
        m_processPosted = true;
        QMetaObject::invokeMethod(this, &LinkWorker::processTransportState, Qt::QueuedConnection);
    }
}

void LinkWorker::processTransportState() {
    m_processPosted = false;
    if (!m_transport || !m_running) {
        return;
    }
    switch (m_transport->state()) {
        case Transport::State::Open:
            if (m_state != LinkState::Connected && m_state != LinkState::Stalled) {
                onConnected();
            }
            break;
        case Transport::State::Failed:
            onTransportFailed();
            break;
        case Transport::State::Closed:
        case Transport::State::Opening:
            break;
    }
}

void LinkWorker::onConnected() {
    const bool again = m_reconnecting;
    m_reconnecting = false;
    m_attempt = 0;
    m_port = m_transport->name();
    ++m_stats.connections;
    m_stats.connectedSinceNs = steadyClockNs();
    setState(LinkState::Connected, again ? tr("reconnected to %1").arg(m_port) : tr("connected to %1").arg(m_port));
}

void LinkWorker::onTransportFailed() {
    const bool lost = m_transportOpened;
    const QString reason = m_transport->errorString();
    drain();
    flushBatch();
    m_transport->close();
    m_transportOpened = false;
    m_stats.connectedSinceNs = 0;
    if (lost) {
        ++m_stats.losses;
    }
    qCInfo(lcLink) << m_port << (lost ? "lost:" : "open failed:") << reason;
    const ReconnectPolicy& policy = m_options.reconnect;
    const bool retry = policy.maxAttempts != 0 && (lost || m_reconnecting || policy.retryInitialOpen);
    if (retry) {
        scheduleReconnect(reason);
    } else {
        endRun(lost ? LinkState::Disconnected : LinkState::Failed, reason);
    }
}

void LinkWorker::scheduleReconnect(const QString& reason) {
    const ReconnectPolicy& policy = m_options.reconnect;
    if (policy.maxAttempts >= 0 && m_attempt >= policy.maxAttempts) {
        endRun(LinkState::Failed, m_attempt == 1 ? tr("%1; gave up after 1 attempt").arg(reason)
                                                 : tr("%1; gave up after %2 attempts").arg(reason).arg(m_attempt));
        return;
    }
    ++m_attempt;
    const double delay = std::min(static_cast<double>(policy.maxDelayMs),
                                  policy.initialDelayMs * std::pow(std::max(policy.backoffFactor, 1.0), m_attempt - 1));
    const int delayMs = std::max(0, static_cast<int>(delay));
    m_reconnecting = true;
    const QString attempt = policy.maxAttempts < 0 ? tr("attempt %1").arg(m_attempt)
                                                   : tr("attempt %1 of %2").arg(m_attempt).arg(policy.maxAttempts);
    setState(LinkState::Reconnecting, tr("%1; reconnecting in %2 s (%3)").arg(reason, seconds(delayMs), attempt));
    m_retryTimer.start(delayMs);
}

void LinkWorker::endRun(LinkState state, const QString& message) {
    m_running = false;
    m_reconnecting = false;
    m_retryTimer.stop();
    m_tickTimer.stop();
    setState(state, message);
}

void LinkWorker::stop() {
    const bool wasActive = m_running || m_state != LinkState::Disconnected;
    m_retryTimer.stop();
    if (m_transport) {
        drain();
        flushBatch();
        m_transport->close();
        m_transportOpened = false;
    }
    m_stats.connectedSinceNs = 0;
    if (wasActive) {
        endRun(LinkState::Disconnected, tr("disconnected from %1").arg(m_port));
    }
}

void LinkWorker::shutdown(QThread* home) {
    stop();
    m_batchTimer.stop();
    m_transport.reset();
    m_decoder.reset();
    moveToThread(home);
}

void LinkWorker::write(const QByteArray& data) {
    if (m_transport && m_transport->state() == Transport::State::Open && m_transport->write(data)) {
        return;
    }
    m_stats.writesDropped += static_cast<std::uint64_t>(data.size());
    publishStats();
}

void LinkWorker::setStreamingExpected(bool expected) {
    m_expectStreaming = expected;
    m_expectSinceNs = steadyClockNs();
    if (!expected && m_state == LinkState::Stalled) {
        setState(LinkState::Connected, tr("connected to %1").arg(m_port));
    }
}

void LinkWorker::onReadyRead() {
    const std::int64_t rxNs = steadyClockNs();  // before reading: the bytes are here now
    if (!m_transport) {
        return;
    }
    const QByteArray data = m_transport->readAll();
    if (!data.isEmpty()) {
        handleChunk(data, rxNs);
    }
}

void LinkWorker::drain() {
    const QByteArray rest = m_transport->readAll();
    if (!rest.isEmpty()) {
        handleChunk(rest, steadyClockNs());
    }
}

void LinkWorker::handleChunk(const QByteArray& data, std::int64_t rxNs) {
    const auto n = static_cast<std::uint64_t>(data.size());
    if (m_pendingBytes == 0) {
        m_pendingOffset = m_stats.bytesIn;
    }
    m_stats.bytesIn += n;
    ++m_stats.chunks;
    m_stats.lastByteNs = rxNs;
    m_rateWindow.emplace_back(rxNs, n);
    m_windowBytes += n;
    if (m_decoder) {
        m_decoder->feed(reinterpret_cast<const std::uint8_t*>(data.constData()), static_cast<std::size_t>(data.size()),
                        rxNs);
    }
    if (m_options.keepRawChunks) {
        m_pendingChunks.push_back(RxChunk{rxNs, data});
    }
    m_pendingBytes += n;
    if (m_state == LinkState::Stalled) {
        setState(LinkState::Connected, tr("receiving from %1 again").arg(m_port));
    }
    const bool full = m_pendingBytes >= m_options.batchMaxBytes ||
                      (m_decoder && m_decoder->pendingItems() >= m_options.batchMaxItems);
    if (full) {
        flushBatch();
    } else if (!m_batchTimer.isActive()) {
        m_batchTimer.start(std::max(0, m_options.batchIntervalMs));
    }
}

void LinkWorker::flushBatch() {
    m_batchTimer.stop();
    std::unique_ptr<DecodedItems> items = m_decoder ? m_decoder->takeItems() : nullptr;
    if (items && items->size() == 0) {
        items.reset();
    }
    if (m_pendingBytes == 0 && !items) {
        return;
    }
    LinkBatch batch;
    batch.connection = m_connection;
    batch.firstByteOffset = m_pendingOffset;
    batch.byteCount = m_pendingBytes;
    batch.chunks = std::move(m_pendingChunks);
    batch.items = std::move(items);
    m_pendingChunks = {};
    m_pendingBytes = 0;
    bool dropped = false;
    {
        std::lock_guard<std::mutex> lock(m_shared->mutex);
        if (m_shared->queuedBytes + batch.byteCount > m_options.maxQueuedBytes) {
            dropped = true;
            m_stats.droppedBytes += batch.byteCount;
        } else {
            m_stats.bytesDelivered += batch.byteCount;
            ++m_stats.batches;
            m_shared->queuedBytes += batch.byteCount;
            m_shared->queue.push_back(std::move(batch));
        }
    }
    publishStats();
    if (dropped) {
        if (!m_warnedDrop) {
            qCWarning(lcLink) << m_port << "consumer does not take batches; dropping data";
            m_warnedDrop = true;
        }
        return;
    }
    emit batchesQueued();
}

void LinkWorker::tick() {
    const std::int64_t now = steadyClockNs();
    if (m_expectStreaming && m_options.stallTimeoutMs > 0 && m_state == LinkState::Connected) {
        const std::int64_t since = std::max({m_stats.lastByteNs, m_stats.connectedSinceNs, m_expectSinceNs});
        if (now - since >= m_options.stallTimeoutMs * kNsPerMs) {
            setState(LinkState::Stalled, tr("no data from %1 for %2 s").arg(m_port, seconds(m_options.stallTimeoutMs)));
        }
    }
    publishStats();
}

void LinkWorker::publishStats() {
    const std::int64_t now = steadyClockNs();
    const std::int64_t window = std::max(1, m_options.rateWindowMs) * kNsPerMs;
    while (!m_rateWindow.empty() && now - m_rateWindow.front().first > window) {
        m_windowBytes -= m_rateWindow.front().second;
        m_rateWindow.pop_front();
    }
    // Over the time connected when that is shorter than the window, so the rate is right from the start.
    std::int64_t span = window;
    if (m_stats.connectedSinceNs > 0) {
        span = std::min(span, std::max(now - m_stats.connectedSinceNs, 100 * kNsPerMs));
    }
    m_stats.rateBytesPerSecond = static_cast<double>(m_windowBytes) / (static_cast<double>(span) * 1e-9);
    if (m_decoder) {
        m_stats.decoder = m_decoder->counters();
    }
    m_stats.workerCpuSeconds = threadCpuSeconds();
    std::lock_guard<std::mutex> lock(m_shared->mutex);
    m_shared->stats = m_stats;
}

void LinkWorker::setState(LinkState state, const QString& message) {
    if (state == m_state && message == m_message) {
        return;
    }
    m_state = state;
    m_message = message;
    publishStats();
    qCDebug(lcLink) << m_port << linkStateText(state) << message;
    emit stateChanged(state, message, m_port);
}

}  // namespace rimu::devices::detail
