// SPDX-License-Identifier: Apache-2.0
#include "board/host/RegisterModels.hpp"

#include <algorithm>
#include <cmath>

namespace rimu::firmware::host {

namespace sim = devices::sim;

// ---------------------------------------------------------------------------------------------------------------
// Common part
// ---------------------------------------------------------------------------------------------------------------

RegisterModel::RegisterModel(std::uint8_t address) : m_address(address) {}
RegisterModel::~RegisterModel() = default;

bool RegisterModel::acknowledges(std::uint64_t) const { return true; }
std::uint64_t RegisterModel::stretchNs(std::uint64_t) const { return 0; }

std::uint8_t RegisterModel::beginTransfer(std::uint8_t addressByte, bool& increment) const {
    increment = true;
    return addressByte;
}

void RegisterModel::onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t) { m_regs[reg] = value; }
bool RegisterModel::beforeRead(std::uint8_t, std::uint64_t) { return false; }
const sim::RimuReading& RegisterModel::held() const {
    static const sim::RimuReading none;
    return none;
}

void RegisterModel::write(const std::uint8_t* data, std::size_t length, std::uint64_t tNs) {
    if (length == 0) {
        return;
    }
    bool increment = true;
    m_pointer = beginTransfer(data[0], increment);
    m_increment = increment;
    std::uint8_t p = m_pointer;
    for (std::size_t i = 1; i < length; ++i) {
        m_writes.emplace_back(p, data[i]);
        onWrite(p, data[i], tNs);
        if (m_increment) {
            ++p;
        }
    }
}

void RegisterModel::read(std::uint8_t* out, std::size_t length, std::uint64_t tNs) {
    const bool data = beforeRead(m_pointer, tNs);
    if (data && m_recording) {
        m_reads.push_back(DataRead{tNs, held()});
    }
    std::uint8_t p = m_pointer;
    for (std::size_t i = 0; i < length; ++i) {
        out[i] = m_regs[p];
        if (m_increment) {
            ++p;
        }
    }
}

bool HeldReading::refresh(std::uint64_t tNs, double rateHz) {
    if (!(rateHz > 0.0)) {
        return false;
    }
    const auto period = static_cast<std::int64_t>(std::floor(static_cast<double>(tNs) * 1e-9 * rateHz));
    if (m_have && period == m_period) {
        return false;
    }
    m_value = m_source(tNs);
    m_period = period;
    m_have = true;
    return true;
}

void HeldReading::clear() {
    m_value = sim::RimuReading();
    m_value.raw = core::protocol::RimuSample();
    m_value.temperature = 25.0;
    m_have = false;
    m_period = -1;
}

std::int16_t quantise(double value, double lsb) {
    const double n = std::round(value / lsb);
    return static_cast<std::int16_t>(std::clamp(n, -32768.0, 32767.0));
}

void putInt16(std::array<std::uint8_t, 256>& regs, std::uint8_t reg, std::int16_t value, bool bigEndian) {
    const auto u = static_cast<std::uint16_t>(value);
    const auto lo = static_cast<std::uint8_t>(u & 0xFFU);
    const auto hi = static_cast<std::uint8_t>(u >> 8U);
    regs[reg] = bigEndian ? hi : lo;
    regs[static_cast<std::uint8_t>(reg + 1U)] = bigEndian ? lo : hi;
}

