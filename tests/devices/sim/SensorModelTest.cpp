// SPDX-License-Identifier: Apache-2.0
// The sensor models: static statistics against the configuration (several seeds, bounds from the sample size),
// temperature drift, saturation and quantisation, magnetic dipoles, the lab-calibration iron, the board kinematics.
#include "devices/sim/SensorModels.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <vector>

namespace {

namespace sim = rimu::devices::sim;
using sim::Vec3;

constexpr double kPi = 3.14159265358979323846;

struct AxisStats {
    double mean = 0.0;
    double variance = 0.0;
    double lag1 = 0.0;  // lag-1 autocorrelation
};

AxisStats stats(const std::vector<double>& x) {
    AxisStats s;
    const double n = static_cast<double>(x.size());
    for (double v : x) {
        s.mean += v;
    }
    s.mean /= n;
    double c1 = 0.0;
    for (size_t i = 0; i < x.size(); ++i) {
        const double d = x[i] - s.mean;
        s.variance += d * d;
        if (i > 0) {
            c1 += d * (x[i - 1] - s.mean);
        }
    }
    s.lag1 = c1 / s.variance;
    s.variance /= n - 1.0;
    return s;
}

// Checks one axis of a sensor against its configuration: a stationary AR(1) process with standard deviation
// `sigma`, lag-1 correlation `phi`, plus uniform quantisation of `lsb`. Bounds are 5 standard errors of each
// estimator for N samples of an AR(1) process.
void expectAxis(const std::vector<double>& x, double mean, double sigma, double phi, double lsb, const char* what) {
    const auto n = static_cast<double>(x.size());
    const AxisStats s = stats(x);
    const double q = lsb * lsb / 12.0;
    const double var = sigma * sigma + q;
    const double seMean = std::sqrt(sigma * sigma * (1.0 + phi) / ((1.0 - phi) * n));
    EXPECT_NEAR(s.mean, mean, 5.0 * seMean + 0.05 * lsb) << what;
    const double seVar = std::sqrt(2.0 * (1.0 + phi * phi) / (n * (1.0 - phi * phi)));
    EXPECT_NEAR(s.variance / var, 1.0, 5.0 * seVar) << what;
    const double seLag = std::sqrt((1.0 - phi * phi) / n) + 1.0 / n;
    EXPECT_NEAR(s.lag1, phi * sigma * sigma / var, 5.0 * seLag) << what;
}

sim::RimuModelParams staticParams() {
    sim::RimuModelParams p;
    // Fixed temperature at the reference and no random walk: the means are then exactly the configured biases.
    p.temperature.warmUp = 0.0;
    p.temperature.wander = 0.0;
    for (sim::TriadParams* t : {&p.lsm.gyro, &p.lsm.acc, &p.lis.mag, &p.bno.acc, &p.bno.gyro, &p.bno.mag}) {
        t->biasRandomWalk = Vec3{0.0, 0.0, 0.0};
    }
    return p;
}

TEST(SensorModels, StaticStatisticsMatchTheConfiguration) {
    const sim::RimuModelParams p = staticParams();
    const double fs = 100.0;
    const int n = 20000;
    for (const uint64_t seed : {1ULL, 2ULL, 77ULL}) {
        sim::BoardKinematics board(p.mount, p.vibration, p.magnetic, seed);
        sim::RimuSensorModel model(p, seed);
        const sim::BoardTruth truth = board.truth(sim::JigMotionState(), 0.0);
        struct Channel {
            const char* name;
            const sim::TriadParams* params;
            Vec3 input;
            std::function<Vec3(const sim::RimuReading&)> value;
            std::vector<double> axis[3];
        };
        std::vector<Channel> channels;
        channels.push_back(
            {"lsm gyro",
             &p.lsm.gyro,
             truth.rate,
             [](const sim::RimuReading& r) {
                 return Vec3{double(r.raw.lsmGyro[0]), double(r.raw.lsmGyro[1]), double(r.raw.lsmGyro[2])};
             },
             {}});
        channels.push_back({"lsm acc",
                            &p.lsm.acc,
                            truth.specificForce,
                            [](const sim::RimuReading& r) {
                                return Vec3{double(r.raw.lsmAcc[0]), double(r.raw.lsmAcc[1]), double(r.raw.lsmAcc[2])};
                            },
                            {}});
        channels.push_back({"lis mag",
                            &p.lis.mag,
                            truth.field,
                            [](const sim::RimuReading& r) {
                                return Vec3{double(r.raw.lisMag[0]), double(r.raw.lisMag[1]), double(r.raw.lisMag[2])};
                            },
                            {}});
        channels.push_back({"bno acc",
                            &p.bno.acc,
                            truth.specificForce,
                            [](const sim::RimuReading& r) {
                                return Vec3{double(r.raw.bnoAcc[0]), double(r.raw.bnoAcc[1]), double(r.raw.bnoAcc[2])};
                            },
                            {}});
        channels.push_back(
            {"bno gyro",
             &p.bno.gyro,
             truth.rate,
             [](const sim::RimuReading& r) {
                 return Vec3{double(r.raw.bnoGyro[0]), double(r.raw.bnoGyro[1]), double(r.raw.bnoGyro[2])};
             },
             {}});
        channels.push_back({"bno mag",
                            &p.bno.mag,
                            truth.field,
                            [](const sim::RimuReading& r) {
                                return Vec3{double(r.raw.bnoMag[0]), double(r.raw.bnoMag[1]), double(r.raw.bnoMag[2])};
                            },
                            {}});
        std::vector<double> temperature;
        for (int k = 0; k < n; ++k) {
            const double t = k / fs;
            const sim::RimuReading r = model.read(board.truth(sim::JigMotionState(), t), t);
            for (Channel& c : channels) {
                const Vec3 v = c.value(r) * c.params->lsb;
                // The BNO055 magnetometer only updates at 20 Hz: one value per update.
                if (c.params->outputRate > 0.0 && k % static_cast<int>(fs / c.params->outputRate) != 0) {
                    continue;
                }
                for (uint8_t i = 0; i < 3; ++i) {
                    c.axis[i].push_back(v[i]);
                }
            }
            temperature.push_back(r.raw.lsmTemp / 16.0 + 25.0);  // LSM6DS33: 16 LSB/°C, 0 at 25 °C
        }
        for (const Channel& c : channels) {
            // Expected mean: S·(chip ← board)·input + bias, from the configured parameters alone.
            const sim::TriadModel reference(*c.params, 0);
            const Vec3 mean = reference.sensitivity() * reference.chipToBoard().rotateInverse(c.input) + c.params->bias;
            const double rate = c.params->outputRate > 0.0 ? c.params->outputRate : fs;
            const double phi =
                c.params->noiseCorrelation > 0.0 ? std::exp(-1.0 / (rate * c.params->noiseCorrelation)) : 0.0;
            for (uint8_t i = 0; i < 3; ++i) {
                expectAxis(
                    c.axis[i], mean[i], c.params->noise[i], phi, c.params->lsb,
                    (std::string(c.name) + " axis " + std::to_string(i) + " seed " + std::to_string(seed)).c_str());
            }
        }
        EXPECT_NEAR(stats(temperature).mean, p.temperature.ambient, 0.01);
    }
}

TEST(SensorModels, BiasFollowsTheTemperature) {
    sim::RimuModelParams p = sim::RimuModelParams::ideal();
    p.temperature.warmUp = 3.0;
    p.temperature.warmUpTimeConstant = 600.0;
    p.lsm.gyro.biasTempCoeff = Vec3{0.05, -0.04, 0.0};
    sim::RimuSensorModel model(p, 1);
    const sim::BoardTruth still;
    const sim::RimuReading a = model.read(still, 0.0);
    const sim::RimuReading b = model.read(still, 600.0);
    const double dT = 3.0 * (1.0 - std::exp(-1.0));  // 1.896 °C after one time constant
    EXPECT_NEAR(b.temperature - a.temperature, dT, 1e-12);
    EXPECT_NEAR(b.lsmGyr.x - a.lsmGyr.x, 0.05 * dT, 1e-12);
    EXPECT_NEAR(b.lsmGyr.y - a.lsmGyr.y, -0.04 * dT, 1e-12);
    EXPECT_EQ(b.raw.lsmTemp - a.raw.lsmTemp, 30);  // 1.896 °C · 16 LSB/°C = 30.3
}

TEST(SensorModels, SaturationAndQuantisation) {
    sim::TriadParams p;
    p.fullScale = Vec3{1000.0, 1000.0, 1000.0};
    p.lsb = 0.035;
    sim::TriadModel gyro(p, 1);
    const Vec3 v = gyro.read(Vec3{1500.0, -2000.0, 12.3456}, 0.0, 25.0, 25.0);
    EXPECT_EQ(v.x, 1000.0);
    EXPECT_EQ(v.y, -1000.0);
    const std::array<int16_t, 3> c = gyro.quantise(v);
    EXPECT_EQ(c[0], 28571);  // round(1000/0.035)
    EXPECT_EQ(c[1], -28571);
    EXPECT_EQ(c[2], 353);  // round(12.3456/0.035) = round(352.73)
    sim::TriadParams fine = p;
    fine.lsb = 0.001;  // the chip's range exceeds int16 at this lsb: counts clamp
    const std::array<int16_t, 3> d = sim::TriadModel(fine, 1).quantise(Vec3{1000.0, -1000.0, 0.0});
    EXPECT_EQ(d[0], 32767);
    EXPECT_EQ(d[1], -32768);
}

TEST(SensorModels, DipoleFieldKnownAnswers) {
    // μ0/(4π)·m/d³ = 1e-7·1/0.2³ T = 12.5 µT: in the equatorial plane the field is −m·12.5, on the axis +2m·12.5.
    const Vec3 m{0.0, 0.0, 1.0};
    const Vec3 eq = sim::dipoleField(m, Vec3{0.2, 0.0, 0.0});
    EXPECT_NEAR(eq.z, -12.5, 1e-9);
    EXPECT_NEAR(eq.x, 0.0, 1e-12);
    const Vec3 axial = sim::dipoleField(m, Vec3{0.0, 0.0, -0.2});
    EXPECT_NEAR(axial.z, 25.0, 1e-9);
    // Inverse cube.
    EXPECT_NEAR(sim::dipoleField(m, Vec3{0.4, 0.0, 0.0}).z, -12.5 / 8.0, 1e-9);
}

TEST(SensorModels, MagneticDisturbanceShiftsTheMagnetometers) {
    sim::RimuModelParams clean = sim::RimuModelParams::ideal();
    sim::RimuModelParams disturbed = clean;
    sim::DipolePass magnet;  // 1 A·m² vertical, 0.2 m east of the board at its closest, passing north at 0.5 m/s
    magnet.closestTime = 10.0;
    disturbed.magnetic.disturbances.push_back(magnet);
    auto read = [](const sim::RimuModelParams& p, double t) {
        sim::BoardKinematics board(p.mount, p.vibration, p.magnetic, 1);
        sim::RimuSensorModel model(p, 1);
        return model.read(board.truth(sim::JigMotionState(), t), t);
    };
    const sim::RimuReading a = read(clean, 10.0);
    const sim::RimuReading b = read(disturbed, 10.0);
    EXPECT_NEAR(b.lisMag.z - a.lisMag.z, -12.5, 1e-9);
    EXPECT_NEAR(b.lisMag.x - a.lisMag.x, 0.0, 1e-9);
    EXPECT_NEAR(b.bnoMag.z - a.bnoMag.z, -12.5, 1e-9);
    EXPECT_NEAR((b.raw.lisMag[2] - a.raw.lisMag[2]) * clean.lis.mag.lsb, -12.5, clean.lis.mag.lsb);
    // 1 s later it is 0.54 m away: the field there, by the same formula.
    const double r = std::hypot(0.2, 0.5);
    const Vec3 expected = sim::dipoleField(magnet.moment, Vec3{-0.2, -0.5, 0.0});
    EXPECT_NEAR(read(disturbed, 11.0).lisMag.z - read(clean, 11.0).lisMag.z, expected.z, 1e-9);
    EXPECT_LT(std::abs(expected.z), 12.5 * std::pow(0.2 / r, 3.0) * 1.0001);
    // A stationary magnet with a presence window.
    sim::RimuModelParams windowed = clean;
    sim::DipolePass fixed = magnet;
    fixed.speed = 0.0;
    fixed.duration = 4.0;
    windowed.magnetic.disturbances = {fixed};
    EXPECT_NEAR(read(windowed, 9.0).lisMag.z - read(clean, 9.0).lisMag.z, -12.5, 1e-9);
    EXPECT_NEAR(read(windowed, 13.0).lisMag.z - read(clean, 13.0).lisMag.z, 0.0, 1e-12);
}

TEST(SensorModels, BnoHeadingFollowsADisturbedField) {
    sim::RimuModelParams p = sim::RimuModelParams::ideal();
    p.bno.fusion.magneticTimeConstant = 2.0;
    sim::DipolePass magnet;  // 1 A·m² pointing east, 0.2 m above the board, not moving: (−12.5, 0, 0) µT
    magnet.speed = 0.0;
    magnet.moment = Vec3{1.0, 0.0, 0.0};
    magnet.offsetDirection = Vec3{0.0, 0.0, 1.0};
    p.magnetic.disturbances.push_back(magnet);
    sim::BoardKinematics board(p.mount, p.vibration, p.magnetic, 1);
    sim::RimuSensorModel model(p, 1);
    sim::RimuReading r;
    for (int k = 0; k <= 3000; ++k) {
        r = model.read(board.truth(sim::JigMotionState(), k * 0.01), k * 0.01);
    }
    // Horizontal field (−12.5, 18.72): turned by δ = atan2(12.5, 18.72) counter-clockwise; the fusion's heading is
    // then δ too small (after 15 time constants).
    ASSERT_EQ(p.magnetic.earth.magneticField.y, 18.72);
    const double delta = std::atan2(12.5, 18.72);
    const sim::Quat q = r.bnoQuat;
    const double yaw = std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z));
    EXPECT_NEAR(yaw, -delta, 1e-6);
}

