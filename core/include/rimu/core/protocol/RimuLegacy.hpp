// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file RimuLegacy.hpp
/// The serial protocol of the 2018 RIMU firmware (reference-hardware.md §2), as the MATLAB host scripts speak it:
///
/// - the 5-byte command `53 AC ACTION T_hi T_lo` with the duration T in seconds in base 255
///   (`encodeRimuCommand()`, and `RimuCommandParser` for the device side);
/// - the BNO055 status reply of action 0xB0 (`encodeBnoStatus()`, `decodeBnoStatus()`);
/// - every streaming action's packet layout (one table, `rimuStreamLayout()`), a packet encoder for simulated
///   devices (`RimuStreamEncoder`) and the stream decoder `RimuStreamDecoder`.
///
/// The legacy stream has no header, sequence number or checksum: int16 little-endian fields are concatenated in
/// the order of the MATLAB `fread` calls. A lost or inserted byte shifts every later field. `RimuStreamDecoder`
/// decodes by packet length and checks each packet for plausibility (quaternion norm ≈ 2^14, accelerometer norms
/// near 1 g, BNO055 against LSM6DS33 acceleration and rate, magnetometer and temperature ranges). An implausible
/// packet starts a search over every byte alignment of the packet cycle; an alignment is accepted only when
/// `confirmPackets` consecutive packets, and at least one whole cycle of packets, are plausible there. The decoder then
/// reports a slip with its byte offset, the bytes skipped and the samples lost, and continues on the corrected
/// alignment, instead of silently shifting every later field. An implausible packet followed by plausible ones on the
/// current alignment is a glitch: it is delivered, flagged. When no alignment is plausible the decoder keeps the
/// current one, reports a loss of sync once, and flags the samples until the stream is plausible again.
///
/// Limits of the detection: it needs evidence. Action 0xA1 (LIS3MDL only) has no plausibility check at all, and
/// the LSM-only actions (0xA0, 0xA2, 0xA7, 0xA8) only the accelerometer norm; the BNO055 actions (0xA3–0xA6, 0xA9,
/// 0xAA, 0xC0/0xC1) have the quaternion and the cross-sensor checks.

#include <stddef.h>
#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

// ---------------------------------------------------------------------------------------------------------------
// Link and command (§2.1)
// ---------------------------------------------------------------------------------------------------------------

/// Serial speed of the RIMU's USB-serial link, baud (8N1). The temperature script used 460800.
constexpr uint32_t kRimuBaud = 230400UL;
/// First byte of the command (83).
constexpr uint8_t kRimuHeader1 = 0x53U;
/// Second byte of the command (172).
constexpr uint8_t kRimuHeader2 = 0xACU;
/// Bytes of the command.
constexpr uint8_t kRimuCommandBytes = 5U;
/// Longest duration the base-255 encoding can carry: 255·255 + 254 = 65279 s.
constexpr uint16_t kRimuMaxDurationS = 65279U;

/// The action codes of the firmware's `ACTION_TYPE` enum (`prelocateRimuVar.m`), plus 0xAA.
enum class RimuAction : uint8_t {
    None = 0x00,                           ///< NOTHING
    AcquireLsm500Hz = 0xA0,                ///< LSM6DS33 gyro + acc, 500 Hz, 12 B
    AcquireLis500Hz = 0xA1,                ///< LIS3MDL mag, 500 Hz, 6 B
    AcquireImu500Hz = 0xA2,                ///< LSM + LIS, 500 Hz, 18 B
    AcquireBno100Hz = 0xA3,                ///< BNO055 raw acc, mag, gyro, 100 Hz, 18 B
    AcquireBothRaw100Hz = 0xA4,            ///< LSM + LIS + BNO raw, 100 Hz, 36 B
    AcquireBothRawFusion100Hz = 0xA5,      ///< LSM + LIS + BNO raw + BNO quaternion, 100 Hz, 44 B (every stored run)
    AcquireBothRawFusion500Hz = 0xA6,      ///< LSM at 500 Hz (12 B) with every 5th packet the 44-byte A5 packet
    AcquireImu1kHz = 0xA7,                 ///< LSM "1 kHz" (750 Hz delivered) 12 B, every 10th packet adds LIS: 18 B
    AcquireImu500HzWait = 0xA8,            ///< as 0xA2, starts on the PA1 trigger
    AcquireBothRawFusion100HzWait = 0xA9,  ///< as 0xA5, starts on the PA1 trigger
    AcquireTemperature100Hz = 0xAA,        ///< 40 B with the LSM temperature and without BNO mag (not in the enum)
    BnoStatus = 0xB0,                      ///< one 7-byte status reply (§2.4)
    ReadCalibration = 0xB1,                ///< no host code, reply unknown
    TriggerSelfTest = 0xB2,                ///< no host code, reply unknown
    Tug100Hz = 0xC0,                       ///< TUG test: LSM gyro/acc, BNO acc/gyro, quaternion, BNO linear acc, 38 B
    Tug100HzWait = 0xC1,                   ///< as 0xC0, starts on the trigger
    Stop = 0xEE,                           ///< stop the acquisition (no host code)
};

