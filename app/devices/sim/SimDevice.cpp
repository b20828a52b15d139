// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SimDevice.hpp"

#include <algorithm>
#include <cmath>

namespace rimu::devices::sim {

SimByteLink::SimByteLink(const SimLinkParams& params, uint64_t seed, bool withJitter)
    : m_params(params), m_rng(seed), m_jitter(withJitter && params.jitter > 0.0) {}

void SimByteLink::send(double t, const QByteArray& bytes) {
    if (bytes.isEmpty()) {
        return;
    }
    // The UART sends one byte after the other; a write waits for the line to be free.
    const double start = std::max(t, m_lineFree);
    m_lineFree = start + byteTime() * static_cast<double>(bytes.size());
    double delivery = m_lineFree + m_params.latency;
    if (m_jitter) {
        delivery += std::abs(m_normal(m_rng)) * m_params.jitter;
    }
    delivery = std::max(delivery, m_lastDelivery);
    m_lastDelivery = delivery;
    if (!m_queue.empty() && m_queue.back().time == delivery) {
        m_queue.back().bytes.append(bytes);
    } else {
        m_queue.push_back(TimedBytes{delivery, bytes});
    }
}

std::vector<TimedBytes> SimByteLink::takeUntil(double t) {
    std::vector<TimedBytes> out;
    while (!m_queue.empty() && m_queue.front().time <= t) {
        out.push_back(std::move(m_queue.front()));
        m_queue.pop_front();
    }
    return out;
}

std::optional<double> SimByteLink::nextDelivery() const {
    if (m_queue.empty()) {
        return std::nullopt;
    }
    return m_queue.front().time;
}

void SimByteLink::clear() { m_queue.clear(); }

SimDevice::SimDevice(const SimLinkParams& link, uint64_t seed)
    : m_toDevice(link, seed ^ 0x5A5A5A5AULL, false), m_toHost(link, seed, true) {}

SimDevice::~SimDevice() = default;

void SimDevice::write(const QByteArray& bytes) {
    // One chunk per byte: each byte then has its own arrival time, whatever steps the caller advances in.
    for (const char c : bytes) {
        m_toDevice.send(m_now, QByteArray(1, c));
    }
}

void SimDevice::advanceTo(double t) {
    if (t < m_now) {
        return;
    }
    for (const TimedBytes& chunk : m_toDevice.takeUntil(t)) {
        for (const char c : chunk.bytes) {
            m_pendingIn.push_back(InByte{chunk.time, static_cast<uint8_t>(c)});
        }
    }
    while (!m_pendingIn.empty() && m_pendingIn.front().time <= t) {
        const InByte in = m_pendingIn.front();
        m_pendingIn.pop_front();
        const double at = std::max(in.time, m_now);
        runEventsUntil(at);
        m_now = at;
        receiveByte(in.byte, at);
    }
    runEventsUntil(t);
    m_now = t;
}

QByteArray SimDevice::readAvailable() {
    QByteArray out;
    for (TimedBytes& chunk : m_toHost.takeUntil(m_now)) {
        out.append(chunk.bytes);
    }
    return out;
}

std::vector<TimedBytes> SimDevice::readTimed() { return m_toHost.takeUntil(m_now); }

}  // namespace rimu::devices::sim
