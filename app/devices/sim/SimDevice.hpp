// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SimDevice.hpp
/// The common shape of the simulated devices: a byte-level device that lives in simulated time. The host writes
/// bytes (`write`), moves the device's clock forward (`advanceTo`) and takes what the device sent and the link
/// delivered by then (`readAvailable`). Tests and the in-process acquisition drive these objects directly, with a
/// stepped clock; `SimServer` serves them on pseudo-terminals in real time.
///
/// The link between host and device (SimLinkParams) adds the serial line's byte time (8N1: 10 bits per byte), a
/// fixed latency and a random jitter per write, in both directions; bytes never overtake each other.

#include <QByteArray>

#include <cstdint>
#include <deque>
#include <optional>
#include <random>
#include <vector>

namespace rimu::devices::sim {

/// @brief Timing of one direction pair of a device's link (USB-UART, Bluetooth SPP).
struct SimLinkParams {
    double baud = 0.0;     ///< bit/s of the serial line, 10 bits per byte (8N1); 0: bytes take no time. Default 0
    double latency = 0.0;  ///< s, fixed delay after the last bit (driver, USB frames, radio). Default 0
    double jitter = 0.0;   ///< s, scale of an extra delay |N(0, jitter)| per write, device → host only. Default 0
};

/// @brief Bytes with the simulated time at which the receiver has them (the time of their last byte).
struct TimedBytes {
    double time = 0.0;  ///< s, simulated
    QByteArray bytes;
};

/// @brief One direction of a link: a FIFO of timed bytes with the line's byte time, latency and jitter.
class SimByteLink {
public:
    /// @param params timing @param seed jitter stream @param withJitter apply `params.jitter`
    SimByteLink(const SimLinkParams& params, uint64_t seed, bool withJitter);
    /// @brief The sender writes `bytes` at time `t` (s, non-decreasing).
    void send(double t, const QByteArray& bytes);
    /// @brief Removes and returns every chunk delivered by time `t`, in order.
    std::vector<TimedBytes> takeUntil(double t);
    /// @brief Time of the next delivery, if any bytes are in flight.
    std::optional<double> nextDelivery() const;
    /// @brief Drops everything in flight (a reset, a closed port).
    void clear();
    /// @brief Seconds one byte takes on the line (10 bits at `baud`; 0 without a baud rate).
    double byteTime() const { return m_params.baud > 0.0 ? 10.0 / m_params.baud : 0.0; }
    /// @brief The timing.
    const SimLinkParams& params() const { return m_params; }

private:
    SimLinkParams m_params;
    std::mt19937_64 m_rng;
    std::normal_distribution<double> m_normal{0.0, 1.0};
    bool m_jitter;
    double m_lineFree = 0.0;      // when the line has sent everything queued so far
    double m_lastDelivery = 0.0;  // deliveries stay in order
    std::deque<TimedBytes> m_queue;
};

/// @brief A simulated device in simulated time (seconds since the simulation started).
class SimDevice {
public:
    virtual ~SimDevice();

    /// @brief The host writes `bytes` at the current time now(); the device receives them after the link's delay.
    void write(const QByteArray& bytes);
    /// @brief Runs the device up to time `t` (s; earlier times are ignored): processes received bytes and produces
    /// output on the device's own schedule.
    void advanceTo(double t);
    /// @brief Takes every byte the host has received by now().
    QByteArray readAvailable();
    /// @brief Takes every chunk the host has received by now(), with its receive time.
    std::vector<TimedBytes> readTimed();
    /// @brief Time of the next byte the host will receive, if any are in flight.
    std::optional<double> nextDelivery() const { return m_toHost.nextDelivery(); }
    /// @brief The device's current time, s.
    double now() const { return m_now; }
    /// @brief A host opened the port (a pseudo-terminal client appeared). Default: nothing.
    virtual void hostOpened() {}
    /// @brief The host closed the port. Default: nothing.
    virtual void hostClosed() {}

protected:
    /// @param link timing of both directions @param seed jitter seed
    SimDevice(const SimLinkParams& link, uint64_t seed);

    /// @brief One received byte, at its arrival time `t`; the device's own events before `t` have been run.
    virtual void receiveByte(uint8_t byte, double t) = 0;
    /// @brief Runs the device's own events (replies, samples) up to and including time `t` (non-decreasing).
    virtual void runEventsUntil(double t) = 0;
    /// @brief The device sends `bytes` at time `t`.
    void send(double t, const QByteArray& bytes) { m_toHost.send(t, bytes); }
    /// @brief Drops the bytes that are on their way to the device (a reset).
    void dropIncoming() {
        m_toDevice.clear();
        m_pendingIn.clear();
    }

private:
    struct InByte {
        double time;
        uint8_t byte;
    };

    SimByteLink m_toDevice;
    SimByteLink m_toHost;
    std::deque<InByte> m_pendingIn;  // bytes whose arrival time is known, not yet processed
    double m_now = 0.0;
};

}  // namespace rimu::devices::sim