TEST(SensorModels, LabCalibrationIronRoundTrip) {
    // LIS_cal_mat of reference-hardware.md §3.3 (6 digits).
    const sim::Mat3 ca{
        {{0.485981, 0.003840, -0.003253}, {0.003840, 0.484705, -0.000585}, {-0.003253, -0.000585, 0.500818}}};
    const Vec3 cb{-9.303814, -5.133606, -1.686776};
    const double lsb = sim::LisParams().mag.lsb;
    const double field = sim::MagneticParams().earth.magneticField.norm();
    Vec3 scale, cross, hard;
    ASSERT_TRUE(sim::fromLabCalibration(ca, cb, field, 40.0 / 32768.0, lsb, scale, cross, hard));
    sim::TriadParams t;
    t.scaleError = scale;
    t.crossAxis = cross;
    const sim::TriadModel model(t, 0);
    // Every field direction of the right magnitude calibrates to a unit vector.
    for (int i = 0; i < 50; ++i) {
        const double a = 0.7 * i;
        const double b = 0.3 * i - 7.0;
        const Vec3 dir{std::cos(a) * std::cos(b), std::sin(a) * std::cos(b), std::sin(b)};
        const Vec3 counts = (model.sensitivity() * (dir * field) + hard) / lsb;
        const Vec3 cal = ca * (counts * (40.0 / 32768.0)) + cb;
        EXPECT_NEAR(cal.norm(), 1.0, 1e-9);
        EXPECT_NEAR(cal.dot(dir), 1.0, 1e-9);
    }
    // The defaults are this calibration (rounded to 6 digits, for 23.600 µT): the lab's LIS_cal_mat maps the default
    // board to the unit sphere within 1e-4.
    const sim::TriadParams d = sim::LisParams().mag;
    for (uint8_t i = 0; i < 3; ++i) {
        EXPECT_NEAR(d.bias[i], hard[i], 0.01) << int(i);
        EXPECT_NEAR(d.scaleError[i], scale[i], 1e-4) << int(i);
        EXPECT_NEAR(d.crossAxis[i], cross[i], 1e-5) << int(i);
    }
    // Raw counts carry the large hard-iron offset of the real board (≈ 15 600 counts on x).
    EXPECT_GT(d.bias.x / d.lsb, 15000.0);
}

