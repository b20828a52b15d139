// SPDX-License-Identifier: Apache-2.0
#include "devices/link/DeviceLink.hpp"

#include "devices/link/LinkWorker.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QLoggingCategory>
#include <QTimer>

#include <algorithm>

namespace rimu::devices {

namespace {
Q_LOGGING_CATEGORY(lcDeviceLink, "rimu.devices.link", QtWarningMsg)
constexpr int kShutdownWaitMs = 5000;
constexpr int kWaitPollMs = 10;
}  // namespace

QString linkStateText(LinkState state) {
    switch (state) {
        case LinkState::Disconnected:
            return QCoreApplication::translate("rimu", "disconnected");
        case LinkState::Connecting:
            return QCoreApplication::translate("rimu", "connecting");
        case LinkState::Connected:
            return QCoreApplication::translate("rimu", "connected");
        case LinkState::Stalled:
            return QCoreApplication::translate("rimu", "stalled");
        case LinkState::Reconnecting:
            return QCoreApplication::translate("rimu", "reconnecting");
        case LinkState::Failed:
            return QCoreApplication::translate("rimu", "failed");
    }
    return QString();
}

DeviceLink::DeviceLink(TransportFactory transport, DecoderFactory decoder, LinkOptions options, QObject* parent)
    : QObject(parent), m_shared(std::make_shared<detail::LinkShared>()) {
    qRegisterMetaType<rimu::devices::LinkState>();
    m_worker = std::make_unique<detail::LinkWorker>(std::move(transport), std::move(decoder), options, m_shared);
    m_worker->moveToThread(&m_thread);
    connect(m_worker.get(), &detail::LinkWorker::stateChanged, this, &DeviceLink::onWorkerState, Qt::QueuedConnection);
    connect(m_worker.get(), &detail::LinkWorker::batchesQueued, this, &DeviceLink::batchesReady, Qt::QueuedConnection);
    m_thread.setObjectName(QStringLiteral("rimu.link"));
    m_thread.start();
}

DeviceLink::~DeviceLink() {
    if (m_thread.isRunning()) {
        detail::LinkWorker* worker = m_worker.get();
        QThread* home = thread();
        QMetaObject::invokeMethod(
            worker, [worker, home] { worker->shutdown(home); }, Qt::BlockingQueuedConnection);
        m_thread.quit();
        if (!m_thread.wait(kShutdownWaitMs)) {
            // Should not happen (nothing on the worker blocks); leaking the worker beats deleting it while it runs.
            qCCritical(lcDeviceLink) << "link thread of" << m_port << "did not stop";
            static_cast<void>(m_worker.release());
            return;
        }
    }
    m_worker.reset();
}

void DeviceLink::start() {
    QMetaObject::invokeMethod(m_worker.get(), &detail::LinkWorker::start, Qt::QueuedConnection);
}

void DeviceLink::stop() { QMetaObject::invokeMethod(m_worker.get(), &detail::LinkWorker::stop, Qt::QueuedConnection); }

void DeviceLink::write(const QByteArray& data) {
    detail::LinkWorker* worker = m_worker.get();
    QMetaObject::invokeMethod(
        worker, [worker, data] { worker->write(data); }, Qt::QueuedConnection);
}

void DeviceLink::setStreamingExpected(bool expected) {
    detail::LinkWorker* worker = m_worker.get();
    QMetaObject::invokeMethod(
        worker, [worker, expected] { worker->setStreamingExpected(expected); }, Qt::QueuedConnection);
}

LinkStatistics DeviceLink::statistics() const {
    std::lock_guard<std::mutex> lock(m_shared->mutex);
    return m_shared->stats;
}

std::vector<LinkBatch> DeviceLink::takeBatches() {
    std::vector<LinkBatch> out;
    std::lock_guard<std::mutex> lock(m_shared->mutex);
    out.reserve(m_shared->queue.size());
    for (LinkBatch& b : m_shared->queue) {
        out.push_back(std::move(b));
    }
    m_shared->queue.clear();
    m_shared->queuedBytes = 0;
    return out;
}

bool DeviceLink::hasBatches() const {
    std::lock_guard<std::mutex> lock(m_shared->mutex);
    return !m_shared->queue.empty();
}

void DeviceLink::onWorkerState(LinkState state, const QString& message, const QString& port) {
    m_state = state;
    m_message = message;
    m_port = port;
    emit stateChanged(state, message);
}

bool DeviceLink::waitFor(const std::function<bool()>& done, int timeoutMs) {
    if (done()) {
        return true;
    }
    QEventLoop loop;
    QElapsedTimer clock;
    clock.start();
    const auto check = [&] {
        if (done() || clock.elapsed() >= timeoutMs) {
            loop.quit();
        }
    };
    QTimer poll;
    poll.setInterval(std::clamp(timeoutMs, 0, kWaitPollMs));
    connect(&poll, &QTimer::timeout, &loop, check);
    connect(this, &DeviceLink::stateChanged, &loop, check);
    connect(this, &DeviceLink::batchesReady, &loop, check);
    poll.start();
    loop.exec();
    return done();
}

bool DeviceLink::waitForState(std::initializer_list<LinkState> states, int timeoutMs) {
    const std::vector<LinkState> wanted(states);
    return waitFor([&] { return std::find(wanted.begin(), wanted.end(), m_state) != wanted.end(); }, timeoutMs);
}

bool DeviceLink::waitForBytes(std::uint64_t totalBytes, int timeoutMs) {
    return waitFor([&] { return statistics().bytesDelivered >= totalBytes; }, timeoutMs);
}

bool DeviceLink::waitForBatches(int timeoutMs) {
    return waitFor([&] { return hasBatches(); }, timeoutMs);
}

}  // namespace rimu::devices
