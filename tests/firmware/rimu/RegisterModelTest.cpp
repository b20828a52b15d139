// SPDX-License-Identifier: Apache-2.0
// The chip register models of the host board: known physical values → the counts of the datasheets' sensitivities
// at each full scale, identities and reset values, auto-increment rules, byte order, power modes, resets, the
// BNO055's boot, modes, units, status and calibration registers.
#include "board/host/RegisterModels.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace rimu::firmware::host {
namespace {

namespace sim = devices::sim;

constexpr std::uint64_t kMs = 1000000ULL;

/// A source that always reports the same physical values.
sim::RimuReading fixedReading() {
    sim::RimuReading r;
    r.lsmGyr = sim::Vec3{100.0, -50.0, 10.5};    // °/s
    r.lsmAcc = sim::Vec3{1.0, -0.5, 0.25};       // g
    r.lisMag = sim::Vec3{50.0, -25.0, 12.5};     // µT = 0.5, −0.25, 0.125 G
    r.bnoAcc = sim::Vec3{0.0, 0.5, 1.0};         // g
    r.bnoGyr = sim::Vec3{10.0, -20.0, 0.5};      // °/s
    r.bnoMag = sim::Vec3{40.0, -10.0, 0.03125};  // µT
    r.bnoLinAcc = sim::Vec3{0.1, 0.0, -0.2};     // g
    r.temperature = 30.0;
    r.raw.bnoQuat[0] = 16384;  // identity, 2^14
    return r;
}

ReadingSource fixedSource(int* calls = nullptr) {
    return [calls](std::uint64_t tNs) {
        if (calls != nullptr) {
            ++*calls;
        }
        sim::RimuReading r = fixedReading();
        r.time = static_cast<double>(tNs) * 1e-9;
        return r;
    };
}

void writeReg(RegisterModel& m, std::uint8_t reg, std::uint8_t value, std::uint64_t t = 0) {
    const std::uint8_t b[2] = {reg, value};
    m.write(b, 2, t);
}

std::vector<std::uint8_t> readRegs(RegisterModel& m, std::uint8_t reg, std::size_t n, std::uint64_t t = 0) {
    m.write(&reg, 1, t);
    std::vector<std::uint8_t> out(n);
    m.read(out.data(), n, t);
    return out;
}

std::int16_t le16(const std::vector<std::uint8_t>& b, int index) {
    const auto i = static_cast<std::size_t>(index);
    return static_cast<std::int16_t>(static_cast<std::uint16_t>(b[i] | (b[i + 1] << 8)));
}

TEST(Lsm6ds33ModelTest, IdentityResetValuesAndPowerDown) {
    Lsm6ds33Model m(fixedSource(), sim::LsmParams());
    EXPECT_EQ(m.address(), 0x6B);
    EXPECT_EQ(readRegs(m, 0x0F, 1)[0], 0x69);
    EXPECT_EQ(m.reg(0x12), 0x04);  // IF_INC
    EXPECT_EQ(m.reg(0x10), 0x00);
    EXPECT_EQ(m.outputRate(), 0.0);
    // Powered down: the outputs stay 0.
    for (std::uint8_t b : readRegs(m, 0x20, 14)) {
        EXPECT_EQ(b, 0);
    }
}

TEST(Lsm6ds33ModelTest, CountsFollowTheConfiguredFullScale) {
    Lsm6ds33Model m(fixedSource(), sim::LsmParams());
    writeReg(m, 0x10, 0x7C);  // 833 Hz, ±8 g
    writeReg(m, 0x11, 0x78);  // 833 Hz, ±1000 °/s
    EXPECT_DOUBLE_EQ(m.outputRate(), 833.0);
    std::vector<std::uint8_t> b = readRegs(m, 0x20, 14, 5 * kMs);
    EXPECT_EQ(le16(b, 0), 80);      // (30 − 25) °C · 16
    EXPECT_EQ(le16(b, 2), 2857);    // 100 / 0.035
    EXPECT_EQ(le16(b, 4), -1429);   // −50 / 0.035 = −1428.6
    EXPECT_EQ(le16(b, 6), 300);     // 10.5 / 0.035
    EXPECT_EQ(le16(b, 8), 4098);    // 1 / 0.000244 = 4098.4
    EXPECT_EQ(le16(b, 10), -2049);  // −2049.2
    EXPECT_EQ(le16(b, 12), 1025);   // 1024.6

    writeReg(m, 0x10, 0x70);  // ±2 g: 0.061 mg
    writeReg(m, 0x11, 0x70);  // ±245 °/s: 8.75 m°/s
    b = readRegs(m, 0x22, 12, 6 * kMs);
    EXPECT_EQ(le16(b, 0), 11429);  // 100 / 0.00875 = 11428.6
    EXPECT_EQ(le16(b, 6), 16393);  // 1 / 0.000061
    EXPECT_EQ(le16(b, 10), 4098);  // 0.25 / 0.000061 = 4098.4
    writeReg(m, 0x11, 0x7C);       // ±2000 °/s: 70 m°/s
    writeReg(m, 0x10, 0x74);       // ±16 g: 0.488 mg
    b = readRegs(m, 0x22, 12, 7 * kMs);
    EXPECT_EQ(le16(b, 0), 1429);  // 1428.6
    EXPECT_EQ(le16(b, 6), 2049);  // 2049.2
    writeReg(m, 0x11, 0x72);      // FS_125: 4.375 m°/s, and 100 °/s saturates
    b = readRegs(m, 0x22, 2, 8 * kMs);
    EXPECT_EQ(le16(b, 0), 22857);  // 100 / 0.004375 = 22857.1
}

TEST(Lsm6ds33ModelTest, AutoIncrementByteOrderAndSoftwareReset) {
    Lsm6ds33Model m(fixedSource(), sim::LsmParams());
    writeReg(m, 0x11, 0x78);
    // IF_INC off: a burst reads one register over and over.
    writeReg(m, 0x12, 0x00);
    std::vector<std::uint8_t> b = readRegs(m, 0x22, 4, kMs);
    EXPECT_EQ(b[0], b[1]);
    EXPECT_EQ(b[0], b[2]);
    EXPECT_EQ(b[0], static_cast<std::uint8_t>(2857 & 0xFF));
    // BLE: high byte first.
    writeReg(m, 0x12, 0x06);
    b = readRegs(m, 0x22, 2, 2 * kMs);
    EXPECT_EQ(b[0], static_cast<std::uint8_t>(2857 >> 8));
    EXPECT_EQ(b[1], static_cast<std::uint8_t>(2857 & 0xFF));
    // SW_RESET: back to the reset values.
    writeReg(m, 0x12, 0x01);
    EXPECT_EQ(m.reg(0x12), 0x04);
    EXPECT_EQ(m.reg(0x11), 0x00);
    EXPECT_EQ(m.reg(0x0F), 0x69);
    // WHO_AM_I is read-only.
    writeReg(m, 0x0F, 0x00);
    EXPECT_EQ(m.reg(0x0F), 0x69);
}

TEST(Lsm6ds33ModelTest, SamplesAtItsOutputRateAndHolds) {
    int calls = 0;
    Lsm6ds33Model m(fixedSource(&calls), sim::LsmParams());
    writeReg(m, 0x11, 0x40);  // 104 Hz
    readRegs(m, 0x22, 6, 1 * kMs);
    readRegs(m, 0x22, 6, 5 * kMs);  // same 9.6 ms period: held
    EXPECT_EQ(calls, 1);
    readRegs(m, 0x22, 6, 11 * kMs);
    EXPECT_EQ(calls, 2);
}

TEST(Lis3mdlModelTest, IdentityPowerDownAndFullScales) {
    Lis3mdlModel m(fixedSource(), sim::LisParams());
    EXPECT_EQ(m.address(), 0x1E);
    EXPECT_EQ(readRegs(m, 0x0F, 1)[0], 0x3D);
    EXPECT_EQ(m.reg(0x22), 0x03);  // power-down at reset
    EXPECT_EQ(m.outputRate(), 0.0);
    for (std::uint8_t b : readRegs(m, 0xA8, 6)) {
        EXPECT_EQ(b, 0);
    }
    writeReg(m, 0x20, 0x22);  // medium performance, FAST_ODR: 560 Hz
    writeReg(m, 0x22, 0x00);  // continuous
    EXPECT_DOUBLE_EQ(m.outputRate(), 560.0);
    std::vector<std::uint8_t> b = readRegs(m, 0xA8, 6, kMs);  // bit 7: auto-increment
    EXPECT_EQ(le16(b, 0), 3421);                              // 0.5 G · 6842
    EXPECT_EQ(le16(b, 2), -1711);                             // −0.25 G · 6842 = −1710.5, rounded away from 0
    EXPECT_EQ(le16(b, 4), 855);                               // 855.25
    writeReg(m, 0x21, 0x60);                                  // ±16 G: 1711 LSB/G
    b = readRegs(m, 0xA8, 6, 2 * kMs);
    EXPECT_EQ(le16(b, 0), 856);  // 855.5
    writeReg(m, 0x20, 0x62);     // ultra-high performance with FAST_ODR: 155 Hz
    EXPECT_DOUBLE_EQ(m.outputRate(), 155.0);
    writeReg(m, 0x20, 0x10);  // no FAST_ODR, DO = 100: 10 Hz
    EXPECT_DOUBLE_EQ(m.outputRate(), 10.0);
}

TEST(Lis3mdlModelTest, AutoIncrementNeedsBit7AndSoftResetRestoresDefaults) {
    Lis3mdlModel m(fixedSource(), sim::LisParams());
    writeReg(m, 0x20, 0x22);
    writeReg(m, 0x22, 0x00);
    const std::vector<std::uint8_t> b = readRegs(m, 0x28, 3, kMs);  // no bit 7: OUT_X_L three times
    EXPECT_EQ(b[0], static_cast<std::uint8_t>(3421 & 0xFF));
    EXPECT_EQ(b[1], b[0]);
    EXPECT_EQ(b[2], b[0]);
    writeReg(m, 0x21, 0x04);  // SOFT_RST
    EXPECT_EQ(m.reg(0x20), 0x10);
    EXPECT_EQ(m.reg(0x21), 0x00);
    EXPECT_EQ(m.reg(0x22), 0x03);
}

TEST(Bno055ModelTest, BootsFor650MsThenAnswersItsIdentity) {
    Bno055Model m(fixedSource(), sim::BnoParams());
    EXPECT_EQ(m.address(), 0x28);
    EXPECT_FALSE(m.acknowledges(0));
    EXPECT_FALSE(m.acknowledges(649 * kMs));
    EXPECT_TRUE(m.acknowledges(650 * kMs));
    const std::vector<std::uint8_t> id = readRegs(m, 0x00, 4, 700 * kMs);
    EXPECT_EQ(id, (std::vector<std::uint8_t>{0xA0, 0xFB, 0x32, 0x0F}));
    EXPECT_EQ(m.mode(), 0);                               // CONFIGMODE
    EXPECT_EQ(readRegs(m, 0x39, 1, 700 * kMs)[0], 0);     // SYS_STATUS idle
    EXPECT_EQ(readRegs(m, 0x36, 1, 700 * kMs)[0], 0x0F);  // power-on self-test passed
    // CONFIGMODE: the outputs stay 0.
    for (std::uint8_t b : readRegs(m, 0x08, 18, 700 * kMs)) {
        EXPECT_EQ(b, 0);
    }
    // RST_SYS: no answer for another boot time.
    writeReg(m, 0x3F, 0x20, 800 * kMs);
    EXPECT_FALSE(m.acknowledges(1000 * kMs));
    EXPECT_TRUE(m.acknowledges(1450 * kMs));
}

TEST(Bno055ModelTest, DefaultUnitsAndTheAlternatives) {
    Bno055Model m(fixedSource(), sim::BnoParams());
    const std::uint64_t t0 = 700 * kMs;
    writeReg(m, 0x3D, 0x0C, t0);  // NDOF
    std::vector<std::uint8_t> b = readRegs(m, 0x08, 38, t0 + 20 * kMs);
    EXPECT_EQ(le16(b, 0), 0);
    EXPECT_EQ(le16(b, 2), 490);  // 0.5 g = 4.903 m/s², 100 LSB per m/s²: 490.3
    EXPECT_EQ(le16(b, 4), 981);  // 980.665
    EXPECT_EQ(le16(b, 6), 640);  // 40 µT · 16
    EXPECT_EQ(le16(b, 8), -160);
    EXPECT_EQ(le16(b, 10), 1);    // 0.5
    EXPECT_EQ(le16(b, 12), 160);  // 10 °/s · 16
    EXPECT_EQ(le16(b, 14), -320);
    EXPECT_EQ(le16(b, 16), 8);
    EXPECT_EQ(le16(b, 24), 16384);  // quaternion w
    EXPECT_EQ(le16(b, 32), 98);     // linear acc 0.1 g = 98.07
    EXPECT_EQ(le16(b, 36), -196);
    EXPECT_EQ(readRegs(m, 0x34, 1, t0 + 20 * kMs)[0], 30);  // TEMP, °C
    EXPECT_EQ(readRegs(m, 0x39, 1, t0 + 20 * kMs)[0], 5);   // fusion running
    // UNIT_SEL: acc in mg, rate in rad/s (900 LSB per rad/s).
    writeReg(m, 0x3B, 0x03, t0 + 30 * kMs);
    b = readRegs(m, 0x08, 18, t0 + 40 * kMs);
    EXPECT_EQ(le16(b, 4), 1000);
    EXPECT_EQ(le16(b, 12), 157);  // 10 °/s = 0.17453 rad/s · 900 = 157.08
    // A non-fusion mode (AMG): raw outputs, no quaternion, SYS_STATUS 6.
    writeReg(m, 0x3D, 0x07, t0 + 50 * kMs);
    b = readRegs(m, 0x08, 38, t0 + 70 * kMs);
    EXPECT_EQ(le16(b, 4), 1000);
    EXPECT_EQ(le16(b, 24), 0);
    EXPECT_EQ(readRegs(m, 0x39, 1, t0 + 70 * kMs)[0], 6);
}

TEST(Bno055ModelTest, CalibrationRisesWhileFusingAndSelfTestRunsInConfigMode) {
    Bno055ModelParams options;
    options.selfTestResult = 0x0D;  // gyro failed
    Bno055Model m(fixedSource(), sim::BnoParams(), options);
    const std::uint64_t t0 = 700 * kMs;
    writeReg(m, 0x3D, 0x0C, t0);
    EXPECT_EQ(readRegs(m, 0x35, 1, t0)[0], 0x00);
    // After 1 s: gyro 3 (1 s), acc ⌊3·1/3⌋ = 1, mag ⌊3·1/2⌋ = 1, sys ⌊3·1/4⌋ = 0.
    EXPECT_EQ(readRegs(m, 0x35, 1, t0 + 1000 * kMs)[0], (0 << 6) | (3 << 4) | (1 << 2) | 1);
    EXPECT_EQ(readRegs(m, 0x35, 1, t0 + 4000 * kMs)[0], 0xFF);
    // Self-test only in CONFIGMODE: SYS_STATUS 4 while it runs, then ST_RESULT.
    writeReg(m, 0x3F, 0x01, t0 + 4100 * kMs);  // ignored in NDOF
    EXPECT_EQ(readRegs(m, 0x39, 1, t0 + 4150 * kMs)[0], 5);
    writeReg(m, 0x3D, 0x00, t0 + 4200 * kMs);
    writeReg(m, 0x3F, 0x01, t0 + 4220 * kMs);
    EXPECT_EQ(readRegs(m, 0x39, 1, t0 + 4300 * kMs)[0], 4);
    EXPECT_EQ(readRegs(m, 0x39, 1, t0 + 4700 * kMs)[0], 0);
    EXPECT_EQ(readRegs(m, 0x36, 1, t0 + 4700 * kMs)[0], 0x0D);
}

TEST(Bno055ModelTest, PageOneIsSeparateAndClockStretchingIsReported) {
    Bno055ModelParams options;
    options.stretchUs = 120.0;
    options.dataStretchUs = 300.0;
    Bno055Model m(fixedSource(), sim::BnoParams(), options);
    EXPECT_EQ(m.stretchNs(700 * kMs), 120000U);
    writeReg(m, 0x07, 0x01, 700 * kMs);
    EXPECT_EQ(readRegs(m, 0x08, 1, 700 * kMs)[0], 0x0D);  // ACC_Config on page 1
    EXPECT_EQ(readRegs(m, 0x00, 1, 700 * kMs)[0], 0x00);  // no CHIP_ID there
    writeReg(m, 0x07, 0x00, 700 * kMs);
    EXPECT_EQ(readRegs(m, 0x00, 1, 700 * kMs)[0], 0xA0);
    writeReg(m, 0x3D, 0x0C, 700 * kMs);
    EXPECT_EQ(m.stretchNs(800 * kMs), 420000U);  // longer while fusing
}

TEST(RegisterModelTest, DefaultFullScalesGiveTheSensorModelsCounts) {
    // With the real sensor model as the source, the registers at the legacy full scales hold RimuReading::raw.
    sim::RimuModelParams params;
    sim::RimuSensorModel model(params, 7);
    sim::BoardKinematics board(params.mount, params.vibration, params.magnetic, 8);
    sim::RimuReading last;
    ReadingSource source = [&](std::uint64_t tNs) {
        const double t = static_cast<double>(tNs) * 1e-9;
        sim::JigMotionState jig;
        jig.baseDeg = 30.0 * t;
        jig.baseRateDps = 30.0;
        last = model.read(board.truth(jig, t), t);
        return last;
    };
    Lsm6ds33Model lsm(source, params.lsm);
    Lis3mdlModel lis(source, params.lis);
    Bno055Model bno(source, params.bno);
    writeReg(lsm, 0x10, 0x7C);
    writeReg(lsm, 0x11, 0x78);
    writeReg(lis, 0x20, 0x22);
    writeReg(lis, 0x22, 0x00);
    writeReg(bno, 0x3D, 0x0C, 700 * kMs);
    for (int k = 0; k < 50; ++k) {
        const std::uint64_t t = 800 * kMs + static_cast<std::uint64_t>(k) * 10 * kMs;
        std::vector<std::uint8_t> b = readRegs(lsm, 0x20, 14, t);
        EXPECT_EQ(le16(b, 0), last.raw.lsmTemp);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(le16(b, 2 + 2 * i), last.raw.lsmGyro[i]);
            EXPECT_EQ(le16(b, 8 + 2 * i), last.raw.lsmAcc[i]);
        }
        b = readRegs(lis, 0xA8, 6, t + kMs);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(le16(b, 2 * i), last.raw.lisMag[i]);
        }
        b = readRegs(bno, 0x08, 38, t + 2 * kMs);
        for (int i = 0; i < 3; ++i) {
            EXPECT_EQ(le16(b, 2 * i), last.raw.bnoAcc[i]);
            EXPECT_EQ(le16(b, 6 + 2 * i), last.raw.bnoMag[i]);
            EXPECT_EQ(le16(b, 12 + 2 * i), last.raw.bnoGyro[i]);
            EXPECT_EQ(le16(b, 32 + 2 * i), last.raw.bnoLinAcc[i]);
        }
        for (int i = 0; i < 4; ++i) {
            EXPECT_EQ(le16(b, 24 + 2 * i), last.raw.bnoQuat[i]);
        }
    }
}

}  // namespace
}  // namespace rimu::firmware::host