/// @brief True for the codes of RimuAction other than None.
/// @param code action byte
bool isKnownRimuAction(uint8_t code);

/// The command: an action and a duration.
struct RimuCommand {
    uint8_t action = 0;      ///< action code (RimuAction). Default 0
    uint16_t durationS = 0;  ///< acquisition time, s (0 for BnoStatus and Stop). Default 0
};

/// @brief Writes `53 AC action floor(T/255) T−255·floor(T/255)` (e.g. 400 s → `53 AC A5 01 91`).
/// @param command action and duration (≤ kRimuMaxDurationS)
/// @param out destination, 5 bytes
/// @return false (nothing written) when the duration exceeds kRimuMaxDurationS
bool encodeRimuCommand(const RimuCommand& command, uint8_t* out);

/// @brief Reads a 5-byte command.
/// @param in 5 bytes
/// @param command receives action and duration = 255·T_hi + T_lo (a T_lo of 255 is accepted as 255)
/// @return false when the two header bytes are wrong
bool decodeRimuCommand(const uint8_t* in, RimuCommand& command);

/// What a byte did to the device-side command parser.
enum class RimuCommandEvent : uint8_t {
    None = 0,     ///< consumed, no complete command yet
    Command,      ///< a complete command: see `RimuCommandParser::command()`
    HeaderError,  ///< a byte that is not the expected header byte (ignored; the parser waits for 0x53)
};

/// @brief The device side of the command: incremental, so that bytes sent one at a time with pauses (as the 1 kHz
/// and 0xA6 scripts do) parse like a burst. A 0x53 where 0xAC is expected restarts the header.
class RimuCommandParser {
public:
    RimuCommandParser();

    /// @brief Waits for the next command.
    void reset();
    /// @brief Parses one byte.
    /// @param byte received byte
    RimuCommandEvent push(uint8_t byte);
    /// @brief The last complete command.
    const RimuCommand& command() const { return m_command; }
    /// @brief True when the last command's action is one of RimuAction.
    bool commandKnown() const { return isKnownRimuAction(m_command.action); }

private:
    RimuCommand m_command;
    uint8_t m_stage;  // bytes of the command received so far
    uint8_t m_action;
    uint8_t m_high;
};

// ---------------------------------------------------------------------------------------------------------------
// BNO055 status (§2.4)
// ---------------------------------------------------------------------------------------------------------------

/// Bytes of the status reply.
constexpr uint8_t kBnoStatusBytes = 7U;
/// Second byte of the status reply (202).
constexpr uint8_t kBnoStatusHeader = 0xCAU;

/// BNO055 SYS_STATUS values as the BNO055 datasheet defines them. The lab's `BNO_status.m` prints 5 and 6 the other
/// way round ("without" / "with" fusion).
enum class BnoSystemStatus : uint8_t {
    Idle = 0,                     ///< system idle
    SystemError = 1,              ///< system error
    InitializingPeripherals = 2,  ///< initialising peripherals
    SystemInitialization = 3,     ///< system initialisation
    ExecutingSelfTest = 4,        ///< executing self-test
    FusionRunning = 5,            ///< sensor fusion algorithm running
    RunningWithoutFusion = 6,     ///< system running without fusion algorithm
};

