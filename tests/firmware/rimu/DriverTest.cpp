// SPDX-License-Identifier: Apache-2.0
// The sensor drivers against the register models on the host board's I²C bus: identity checks, the exact
// initialisation sequences (register, value, order), burst reads (one transfer, register address, byte order),
// the LIS3MDL's auto-increment flag, the BNO055's boot wait, clock stretching within and beyond the bus timeout,
// and the status registers.
#include "FirmwareTestSupport.hpp"
#include "drivers/Bno055.hpp"
#include "drivers/Lis3mdl.hpp"
#include "drivers/Lsm6ds33.hpp"

#include <gtest/gtest.h>

#include <utility>
#include <vector>

namespace rimu::firmware::test {
namespace {

using Writes = std::vector<std::pair<std::uint8_t, std::uint8_t>>;
constexpr std::uint64_t kMs = 1000000ULL;

/// Transfers to `address` in the board's log.
std::vector<host::I2cTransfer> transfersTo(const host::HostBoard& board, std::uint8_t address) {
    std::vector<host::I2cTransfer> out;
    for (const host::I2cTransfer& t : board.i2cLog()) {
        if (t.address == address) {
            out.push_back(t);
        }
    }
    return out;
}

TEST(Lsm6ds33DriverTest, InitChecksIdentityResetsAndConfiguresTheLegacyRanges) {
    host::HostBoard board;
    board.setI2cLog(true);
    Lsm6ds33 lsm(board.io().i2c, board.io().clock);
    ASSERT_EQ(lsm.init(), SensorStatus::Ok);
    EXPECT_TRUE(lsm.present());
    EXPECT_EQ(board.lsm()->writes(), (Writes{{0x12, 0x05}, {0x12, 0x44}, {0x10, 0x7C}, {0x11, 0x78}}));
    EXPECT_DOUBLE_EQ(board.lsm()->gyroLsb(), board.sensorModel().params().lsm.gyro.lsb);  // ±1000 °/s
    EXPECT_DOUBLE_EQ(board.lsm()->accLsb(), board.sensorModel().params().lsm.acc.lsb);    // ±8 g
    EXPECT_DOUBLE_EQ(board.lsm()->outputRate(), 833.0);
    const std::vector<host::I2cTransfer> t = transfersTo(board, 0x6B);
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.front().tx, std::vector<std::uint8_t>{0x0F});  // WHO_AM_I first
}

TEST(Lsm6ds33DriverTest, BurstReadIsOneLittleEndianTransferFromOutTemp) {
    host::HostBoard board;
    board.setI2cLog(true);
    Lsm6ds33 lsm(board.io().i2c, board.io().clock);  // not initialised: powered down, the outputs hold what we poke
    const std::uint8_t bytes[14] = {0x34, 0x12, 0xAB, 0xCD, 0x01, 0x80, 0xFF, 0x7F, 0x00, 0x00, 0xFF, 0xFF, 0x10, 0x00};
    for (std::uint8_t i = 0; i < 14; ++i) {
        board.lsm()->poke(static_cast<std::uint8_t>(0x20 + i), bytes[i]);
    }
    Lsm6ds33Sample s;
    ASSERT_EQ(lsm.read(s), I2cStatus::Ok);
    EXPECT_EQ(s.temperature, 0x1234);
    EXPECT_EQ(s.gyro[0], static_cast<std::int16_t>(0xCDAB));
    EXPECT_EQ(s.gyro[1], -32767);
    EXPECT_EQ(s.gyro[2], 32767);
    EXPECT_EQ(s.acc[0], 0);
    EXPECT_EQ(s.acc[1], -1);
    EXPECT_EQ(s.acc[2], 16);
    ASSERT_EQ(board.i2cLog().size(), 1u);
    EXPECT_EQ(board.i2cLog()[0].tx, std::vector<std::uint8_t>{0x20});
    EXPECT_EQ(board.i2cLog()[0].rx.size(), 14u);
}

TEST(Lsm6ds33DriverTest, MissingAndWrongChips) {
    host::HostBoardParams params;
    params.lsmPresent = false;
    host::HostBoard missing(params);
    Lsm6ds33 a(missing.io().i2c, missing.io().clock);
    EXPECT_EQ(a.init(), SensorStatus::NotFound);
    EXPECT_FALSE(a.present());
    host::HostBoard wrong;
    wrong.lsm()->poke(0x0F, 0x6A);
    Lsm6ds33 b(wrong.io().i2c, wrong.io().clock);
    EXPECT_EQ(b.init(), SensorStatus::WrongId);
    // At the other SA0 address there is nothing.
    host::HostBoard board;
    Lsm6ds33 c(board.io().i2c, board.io().clock, lsm6ds33::kAddressLow);
    EXPECT_EQ(c.init(), SensorStatus::NotFound);
}

TEST(Lis3mdlDriverTest, InitSequenceAndReadsUseTheAutoIncrementFlag) {
    host::HostBoard board;
    board.setI2cLog(true);
    Lis3mdl lis(board.io().i2c, board.io().clock);
    ASSERT_EQ(lis.init(), SensorStatus::Ok);
    EXPECT_EQ(board.lis()->writes(),
              (Writes{{0x21, 0x04}, {0x20, 0x22}, {0x21, 0x00}, {0x23, 0x04}, {0x24, 0x40}, {0x22, 0x00}}));
    EXPECT_DOUBLE_EQ(board.lis()->magLsb(), board.sensorModel().params().lis.mag.lsb);  // ±4 G
    EXPECT_DOUBLE_EQ(board.lis()->outputRate(), 560.0);
    board.clearI2cLog();
    Lis3mdlSample s;
    ASSERT_EQ(lis.read(s), I2cStatus::Ok);
    ASSERT_EQ(board.i2cLog().size(), 1u);
    EXPECT_EQ(board.i2cLog()[0].tx, std::vector<std::uint8_t>{0xA8});  // OUT_X_L | auto-increment
    const std::vector<std::uint8_t>& rx = board.i2cLog()[0].rx;
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.mag[i], static_cast<std::int16_t>(rx[2 * i] | (rx[2 * i + 1] << 8)));
        EXPECT_EQ(s.mag[i],
                  static_cast<std::int16_t>(board.lis()->reg(static_cast<std::uint8_t>(0x28 + 2 * i)) |
                                            (board.lis()->reg(static_cast<std::uint8_t>(0x29 + 2 * i)) << 8)));
    }
    EXPECT_NE(s.mag[0], s.mag[1]);  // a non-incrementing burst would repeat OUT_X_L
    // 100 Hz reads: ultra-high performance at 155 Hz.
    ASSERT_EQ(lis.configureRate(100), I2cStatus::Ok);
    EXPECT_DOUBLE_EQ(board.lis()->outputRate(), 155.0);
    EXPECT_EQ(board.lis()->reg(0x23), 0x0C);
}