namespace {
void putTriad(std::array<std::uint8_t, 256>& regs, std::uint8_t reg, const sim::Vec3& v, double lsb, bool bigEndian) {
    for (std::uint8_t i = 0; i < 3; ++i) {
        putInt16(regs, static_cast<std::uint8_t>(reg + 2U * i), quantise(v[i], lsb), bigEndian);
    }
}
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// LSM6DS33
// ---------------------------------------------------------------------------------------------------------------

namespace {
constexpr std::uint8_t kLsmWhoAmI = 0x0F, kLsmCtrl1 = 0x10, kLsmCtrl2 = 0x11, kLsmCtrl3 = 0x12, kLsmStatus = 0x1E,
                       kLsmOutTemp = 0x20, kLsmOutG = 0x22, kLsmOutXl = 0x28;
double lsmOdr(std::uint8_t code) {
    static constexpr double kOdr[16] = {0, 12.5, 26, 52, 104, 208, 416, 833, 1660, 3330, 6660, 0, 0, 0, 0, 0};
    return kOdr[code & 0x0FU];
}
bool lsmWritable(std::uint8_t r) {
    return (r >= 0x01 && r <= 0x0E && r != 0x0F) || (r >= 0x10 && r <= 0x19) || (r >= 0x58 && r <= 0x5F);
}
}  // namespace

Lsm6ds33Model::Lsm6ds33Model(ReadingSource source, const sim::LsmParams& params, std::uint8_t address)
    : RegisterModel(address), m_params(params), m_held(std::move(source)) {
    reset();
}

void Lsm6ds33Model::reset() {
    m_regs.fill(0);
    m_regs[kLsmWhoAmI] = 0x69;
    m_regs[kLsmCtrl3] = 0x04;  // IF_INC
    m_held.clear();
}

double Lsm6ds33Model::gyroLsb() const {
    const std::uint8_t c = m_regs[kLsmCtrl2];
    if ((c & 0x02U) != 0U) {
        return 4.375e-3;
    }
    switch ((c >> 2U) & 0x03U) {
        case 0:
            return 8.75e-3;
        case 1:
            return 17.5e-3;
        case 2:
            return m_params.gyro.lsb;  // ±1000 °/s: the sensor model's 35 m°/s
        default:
            return 70e-3;
    }
}

double Lsm6ds33Model::accLsb() const {
    switch ((m_regs[kLsmCtrl1] >> 2U) & 0x03U) {
        case 0:
            return 0.061e-3;
        case 1:
            return 0.488e-3;
        case 2:
            return 0.122e-3;
        default:
            return m_params.acc.lsb;  // ±8 g: the sensor model's 0.244 mg
    }
}

double Lsm6ds33Model::outputRate() const {
    return std::max(lsmOdr(static_cast<std::uint8_t>(m_regs[kLsmCtrl1] >> 4U)),
                    lsmOdr(static_cast<std::uint8_t>(m_regs[kLsmCtrl2] >> 4U)));
}

std::uint8_t Lsm6ds33Model::beginTransfer(std::uint8_t addressByte, bool& increment) const {
    increment = (m_regs[kLsmCtrl3] & 0x04U) != 0U;
    return addressByte;
}

void Lsm6ds33Model::onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t) {
    if (reg == kLsmCtrl3 && (value & 0x01U) != 0U) {
        reset();  // SW_RESET: the bit reads 0 again at once
        return;
    }
    if (lsmWritable(reg)) {
        m_regs[reg] = value;
    }
}

void Lsm6ds33Model::updateOutputs() {
    const bool big = (m_regs[kLsmCtrl3] & 0x02U) != 0U;
    const sim::RimuReading& r = m_held.value();
    putInt16(m_regs, kLsmOutTemp, quantise(r.temperature - 25.0, m_params.temperatureLsb), big);
    if ((m_regs[kLsmCtrl2] >> 4U) != 0U) {
        putTriad(m_regs, kLsmOutG, r.lsmGyr, gyroLsb(), big);
    }
    if ((m_regs[kLsmCtrl1] >> 4U) != 0U) {
        putTriad(m_regs, kLsmOutXl, r.lsmAcc, accLsb(), big);
    }
    m_regs[kLsmStatus] = 0x07;
}

bool Lsm6ds33Model::beforeRead(std::uint8_t first, std::uint64_t tNs) {
    const double rate = outputRate();
    if (rate > 0.0) {
        m_held.refresh(tNs, rate);
        updateOutputs();
    }
    return first >= kLsmOutTemp && first < kLsmOutXl + 6U;
}

// ---------------------------------------------------------------------------------------------------------------
// LIS3MDL
// ---------------------------------------------------------------------------------------------------------------

namespace {
constexpr std::uint8_t kLisWhoAmI = 0x0F, kLisCtrl1 = 0x20, kLisCtrl2 = 0x21, kLisCtrl3 = 0x22, kLisCtrl4 = 0x23,
                       kLisCtrl5 = 0x24, kLisStatus = 0x27, kLisOut = 0x28;
}  // namespace

Lis3mdlModel::Lis3mdlModel(ReadingSource source, const sim::LisParams& params, std::uint8_t address)
    : RegisterModel(address), m_params(params), m_held(std::move(source)) {
    reset();
    m_regs[kLisWhoAmI] = 0x3D;
}

void Lis3mdlModel::reset() {
    m_regs[kLisCtrl1] = 0x10;
    m_regs[kLisCtrl2] = 0x00;
    m_regs[kLisCtrl3] = 0x03;  // power-down
    m_regs[kLisCtrl4] = 0x00;
    m_regs[kLisCtrl5] = 0x00;
    m_singleDone = false;
}

double Lis3mdlModel::magLsb() const {
    switch ((m_regs[kLisCtrl2] >> 5U) & 0x03U) {
        case 0:
            return m_params.mag.lsb;  // ±4 G: the sensor model's 100/6842 µT
        case 1:
            return 100.0 / 3421.0;
        case 2:
            return 100.0 / 2281.0;
        default:
            return 100.0 / 1711.0;
    }
}