/// The 7-byte reply to action 0xB0: `53 CA echo CALIB_STAT ST_RESULT SYS_STATUS SYS_CLK_STATUS`.
struct BnoStatus {
    uint8_t echo = 0xB0U;      ///< third byte: an action echo (the script's comment expects 0xC1). Default 0xB0
    uint8_t calibStat = 0;     ///< CALIB_STAT: sys 7:6, gyro 5:4, acc 3:2, mag 1:0 (0..3 each). Default 0
    uint8_t selfTest = 0;      ///< ST_RESULT: MCU bit 3, gyro 2, mag 1, acc 0 (1 = passed). Default 0
    uint8_t sysStatus = 0;     ///< SYS_STATUS (BnoSystemStatus). Default 0
    uint8_t sysClkStatus = 0;  ///< SYS_CLK_STATUS, bit 0 (1: do not change the clock source). Default 0

    /// @brief System calibration level 0..3.
    uint8_t sysCalibration() const { return uint8_t(calibStat >> 6U); }
    /// @brief Gyroscope calibration level 0..3.
    uint8_t gyroCalibration() const { return uint8_t((calibStat >> 4U) & 3U); }
    /// @brief Accelerometer calibration level 0..3.
    uint8_t accCalibration() const { return uint8_t((calibStat >> 2U) & 3U); }
    /// @brief Magnetometer calibration level 0..3.
    uint8_t magCalibration() const { return uint8_t(calibStat & 3U); }
};

/// @brief Writes the 7-byte status reply.
/// @param status values
/// @param out destination, 7 bytes
void encodeBnoStatus(const BnoStatus& status, uint8_t* out);

/// @brief Reads a 7-byte status reply.
/// @param in 7 bytes
/// @param status receives the values
/// @return false when the first two bytes are not `53 CA`
bool decodeBnoStatus(const uint8_t* in, BnoStatus& status);

// ---------------------------------------------------------------------------------------------------------------
// Packet layouts (§2.2) and scales (§2.3, datasheets)
// ---------------------------------------------------------------------------------------------------------------

/// A sensor field of a legacy packet: 3 int16 (x, y, z), 4 for the quaternion (w, x, y, z), 1 for the temperature.
enum class RimuField : uint8_t {
    LsmGyro = 0,  ///< LSM6DS33 angular rate
    LsmAcc,       ///< LSM6DS33 acceleration
    LisMag,       ///< LIS3MDL magnetic field
    BnoAcc,       ///< BNO055 acceleration
    BnoMag,       ///< BNO055 magnetic field
    BnoGyro,      ///< BNO055 angular rate
    BnoQuat,      ///< BNO055 fused quaternion w, x, y, z
    LsmTemp,      ///< LSM6DS33 temperature
    BnoLinAcc,    ///< BNO055 linear acceleration
};

/// Number of RimuField values.
constexpr uint8_t kRimuFieldCount = 9U;

/// @brief Bit of `field` in a field mask (RimuSample::fields, RimuStreamLayout::fields).
constexpr uint16_t rimuFieldBit(RimuField field) { return uint16_t(1U << uint8_t(field)); }

/// @brief Number of int16 components of `field` (3, 4 or 1).
constexpr uint8_t rimuFieldComponents(RimuField field) {
    return field == RimuField::BnoQuat ? uint8_t(4) : (field == RimuField::LsmTemp ? uint8_t(1) : uint8_t(3));
}

/// The distinct packet layouts of the legacy stream.
enum class RimuPacket : uint8_t {
    LsmGyroAcc = 0,  ///< 12 B: LSM gyro, LSM acc (A0; 4 of 5 packets of A6; 9 of 10 of A7)
    LisMag,          ///< 6 B: LIS mag (A1)
    Imu,             ///< 18 B: LSM gyro, LSM acc, LIS mag (A2, A8; every 10th packet of A7)
    BnoRaw,          ///< 18 B: BNO acc, BNO mag, BNO gyro (A3)
    BothRaw,         ///< 36 B: LSM gyro, acc, LIS mag, BNO acc, mag, gyro (A4)
    BothRawFusion,   ///< 44 B: as BothRaw + BNO quaternion (A5, A9; every 5th packet of A6)
    Temperature,     ///< 40 B: LSM gyro, acc, LIS mag, BNO acc, BNO gyro, quaternion, LSM temperature (AA)
    Tug,             ///< 38 B: LSM gyro, acc, BNO acc, BNO gyro, quaternion, BNO linear acc (C0, C1)
};

/// Number of RimuPacket values.
constexpr uint8_t kRimuPacketCount = 8U;
/// Largest packet, bytes.
constexpr uint8_t kRimuMaxPacketBytes = 44U;
/// Most packets in one cycle of a stream (A7: 9 + 1).
constexpr uint8_t kRimuMaxCycle = 10U;

