// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RegisterModels.hpp
/// Register-level models of the RIMU's three I²C chips for the host board layer: what the firmware's drivers see
/// on the bus. Each model has the chip's register file, identity, reset values, auto-increment rule, configuration
/// registers that change the output scaling and rate, and output registers that sample a source of physical
/// values (the devices' sensor models, SensorModels.hpp) at the chip's output data rate and hold them in between.
///
/// Quantisation: count = round(value/lsb) clamped to int16, with the lsb of the configured full scale. At the full
/// scale the legacy host formulas assume (LSM ±1000 °/s and ±8 g, LIS ±4 G, BNO m/s² and °/s), the lsb is the sensor
/// model's own, so the registers hold exactly the counts of `RimuReading::raw`.
///
/// Host-only code (C++17).

#include "devices/sim/SensorModels.hpp"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace rimu::firmware::host {

/// @brief Physical values at a host time (ns since power-up); the board supplies it from the sensor model.
using ReadingSource = std::function<devices::sim::RimuReading(std::uint64_t tNs)>;

/// @brief A value a data read returned: the held reading and when the firmware read it.
struct DataRead {
    std::uint64_t tNs = 0;              ///< time of the read transfer, ns
    devices::sim::RimuReading reading;  ///< the reading the output registers held
};

/// @brief The common part: a 256-byte register file behind an I²C address with a register pointer.
class RegisterModel {
public:
    /// @param address 7-bit I²C address
    explicit RegisterModel(std::uint8_t address);
    virtual ~RegisterModel();
    RegisterModel(const RegisterModel&) = delete;
    RegisterModel& operator=(const RegisterModel&) = delete;

    /// @brief The 7-bit address.
    std::uint8_t address() const { return m_address; }
    /// @brief Whether the chip acknowledges its address at `tNs` (false while it boots).
    virtual bool acknowledges(std::uint64_t tNs) const;
    /// @brief How long the chip holds SCL low in a transfer at `tNs`, ns (clock stretching).
    virtual std::uint64_t stretchNs(std::uint64_t tNs) const;
    /// @brief A write transfer: data[0] is the register address, the rest are written from there on.
    void write(const std::uint8_t* data, std::size_t length, std::uint64_t tNs);
    /// @brief A read transfer from the register pointer.
    void read(std::uint8_t* out, std::size_t length, std::uint64_t tNs);

    /// @brief A register's raw value (tests).
    std::uint8_t reg(std::uint8_t r) const { return m_regs[r]; }
    /// @brief Sets a register's raw value, bypassing the write logic (tests).
    void poke(std::uint8_t r, std::uint8_t v) { m_regs[r] = v; }
    /// @brief Record every data read (DataRead) from now on, or stop.
    void setRecording(bool on) { m_recording = on; }
    /// @brief The data reads recorded.
    const std::vector<DataRead>& dataReads() const { return m_reads; }
    /// @brief Forgets the recorded data reads.
    void clearDataReads() { m_reads.clear(); }
    /// @brief Register writes seen (register, value), in order (tests of init sequences).
    const std::vector<std::pair<std::uint8_t, std::uint8_t>>& writes() const { return m_writes; }

protected:
    /// Maps the register-address byte of a transfer to the pointer and decides auto-increment for the transfer.
    virtual std::uint8_t beginTransfer(std::uint8_t addressByte, bool& increment) const;
    /// A register write.
    virtual void onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t tNs);
    /// Called before a read transfer that starts at `first`; refreshes the outputs. Returns true for a data read.
    virtual bool beforeRead(std::uint8_t first, std::uint64_t tNs);
    /// The reading held by the outputs (for DataRead).
    virtual const devices::sim::RimuReading& held() const;

    std::array<std::uint8_t, 256> m_regs{};

private:
    std::uint8_t m_address;
    std::uint8_t m_pointer = 0;
    bool m_increment = true;
    bool m_recording = false;
    std::vector<DataRead> m_reads;
    std::vector<std::pair<std::uint8_t, std::uint8_t>> m_writes;
};

/// @brief Sample-and-hold of a source at an output data rate.
class HeldReading {
public:
    explicit HeldReading(ReadingSource source) : m_source(std::move(source)) {}
    /// @brief Takes a fresh reading when another output period has begun at `tNs` (rate in Hz, 0: hold).
    /// @return true when the value changed
    bool refresh(std::uint64_t tNs, double rateHz);
    /// @brief The held reading.
    const devices::sim::RimuReading& value() const { return m_value; }
    /// @brief Forgets the held value (after a reset the outputs read 0 until the first sample).
    void clear();

private:
    ReadingSource m_source;
    devices::sim::RimuReading m_value;
    std::int64_t m_period = -1;
    bool m_have = false;
};

/// @brief count = round(value/lsb) clamped to int16.
std::int16_t quantise(double value, double lsb);
/// @brief Writes an int16 into two registers (low byte first unless `bigEndian`).
void putInt16(std::array<std::uint8_t, 256>& regs, std::uint8_t reg, std::int16_t value, bool bigEndian = false);

