// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SensorModels.hpp
/// What the three chips of the RIMU (LSM6DS33 gyro + acc + temperature, LIS3MDL mag, BNO055 acc + mag + gyro +
/// fused quaternion) report for a known true motion of the board: seeded models of noise, bias with temperature
/// drift, scale and cross-axis errors, chip-to-board misalignment, vibration, the magnetic field with hard and soft
/// iron and scripted disturbances, saturation and quantisation to the int16 counts of the legacy packets
/// (reference-hardware.md §2.2–§2.3).
///
/// Frames. Earth: z up, y magnetic north, x east (as `rimu::sim::EarthModel`). Board: the RIMU's axes, which the lab's
/// scripts take as the axes of every chip. Chip: each chip's own axes, a fixed small rotation of the board's.
/// Quaternions rotate body vectors into the earth frame (Hamilton, [w x y z]).
///
/// Units. Every parameter and every physical value here is in °/s (rates), g (specific force; 1 g = 9.80665 m/s²),
/// µT (magnetic field), °C, s, or a fraction (scale errors) — the units of the datasheets. Counts are the int16
/// values of the packets: count = round(value/lsb) with the chip's own sensitivity `lsb`. The lab's host formulas
/// (§2.3) use other full scales for some fields, so they give back the physical value times a constant:
///
/// | field      | default lsb (datasheet)        | host formula per count | host/physical |
/// |------------|--------------------------------|------------------------|---------------|
/// | LSM gyro   | 35 m°/s                        | 1000/32768 °/s         | 0.8719 (12.8 % low, the lab's gain 1.1692
/// corrects it) | | LSM acc    | 0.244 mg                       | 8/32768 g              | 1.0006 | | LIS mag    |
/// 100/6842 µT (6842 LSB/G)       | 40/32768 (arbitrary unit) | 0.0835 per µT (the ellipsoid calibration removes it) |
/// | BNO acc    | 0.01 m/s² (100 LSB per m/s²)   | 1/1024 g               | 0.9577 (4 % low) |
/// | BNO gyro   | 1/16 °/s                       | 1/16.384 °/s           | 0.9766 (2.3 % low) |
/// | BNO mag    | 1/16 µT                        | 1/409.6 (arbitrary)    | 0.0391 per µT |
/// | quaternion | 2^-14                          | 2^-14                  | 1 |
/// | LSM temp   | 1/16 °C, 0 at 25 °C            | raw/16 + 25 °C         | 1 |
///
/// `RimuModelParams::hostExactScales()` sets every lsb to the host formula instead (the lab's formulas then give
/// back the physical values, but the stored recordings' scale mismatch is gone).
///
/// The sensitivities are core's (`rimu/core/protocol/RimuLegacy.hpp`, kLsmGyroLsbPerDps …), so the simulated counts
/// and the decoders agree. Defaults are realistic: of the order of the datasheets and of the static seconds of the
/// lab's recordings (the realism check of the simulated devices). They describe one plausible board, not a
/// particular file.

#include "sim/SyntheticImu.hpp"

#include "rimu/core/math/Matrix3.hpp"
#include "rimu/core/math/Quaternion.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <array>
#include <cstdint>
#include <random>
#include <vector>