/// Layout of one packet: its fields in wire order.
struct RimuPacketLayout {
    uint8_t bytes;        ///< packet length, bytes
    uint8_t fieldCount;   ///< number of fields
    RimuField fields[7];  ///< fields in wire order (`fieldCount` used)
};

/// @brief Layout of packet `packet`.
const RimuPacketLayout& rimuPacketLayout(RimuPacket packet);

/// Layout of the stream of one streaming action: a repeating cycle of packets.
struct RimuStreamLayout {
    uint8_t action;                   ///< action code
    uint16_t rateHz;                  ///< packets per second, nominal (0xA7: 750, what the firmware delivered)
    uint8_t cycleLength;              ///< packets per cycle (1, 5 or 10)
    uint8_t cycleBytes;               ///< bytes per cycle
    RimuPacket cycle[kRimuMaxCycle];  ///< packets of one cycle in order (`cycleLength` used)
    uint16_t fields;                  ///< union of the fields of the cycle (rimuFieldBit mask)
};

/// @brief Stream layout of a streaming action (0xA0–0xAA, 0xC0, 0xC1).
/// @param action action code
/// @return layout, or null for a code that does not stream
const RimuStreamLayout* rimuStreamLayout(uint8_t action);

/// LSM6DS33 gyro at ±1000 °/s: 35 m°/s per LSB (datasheet). The MATLAB host used 1000/32768.
constexpr float kLsmGyroLsbPerDps = 1000.0f / 35.0f;
/// LSM6DS33 acc at ±8 g: 0.244 mg per LSB.
constexpr float kLsmAccLsbPerG = 1000.0f / 0.244f;
/// LSM6DS33 temperature: 16 LSB per °C, 0 at 25 °C.
constexpr float kLsmTempLsbPerC = 16.0f;
/// LSM6DS33 temperature at raw 0, °C.
constexpr float kLsmTempOffsetC = 25.0f;
/// LIS3MDL at ±4 gauss: 6842 LSB per gauss.
constexpr float kLisMagLsbPerGauss = 6842.0f;
/// BNO055 acceleration and linear acceleration: 100 LSB per m/s², i.e. per g (9.80665 m/s²).
constexpr float kBnoAccLsbPerG = 980.665f;
/// BNO055 angular rate: 16 LSB per °/s.
constexpr float kBnoGyroLsbPerDps = 16.0f;
/// BNO055 magnetic field: 16 LSB per µT.
constexpr float kBnoMagLsbPerUt = 16.0f;
/// BNO055 quaternion: 2^14 LSB = 1.
constexpr float kBnoQuatLsb = 16384.0f;

// ---------------------------------------------------------------------------------------------------------------
// Samples
// ---------------------------------------------------------------------------------------------------------------

/// Bits of RimuSample::flags.
enum RimuSampleFlag : uint8_t {
    kRimuSampleImplausible = 1U,  ///< the packet failed a plausibility check (a glitch, or while sync is lost)
    kRimuSampleAfterResync = 2U,  ///< first sample after the decoder changed the alignment
};

/// One decoded packet: the raw int16 values of the fields it carries.
struct RimuSample {
    uint32_t index = 0;         ///< sample number since the stream start, counting lost packets (t = index/rateHz)
    uint32_t offset = 0;        ///< stream offset of the packet's first byte
    uint16_t fields = 0;        ///< rimuFieldBit mask of the fields present
    uint8_t flags = 0;          ///< RimuSampleFlag bits
    uint8_t packetBytes = 0;    ///< packet length, bytes
    uint16_t failedChecks = 0;  ///< RimuCheck bits the packet failed (0 when plausible)
    int16_t lsmGyro[3] = {};    ///< LSM6DS33 rate x, y, z, raw
    int16_t lsmAcc[3] = {};     ///< LSM6DS33 acceleration x, y, z, raw
    int16_t lisMag[3] = {};     ///< LIS3MDL field x, y, z, raw
    int16_t bnoAcc[3] = {};     ///< BNO055 acceleration x, y, z, raw
    int16_t bnoMag[3] = {};     ///< BNO055 field x, y, z, raw
    int16_t bnoGyro[3] = {};    ///< BNO055 rate x, y, z, raw
    int16_t bnoQuat[4] = {};    ///< BNO055 quaternion w, x, y, z, raw (2^14 = 1)
    int16_t lsmTemp = 0;        ///< LSM6DS33 temperature, raw
    int16_t bnoLinAcc[3] = {};  ///< BNO055 linear acceleration x, y, z, raw