TEST(SensorModels, BoardRateIsTheDerivativeOfTheOrientation) {
    const sim::RimuModelParams p;  // default mount: tilted board, tilted jig
    sim::VibrationParams still = p.vibration;
    still.rateRipple = 0.0;
    still.crossRipple = 0.0;
    still.linearAmplitude = 0.0;
    sim::BoardKinematics board(p.mount, still, p.magnetic, 1);
    const double dt = 1e-6;
    for (int i = 0; i < 20; ++i) {
        sim::JigMotionState s;
        s.baseDeg = 17.0 * i - 100.0;
        s.topDeg = 23.0 * i - 150.0;
        s.baseRateDps = 60.0 - 7.0 * i;
        s.topRateDps = -45.0 + 5.0 * i;
        const sim::BoardTruth truth = board.truth(s, 0.0);
        const sim::Quat q0 = board.orientation(s.baseDeg, s.topDeg);
        const sim::Quat q1 = board.orientation(s.baseDeg + s.baseRateDps * dt, s.topDeg + s.topRateDps * dt);
        const Vec3 numeric = (q0.conjugate() * q1).toRotationVector() * (180.0 / kPi / dt);
        EXPECT_NEAR((numeric - truth.rate).norm(), 0.0, 1e-4) << i;
        // Gravity in the board frame is the rotated earth vector.
        EXPECT_NEAR((truth.specificForce - q0.rotateInverse(p.magnetic.earth.gravityUp) / sim::kStandardGravity).norm(),
                    0.0, 1e-12);
    }
}

