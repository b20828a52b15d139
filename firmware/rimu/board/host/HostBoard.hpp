// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file HostBoard.hpp
/// The host board layer of the RIMU firmware: the same application (RimuApp) on a simulated board.
///
/// - Time is simulated (ns since power-up) and advances only through the board: I²C transfers take their bus time
///   (bits at the bus clock plus the chip's clock stretching), delays advance it, and the run loop moves it to the
///   next tick. Tests run faster than real time; the executable paces it to the wall clock.
/// - The I²C bus holds register models of the three chips (RegisterModels.hpp) whose outputs sample the devices'
///   sensor models (SensorModels.hpp) for the board's true motion.
/// - The UART is a byte pipe with the board's transmit buffer and baud rate: bytes leave at 230400 baud and reach the
///   sink when their last bit would have been sent; a full buffer refuses writes as the SAMC21 board's ring does.
/// - PA1 is a function of time.
///
/// Host-only code (C++17).

#include "app/RimuApp.hpp"
#include "board/host/RegisterModels.hpp"
#include "devices/sim/SensorModels.hpp"
#include "devices/sim/SimulatedRimu.hpp"

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <vector>

namespace rimu::firmware::host {

/// @brief Options of the simulated board.
struct HostBoardParams {
    devices::sim::RimuModelParams model;  ///< the sensors' error models
    std::uint64_t seed = 1;               ///< sensor seed
    Bno055ModelParams bno;                ///< BNO055 model options (boot, stretching, calibration)
    bool lsmPresent = true;               ///< populate the LSM6DS33. Default true
    bool lisPresent = true;               ///< populate the LIS3MDL. Default true
    bool bnoPresent = true;               ///< populate the BNO055. Default true
    double i2cHz = 400000.0;              ///< I²C clock, Hz. Default 400 kHz (the SAMC21 board's)
    double i2cTimeoutUs = 10000.0;        ///< longest SCL hold the master waits for, µs. Default 10 ms (the board's)
    double uartBaud = 230400.0;           ///< 8N1 baud rate of the transmit side; 0: unlimited. Default 230400
    std::size_t uartBufferBytes = 1024;   ///< transmit buffer, bytes (the SAMC21 board's ring). Default 1024
};

/// @brief One I²C transfer as the bus saw it (tests).
struct I2cTransfer {
    std::uint64_t tNs = 0;             ///< start, ns
    std::uint8_t address = 0;          ///< 7-bit address
    std::vector<std::uint8_t> tx;      ///< bytes written
    std::vector<std::uint8_t> rx;      ///< bytes read
    I2cStatus status = I2cStatus::Ok;  ///< result
};

/// @brief The simulated board: clock, I²C bus with the chip models, UART pipe, trigger.
class HostBoard {
public:
    /// @param params options @param motion true motion of the board (empty: still, drivers off)
    explicit HostBoard(const HostBoardParams& params = HostBoardParams(),
                       devices::sim::MotionSource motion = devices::sim::MotionSource());
    HostBoard(const HostBoard&) = delete;
    HostBoard& operator=(const HostBoard&) = delete;

    /// @brief The board interface for RimuApp (valid while this object lives).
    BoardIo io();
    /// @brief Simulated time, ns since power-up.
    std::uint64_t nowNs() const { return m_nowNs; }
    /// @brief Moves time forward to `tNs` (never back) and delivers the UART bytes sent by then.
    void advanceTo(std::uint64_t tNs);

    /// @brief Receives every transmitted chunk with the time its last byte left, ns.
    void setTxSink(std::function<void(const std::uint8_t*, std::size_t, std::uint64_t)> sink) {
        m_sink = std::move(sink);
    }
    /// @brief PA1 as a function of time (empty: low).
    void setTrigger(std::function<bool(std::uint64_t)> trigger) { m_trigger = std::move(trigger); }
    /// @brief Record every I²C transfer from now on (or stop).
    void setI2cLog(bool on) { m_logging = on; }
    /// @brief The recorded transfers.
    const std::vector<I2cTransfer>& i2cLog() const { return m_log; }
    /// @brief Forgets the recorded transfers.
    void clearI2cLog() { m_log.clear(); }
    /// @brief Bytes refused because the transmit buffer was full.
    std::uint64_t uartRefusedBytes() const { return m_refused; }