    /// @brief True when `field` is present.
    bool has(RimuField field) const { return (fields & rimuFieldBit(field)) != 0; }
};

/// @brief The components of `field` in `sample` (rimuFieldComponents(field) values).
int16_t* rimuFieldValues(RimuSample& sample, RimuField field);
/// @brief The components of `field` in `sample` (rimuFieldComponents(field) values).
const int16_t* rimuFieldValues(const RimuSample& sample, RimuField field);

/// @brief Decodes one packet into the field values and `fields`/`packetBytes` of `out`; index, offset, flags and
/// failedChecks are left alone.
/// @param packet layout
/// @param in rimuPacketLayout(packet).bytes bytes
/// @param out destination
void decodeRimuPacket(RimuPacket packet, const uint8_t* in, RimuSample& out);

/// @brief Writes the fields of `packet` from `sample` (whatever values it holds, present or not).
/// @param packet layout
/// @param sample values
/// @param out destination, rimuPacketLayout(packet).bytes bytes
/// @return bytes written
uint8_t encodeRimuPacket(RimuPacket packet, const RimuSample& sample, uint8_t* out);

/// @brief Packet writer of a simulated RIMU: walks the action's packet cycle.
class RimuStreamEncoder {
public:
    /// @brief An encoder without a layout (encodes nothing until reset with a streaming action).
    RimuStreamEncoder();
    /// @brief Starts a fresh stream.
    /// @param action streaming action code
    /// @return false (and no layout) for a code that does not stream
    bool reset(uint8_t action);
    /// @brief The packet the next `encode()` writes.
    RimuPacket nextPacket() const;
    /// @brief Writes the next packet of the cycle from `sample`.
    /// @param sample values (fields absent from the packet are ignored)
    /// @param out destination
    /// @param capacity size of `out`, bytes
    /// @return bytes written; 0 without a layout or when `capacity` is too small (the cycle does not advance)
    uint8_t encode(const RimuSample& sample, uint8_t* out, uint16_t capacity);
    /// @brief The layout, or null.
    const RimuStreamLayout* layout() const { return m_layout; }

private:
    const RimuStreamLayout* m_layout;
    uint8_t m_phase;
};

// ---------------------------------------------------------------------------------------------------------------
// Plausibility
// ---------------------------------------------------------------------------------------------------------------

/// Bits of RimuSample::failedChecks: the checks of `rimuFailedChecks()`.
enum RimuCheck : uint16_t {
    kRimuCheckQuatNorm = 1U << 0,     ///< ‖q‖ differs from 2^14 by more than quatNormTolerance (q ≠ 0)
    kRimuCheckLsmAccRange = 1U << 1,  ///< ‖LSM acc‖ outside [accMinG, accMaxG]
    kRimuCheckBnoAccRange = 1U << 2,  ///< ‖BNO acc‖ outside [accMinG, accMaxG] (BNO acc ≠ 0)
    kRimuCheckBnoMagRange = 1U << 3,  ///< ‖BNO mag‖ outside [magMinUt, magMaxUt] (BNO mag ≠ 0)
    kRimuCheckTempRange = 1U << 4,    ///< LSM temperature outside [tempMinC, tempMaxC]
    kRimuCheckLinAccRange = 1U << 5,  ///< ‖BNO linear acc‖ above accMaxG
    kRimuCheckAccCross = 1U << 6,     ///< ‖LSM acc‖ and ‖BNO acc‖ differ by more than accCrossToleranceG
    kRimuCheckGyroCross = 1U << 7,    ///< ‖LSM rate‖ and ‖BNO rate‖ differ by more than the gyro tolerance
};

