// SPDX-License-Identifier: Apache-2.0
#include "cli/Interrupt.hpp"

#include <csignal>

namespace rimu::cli {

namespace {

std::atomic<bool> g_raised{false};

// Only an atomic store: nothing else is async-signal-safe.
extern "C" void rimuOnInterrupt(int /*signal*/) { g_raised.store(true); }

}  // namespace

InterruptGuard::InterruptGuard() {
    g_raised.store(false);
    std::signal(SIGINT, rimuOnInterrupt);
    std::signal(SIGTERM, rimuOnInterrupt);
}

InterruptGuard::~InterruptGuard() {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
}

bool InterruptGuard::raised() { return g_raised.load(); }

std::atomic<bool>* InterruptGuard::flag() { return &g_raised; }

}  // namespace rimu::cli