    /// @brief The chip models (null when not populated).
    Lsm6ds33Model* lsm() { return m_lsm.get(); }
    /// @brief The LIS3MDL model.
    Lis3mdlModel* lis() { return m_lis.get(); }
    /// @brief The BNO055 model.
    Bno055Model* bno() { return m_bno.get(); }
    /// @brief The sensor model.
    const devices::sim::RimuSensorModel& sensorModel() const { return m_model; }
    /// @brief The board's true motion at `tNs` (tests compare the on-board fusion with it).
    devices::sim::BoardTruth truthAt(std::uint64_t tNs) const;

private:
    devices::sim::RimuReading readingAt(std::uint64_t tNs);
    RegisterModel* find(std::uint8_t address);
    I2cStatus transfer(std::uint8_t address, const std::uint8_t* tx, std::uint16_t txLength, std::uint8_t* rx,
                       std::uint16_t rxLength);
    bool uartWrite(const std::uint8_t* data, std::uint16_t length);

    static I2cStatus busWrite(void* context, std::uint8_t address, const std::uint8_t* data, std::uint16_t length);
    static I2cStatus busWriteRead(void* context, std::uint8_t address, const std::uint8_t* tx, std::uint16_t txLength,
                                  std::uint8_t* rx, std::uint16_t rxLength);
    static std::uint32_t clockMicros(void* context);
    static void clockDelay(void* context, std::uint32_t micros);
    static bool uartWriteThunk(void* context, const std::uint8_t* data, std::uint16_t length);
    static bool triggerThunk(void* context);

    struct TxChunk {
        std::uint64_t doneNs;
        std::vector<std::uint8_t> bytes;
    };

    HostBoardParams m_params;
    devices::sim::MotionSource m_motion;
    devices::sim::RimuSensorModel m_model;
    devices::sim::BoardKinematics m_kinematics;
    devices::sim::RimuReading m_reading;
    bool m_haveReading = false;
    std::unique_ptr<Lsm6ds33Model> m_lsm;
    std::unique_ptr<Lis3mdlModel> m_lis;
    std::unique_ptr<Bno055Model> m_bno;
    std::uint64_t m_nowNs = 0;
    std::function<void(const std::uint8_t*, std::size_t, std::uint64_t)> m_sink;
    std::function<bool(std::uint64_t)> m_trigger;
    std::deque<TxChunk> m_tx;
    std::uint64_t m_txFreeNs = 0;  // when the transmitter has sent everything queued
    std::uint64_t m_refused = 0;
    bool m_logging = false;
    std::vector<I2cTransfer> m_log;
};

/// @brief The RIMU firmware on the host board: RimuApp + HostBoard + the tick loop.
class HostFirmware {
public:
    /// @param board board options @param config application options (the simulated capability is added)
    /// @param motion true motion of the board
    explicit HostFirmware(const HostBoardParams& board = HostBoardParams(), const RimuAppConfig& config = {},
                          devices::sim::MotionSource motion = devices::sim::MotionSource());
    /// @brief Power-up: initialises the sensors (the BNO055 boot takes 650 ms of simulated time).
    void powerUp();
    /// @brief Bytes from the host; the application sees them at the start of the next loop iteration.
    void hostWrite(const std::uint8_t* data, std::size_t length);
    /// @brief Runs the main loop until simulated time `tNs`.
    void runUntil(std::uint64_t tNs);
    /// @brief Runs the main loop for `seconds` of simulated time.
    void runFor(double seconds);
    /// @brief The board.
    HostBoard& board() { return m_board; }
    /// @brief The application.
    RimuApp& app() { return m_app; }
    /// @brief Board ticks so far.
    std::uint64_t ticks() const { return m_ticks; }

private:
    HostBoard m_board;
    RimuApp m_app;
    std::deque<std::uint8_t> m_rx;
    std::uint64_t m_ticks = 0;
};

/// @brief Host ns of board tick `tick` (tick k at k/kTickHz s).
inline std::uint64_t tickTimeNs(std::uint64_t tick) { return tick * 1000000000ULL / kTickHz; }

}  // namespace rimu::firmware::host