/// Thresholds of the plausibility checks, for a RIMU on the jig or on a person (gravity always present). The
/// defaults pass every packet of the stored lab runs (slow/mid/yaw/pitch/gyro tests, 0xA5) except the never-read
/// all-zero last sample, with the margins given per field: the two chips sample and filter differently, so the
/// cross-sensor checks are loose; the BNO055 quaternion norm is the sharp test.
struct RimuPlausibilityParams {
    float quatNormTolerance = 0.02f;  ///< allowed |‖q‖/2^14 − 1| (the lab's BNO055: < 6e-5). Default 0.02
    float accMinG = 0.2f;             ///< smallest plausible accelerometer norm, g. Default 0.2
    float accMaxG = 4.0f;             ///< largest plausible accelerometer norm, g. Default 4
    float accCrossToleranceG = 1.0f;  ///< allowed | ‖a_LSM‖ − ‖a_BNO‖ | (stored runs: ≤ 0.66), g. Default 1
    float gyroCrossToleranceDps =
        100.0f;                       ///< absolute part of the rate tolerance (stored runs: ≤ 75), °/s. Default 100
    float gyroCrossRelative = 0.25f;  ///< relative part of the rate tolerance (× the larger norm). Default 0.25
    float magMinUt = 1.0f;            ///< smallest plausible BNO field norm, µT. Default 1
    float magMaxUt = 1000.0f;         ///< largest plausible BNO field norm, µT. Default 1000
    float tempMinC = -40.0f;          ///< lowest plausible temperature, °C. Default −40
    float tempMaxC = 85.0f;           ///< highest plausible temperature, °C. Default 85
    uint8_t confirmPackets = 3;       ///< consecutive plausible packets that confirm an alignment, 1..6 (at least
                                      ///< one whole cycle is always required). Default 3
};

/// @brief The plausibility checks that `sample` fails (RimuCheck bits; 0 = plausible). Only the fields present
/// take part; an all-zero BNO vector or quaternion (BNO not running yet) is not checked.
/// @param sample decoded packet
/// @param params thresholds
uint16_t rimuFailedChecks(const RimuSample& sample, const RimuPlausibilityParams& params);

// ---------------------------------------------------------------------------------------------------------------
// Stream decoder
// ---------------------------------------------------------------------------------------------------------------

/// Counters of a RimuStreamDecoder. Invariant: bytes = packetBytes + discardedBytes + buffered().
struct RimuStreamCounters {
    uint32_t bytes = 0;               ///< bytes accepted by write(). Default 0
    uint32_t packets = 0;             ///< samples delivered (plausible or flagged). Default 0
    uint32_t packetBytes = 0;         ///< bytes of the delivered samples. Default 0
    uint32_t implausiblePackets = 0;  ///< samples delivered with kRimuSampleImplausible. Default 0
    uint32_t slips = 0;               ///< slips detected (Slip and LostSync items). Default 0
    uint32_t resyncs = 0;             ///< alignments changed (Slip items). Default 0
    uint32_t discardedBytes = 0;      ///< bytes skipped by resynchronisation or left incomplete at finish(). Default 0
    uint32_t lostSamples = 0;         ///< sample numbers skipped (index gaps). Default 0
};

/// What a RimuStreamItem holds.
enum class RimuStreamItemKind : uint8_t {
    Sample = 0,  ///< `sample` is valid
    Slip,        ///< the alignment changed: `slip` is valid
    LostSync,    ///< no alignment is plausible; the current one is kept and samples are flagged: `slip` is valid
};

/// A detected slip.
struct RimuSlip {
    uint32_t offset = 0;          ///< stream offset of the first implausible packet. Default 0
    uint32_t resumeOffset = 0;    ///< stream offset where decoding continues (Slip), or = offset (LostSync). Default 0
    int16_t shiftBytes = 0;       ///< bytes inserted (> 0) or dropped (< 0) relative to the nominal stream. Default 0
    uint16_t discardedBytes = 0;  ///< bytes skipped. Default 0
    uint32_t lostSamples = 0;     ///< sample numbers skipped. Default 0
    uint16_t failedChecks = 0;    ///< RimuCheck bits of the packet that triggered the search. Default 0
};

/// One output of RimuStreamDecoder::next().
struct RimuStreamItem {
    RimuStreamItemKind kind = RimuStreamItemKind::Sample;  ///< which member is valid. Default Sample
    RimuSample sample;                                     ///< decoded packet (kind Sample)
    RimuSlip slip;                                         ///< slip report (kind Slip or LostSync)
};