double Lis3mdlModel::outputRate() const {
    const std::uint8_t md = m_regs[kLisCtrl3] & 0x03U;
    if (md >= 2U) {
        return 0.0;
    }
    const std::uint8_t c1 = m_regs[kLisCtrl1];
    if ((c1 & 0x02U) != 0U) {
        static constexpr double kFast[4] = {1000.0, 560.0, 300.0, 155.0};
        return kFast[(c1 >> 5U) & 0x03U];
    }
    static constexpr double kDo[8] = {0.625, 1.25, 2.5, 5.0, 10.0, 20.0, 40.0, 80.0};
    return kDo[(c1 >> 2U) & 0x07U];
}

std::uint8_t Lis3mdlModel::beginTransfer(std::uint8_t addressByte, bool& increment) const {
    increment = (addressByte & 0x80U) != 0U;
    return static_cast<std::uint8_t>(addressByte & 0x7FU);
}

void Lis3mdlModel::onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t) {
    if (reg == kLisCtrl2 && (value & 0x04U) != 0U) {
        reset();  // SOFT_RST: configuration registers to their reset values, the bit reads 0
        return;
    }
    if ((reg >= kLisCtrl1 && reg <= kLisCtrl5) || reg == 0x30 || reg == 0x32 || reg == 0x33) {
        m_regs[reg] = value;
        if (reg == kLisCtrl3) {
            m_singleDone = false;
        }
    }
}

bool Lis3mdlModel::beforeRead(std::uint8_t first, std::uint64_t tNs) {
    const std::uint8_t md = m_regs[kLisCtrl3] & 0x03U;
    bool fresh = false;
    if (md == 0U) {
        fresh = m_held.refresh(tNs, outputRate());
    } else if (md == 1U && !m_singleDone) {
        fresh = m_held.refresh(tNs, 1e12);  // one conversion, then power-down
        m_singleDone = true;
        m_regs[kLisCtrl3] = static_cast<std::uint8_t>(m_regs[kLisCtrl3] | 0x03U);
    }
    if (md <= 1U || fresh) {
        const bool big = (m_regs[kLisCtrl4] & 0x02U) != 0U;
        putTriad(m_regs, kLisOut, m_held.value().lisMag, magLsb(), big);
        m_regs[kLisStatus] = 0x0F;
    }
    return first >= kLisOut && first < kLisOut + 6U;
}

// ---------------------------------------------------------------------------------------------------------------
// BNO055
// ---------------------------------------------------------------------------------------------------------------

namespace {
constexpr std::uint8_t kBnoPageId = 0x07, kBnoAcc = 0x08, kBnoMag = 0x0E, kBnoGyr = 0x14, kBnoQua = 0x20,
                       kBnoLia = 0x28, kBnoTemp = 0x34, kBnoCalib = 0x35, kBnoSt = 0x36, kBnoClk = 0x38, kBnoSys = 0x39,
                       kBnoErr = 0x3A, kBnoUnit = 0x3B, kBnoOpr = 0x3D, kBnoPwr = 0x3E, kBnoTrigger = 0x3F;
constexpr double kBnoOutputRate = 100.0;
constexpr std::uint64_t kFromConfigNs = 7000000ULL;
}  // namespace

Bno055Model::Bno055Model(ReadingSource source, const sim::BnoParams& params, const Bno055ModelParams& options,
                         std::uint8_t address)
    : RegisterModel(address), m_params(params), m_options(options), m_held(std::move(source)) {
    reset(0);
}

void Bno055Model::reset(std::uint64_t tNs) {
    m_page = 0;
    m_regs.fill(0);
    m_otherPage.fill(0);
    m_regs[0x00] = 0xA0;  // CHIP_ID
    m_regs[0x01] = 0xFB;  // ACC_ID
    m_regs[0x02] = 0x32;  // MAG_ID
    m_regs[0x03] = 0x0F;  // GYR_ID
    m_regs[0x04] = 0x11;  // SW_REV_ID_LSB
    m_regs[0x05] = 0x03;  // SW_REV_ID_MSB
    m_regs[0x06] = 0x15;  // BL_REV_ID
    m_regs[kBnoUnit] = 0x80;
    m_regs[0x41] = 0x24;  // AXIS_MAP_CONFIG
    m_regs[kBnoSt] = m_options.selfTestResult;
    // Page 1 (sensor configurations): their reset values.
    m_otherPage[kBnoPageId] = 1;
    m_otherPage[0x08] = 0x0D;  // ACC_Config: 4 g, 62.5 Hz
    m_otherPage[0x09] = 0x6D;  // MAG_Config
    m_otherPage[0x0A] = 0x38;  // GYR_Config_0
    m_bootEndNs = tNs + static_cast<std::uint64_t>(m_options.bootTime * 1e9);
    m_modeSinceNs = tNs;
    m_selfTestEndNs = 0;
    m_held.clear();
}

bool Bno055Model::acknowledges(std::uint64_t tNs) const { return tNs >= m_bootEndNs; }

