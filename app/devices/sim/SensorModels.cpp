// SPDX-License-Identifier: Apache-2.0
#include "devices/sim/SensorModels.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::devices::sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kDegPerStep = 9.0 / 80.0;  // 0.1125°
constexpr double kStepsPerFullStep = 16.0;  // 1/16 microstepping

Quat fromRotationVectorDeg(const Vec3& deg) { return Quat::fromRotationVector(deg * kRadPerDeg); }

Mat3 sensitivityMatrix(const TriadParams& p) {
    Mat3 s = Mat3::identity();
    s.m[0][0] += p.scaleError.x;
    s.m[1][1] += p.scaleError.y;
    s.m[2][2] += p.scaleError.z;
    s.m[0][1] = s.m[1][0] = p.crossAxis.x;
    s.m[0][2] = s.m[2][0] = p.crossAxis.y;
    s.m[1][2] = s.m[2][1] = p.crossAxis.z;
    return s;
}

Vec3 gaussian3(std::mt19937_64& rng, std::normal_distribution<double>& n) {
    const double x = n(rng);
    const double y = n(rng);
    const double z = n(rng);
    return Vec3{x, y, z};
}

// A unit vector perpendicular to `v` (any, deterministic).
Vec3 perpendicular(const Vec3& v) {
    const Vec3 a = std::abs(v.x) < 0.9 ? Vec3{1.0, 0.0, 0.0} : Vec3{0.0, 1.0, 0.0};
    return v.cross(a).normalized();
}

TriadParams idealTriad(const TriadParams& p) {
    TriadParams q;
    q.fullScale = p.fullScale;
    q.lsb = p.lsb;
    q.outputRate = p.outputRate;
    return q;
}

}  // namespace

uint64_t deriveSeed(uint64_t seed, uint64_t stream) {
    uint64_t z = seed + 0x9E3779B97F4A7C15ULL * (stream + 1U);
    z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31U);
}

// ---------------------------------------------------------------------------------------------------------------
// Parameters

RimuModelParams RimuModelParams::hostExactScales() const {
    RimuModelParams p = *this;
    p.lsm.gyro.lsb = 1000.0 / 32768.0;
    p.lsm.acc.lsb = 8.0 / 32768.0;
    p.bno.acc.lsb = 8.0 / 8192.0;
    p.bno.gyro.lsb = 2000.0 / 32768.0;
    return p;
}

RimuModelParams RimuModelParams::ideal() {
    RimuModelParams p;
    p.lsm.gyro = idealTriad(p.lsm.gyro);
    p.lsm.acc = idealTriad(p.lsm.acc);
    p.lsm.temperatureNoise = 0.0;
    p.lis.mag = idealTriad(p.lis.mag);
    p.bno.acc = idealTriad(p.bno.acc);
    p.bno.gyro = idealTriad(p.bno.gyro);
    p.bno.mag = idealTriad(p.bno.mag);
    p.bno.mag.outputRate = 0.0;
    p.bno.fusion = BnoFusionParams{0.0, 30.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0};
    p.temperature.warmUp = 0.0;
    p.temperature.wander = 0.0;
    p.vibration = VibrationParams{15.2, Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, 0.0, 0.0, 0.0, 500.0};
    p.mount = MountParams{Vec3{0.0, 0.0, 0.0}, Vec3{0.0, 0.0, 0.0}, 0.0};
    return p;
}

