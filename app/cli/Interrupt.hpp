// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Interrupt.hpp
/// Ctrl-C (SIGINT) and SIGTERM as a request to stop cleanly: long commands poll the flag and keep what they have.

#include <atomic>

namespace rimu::cli {

/// @brief While it lives, SIGINT and SIGTERM set a flag instead of killing the process; the default handlers come
/// back when it is destroyed. Only one may be alive at a time.
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;

    /// @brief True once a signal has arrived since the guard was created.
    static bool raised();
    /// @brief The flag itself, for engine functions that take a cancel flag.
    static std::atomic<bool>* flag();
};

}  // namespace rimu::cli