namespace rimu::devices::sim {

using Vec3 = core::Vector3<double>;
using Quat = core::Quaternion<double>;
using Mat3 = core::Matrix3<double>;

/// Standard gravity, m/s² per g.
inline constexpr double kStandardGravity = 9.80665;

// ---------------------------------------------------------------------------------------------------------------
// Parameters
// ---------------------------------------------------------------------------------------------------------------

/// @brief Error model of one three-axis sensor (one chip's gyro, accelerometer or magnetometer), in the sensor's unit
/// U (°/s, g or µT).
///
/// reported = S·(R_chipᵀ·x) + bias(T, t) + noise, saturated at ±fullScale, then quantised to round(reported/lsb)
/// and clamped to int16. S = I + diag(scaleError) + the symmetric matrix of `crossAxis` (for a magnetometer S is the
/// soft iron and `bias` the hard iron); R_chip the rotation vector `misalignmentDeg`; bias(T, t) = bias +
/// biasTempCoeff·(T − referenceTemperature) + a random walk of `biasRandomWalk`. The noise is a first-order
/// Gauss-Markov process per axis with standard deviation `noise` and correlation time `noiseCorrelation` (the chip's
/// digital low-pass; 0: white): its per-sample statistics do not depend on the rate at which the firmware reads it.
/// With `outputRate` > 0 the chip produces a new value only that often and the firmware reads the latest one
/// (the BNO055 fusion mode runs its magnetometer at 20 Hz).
struct TriadParams {
    Vec3 bias{0.0, 0.0, 0.0};             ///< U, at `referenceTemperature` (hard iron for a magnetometer)
    Vec3 biasTempCoeff{0.0, 0.0, 0.0};    ///< U/°C
    Vec3 biasRandomWalk{0.0, 0.0, 0.0};   ///< U/√s, bias instability as a random walk
    Vec3 scaleError{0.0, 0.0, 0.0};       ///< fraction (0.01 = 1 % high), diagonal of S − I
    Vec3 crossAxis{0.0, 0.0, 0.0};        ///< fraction, symmetric off-diagonal of S: (xy, xz, yz)
    Vec3 misalignmentDeg{0.0, 0.0, 0.0};  ///< °, rotation vector of the chip's axes relative to the board's
    Vec3 noise{0.0, 0.0, 0.0};            ///< U, standard deviation per sample
    double noiseCorrelation = 0.0;        ///< s, correlation time of the noise (0: white)
    double outputRate = 0.0;              ///< Hz, the chip's own output rate (0: a fresh value at every read)
    Vec3 fullScale{1e9, 1e9, 1e9};        ///< U, saturation per axis (the chip's range)
    double lsb = 1.0;                     ///< U per count (the chip's sensitivity)
};

/// @brief LSM6DS33 (gyro ±1000 °/s, acc ±8 g, temperature).
struct LsmParams {
    /// Gyro, °/s. Defaults: bias (2.5, −6.5, −5.5) °/s (zero-rate level, datasheet ±10 °/s; the lab's board reads
    /// about this much), 0.05 °/s/°C, scale −2 % (with the host's 12.8 % low formula this makes the lab's empirical
    /// gain 1.1692 = 1.147/0.98 right), cross-axis 0.5 %, noise 0.5 °/s with 25 ms correlation (the lab's board at
    /// rest, well above the datasheet's 7 m°/s/√Hz), lsb 35 m°/s, range ±1000 °/s.
    TriadParams gyro{Vec3{2.5, -6.5, -5.5},
                     Vec3{0.05, -0.04, 0.03},
                     Vec3{0.002, 0.002, 0.002},
                     Vec3{-0.019, -0.021, -0.018},
                     Vec3{0.005, -0.003, 0.004},
                     Vec3{0.3, -0.2, 0.4},
                     Vec3{0.5, 0.5, 0.5},
                     0.025,
                     0.0,
                     Vec3{1000.0, 1000.0, 1000.0},
                     1.0 / static_cast<double>(core::protocol::kLsmGyroLsbPerDps)};
    /// Acc, g. Defaults: bias (18, 17, 4) mg (zero-g level, datasheet ±40 mg): the lab's board reads
    /// (−22, 4, 1008) mg at rest on the jig, of which the default jig tilt and mount (MountParams) make
    /// (−40, −13, 1004) mg — the bias is the rest, so that tilt and bias together give the board's reading;
    /// 0.5 mg/°C, scale 0.5 %, cross-axis 0.3 %, noise 3 mg with 25 ms correlation, lsb 0.244 mg, range ±8 g.
    TriadParams acc{Vec3{0.018, 0.017, 0.004},
                    Vec3{0.0005, -0.0004, 0.0005},
                    Vec3{0.0, 0.0, 0.0},
                    Vec3{0.005, -0.004, 0.006},
                    Vec3{0.003, -0.002, 0.002},
                    Vec3{0.3, -0.2, 0.4},
                    Vec3{0.003, 0.003, 0.003},
                    0.025,
                    0.0,
                    Vec3{8.0, 8.0, 8.0},
                    1.0 / static_cast<double>(core::protocol::kLsmAccLsbPerG)};
    double temperatureNoise = 0.05;  ///< °C, standard deviation of the temperature output. Default 0.05
    /// °C per count, 0 counts at 25 °C. Default 1/16 (16 LSB/°C)
    double temperatureLsb = 1.0 / static_cast<double>(core::protocol::kLsmTempLsbPerC);
};

/// @brief LIS3MDL (±4 G, 6842 LSB/G).
struct LisParams {
    /// Magnetometer, µT. Defaults: hard iron (228.5, 125.0, 42.0) µT and soft iron S = (0.0835·23.6 µT·Ca)⁻¹ of the
    /// lab's `LIS_cal_mat` (reference-hardware.md §3.3; `fromLabCalibration()`), so that the lab's calibration maps
    /// the default board's counts to a unit vector — the board's own iron is about that large (raw offsets of
    /// 15 000 counts); noise 0.32 µT per axis (datasheet 3.2 mG rms at ±4 G, also the lab's board), correlation
    /// 10 ms, 0.02 µT/°C offset drift, lsb 100/6842 µT, range ±400 µT.
    TriadParams mag{Vec3{228.511, 125.050, 41.956},
                    Vec3{0.02, 0.02, 0.02},
                    Vec3{0.0, 0.0, 0.0},
                    Vec3{0.044047, 0.046750, 0.013053},
                    Vec3{-0.008262, 0.006771, 0.001169},
                    Vec3{0.5, 0.4, -0.6},
                    Vec3{0.32, 0.32, 0.35},
                    0.010,
                    0.0,
                    Vec3{400.0, 400.0, 400.0},
                    100.0 / static_cast<double>(core::protocol::kLisMagLsbPerGauss)};
};

/// @brief Heading and tilt error of the BNO055's fused quaternion.
///
/// The quaternion is the chip's true orientation rotated by an error: heading (about earth z) and tilt (about earth
/// x and y), each an Ornstein-Uhlenbeck process that wanders at rest with standard deviation `...Static` and time
/// constant `...TimeConstant` (the fusion's correction by mag or acc), and that in motion also takes a random walk of
/// `...PerRotation` per √degree of rotation (tracking errors). A magnetic disturbance turns the heading towards the
/// disturbed field's direction with the time constant `magneticTimeConstant`. Small white noise is added.
struct BnoFusionParams {
    double headingStaticDeg = 0.05;     ///< °, heading wander at rest. Default 0.05
    double headingTimeConstant = 30.0;  ///< s. Default 30
    double headingPerRotation = 0.06;   ///< °/√°, heading random walk per rotated degree. Default 0.06
    double tiltStaticDeg = 0.03;        ///< °, tilt wander at rest. Default 0.03
    double tiltTimeConstant = 5.0;      ///< s. Default 5
    double tiltPerRotation = 0.03;      ///< °/√°, tilt random walk per rotated degree. Default 0.03
    double magneticTimeConstant = 2.0;  ///< s, how fast the heading follows a disturbed field. Default 2
    double noiseDeg = 0.005;            ///< °, white noise per sample (rotation vector). Default 0.005
};

/// @brief BNO055 in NDOF fusion mode (acc ±4 g, gyro ±2000 °/s, mag 20 Hz).
struct BnoParams {
    /// Acc, g. Defaults: bias (0, −8, −5) mg (after the chip's own calibration). The lab's board reads
    /// (−45, −36, 994) mg at rest on the jig (physical, i.e. the host formula's value / 0.9577), and the default jig
    /// tilt and mount alone give (−46, −29, 999) mg: the BNO055 reading is almost all tilt, as MountParams says.
    /// (A bias of the whole reading on top of the tilt counted the tilt twice: 1.7× the board's static offset, and
    /// a tilt error that turns with the board.) Scale 0.3 %, noise 4 mg white, lsb 0.01 m/s², range ±4 g.
    TriadParams acc{Vec3{0.0, -0.008, -0.005},
                    Vec3{0.0003, 0.0003, 0.0003},
                    Vec3{0.0, 0.0, 0.0},
                    Vec3{0.003, -0.002, 0.003},
                    Vec3{0.002, 0.001, -0.002},
                    Vec3{-0.4, 0.3, 1.0},
                    Vec3{0.004, 0.004, 0.004},
                    0.0,
                    0.0,
                    Vec3{4.0, 4.0, 4.0},
                    1.0 / static_cast<double>(core::protocol::kBnoAccLsbPerG)};
    /// Gyro, °/s. Defaults: bias 0.05 °/s (the chip removes most of it), 0.015 °/s/°C, scale 0.5 %, noise 0.1 °/s
    /// with 5 ms correlation, lsb 1/16 °/s, range ±2000 °/s.
    TriadParams gyro{Vec3{0.05, -0.03, 0.04},
                     Vec3{0.015, -0.01, 0.01},
                     Vec3{0.001, 0.001, 0.001},
                     Vec3{0.005, -0.004, 0.006},
                     Vec3{0.002, 0.001, -0.002},
                     Vec3{-0.4, 0.3, 1.0},
                     Vec3{0.1, 0.1, 0.1},
                     0.005,
                     0.0,
                     Vec3{2000.0, 2000.0, 2000.0},
                     1.0 / static_cast<double>(core::protocol::kBnoGyroLsbPerDps)};
    /// Mag, µT. Defaults: residual hard iron 0.3 µT per axis (the chip calibrates itself), soft iron 1 %, noise
    /// 0.5 µT (the lab's board), output rate 20 Hz (NDOF), lsb 1/16 µT, range ±1300 µT. The residual iron is what
    /// the lab's slow-range run allows: its field magnitude varies by 2.5 % (sd) over all orientations, of which the
    /// 0.5 µT noise makes 2.1 %, leaving ≈ 0.35 µT for hard and soft iron (1–1.2 µT per axis gave 5.3 %).
    TriadParams mag{Vec3{0.3, -0.25, 0.35},
                    Vec3{0.0, 0.0, 0.0},
                    Vec3{0.0, 0.0, 0.0},
                    Vec3{0.01, -0.008, 0.012},
                    Vec3{0.004, -0.003, 0.002},
                    Vec3{-0.4, 0.3, 1.0},
                    Vec3{0.5, 0.5, 0.6},
                    0.0,
                    20.0,
                    Vec3{1300.0, 1300.0, 2500.0},
                    1.0 / static_cast<double>(core::protocol::kBnoMagLsbPerUt)};
    BnoFusionParams fusion;                                                         ///< the fused quaternion's errors
    double quaternionLsb = 1.0 / static_cast<double>(core::protocol::kBnoQuatLsb);  ///< per count. Default 2^-14
};

/// @brief Board temperature: ambient + warm-up after power-up + a slow random wander (Ornstein-Uhlenbeck).
struct TemperatureParams {
    double ambient = 25.0;              ///< °C at power-up. Default 25
    double warmUp = 3.0;                ///< °C of self-heating reached after a long time. Default 3
    double warmUpTimeConstant = 600.0;  ///< s. Default 600
    double wander = 0.2;                ///< °C, standard deviation of the wander. Default 0.2
    double wanderTimeConstant = 300.0;  ///< s. Default 300
    double reference = 25.0;            ///< °C at which the biases are the configured ones. Default 25
};

/// @brief Vibration of the board, added to its true rate and specific force before the chips see them.
///
/// While the jig's drivers hold the motors (from a loaded sequence to its end), the board vibrates at `idleFrequency`
/// (the lab's static recordings show a 15.2 Hz tone at 100 Hz sampling, possibly an alias). While a motor turns, its
/// torque ripple at the full-step frequency (step rate/16) modulates its rate by `rateRipple` (fraction of the speed,
/// along its axis; `crossRipple` on a perpendicular axis) and shakes the board linearly with
/// linearAmplitude·r/(r + halfRate) g, r = step rate. The phase follows the motor's position, so the frequency
/// follows the speed exactly.
struct VibrationParams {
    double idleFrequency = 15.2;              ///< Hz. Default 15.2
    Vec3 idleRate{0.0, 0.0, 0.8};             ///< °/s amplitude, board frame. Default (0, 0, 0.8)
    Vec3 idleAcceleration{0.02, 0.0, 0.004};  ///< g amplitude, board frame. Default (0.02, 0, 0.004)
    double rateRipple = 0.03;                 ///< fraction of the motor's speed. Default 0.03
    double crossRipple = 0.005;               ///< fraction of the motor's speed, perpendicular. Default 0.005
    double linearAmplitude = 0.02;            ///< g at high step rates. Default 0.02
    double halfRate = 500.0;  ///< steps/s at which the linear vibration is half its amplitude. Default 500
};

/// @brief A magnetic dipole passing the board on a straight line (a magnet, a tool, a phone carried past).
///
/// Position relative to the board: closestDistance·offsetDirection + speed·(t − closestTime)·travelDirection (earth
/// frame; the two directions are made perpendicular and unit). Field (earth frame) B = μ0/(4π)·(3(m·r̂)r̂ − m)/|r|³.
/// Speed 0 gives a magnet that stays at its closest point from `closestTime` − `duration`/2 to + `duration`/2
/// (duration 0: always).
struct DipolePass {
    double closestTime = 10.0;            ///< s (simulated time), closest approach. Default 10
    double closestDistance = 0.2;         ///< m. Default 0.2
    double speed = 0.5;                   ///< m/s. Default 0.5
    Vec3 moment{0.0, 0.0, 1.0};           ///< A·m², earth frame. Default 1 A·m² vertical (a strong fridge magnet)
    Vec3 offsetDirection{1.0, 0.0, 0.0};  ///< direction of the closest point from the board, earth frame. Default east
    Vec3 travelDirection{0.0, 1.0, 0.0};  ///< direction of travel, earth frame. Default north
    double duration = 0.0;                ///< s, presence window of a stationary magnet (speed 0). Default 0
};

/// @brief The earth's field and gravity at the lab plus scripted disturbances.
struct MagneticParams {
    /// Gravity and field at the lab (Vitória, Brazil): 9.7865 m/s²; 23.6 µT with an inclination of −37.5° (the field
    /// points up, as the lab's calibrated LIS3MDL data show: ≈ −40°), i.e. (0, 18.72, 14.37) µT. (The demo's
    /// `rimu::sim::EarthModel` default points its field down; it is kept for the demo's and benchmarks' numbers.)
    rimu::sim::EarthModel earth{Vec3{0.0, 0.0, 9.7865}, Vec3{0.0, 18.72, 14.37}};
    std::vector<DipolePass> disturbances;  ///< none by default
};

/// @brief How the board sits: chip misalignments are per sensor (TriadParams); this is the board on the jig's top
/// plate and the jig in the room. Defaults: the lab's BNO055 reads the board ≈ 3° off level at rest, while its gyro
/// test shows the board's axes within ≈ 0.3° of the top motor's axis: most of the tilt is the jig's.
struct MountParams {
    Vec3 boardToJigDeg{0.3, -0.2, 0.5};  ///< °, rotation vector of the board relative to the top plate
    Vec3 jigTiltDeg{-1.5, 2.5, 0.0};     ///< °, rotation vector of the jig's base relative to level (x, y only)
    /// °, rotation of the jig's base frame about the vertical relative to the earth frame (x east, y magnetic north),
    /// counter-clockwise. Default 20
    double jigYawDeg = 20.0;
};

/// @brief Every parameter of the simulated RIMU's sensors.
struct RimuModelParams {
    LsmParams lsm;
    LisParams lis;
    BnoParams bno;
    TemperatureParams temperature;
    VibrationParams vibration;
    MagneticParams magnetic;
    MountParams mount;