/// @brief Decoder of the legacy stream with slip detection, over one fixed window of kWindowBytes bytes.
///
/// Usage: `write()` bytes (it takes what fits), then call `next()` until it returns false; repeat. Or use `feed()`,
/// which does both and calls a sink for each item. At the end of the stream call `finish()` and drain `next()`.
/// While it decides about an implausible packet the decoder holds back up to max(confirmPackets, cycle) + 2
/// packets (at most 362 bytes; the window always suffices).
class RimuStreamDecoder {
public:
    /// Bytes of the window.
    static constexpr uint16_t kWindowBytes = 512U;
    /// Largest confirmPackets accepted.
    static constexpr uint8_t kMaxConfirmPackets = 6U;

    /// @brief A decoder without a layout (decodes nothing until reset with a streaming action).
    RimuStreamDecoder();
    /// @brief A decoder for the stream of `action`.
    /// @param action streaming action code
    /// @param params plausibility thresholds (confirmPackets is clamped to 1..6)
    explicit RimuStreamDecoder(uint8_t action, const RimuPlausibilityParams& params = RimuPlausibilityParams());

    /// @brief Starts a fresh stream; clears the counters.
    /// @param action streaming action code
    /// @param params plausibility thresholds
    /// @return false (and no layout) for a code that does not stream
    bool reset(uint8_t action, const RimuPlausibilityParams& params = RimuPlausibilityParams());
    /// @brief Appends bytes to the window.
    /// @param data bytes
    /// @param length number of bytes
    /// @return bytes accepted (less than `length` when the window is full: call next() and write the rest; 0 after
    /// finish(), which ends the stream until reset())
    uint16_t write(const uint8_t* data, uint16_t length);
    /// @brief The next sample or slip report, if one can be decided with the bytes written so far.
    /// @param item destination
    /// @return false when more bytes are needed (or after finish(), when everything is drained)
    bool next(RimuStreamItem& item);
    /// @brief End of stream: decide with the bytes there are; a trailing incomplete packet is discarded.
    void finish();
    /// @brief Writes `length` bytes and calls `sink(const RimuStreamItem&)` for every item.
    template <typename Sink>
    void feed(const uint8_t* data, size_t length, Sink&& sink);

    /// @brief Bytes written but not yet delivered or discarded.
    uint16_t buffered() const { return uint16_t(m_tail - m_head); }
    /// @brief The counters.
    const RimuStreamCounters& counters() const { return m_counters; }
    /// @brief The layout, or null.
    const RimuStreamLayout* layout() const { return m_layout; }
    /// @brief True while no alignment is plausible (after a LostSync item, until a plausible packet).
    bool syncLost() const { return m_syncLost; }

private:
    enum class Verdict : uint8_t { Accept, Reject, Undecided };

    uint8_t packetBytes(uint8_t phase) const;
    bool decodeAt(uint16_t position, uint8_t phase, RimuSample& sample, bool quick = false) const;
    Verdict tryAlignment(uint8_t shift, uint16_t badBytes, uint16_t& resume, uint8_t& resumePhase) const;
    void deliver(RimuStreamItem& item, const RimuSample& sample);
    void compact();
    uint32_t sampleIndex(uint32_t nominal, uint8_t phase) const;

    uint8_t m_buf[kWindowBytes];
    RimuPlausibilityParams m_params;
    RimuStreamCounters m_counters;
    const RimuStreamLayout* m_layout;
    uint32_t m_offset;   // stream offset of m_buf[m_head]
    uint32_t m_nominal;  // position of the packet at m_head in the ideal (slip-free) stream
    uint16_t m_head;
    uint16_t m_tail;
    uint8_t m_starts[kRimuMaxCycle];  // cycle position of each packet of the cycle
    uint8_t m_phase;                  // cycle phase of the packet at m_head
    uint8_t m_pendingFlags;
    bool m_syncLost;
    bool m_emitFlagged;  // deliver the packet at m_head flagged, without searching again
    bool m_finishing;
};

template <typename Sink>
void RimuStreamDecoder::feed(const uint8_t* data, size_t length, Sink&& sink) {
    RimuStreamItem item;
    for (;;) {
        while (next(item)) {
            sink(static_cast<const RimuStreamItem&>(item));
        }
        if (length == 0) {
            return;
        }
        const uint16_t chunk = length > 0xFFFFU ? uint16_t(0xFFFFU) : uint16_t(length);
        const uint16_t taken = write(data, chunk);
        if (taken == 0) {
            return;  // nothing accepted (after finish()): stop rather than spin
        }
        data += taken;
        length -= taken;
    }
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