std::uint64_t Bno055Model::stretchNs(std::uint64_t) const {
    const double us = m_options.stretchUs + (fusionMode() ? m_options.dataStretchUs : 0.0);
    return static_cast<std::uint64_t>(std::max(0.0, us) * 1000.0);
}

bool Bno055Model::fusionMode() const {
    const std::uint8_t m = mode();
    return m >= 0x08U && m <= 0x0CU;
}

void Bno055Model::onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t tNs) {
    if (reg == kBnoPageId) {
        const std::uint8_t page = static_cast<std::uint8_t>(value & 0x01U);
        if (page != m_page) {
            std::swap(m_regs, m_otherPage);
            m_page = page;
        }
        m_regs[kBnoPageId] = page;
        return;
    }
    if (m_page == 1U) {
        if (reg >= 0x08 && reg <= 0x1F) {
            m_regs[reg] = value;
        }
        return;
    }
    switch (reg) {
        case kBnoOpr:
            m_regs[kBnoOpr] = static_cast<std::uint8_t>(value & 0x0FU);
            m_modeSinceNs = tNs;
            break;
        case kBnoTrigger:
            if ((value & 0x20U) != 0U) {
                reset(tNs);  // RST_SYS: no acknowledge until the boot is over
                return;
            }
            if ((value & 0x01U) != 0U && mode() == 0U) {
                m_selfTestEndNs = tNs + static_cast<std::uint64_t>(m_options.selfTestTime * 1e9);
            }
            m_regs[kBnoTrigger] = static_cast<std::uint8_t>(value & 0x80U);
            break;
        case kBnoUnit:
        case kBnoPwr:
        case 0x40:  // TEMP_SOURCE
        case 0x41:  // AXIS_MAP_CONFIG
        case 0x42:  // AXIS_MAP_SIGN
            m_regs[reg] = value;
            break;
        default:
            if (reg >= 0x55 && reg <= 0x6A) {  // calibration offsets and radii
                m_regs[reg] = value;
            }
            break;
    }
}

void Bno055Model::updateStatus(std::uint64_t tNs) {
    std::uint8_t sys = 0;
    if (tNs < m_selfTestEndNs) {
        sys = 4;
    } else if (mode() == 0U) {
        sys = 0;
    } else {
        sys = fusionMode() ? 5 : 6;
    }
    page0(kBnoSys) = sys;
    if (m_selfTestEndNs != 0 && tNs >= m_selfTestEndNs) {
        page0(kBnoSt) = m_options.selfTestResult;
    }
    page0(kBnoClk) = 0;
    page0(kBnoErr) = 0;
    if (fusionMode()) {
        const double elapsed = static_cast<double>(tNs - m_modeSinceNs) * 1e-9;
        std::uint8_t calib = 0;
        for (std::size_t i = 0; i < 4; ++i) {
            const double time = m_options.calibrationTime[i];
            const double level = time > 0.0 ? std::floor(3.0 * elapsed / time) : 3.0;
            calib = static_cast<std::uint8_t>((calib << 2U) | static_cast<std::uint8_t>(std::clamp(level, 0.0, 3.0)));
        }
        page0(kBnoCalib) = calib;
    }
}

bool Bno055Model::beforeRead(std::uint8_t first, std::uint64_t tNs) {
    updateStatus(tNs);
    if (m_page != 0U) {
        return false;
    }
    if (mode() != 0U && tNs >= m_modeSinceNs + kFromConfigNs) {
        m_held.refresh(tNs, kBnoOutputRate);
        const sim::RimuReading& r = m_held.value();
        const std::uint8_t unit = m_regs[kBnoUnit];
        const double accLsb = (unit & 0x01U) != 0U ? 1e-3 : m_params.acc.lsb;
        const double gyrLsb = (unit & 0x02U) != 0U ? (180.0 / M_PI) / 900.0 : m_params.gyro.lsb;
        putTriad(m_regs, kBnoAcc, r.bnoAcc, accLsb, false);
        putTriad(m_regs, kBnoMag, r.bnoMag, m_params.mag.lsb, false);
        putTriad(m_regs, kBnoGyr, r.bnoGyr, gyrLsb, false);
        if (fusionMode()) {
            for (std::uint8_t i = 0; i < 4; ++i) {
                putInt16(m_regs, static_cast<std::uint8_t>(kBnoQua + 2U * i), r.raw.bnoQuat[i]);
            }
            putTriad(m_regs, kBnoLia, r.bnoLinAcc, accLsb, false);
        } else {
            std::fill(m_regs.begin() + kBnoQua, m_regs.begin() + kBnoLia + 6, std::uint8_t{0});
        }
        m_regs[kBnoTemp] = static_cast<std::uint8_t>(static_cast<std::int8_t>(std::lround(r.temperature)));
    }
    return first >= kBnoAcc && first < kBnoLia + 6U;
}

}  // namespace rimu::firmware::host