TEST(Bno055DriverTest, InitWaitsForTheBootAndConfiguresNdof) {
    host::HostBoard board;
    board.setI2cLog(true);
    Bno055 bno(board.io().i2c, board.io().clock);
    ASSERT_EQ(bno.init(), SensorStatus::Ok);
    EXPECT_GE(board.nowNs(), 650 * kMs);
    const std::vector<host::I2cTransfer> t = transfersTo(board, 0x28);
    ASSERT_GT(t.size(), 10u);
    EXPECT_EQ(t.front().status, I2cStatus::AddressNack);  // booting
    std::size_t firstOk = 0;
    while (t[firstOk].status != I2cStatus::Ok) {
        ++firstOk;
    }
    EXPECT_GE(t[firstOk].tNs, 650 * kMs);
    EXPECT_LT(t[firstOk].tNs, 680 * kMs);  // polled every 10 ms
    EXPECT_EQ(board.bno()->writes(),
              (Writes{{0x07, 0x00}, {0x3D, 0x00}, {0x3E, 0x00}, {0x3B, 0x00}, {0x3F, 0x00}, {0x3D, 0x0C}}));
    EXPECT_EQ(board.bno()->mode(), 0x0C);
    EXPECT_EQ(bno.powerOnSelfTest(), 0x0F);
}