TEST(SensorModels, VibrationFollowsTheDrivers) {
    sim::RimuModelParams p = sim::RimuModelParams::ideal();
    p.vibration = sim::VibrationParams();
    sim::BoardKinematics board(p.mount, p.vibration, p.magnetic, 3);
    sim::JigMotionState held;
    held.driversEnabled = true;
    double peak = 0.0;
    for (int k = 0; k < 1000; ++k) {
        const sim::BoardTruth off = board.truth(sim::JigMotionState(), k * 0.001);
        EXPECT_EQ(off.rate.norm(), 0.0);
        peak = std::max(peak, std::abs(board.truth(held, k * 0.001).rate.z));
    }
    // The idle tone's amplitude, sampled at 1 kHz.
    EXPECT_NEAR(peak, p.vibration.idleRate.z, 0.02 * p.vibration.idleRate.z);
    // A turning motor: the ripple averages out over a full step (16 µsteps).
    sim::JigMotionState turning;
    turning.baseRateDps = 90.0;
    double sum = 0.0;
    const int steps = 1600;
    for (int k = 0; k < steps; ++k) {
        turning.baseSteps = 16.0 * k / steps;
        sum += board.truth(turning, 0.0).rate.z;
    }
    EXPECT_NEAR(sum / steps, 90.0, 1e-9);
}

}  // namespace