/// @brief LSM6DS33: WHO_AM_I 0x69; CTRL3_C IF_INC auto-increment (reset: on), SW_RESET, BLE; ODR and full scale of
/// CTRL1_XL/CTRL2_G; outputs OUT_TEMP (0x20), gyro (0x22), acc (0x28).
class Lsm6ds33Model final : public RegisterModel {
public:
    /// @param source physical values @param params the sensor model's LSM parameters (their lsb are the default
    /// full scales' sensitivities) @param address 7-bit address
    Lsm6ds33Model(ReadingSource source, const devices::sim::LsmParams& params, std::uint8_t address = 0x6BU);
    /// @brief Gyro sensitivity of the configured full scale, °/s per count.
    double gyroLsb() const;
    /// @brief Accelerometer sensitivity of the configured full scale, g per count.
    double accLsb() const;
    /// @brief Output data rate, Hz (the faster of gyro and accelerometer; 0 = both powered down).
    double outputRate() const;

protected:
    std::uint8_t beginTransfer(std::uint8_t addressByte, bool& increment) const override;
    void onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t tNs) override;
    bool beforeRead(std::uint8_t first, std::uint64_t tNs) override;
    const devices::sim::RimuReading& held() const override { return m_held.value(); }

private:
    void reset();
    void updateOutputs();

    devices::sim::LsmParams m_params;
    HeldReading m_held;
};

/// @brief LIS3MDL: WHO_AM_I 0x3D; auto-increment only when bit 7 of the register address is set; SOFT_RST; OM/DO/
/// FAST_ODR rate; FS full scale; MD continuous/single/power-down (reset: power-down); outputs OUT_X_L (0x28).
class Lis3mdlModel final : public RegisterModel {
public:
    /// @param source physical values @param params the sensor model's LIS parameters @param address 7-bit address
    Lis3mdlModel(ReadingSource source, const devices::sim::LisParams& params, std::uint8_t address = 0x1EU);
    /// @brief Sensitivity of the configured full scale, µT per count.
    double magLsb() const;
    /// @brief Output data rate, Hz (0 in power-down).
    double outputRate() const;

protected:
    std::uint8_t beginTransfer(std::uint8_t addressByte, bool& increment) const override;
    void onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t tNs) override;
    bool beforeRead(std::uint8_t first, std::uint64_t tNs) override;
    const devices::sim::RimuReading& held() const override { return m_held.value(); }

private:
    void reset();

    devices::sim::LisParams m_params;
    HeldReading m_held;
    bool m_singleDone = false;
};

/// @brief Options of the BNO055 model.
struct Bno055ModelParams {
    double bootTime = 0.65;      ///< s from power-up or RST_SYS to the first acknowledge. Default 0.65
    double stretchUs = 0.0;      ///< SCL held low per transfer, µs (clock stretching). Default 0
    double dataStretchUs = 0.0;  ///< extra stretch on a data read while fusing, µs. Default 0
    /// s in a fusion mode until the calibration level of sys, gyro, acc, mag reaches 3 (it rises in steps of a third).
    /// Default sys 4, gyro 1, acc 3, mag 2
    std::array<double, 4> calibrationTime{4.0, 1.0, 3.0, 2.0};
    std::uint8_t selfTestResult = 0x0FU;  ///< ST_RESULT after the power-on and triggered self-test. Default all pass
    double selfTestTime = 0.4;            ///< s the triggered self-test runs (SYS_STATUS 4). Default 0.4
};

/// @brief BNO055: CHIP_ID 0xA0 …; no acknowledge while booting; PAGE_ID; OPR_MODE (CONFIG: outputs frozen, SYS_STATUS
/// 0; a non-fusion mode: raw outputs, SYS_STATUS 6; a fusion mode: raw, quaternion and linear acceleration,
/// SYS_STATUS 5); UNIT_SEL acc m/s² or mg, gyro °/s or rad/s; SYS_TRIGGER RST_SYS and Self_Test; CALIB_STAT rising
/// while fusing; clock stretching. Outputs at 100 Hz.
class Bno055Model final : public RegisterModel {
public:
    /// @param source physical values @param params the sensor model's BNO parameters @param options model options
    /// @param address 7-bit address
    Bno055Model(ReadingSource source, const devices::sim::BnoParams& params, const Bno055ModelParams& options = {},
                std::uint8_t address = 0x28U);
    bool acknowledges(std::uint64_t tNs) const override;
    std::uint64_t stretchNs(std::uint64_t tNs) const override;
    /// @brief The options (stretch, calibration times) can change at run time.
    Bno055ModelParams& options() { return m_options; }
    /// @brief The operating mode (OPR_MODE 3:0).
    std::uint8_t mode() const { return static_cast<std::uint8_t>(page0(0x3DU) & 0x0FU); }

protected:
    void onWrite(std::uint8_t reg, std::uint8_t value, std::uint64_t tNs) override;
    bool beforeRead(std::uint8_t first, std::uint64_t tNs) override;
    const devices::sim::RimuReading& held() const override { return m_held.value(); }

private:
    void reset(std::uint64_t tNs);
    void updateStatus(std::uint64_t tNs);
    bool fusionMode() const;
    std::uint8_t page0(std::uint8_t r) const { return m_page == 0U ? m_regs[r] : m_otherPage[r]; }
    std::uint8_t& page0(std::uint8_t r) { return m_page == 0U ? m_regs[r] : m_otherPage[r]; }

    devices::sim::BnoParams m_params;
    Bno055ModelParams m_options;
    HeldReading m_held;
    std::array<std::uint8_t, 256> m_otherPage{};  // the page not selected by PAGE_ID
    std::uint8_t m_page = 0;
    std::uint64_t m_bootEndNs = 0;
    std::uint64_t m_modeSinceNs = 0;
    std::uint64_t m_selfTestEndNs = 0;
};

}  // namespace rimu::firmware::host