TEST(Bno055DriverTest, OneBurstPerSampleCoversTheRequestedBlocks) {
    host::HostBoard board;
    Bno055 bno(board.io().i2c, board.io().clock);
    ASSERT_EQ(bno.init(), SensorStatus::Ok);
    board.advanceTo(board.nowNs() + 20 * kMs);
    board.setI2cLog(true);
    Bno055Sample s;
    ASSERT_EQ(bno.read(kBnoRaw | kBnoQuat, s), I2cStatus::Ok);
    ASSERT_EQ(board.i2cLog().size(), 1u);
    EXPECT_EQ(board.i2cLog()[0].tx, std::vector<std::uint8_t>{0x08});
    EXPECT_EQ(board.i2cLog()[0].rx.size(), 32u);  // ACC … QUA
    auto reg16 = [&](std::uint8_t r) {
        return static_cast<std::int16_t>(board.bno()->reg(r) |
                                         (board.bno()->reg(static_cast<std::uint8_t>(r + 1)) << 8));
    };
    for (std::uint8_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.acc[i], reg16(static_cast<std::uint8_t>(0x08 + 2 * i)));
        EXPECT_EQ(s.mag[i], reg16(static_cast<std::uint8_t>(0x0E + 2 * i)));
        EXPECT_EQ(s.gyro[i], reg16(static_cast<std::uint8_t>(0x14 + 2 * i)));
    }
    for (std::uint8_t i = 0; i < 4; ++i) {
        EXPECT_EQ(s.quat[i], reg16(static_cast<std::uint8_t>(0x20 + 2 * i)));
    }
    EXPECT_GT(s.acc[2], 900);  // about 1 g up at 100 LSB per m/s²
    board.clearI2cLog();
    ASSERT_EQ(bno.read(kBnoRaw | kBnoQuat | kBnoLinAcc, s), I2cStatus::Ok);
    EXPECT_EQ(board.i2cLog()[0].rx.size(), 38u);  // … LIA
    board.clearI2cLog();
    ASSERT_EQ(bno.read(kBnoRaw, s), I2cStatus::Ok);
    EXPECT_EQ(board.i2cLog()[0].rx.size(), 18u);
}

TEST(Bno055DriverTest, ClockStretchingWithinTheTimeoutCostsTimeBeyondItFails) {
    host::HostBoard board;
    Bno055 bno(board.io().i2c, board.io().clock);
    ASSERT_EQ(bno.init(), SensorStatus::Ok);
    board.advanceTo(board.nowNs() + 20 * kMs);
    Bno055Sample s;
    std::uint64_t t0 = board.nowNs();
    ASSERT_EQ(bno.read(kBnoRaw, s), I2cStatus::Ok);
    const std::uint64_t plain = board.nowNs() - t0;
    EXPECT_NEAR(static_cast<double>(plain), (2 + 9 * 2 + 1 + 9 * 19) * 2500.0, 1.0);  // bits at 400 kHz
    board.bno()->options().stretchUs = 800.0;
    t0 = board.nowNs();
    ASSERT_EQ(bno.read(kBnoRaw, s), I2cStatus::Ok);
    EXPECT_EQ(board.nowNs() - t0, plain + 800000U);
    EXPECT_EQ(bno.errors(), 0u);
    // Longer than the master's 10 ms timeout: both attempts fail, the sample keeps its values.
    const Bno055Sample before = s;
    board.bno()->options().stretchUs = 25000.0;
    t0 = board.nowNs();
    EXPECT_EQ(bno.read(kBnoRaw, s), I2cStatus::Timeout);
    EXPECT_EQ(board.nowNs() - t0, 2 * 10 * kMs);
    EXPECT_EQ(bno.errors(), 2u);
    for (int i = 0; i < 3; ++i) {
        EXPECT_EQ(s.acc[i], before.acc[i]);
    }
    board.bno()->options().stretchUs = 0.0;
    EXPECT_EQ(bno.read(kBnoRaw, s), I2cStatus::Ok);
}

TEST(Bno055DriverTest, StatusRegistersAndSelfTest) {
    host::HostBoardParams params;
    params.bno.selfTestResult = 0x0E;  // accelerometer failed
    host::HostBoard board(params);
    Bno055 bno(board.io().i2c, board.io().clock);
    ASSERT_EQ(bno.init(), SensorStatus::Ok);
    board.advanceTo(board.nowNs() + 4500 * kMs);
    Bno055Status st;
    ASSERT_EQ(bno.readStatus(st), I2cStatus::Ok);
    EXPECT_EQ(st.calibStat, 0xFF);
    EXPECT_EQ(st.sysStatus, 5);
    EXPECT_EQ(st.selfTest, 0x0E);  // the power-on self-test
    EXPECT_EQ(st.sysError, 0);
    board.bno()->options().selfTestResult = 0x0F;
    const std::uint64_t t0 = board.nowNs();
    ASSERT_EQ(bno.runSelfTest(), I2cStatus::Ok);
    EXPECT_GE(board.nowNs() - t0, 400 * kMs);
    EXPECT_EQ(board.bno()->mode(), 0x0C);  // back in NDOF
    ASSERT_EQ(bno.readStatus(st), I2cStatus::Ok);
    EXPECT_EQ(st.selfTest, 0x0F);
}

}  // namespace
}  // namespace rimu::firmware::test