    /// @brief The same parameters with every lsb set to the lab's host formula of §2.3 (°/s, g and µT·host factor
    /// for the magnetometers are not representable: their lsb stay the datasheet's). The lab's formulas then give
    /// back the physical gyro and acc values.
    RimuModelParams hostExactScales() const;
    /// @brief Ideal sensors: no noise, bias, drift, scale, cross-axis, misalignment, vibration, temperature change;
    /// the field and gravity stay (and the LIS's iron, which the quantisation needs to stay realistic, is zeroed too).
    static RimuModelParams ideal();
};

/// @brief Soft iron S and hard iron h (µT) of a magnetometer for which the lab's calibration m_cal = Ca·m + Cb gives a
/// unit vector, where m = counts·hostPerCount and counts = (S·B + h)/lsb, for a field of magnitude `fieldMicroTesla`.
/// @param ca calibration matrix (symmetric, as the lab's method makes it)
/// @param cb calibration offset
/// @param fieldMicroTesla local field magnitude, µT
/// @param hostPerCount host formula per count (40/32768 for the jig runs)
/// @param lsb the chip's µT per count
/// @param scaleError receives diag(S) − 1
/// @param crossAxis receives S's off-diagonal (xy, xz, yz)
/// @param hardIron receives h, µT
/// @return false when Ca is singular
bool fromLabCalibration(const Mat3& ca, const Vec3& cb, double fieldMicroTesla, double hostPerCount, double lsb,
                        Vec3& scaleError, Vec3& crossAxis, Vec3& hardIron);

// ---------------------------------------------------------------------------------------------------------------
// Truth and readings
// ---------------------------------------------------------------------------------------------------------------

/// @brief The true state of the jig at one instant (or of whatever carries the board).
struct JigMotionState {
    double baseDeg = 0.0;         ///< base angle, ° from its start position (positive = CCW, yaw)
    double topDeg = 0.0;          ///< top angle, ° (positive = DIR_POSITIVE, pitch = −top)
    double baseRateDps = 0.0;     ///< °/s, signed
    double topRateDps = 0.0;      ///< °/s, signed
    double baseSteps = 0.0;       ///< base position in µsteps (fractional between steps), for the vibration phase
    double topSteps = 0.0;        ///< top position in µsteps
    bool driversEnabled = false;  ///< the motors are held (a sequence is loaded or running)
};

/// @brief The true motion of the board.
struct BoardTruth {
    Quat orientation = Quat::identity();        ///< board → earth
    Vec3 rate{0.0, 0.0, 0.0};                   ///< °/s, board frame
    Vec3 specificForce{0.0, 0.0, 1.0};          ///< g, board frame (+1 g up at rest)
    Vec3 field{0.0, 0.0, 0.0};                  ///< µT, board frame (earth + disturbances)
    Vec3 earthFieldDisturbance{0.0, 0.0, 0.0};  ///< µT, earth frame: the disturbances alone
};

/// @brief One reading of every sensor: the physical values the chips report (before quantisation) and the counts.
struct RimuReading {
    double time = 0.0;                ///< s, simulated (host) time of the reading
    Vec3 lsmGyr{};                    ///< °/s, LSM6DS33
    Vec3 lsmAcc{};                    ///< g, LSM6DS33
    Vec3 lisMag{};                    ///< µT, LIS3MDL (with its hard and soft iron)
    Vec3 bnoAcc{};                    ///< g, BNO055
    Vec3 bnoMag{};                    ///< µT, BNO055
    Vec3 bnoGyr{};                    ///< °/s, BNO055
    Vec3 bnoLinAcc{};                 ///< g, BNO055 linear acceleration (acc minus its fused gravity estimate)
    Quat bnoQuat = Quat::identity();  ///< BNO055 fused orientation (chip → earth), unit
    double temperature = 25.0;        ///< °C, LSM6DS33 output
    /// Counts of every field (all `fields` bits set; index and offset 0), ready for core's packet encoder.
    core::protocol::RimuSample raw;
};

// ---------------------------------------------------------------------------------------------------------------
// Models
// ---------------------------------------------------------------------------------------------------------------

/// @brief A first-order Gauss-Markov process per axis, sampled at arbitrary increasing times: stationary standard
/// deviation `sigma`, correlation exp(−Δt/τ) (τ = 0: white). The first sample is drawn from the stationary law.
class GaussMarkov3 {
public:
    GaussMarkov3() = default;
    /// @param sigma stationary standard deviation per axis @param tau correlation time, s (0: white)
    GaussMarkov3(const Vec3& sigma, double tau) : m_sigma(sigma), m_tau(tau) {}
    /// @brief The value at time `t` (s, ≥ the previous call's).
    Vec3 at(double t, std::mt19937_64& rng);

private:
    Vec3 m_sigma{0.0, 0.0, 0.0};
    double m_tau = 0.0;
    Vec3 m_value{0.0, 0.0, 0.0};
    double m_time = 0.0;
    bool m_started = false;
    std::normal_distribution<double> m_normal{0.0, 1.0};
};

/// @brief One three-axis sensor (TriadParams) with its own random stream.
class TriadModel {
public:
    /// @param params error model @param seed random seed of this sensor
    TriadModel(const TriadParams& params, uint64_t seed);
    /// @brief The reported value (sensor units, before quantisation, after saturation) for the true board-frame
    /// input `x` at time `t` (s, non-decreasing) and temperature `temperature` (°C).
    Vec3 read(const Vec3& x, double t, double temperature, double referenceTemperature);
    /// @brief Counts of a reported value: round(v/lsb) clamped to int16.
    std::array<int16_t, 3> quantise(const Vec3& v) const;
    /// @brief The sensitivity matrix S.
    const Mat3& sensitivity() const { return m_s; }
    /// @brief Board → chip rotation (chip → board is its conjugate).
    const Quat& chipToBoard() const { return m_chip; }
    const TriadParams& params() const { return m_p; }

private:
    TriadParams m_p;
    Mat3 m_s;
    Quat m_chip;
    std::mt19937_64 m_rng;
    GaussMarkov3 m_noise;
    std::normal_distribution<double> m_normal{0.0, 1.0};
    Vec3 m_walk{0.0, 0.0, 0.0};
    double m_lastTime = 0.0;
    bool m_started = false;
    Vec3 m_held{0.0, 0.0, 0.0};  // last output for a chip with its own output rate
    int64_t m_heldTick = -1;
};

/// @brief The board temperature process (TemperatureParams), t in s since power-up.
class TemperatureModel {
public:
    TemperatureModel(const TemperatureParams& params, uint64_t seed);
    /// @brief Temperature at time `t` (s, non-decreasing), °C.
    double at(double t);

private:
    TemperatureParams m_p;
    std::mt19937_64 m_rng;
    GaussMarkov3 m_wander;
};

/// @brief The field of the disturbances at simulated time `t`, µT, earth frame.
Vec3 disturbanceField(const std::vector<DipolePass>& disturbances, double t);

/// @brief Field of a dipole of moment `m` (A·m²) at offset `r` (m) from it, µT.
Vec3 dipoleField(const Vec3& m, const Vec3& r);

/// @brief The board's true motion on the jig (MountParams, VibrationParams, MagneticParams): orientation = jig in the
/// room ⊗ jigOrientation(base, top) (`rimu::sim::jigOrientation`) ⊗ board on the top plate, with the exact body
/// rate of the two motors, gravity, the earth field plus disturbances, and the vibration.
class BoardKinematics {
public:
    BoardKinematics(const MountParams& mount, const VibrationParams& vibration, const MagneticParams& magnetic,
                    uint64_t seed);
    /// @brief Truth at simulated time `t` for the jig state `jig`.
    BoardTruth truth(const JigMotionState& jig, double t) const;
    /// @brief Board orientation for the jig angles alone (no vibration), board → earth.
    Quat orientation(double baseDeg, double topDeg) const;

private:
    MountParams m_mount;
    VibrationParams m_vib;
    MagneticParams m_mag;
    Quat m_room;   // jig base → earth
    Quat m_board;  // board → top plate
    double m_idlePhase = 0.0;
    double m_phase[2] = {0.0, 0.0};
    Vec3 m_crossAxis[2];   // perpendicular ripple axes (top-plate frame)
    Vec3 m_linearAxis[2];  // linear vibration directions (board frame)
};

/// @brief The three chips of the RIMU, seeded. `read()` must be called with non-decreasing times.
class RimuSensorModel {
public:
    /// @param params every parameter @param seed master seed (each sensor derives its own stream)
    RimuSensorModel(const RimuModelParams& params, uint64_t seed);
    /// @brief Every sensor's reading of `truth` at simulated time `t` (s since the board's power-up).
    RimuReading read(const BoardTruth& truth, double t);
    const RimuModelParams& params() const { return m_p; }

private:
    Quat bnoQuaternion(const BoardTruth& truth, double t);

    RimuModelParams m_p;
    TemperatureModel m_temperature;
    TriadModel m_lsmGyr, m_lsmAcc, m_lisMag, m_bnoAcc, m_bnoGyr, m_bnoMag;
    std::mt19937_64 m_rng;  // temperature output noise and BNO fusion errors
    std::normal_distribution<double> m_normal{0.0, 1.0};
    // BNO fusion error state
    double m_heading = 0.0;  // rad
    Vec3 m_tilt{0.0, 0.0, 0.0};
    double m_magHeading = 0.0;  // rad, low-passed heading deflection by the disturbances
    Quat m_lastOrientation = Quat::identity();
    double m_lastTime = 0.0;
    bool m_started = false;
};

/// @brief splitmix64: derives independent seeds from one master seed.
uint64_t deriveSeed(uint64_t seed, uint64_t stream);

}  // namespace rimu::devices::sim
