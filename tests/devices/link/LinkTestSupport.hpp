// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LinkTestSupport.hpp
/// What the link tests share: the application object, event-loop waits, and collecting a link's batches.

#include "devices/link/DeviceLink.hpp"
#include "devices/link/SerialTransport.hpp"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace rimu::devices::test {

/// @brief Generous bound for anything that should happen "soon" (ms); the tests never depend on it being tight.
constexpr int kSoonMs = 15000;

/// @brief The QCoreApplication the tests need (created once; the link tests use no GUI).
inline void ensureApp() {
    if (QCoreApplication::instance() == nullptr) {
        static int argc = 1;
        static char name[] = "link_tests";
        static char* argv[] = {name, nullptr};
        static auto* app = new QCoreApplication(argc, argv);
        static_cast<void>(app);
    }
}

/// @brief Runs the event loop until `done()` or `timeoutMs`; returns `done()`. Sleeps in the loop, never spins.
inline bool waitUntil(const std::function<bool()>& done, int timeoutMs = kSoonMs) {
    QElapsedTimer clock;
    clock.start();
    while (!done()) {
        if (clock.elapsed() > timeoutMs) {
            return done();
        }
        QEventLoop loop;
        QTimer::singleShot(2, &loop, &QEventLoop::quit);
        loop.exec();
    }
    return true;
}

/// @brief Runs the event loop for `ms` (for checks that something does *not* happen; never used for timing).
inline void spin(int ms) {
    QEventLoop loop;
    QTimer::singleShot(ms, &loop, &QEventLoop::quit);
    loop.exec();
}

/// @brief A transport factory for a serial port at the RIMU's settings.
inline TransportFactory serialFactory(const QString& path, int resetWaitMs = 0) {
    SerialSettings settings = SerialSettings::rimu(path);
    settings.resetWaitMs = resetWaitMs;
    return [settings]() -> std::unique_ptr<Transport> { return std::make_unique<SerialTransport>(settings); };
}

/// @brief Everything a link delivered, flattened.
struct Collected {
    QByteArray bytes;                           ///< all raw bytes, in order
    std::vector<std::int64_t> chunkTimes;       ///< rxNs of each chunk
    std::vector<std::uint32_t> byteConnection;  ///< per chunk: its batch's connection index
    std::vector<QByteArray> chunkBytes;         ///< each chunk
    std::uint64_t nextOffset = 0;               ///< expected firstByteOffset of the next batch
    bool offsetsContiguous = true;              ///< every batch started where the previous one ended
    std::vector<LinkBatch> batches;             ///< the batches themselves (with their items)

    /// @brief Takes the link's queued batches.
    void take(DeviceLink& link) {
        for (LinkBatch& b : link.takeBatches()) {
            if (b.firstByteOffset != nextOffset) {
                offsetsContiguous = false;
            }
            nextOffset = b.firstByteOffset + b.byteCount;
            for (const RxChunk& c : b.chunks) {
                bytes += c.bytes;
                chunkTimes.push_back(c.rxNs);
                byteConnection.push_back(b.connection);
                chunkBytes.push_back(c.bytes);
            }
            batches.push_back(std::move(b));
        }
    }
};

/// @brief A deterministic byte pattern (a 32-bit LCG's high bytes), so that a slip or a loss shows.
inline QByteArray pattern(qsizetype size, std::uint32_t seed = 12345u) {
    QByteArray out(size, Qt::Uninitialized);
    std::uint32_t x = seed;
    for (qsizetype i = 0; i < size; ++i) {
        x = x * 1664525u + 1013904223u;
        out[i] = static_cast<char>(x >> 24);
    }
    return out;
}

}  // namespace rimu::devices::test
