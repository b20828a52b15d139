// SPDX-License-Identifier: Apache-2.0
#include "board/host/HostBoard.hpp"

#include <algorithm>
#include <cmath>

namespace rimu::firmware::host {

namespace sim = devices::sim;

HostBoard::HostBoard(const HostBoardParams& params, sim::MotionSource motion)
    : m_params(params),
      m_motion(std::move(motion)),
      m_model(params.model, sim::deriveSeed(params.seed, 201)),
      m_kinematics(params.model.mount, params.model.vibration, params.model.magnetic,
                   sim::deriveSeed(params.seed, 202)) {
    auto source = [this](std::uint64_t tNs) { return readingAt(tNs); };
    if (params.lsmPresent) {
        m_lsm = std::make_unique<Lsm6ds33Model>(source, params.model.lsm);
    }
    if (params.lisPresent) {
        m_lis = std::make_unique<Lis3mdlModel>(source, params.model.lis);
    }
    if (params.bnoPresent) {
        m_bno = std::make_unique<Bno055Model>(source, params.model.bno, params.bno);
    }
}

BoardIo HostBoard::io() {
    BoardIo io{};
    io.context = this;
    io.i2c = I2cBus{this, &HostBoard::busWrite, &HostBoard::busWriteRead};
    io.clock = BoardClock{this, &HostBoard::clockMicros, &HostBoard::clockDelay};
    io.uartWrite = &HostBoard::uartWriteThunk;
    io.triggerLevel = &HostBoard::triggerThunk;
    return io;
}

sim::BoardTruth HostBoard::truthAt(std::uint64_t tNs) const {
    const double t = static_cast<double>(tNs) * 1e-9;
    const sim::JigMotionState motion = m_motion ? m_motion(t) : sim::JigMotionState();
    return m_kinematics.truth(motion, t);
}

sim::RimuReading HostBoard::readingAt(std::uint64_t tNs) {
    const double t = static_cast<double>(tNs) * 1e-9;
    if (!m_haveReading || t > m_reading.time) {
        m_reading = m_model.read(truthAt(tNs), t);
        m_haveReading = true;
    }
    return m_reading;
}

void HostBoard::advanceTo(std::uint64_t tNs) {
    m_nowNs = std::max(m_nowNs, tNs);
    while (!m_tx.empty() && m_tx.front().doneNs <= m_nowNs) {
        const TxChunk chunk = std::move(m_tx.front());
        m_tx.pop_front();
        if (m_sink) {
            m_sink(chunk.bytes.data(), chunk.bytes.size(), chunk.doneNs);
        }
    }
}

RegisterModel* HostBoard::find(std::uint8_t address) {
    for (RegisterModel* m : {static_cast<RegisterModel*>(m_lsm.get()), static_cast<RegisterModel*>(m_lis.get()),
                             static_cast<RegisterModel*>(m_bno.get())}) {
        if (m != nullptr && m->address() == address) {
            return m;
        }
    }
    return nullptr;
}

I2cStatus HostBoard::transfer(std::uint8_t address, const std::uint8_t* tx, std::uint16_t txLength, std::uint8_t* rx,
                              std::uint16_t rxLength) {
    const std::uint64_t start = m_nowNs;
    const double bitNs = 1e9 / m_params.i2cHz;
    // START + address + ack, data bytes with their acks, a repeated START + address for a read, STOP.
    const double bits = 2.0 + 9.0 * (1.0 + txLength) + (rxLength > 0 ? 1.0 + 9.0 * (1.0 + rxLength) : 0.0);
    RegisterModel* model = find(address);
    I2cStatus status = I2cStatus::Ok;
    if (model == nullptr || !model->acknowledges(start)) {
        status = I2cStatus::AddressNack;
        advanceTo(start + static_cast<std::uint64_t>(11.0 * bitNs));
    } else {
        const std::uint64_t stretch = model->stretchNs(start);
        const auto timeout = static_cast<std::uint64_t>(m_params.i2cTimeoutUs * 1000.0);
        if (stretch > timeout) {
            status = I2cStatus::Timeout;
            advanceTo(start + timeout);
        } else {
            model->write(tx, txLength, start);
            if (rxLength > 0) {
                model->read(rx, rxLength, start);
            }
            advanceTo(start + static_cast<std::uint64_t>(bits * bitNs) + stretch);
        }
    }
    if (m_logging) {
        I2cTransfer t;
        t.tNs = start;
        t.address = address;
        t.tx.assign(tx, tx + txLength);
        if (status == I2cStatus::Ok && rx != nullptr) {
            t.rx.assign(rx, rx + rxLength);
        }
        t.status = status;
        m_log.push_back(std::move(t));
    }
    return status;
}

bool HostBoard::uartWrite(const std::uint8_t* data, std::uint16_t length) {
    if (m_params.uartBaud <= 0.0) {
        if (m_sink) {
            m_sink(data, length, m_nowNs);
        }
        return true;
    }
    const double byteNs = 10.0 * 1e9 / m_params.uartBaud;
    const std::uint64_t busyFrom = std::max(m_txFreeNs, m_nowNs);
    const double pendingBytes = static_cast<double>(busyFrom - m_nowNs) / byteNs;
    if (pendingBytes + length > static_cast<double>(m_params.uartBufferBytes)) {
        m_refused += length;
        return false;
    }
    m_txFreeNs = busyFrom + static_cast<std::uint64_t>(std::llround(length * byteNs));
    m_tx.push_back(TxChunk{m_txFreeNs, std::vector<std::uint8_t>(data, data + length)});
    return true;
}

I2cStatus HostBoard::busWrite(void* context, std::uint8_t address, const std::uint8_t* data, std::uint16_t length) {
    return static_cast<HostBoard*>(context)->transfer(address, data, length, nullptr, 0);
}

I2cStatus HostBoard::busWriteRead(void* context, std::uint8_t address, const std::uint8_t* tx, std::uint16_t txLength,
                                  std::uint8_t* rx, std::uint16_t rxLength) {
    return static_cast<HostBoard*>(context)->transfer(address, tx, txLength, rx, rxLength);
}

std::uint32_t HostBoard::clockMicros(void* context) {
    return static_cast<std::uint32_t>((static_cast<HostBoard*>(context)->m_nowNs / 1000ULL) & 0xFFFFFFFFULL);
}

void HostBoard::clockDelay(void* context, std::uint32_t micros) {
    auto* board = static_cast<HostBoard*>(context);
    board->advanceTo(board->m_nowNs + std::uint64_t{micros} * 1000ULL);
}

bool HostBoard::uartWriteThunk(void* context, const std::uint8_t* data, std::uint16_t length) {
    return static_cast<HostBoard*>(context)->uartWrite(data, length);
}

bool HostBoard::triggerThunk(void* context) {
    auto* board = static_cast<HostBoard*>(context);
    return board->m_trigger ? board->m_trigger(board->m_nowNs) : false;
}

// ---------------------------------------------------------------------------------------------------------------

namespace {
RimuAppConfig simulated(RimuAppConfig config) {
    config.extraCapabilities |= core::protocol::kFramedCapSimulated;
    return config;
}
}  // namespace

HostFirmware::HostFirmware(const HostBoardParams& board, const RimuAppConfig& config, sim::MotionSource motion)
    : m_board(board, std::move(motion)), m_app(m_board.io(), simulated(config)) {}

void HostFirmware::powerUp() {
    m_app.init();
    // The board starts its tick timer after the initialisation, as the SAMC21 board does.
    m_ticks = m_board.nowNs() * kTickHz / 1000000000ULL;
}

void HostFirmware::hostWrite(const std::uint8_t* data, std::size_t length) {
    m_rx.insert(m_rx.end(), data, data + length);
}

void HostFirmware::runUntil(std::uint64_t tNs) {
    for (;;) {
        const std::uint64_t next = tickTimeNs(m_ticks + 1);
        if (next > tNs) {
            m_board.advanceTo(tNs);
            return;
        }
        m_board.advanceTo(next);  // no-op when the work of earlier ticks ran past it: ticks then catch up
        while (!m_rx.empty()) {
            const std::uint8_t byte = m_rx.front();
            m_rx.pop_front();
            m_app.receive(byte);
        }
        ++m_ticks;
        m_app.tick();
    }
}

void HostFirmware::runFor(double seconds) {
    runUntil(m_board.nowNs() + static_cast<std::uint64_t>(std::llround(seconds * 1e9)));
}

}  // namespace rimu::firmware::host