bool fromLabCalibration(const Mat3& ca, const Vec3& cb, double fieldMicroTesla, double hostPerCount, double lsb,
                        Vec3& scaleError, Vec3& crossAxis, Vec3& hardIron) {
    // m = c·(S·B + h) with c = hostPerCount/lsb; Ca·m + Cb = B/|B| for every B gives S = (c·|B|·Ca)⁻¹, h =
    // −(c·Ca)⁻¹·Cb.
    const double c = hostPerCount / lsb;
    Mat3 inv;
    if (!(ca * c).inverse(inv, 1e-300)) {
        return false;
    }
    const Mat3 s = inv * (1.0 / fieldMicroTesla);
    scaleError = Vec3{s.m[0][0] - 1.0, s.m[1][1] - 1.0, s.m[2][2] - 1.0};
    crossAxis = Vec3{0.5 * (s.m[0][1] + s.m[1][0]), 0.5 * (s.m[0][2] + s.m[2][0]), 0.5 * (s.m[1][2] + s.m[2][1])};
    hardIron = -(inv * cb);
    return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Random processes

Vec3 GaussMarkov3::at(double t, std::mt19937_64& rng) {
    const Vec3 w = gaussian3(rng, m_normal);
    if (!m_started || m_tau <= 0.0) {
        m_value = m_sigma.cwiseProduct(w);
        m_started = true;
    } else {
        const double dt = std::max(0.0, t - m_time);
        const double phi = std::exp(-dt / m_tau);
        m_value = m_value * phi + m_sigma.cwiseProduct(w) * std::sqrt(std::max(0.0, 1.0 - phi * phi));
    }
    m_time = t;
    return m_value;
}

TriadModel::TriadModel(const TriadParams& params, uint64_t seed)
    : m_p(params),
      m_s(sensitivityMatrix(params)),
      m_chip(fromRotationVectorDeg(params.misalignmentDeg)),
      m_rng(seed),
      m_noise(params.noise, params.noiseCorrelation) {}

Vec3 TriadModel::read(const Vec3& x, double t, double temperature, double referenceTemperature) {
    if (m_p.outputRate > 0.0) {
        // The chip updates its output register `outputRate` times a second; the firmware reads the latest value.
        const auto tick = static_cast<int64_t>(std::floor(t * m_p.outputRate));
        if (m_started && tick == m_heldTick) {
            return m_held;
        }
        m_heldTick = tick;
    }
    const double dt = m_started ? std::max(0.0, t - m_lastTime) : 0.0;
    if (dt > 0.0) {
        m_walk += m_p.biasRandomWalk.cwiseProduct(gaussian3(m_rng, m_normal)) * std::sqrt(dt);
    }
    m_started = true;
    m_lastTime = t;
    const Vec3 chip = m_chip.rotateInverse(x);
    Vec3 v = m_s * chip + m_p.bias + m_p.biasTempCoeff * (temperature - referenceTemperature) + m_walk +
             m_noise.at(t, m_rng);
    for (uint8_t i = 0; i < 3; ++i) {
        v[i] = std::clamp(v[i], -m_p.fullScale[i], m_p.fullScale[i]);
    }
    m_held = v;
    return v;
}

std::array<int16_t, 3> TriadModel::quantise(const Vec3& v) const {
    std::array<int16_t, 3> c{};
    for (uint8_t i = 0; i < 3; ++i) {
        const double n = std::round(v[i] / m_p.lsb);
        c[i] = static_cast<int16_t>(std::clamp(n, -32768.0, 32767.0));
    }
    return c;
}

TemperatureModel::TemperatureModel(const TemperatureParams& params, uint64_t seed)
    : m_p(params), m_rng(seed), m_wander(Vec3{params.wander, 0.0, 0.0}, params.wanderTimeConstant) {}

double TemperatureModel::at(double t) {
    const double warm = m_p.warmUpTimeConstant > 0.0
                            ? m_p.warmUp * (1.0 - std::exp(-std::max(0.0, t) / m_p.warmUpTimeConstant))
                            : m_p.warmUp;
    return m_p.ambient + warm + m_wander.at(t, m_rng).x;
}

// ---------------------------------------------------------------------------------------------------------------
// Magnetic field

Vec3 dipoleField(const Vec3& m, const Vec3& r) {
    // μ0/(4π) = 1e-7 T·m/A; ×1e6 for µT. A dipole closer than 1 cm is treated as at 1 cm (no singularity).
    const double d = std::max(r.norm(), 0.01);
    const Vec3 u = r.norm() > 0.0 ? r / r.norm() : Vec3{0.0, 0.0, 1.0};
    return (u * (3.0 * m.dot(u)) - m) * (0.1 / (d * d * d));
}

Vec3 disturbanceField(const std::vector<DipolePass>& disturbances, double t) {
    Vec3 b{0.0, 0.0, 0.0};
    for (const DipolePass& p : disturbances) {
        const Vec3 offset = p.offsetDirection.normalized();
        Vec3 travel = p.travelDirection - offset * p.travelDirection.dot(offset);
        travel = travel.normalized();
        Vec3 position = offset * p.closestDistance;
        if (p.speed != 0.0) {
            position += travel * (p.speed * (t - p.closestTime));
        } else if (p.duration > 0.0 && std::abs(t - p.closestTime) > 0.5 * p.duration) {
            continue;
        }
        // Field at the board (the origin) from a dipole at `position`: r points from the dipole to the board.
        b += dipoleField(p.moment, -position);
    }
    return b;
}

// ---------------------------------------------------------------------------------------------------------------
// Board kinematics

BoardKinematics::BoardKinematics(const MountParams& mount, const VibrationParams& vibration,
                                 const MagneticParams& magnetic, uint64_t seed)
    : m_mount(mount), m_vib(vibration), m_mag(magnetic) {
    const Vec3 tilt{mount.jigTiltDeg.x, mount.jigTiltDeg.y, 0.0};
    m_room = Quat::fromAxisAngle(Vec3{0.0, 0.0, 1.0}, mount.jigYawDeg * kRadPerDeg) * fromRotationVectorDeg(tilt);
    m_board = fromRotationVectorDeg(mount.boardToJigDeg);
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> phase(0.0, 2.0 * kPi);
    std::normal_distribution<double> n(0.0, 1.0);
    m_idlePhase = phase(rng);
    for (int m = 0; m < 2; ++m) {
        m_phase[m] = phase(rng);
        m_crossAxis[m] = gaussian3(rng, n).normalized();
        m_linearAxis[m] = gaussian3(rng, n).normalized();
    }
}

Quat BoardKinematics::orientation(double baseDeg, double topDeg) const {
    return m_room * rimu::sim::jigOrientation(baseDeg, topDeg) * m_board;
}

BoardTruth BoardKinematics::truth(const JigMotionState& jig, double t) const {
    BoardTruth out;
    const Quat plate = rimu::sim::jigOrientation(jig.baseDeg, jig.topDeg);  // top plate → jig base
    out.orientation = m_room * plate * m_board;
    // Body rate of each motor in the board frame: the base turns about the jig's vertical, the top about the plate's
    // y axis with pitch = −top (rimu::sim::jigOrientation).
    const Vec3 baseRate = m_board.rotateInverse(plate.rotateInverse(Vec3{0.0, 0.0, jig.baseRateDps}));
    const Vec3 topRate = m_board.rotateInverse(Vec3{0.0, -jig.topRateDps, 0.0});
    out.rate = baseRate + topRate;

    Vec3 vibRate{0.0, 0.0, 0.0};
    Vec3 vibAcc{0.0, 0.0, 0.0};
    if (jig.driversEnabled) {
        const double s = std::sin(2.0 * kPi * m_vib.idleFrequency * t + m_idlePhase);
        vibRate += m_vib.idleRate * s;
        vibAcc += m_vib.idleAcceleration * s;
    }
    const Vec3 motorRate[2] = {baseRate, topRate};
    const double speedDps[2] = {std::abs(jig.baseRateDps), std::abs(jig.topRateDps)};
    const double steps[2] = {jig.baseSteps, jig.topSteps};
    for (int m = 0; m < 2; ++m) {
        if (!(speedDps[m] > 0.0)) {
            continue;
        }
        // Torque ripple at the full-step frequency: the phase is the position in full steps, so the tone follows the
        // speed; over a full step the ripple averages to zero and the true angle is unchanged.
        const double phase = 2.0 * kPi * steps[m] / kStepsPerFullStep + m_phase[m];
        const Vec3 axis = motorRate[m].normalized();
        Vec3 cross = axis.cross(m_crossAxis[m]);
        cross = cross.norm() > 1e-9 ? cross.normalized() : perpendicular(axis);
        vibRate += motorRate[m] * (m_vib.rateRipple * std::sin(phase)) +
                   cross * (m_vib.crossRipple * speedDps[m] * std::cos(phase));
        const double stepRate = speedDps[m] / kDegPerStep;
        const double amplitude = m_vib.linearAmplitude * stepRate / (stepRate + m_vib.halfRate);
        vibAcc += m_linearAxis[m] * (amplitude * std::sin(2.0 * phase));
    }
    out.rate += vibRate;
    out.specificForce = out.orientation.rotateInverse(m_mag.earth.gravityUp) / kStandardGravity + vibAcc;
    out.earthFieldDisturbance = disturbanceField(m_mag.disturbances, t);
    out.field = out.orientation.rotateInverse(m_mag.earth.magneticField + out.earthFieldDisturbance);
    return out;
}

// ---------------------------------------------------------------------------------------------------------------
// The RIMU's sensors

RimuSensorModel::RimuSensorModel(const RimuModelParams& params, uint64_t seed)
    : m_p(params),
      m_temperature(params.temperature, deriveSeed(seed, 0)),
      m_lsmGyr(params.lsm.gyro, deriveSeed(seed, 1)),
      m_lsmAcc(params.lsm.acc, deriveSeed(seed, 2)),
      m_lisMag(params.lis.mag, deriveSeed(seed, 3)),
      m_bnoAcc(params.bno.acc, deriveSeed(seed, 4)),
      m_bnoGyr(params.bno.gyro, deriveSeed(seed, 5)),
      m_bnoMag(params.bno.mag, deriveSeed(seed, 6)),
      m_rng(deriveSeed(seed, 7)) {}

Quat RimuSensorModel::bnoQuaternion(const BoardTruth& truth, double t) {
    const BnoFusionParams& f = m_p.bno.fusion;
    const Quat chip = truth.orientation * m_bnoAcc.chipToBoard();  // the BNO's axes → earth
    const double dt = m_started ? std::max(0.0, t - m_lastTime) : 0.0;
    const double rotatedDeg =
        m_started ? (m_lastOrientation.conjugate() * truth.orientation).angle() / kRadPerDeg : 0.0;
    auto ou = [&](double value, double sigmaDeg, double tau, double perRotation) {
        const double a = tau > 0.0 ? std::exp(-dt / tau) : 0.0;
        const double stationary = sigmaDeg * kRadPerDeg * std::sqrt(std::max(0.0, 1.0 - a * a));
        return value * a + stationary * m_normal(m_rng) +
               perRotation * kRadPerDeg * std::sqrt(rotatedDeg) * m_normal(m_rng);
    };
    if (!m_started) {
        m_heading = f.headingStaticDeg * kRadPerDeg * m_normal(m_rng);
        m_tilt =
            Vec3{f.tiltStaticDeg * kRadPerDeg * m_normal(m_rng), f.tiltStaticDeg * kRadPerDeg * m_normal(m_rng), 0.0};
    } else {
        m_heading = ou(m_heading, f.headingStaticDeg, f.headingTimeConstant, f.headingPerRotation);
        m_tilt.x = ou(m_tilt.x, f.tiltStaticDeg, f.tiltTimeConstant, f.tiltPerRotation);
        m_tilt.y = ou(m_tilt.y, f.tiltStaticDeg, f.tiltTimeConstant, f.tiltPerRotation);
    }
    // A disturbance turns the horizontal field by δ; the fusion then believes north turned by δ and reports the
    // heading −δ off, following with its own time constant.
    const Vec3 earth = m_p.magnetic.earth.magneticField;
    const Vec3 disturbed = earth + truth.earthFieldDisturbance;
    const double delta =
        std::atan2(earth.x * disturbed.y - earth.y * disturbed.x, earth.x * disturbed.x + earth.y * disturbed.y);
    const double k =
        !m_started ? 1.0 : (f.magneticTimeConstant > 0.0 ? 1.0 - std::exp(-dt / f.magneticTimeConstant) : 1.0);
    m_magHeading += (delta - m_magHeading) * k;
    m_started = true;
    m_lastTime = t;
    m_lastOrientation = truth.orientation;

    const Vec3 noise = Vec3{m_normal(m_rng), m_normal(m_rng), m_normal(m_rng)} * (f.noiseDeg * kRadPerDeg);
    const Quat error = Quat::fromAxisAngle(Vec3{0.0, 0.0, 1.0}, m_heading - m_magHeading) *
                       Quat::fromRotationVector(m_tilt) * Quat::fromRotationVector(noise);
    return (error * chip).normalized();
}

RimuReading RimuSensorModel::read(const BoardTruth& truth, double t) {
    RimuReading r;
    r.time = t;
    const double temperature = m_temperature.at(t);
    const double ref = m_p.temperature.reference;
    r.lsmGyr = m_lsmGyr.read(truth.rate, t, temperature, ref);
    r.lsmAcc = m_lsmAcc.read(truth.specificForce, t, temperature, ref);
    r.lisMag = m_lisMag.read(truth.field, t, temperature, ref);
    r.bnoAcc = m_bnoAcc.read(truth.specificForce, t, temperature, ref);
    r.bnoMag = m_bnoMag.read(truth.field, t, temperature, ref);
    r.bnoGyr = m_bnoGyr.read(truth.rate, t, temperature, ref);
    r.bnoQuat = bnoQuaternion(truth, t);
    // The fusion's linear acceleration: the acc minus gravity as its own orientation estimate sees it.
    const Vec3 gravityChip = r.bnoQuat.rotateInverse(m_p.magnetic.earth.gravityUp) / kStandardGravity;
    r.bnoLinAcc = r.bnoAcc - gravityChip;
    r.temperature = temperature + m_p.lsm.temperatureNoise * m_normal(m_rng);

    namespace proto = core::protocol;
    auto put = [](int16_t* out, const std::array<int16_t, 3>& c) {
        for (size_t i = 0; i < 3; ++i) {
            out[i] = c[i];
        }
    };
    auto count = [](double v, double lsb) {
        return static_cast<int16_t>(std::clamp(std::round(v / lsb), -32768.0, 32767.0));
    };
    proto::RimuSample& raw = r.raw;
    put(raw.lsmGyro, m_lsmGyr.quantise(r.lsmGyr));
    put(raw.lsmAcc, m_lsmAcc.quantise(r.lsmAcc));
    put(raw.lisMag, m_lisMag.quantise(r.lisMag));
    put(raw.bnoAcc, m_bnoAcc.quantise(r.bnoAcc));
    put(raw.bnoMag, m_bnoMag.quantise(r.bnoMag));
    put(raw.bnoGyro, m_bnoGyr.quantise(r.bnoGyr));
    put(raw.bnoLinAcc, m_bnoAcc.quantise(r.bnoLinAcc));
    const double ql = m_p.bno.quaternionLsb;
    raw.bnoQuat[0] = count(r.bnoQuat.w, ql);
    raw.bnoQuat[1] = count(r.bnoQuat.x, ql);
    raw.bnoQuat[2] = count(r.bnoQuat.y, ql);
    raw.bnoQuat[3] = count(r.bnoQuat.z, ql);
    raw.lsmTemp = count(r.temperature - 25.0, m_p.lsm.temperatureLsb);
    raw.fields = 0;
    for (uint8_t f = 0; f < proto::kRimuFieldCount; ++f) {
        raw.fields = static_cast<uint16_t>(raw.fields | proto::rimuFieldBit(static_cast<proto::RimuField>(f)));
    }
    return r;
}

}  // namespace rimu::devices::sim
