// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file BoardIo.hpp
/// Everything the board-independent RIMU application needs from a board: the sensor bus, the clock, the UART's
/// transmit side, the PA1 trigger input, and the tick rate. The board owns the main loop: it hands every received
/// byte to RimuApp::receive() and calls RimuApp::tick() once per tick (kTickHz), from thread context (not from an
/// interrupt).

#include "drivers/Bus.hpp"

#include <stdint.h>

namespace rimu {
namespace firmware {

/// Rate of the board tick, Hz: a common multiple of every legacy rate (500, 100 and 750 Hz are 6, 30 and 4 ticks).
constexpr uint32_t kTickHz = 3000UL;

/// @brief The board as the application sees it (function pointers with a context; no virtual functions).
struct BoardIo {
    void* context;     ///< passed to the UART and trigger calls
    I2cBus i2c;        ///< the sensor bus (LSM6DS33, LIS3MDL, BNO055)
    BoardClock clock;  ///< µs clock and delays
    /// Queues `length` bytes for transmission; all or nothing: false (nothing queued) when they do not fit.
    bool (*uartWrite)(void* context, const uint8_t* data, uint16_t length);
    /// Level of the external trigger input PA1 (true = high).
    bool (*triggerLevel)(void* context);
};

}  // namespace firmware
}  // namespace rimu
