// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file FramedMessages.hpp
/// The message table of our framed protocol (FramedProtocol.hpp): the one place that defines every message type,
/// its id, name, direction and payload layout. Everything else is generated from it by the preprocessor:
/// - `enum class FramedType` (the ids);
/// - one payload struct `<Name>Message` per row, with the fields in wire order, `kTypeId`, `type()`,
///   `kMinPayload` and `kMaxPayload`;
/// - `encodePayload()` / `decodePayload()` overloads per struct (FramedProtocol.cpp);
/// - the run-time description `kFramedMessages` (names, lengths, field names, types and meanings), for tools and
///   for the decoder's length check;
/// - `kFramedSchemaHash`, a 32-bit FNV-1a hash of the table (names, ids, types, order, frame format), which the
///   device reports in HelloReply so that a host can tell an incompatible firmware even at an equal version.
///
/// Payload encoding: fields in table order, integers little-endian, no padding, arrays element by element. A tail
/// field T(name, max, …) is last and takes the rest of the payload (0..max bytes); its struct has `nameLength`.
/// Units: the raw sensor values are the chips' register values (the HelloReply gives the full-scale ranges);
/// quaternions are w, x, y, z (Hamilton); times are µs of the device clock (frame header) or ms where named.
///
/// To add a message: add a row to RIMU_FRAMED_MESSAGES and its RIMU_FRAMED_FIELDS_<Name> list, with an unused id.
/// A row's layout never changes once released and ids are never reused (decoders check each known type's length):
/// an added field means an added row, and a changed kFramedSchemaHash. The round-trip test of tests/core/protocol
/// covers every row automatically, and pins the hash.

#include <stdint.h>

namespace rimu {
namespace core {
namespace protocol {

/// Who sends a message.
enum class FramedDirection : uint8_t {
    HostToDevice = 1,  ///< sent by the desktop
    DeviceToHost = 2,  ///< sent by the RIMU (or any device speaking the protocol)
};

// clang-format off
/// @brief The message table: MSG(Name, id, direction, description), one row per message type.
#define RIMU_FRAMED_MESSAGES(MSG)                                                                               \
    MSG(Hello,            0x01, HostToDevice, "capability/version request; a device answers HelloReply")       \
    MSG(Start,            0x02, HostToDevice, "start an acquisition; the device answers Ack")                  \
    MSG(Stop,             0x03, HostToDevice, "stop the acquisition; the device answers Ack")                  \
    MSG(HelloReply,       0x81, DeviceToHost, "device identity, versions, capabilities and sensor ranges")     \
    MSG(Ack,              0x82, DeviceToHost, "result of a host request")                                      \
    MSG(RawLsm6ds33,      0x90, DeviceToHost, "one LSM6DS33 sample; frame timestamp = sampling time")          \
    MSG(RawLis3mdl,       0x91, DeviceToHost, "one LIS3MDL sample; frame timestamp = sampling time")           \
    MSG(RawBno055,        0x92, DeviceToHost, "one BNO055 raw 9-axis sample; frame timestamp = sampling time") \
    MSG(BnoQuaternion,    0x93, DeviceToHost, "BNO055 fused quaternion; frame timestamp = sampling time")      \
    MSG(BnoCalibration,   0x94, DeviceToHost, "BNO055 calibration and system status")                          \
    MSG(Temperature,      0x95, DeviceToHost, "a sensor or MCU temperature")                                   \
    MSG(FusedOrientation, 0xA0, DeviceToHost, "orientation estimated by the device's own filter")              \
    MSG(Log,              0xE0, DeviceToHost, "error, warning or log message")                                 \
    MSG(Heartbeat,        0xE1, DeviceToHost, "once a second: link and device statistics")

// Field lists: S(type, name, meaning) a scalar, A(type, name, count, meaning) an array, T(name, maxBytes, meaning)
// a tail of bytes (last field only).
/// @brief Fields of Hello.
#define RIMU_FRAMED_FIELDS_Hello(S, A, T)                                                                       \
    S(uint16_t, protocolVersion, "protocol version of the host, major*256 + minor")                            \
    S(uint16_t, nonce, "echoed by HelloReply; encodeHelloFrame() picks it so that the frame holds no 0x53")    \
    S(uint32_t, hostCapabilities, "reserved, 0")
/// @brief Fields of Start.
#define RIMU_FRAMED_FIELDS_Start(S, A, T)                                                                       \
    S(uint8_t, action, "acquisition mode: a legacy action code 0xA0..0xC1 (which sensors, which rates)")       \
    S(uint8_t, flags, "bit 0: wait for the external trigger (PA1)")                                            \
    S(uint32_t, durationMs, "acquisition time, ms; 0 = until Stop")                                            \
    S(uint16_t, rateHz, "rate of the fastest sensor, Hz; 0 = the mode's default")
/// @brief Fields of Stop.
#define RIMU_FRAMED_FIELDS_Stop(S, A, T)                                                                        \
    S(uint8_t, reason, "0 = end of run requested by the host, 1 = abort")
/// @brief Fields of HelloReply.
#define RIMU_FRAMED_FIELDS_HelloReply(S, A, T)                                                                  \
    S(uint16_t, protocolVersion, "protocol version of the device, major*256 + minor")                          \
    S(uint16_t, nonce, "the nonce of the Hello answered")                                                      \
    S(uint32_t, schemaHash, "kFramedSchemaHash of the device's message table")                                 \
    S(uint8_t, deviceKind, "FramedDeviceKind")                                                                  \
    A(uint8_t, firmwareVersion, 3, "major, minor, patch")                                                      \
    S(uint32_t, capabilities, "FramedCapability bits")                                                         \
    S(uint32_t, serialNumber, "device serial number, 0 = unknown")                                             \
    S(uint16_t, maxRateHz, "highest sample rate of the fastest sensor, Hz")                                    \
    S(uint16_t, lsmGyroRangeDps, "LSM6DS33 gyroscope full scale, deg/s (e.g. 1000)")                           \
    S(uint8_t, lsmAccRangeG, "LSM6DS33 accelerometer full scale, g (e.g. 8)")                                  \
    S(uint8_t, lisMagRangeGauss, "LIS3MDL full scale, gauss (e.g. 4)")
/// @brief Fields of Ack.
#define RIMU_FRAMED_FIELDS_Ack(S, A, T)                                                                         \
    S(uint8_t, messageType, "type of the request answered")                                                    \
    S(uint16_t, sequence, "sequence number of the request answered")                                           \
    S(uint8_t, status, "FramedAckStatus")
/// @brief Fields of RawLsm6ds33.
#define RIMU_FRAMED_FIELDS_RawLsm6ds33(S, A, T)                                                                 \
    A(int16_t, gyro, 3, "angular rate x, y, z, raw (full scale lsmGyroRangeDps)")                              \
    A(int16_t, acc, 3, "acceleration x, y, z, raw (full scale lsmAccRangeG)")
/// @brief Fields of RawLis3mdl.
#define RIMU_FRAMED_FIELDS_RawLis3mdl(S, A, T)                                                                  \
    A(int16_t, mag, 3, "magnetic field x, y, z, raw (full scale lisMagRangeGauss)")
/// @brief Fields of RawBno055.
#define RIMU_FRAMED_FIELDS_RawBno055(S, A, T)                                                                   \
    A(int16_t, acc, 3, "acceleration x, y, z, 100 LSB per m/s^2")                                              \
    A(int16_t, mag, 3, "magnetic field x, y, z, 16 LSB per uT")                                                \
    A(int16_t, gyro, 3, "angular rate x, y, z, 16 LSB per deg/s")
/// @brief Fields of BnoQuaternion.
#define RIMU_FRAMED_FIELDS_BnoQuaternion(S, A, T)                                                               \
    A(int16_t, quat, 4, "w, x, y, z, 2^14 = 1")
/// @brief Fields of BnoCalibration.
#define RIMU_FRAMED_FIELDS_BnoCalibration(S, A, T)                                                              \
    S(uint8_t, calibStat, "CALIB_STAT: sys 7:6, gyro 5:4, acc 3:2, mag 1:0")                                   \
    S(uint8_t, selfTest, "ST_RESULT: MCU bit 3, gyro 2, mag 1, acc 0")                                         \
    S(uint8_t, sysStatus, "SYS_STATUS (BnoSystemStatus)")                                                      \
    S(uint8_t, sysError, "SYS_ERR")
/// @brief Fields of Temperature.
#define RIMU_FRAMED_FIELDS_Temperature(S, A, T)                                                                 \
    S(uint8_t, sensor, "FramedSensor")                                                                         \
    S(int16_t, centiCelsius, "temperature, 0.01 degC")
/// @brief Fields of FusedOrientation.
#define RIMU_FRAMED_FIELDS_FusedOrientation(S, A, T)                                                            \
    S(uint8_t, filter, "filter id (device-defined)")                                                           \
    S(uint8_t, flags, "bit 0: magnetometer used, bit 1: converged")                                            \
    A(int32_t, quat, 4, "w, x, y, z, 2^30 = 1")
/// @brief Fields of Log.
#define RIMU_FRAMED_FIELDS_Log(S, A, T)                                                                         \
    S(uint8_t, level, "FramedLogLevel")                                                                        \
    S(uint16_t, code, "message code (device-defined), 0 = free text")                                          \
    T(text, 48, "ASCII text, not terminated")
/// @brief Fields of Heartbeat.
#define RIMU_FRAMED_FIELDS_Heartbeat(S, A, T)                                                                   \
    S(uint32_t, uptimeMs, "time since power-up, ms")                                                           \
    S(uint32_t, framesSent, "frames sent since power-up")                                                      \
    S(uint32_t, framesDropped, "frames not sent because the transmit queue was full")                          \
    S(uint32_t, samplesDropped, "sensor samples lost (read too late)")                                         \
    S(uint16_t, rxFrames, "valid frames received (wraps)")                                                     \
    S(uint16_t, rxErrors, "received frames with a bad CRC or header (wraps)")                                  \
    S(uint16_t, batteryMv, "supply voltage, mV; 0 = unknown")                                                  \
    S(uint8_t, cpuLoadPercent, "CPU load, %")                                                                  \
    S(uint8_t, state, "0 = idle, 1 = acquiring, 2 = waiting for the trigger")
// clang-format on

/// The message type ids, one per table row.
enum class FramedType : uint8_t {
#define RIMU_FRAMED_ENUM_ROW(Name, id, dir, doc) Name = id,
    RIMU_FRAMED_MESSAGES(RIMU_FRAMED_ENUM_ROW)
#undef RIMU_FRAMED_ENUM_ROW
};

#define RIMU_FRAMED_COUNT_ROW(Name, id, dir, doc) +1
/// Number of message types in the table.
constexpr uint8_t kFramedMessageCount = uint8_t(0 RIMU_FRAMED_MESSAGES(RIMU_FRAMED_COUNT_ROW));
#undef RIMU_FRAMED_COUNT_ROW

/// The payload structs. Each row gives `struct <Name>Message` with:
///   enum constants kTypeId (the id byte), kMinPayload and kMaxPayload (bytes; enum constants rather than static
///   data members, so that C++14 and C++17 translation units can share them without ODR definitions);
///   static constexpr FramedType type();
///   one member per field (zero-initialised), and for a tail field `uint8_t <name>Length` + `uint8_t <name>[max]`.
#define RIMU_FRAMED_DECL_S(type, name, doc) type name = 0;
#define RIMU_FRAMED_DECL_A(type, name, count, doc) type name[count] = {};
#define RIMU_FRAMED_DECL_T(name, max, doc) \
    uint8_t name##Length = 0;              \
    uint8_t name[max] = {};
#define RIMU_FRAMED_SIZE_S(type, name, doc) +sizeof(type)
#define RIMU_FRAMED_SIZE_A(type, name, count, doc) +sizeof(type) * (count)
#define RIMU_FRAMED_SIZE_TMIN(name, max, doc)
#define RIMU_FRAMED_SIZE_TMAX(name, max, doc) +(max)
#define RIMU_FRAMED_DECL_STRUCT(Name, id, dir, doc)                                                                  \
    struct Name##Message {                                                                                           \
        enum : uint8_t {                                                                                             \
            kTypeId = id,                                                                                            \
            kMinPayload =                                                                                            \
                uint8_t(0 RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_SIZE_S, RIMU_FRAMED_SIZE_A, RIMU_FRAMED_SIZE_TMIN)), \
            kMaxPayload =                                                                                            \
                uint8_t(0 RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_SIZE_S, RIMU_FRAMED_SIZE_A, RIMU_FRAMED_SIZE_TMAX)), \
        };                                                                                                           \
        static constexpr FramedType type() { return FramedType::Name; }                                              \
        RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_DECL_S, RIMU_FRAMED_DECL_A, RIMU_FRAMED_DECL_T)                        \
    };
RIMU_FRAMED_MESSAGES(RIMU_FRAMED_DECL_STRUCT)
#undef RIMU_FRAMED_DECL_STRUCT
#undef RIMU_FRAMED_SIZE_TMAX
#undef RIMU_FRAMED_SIZE_TMIN
#undef RIMU_FRAMED_SIZE_A
#undef RIMU_FRAMED_SIZE_S
#undef RIMU_FRAMED_DECL_T
#undef RIMU_FRAMED_DECL_A
#undef RIMU_FRAMED_DECL_S

/// The payload codec, one overload pair per row:
///   uint8_t encodePayload(const <Name>Message& message, uint8_t* out)
///     writes the payload (message.kMaxPayload bytes at most; a tail longer than its maximum is cut) and returns
///     its length;
///   bool decodePayload(const uint8_t* in, uint8_t length, <Name>Message& message)
///     reads a payload of `length` bytes; false (message unspecified) when `length` is outside
///     [kMinPayload, kMaxPayload].
#define RIMU_FRAMED_DECL_CODEC(Name, id, dir, doc)                     \
    uint8_t encodePayload(const Name##Message& message, uint8_t* out); \
    bool decodePayload(const uint8_t* in, uint8_t length, Name##Message& message);
RIMU_FRAMED_MESSAGES(RIMU_FRAMED_DECL_CODEC)
#undef RIMU_FRAMED_DECL_CODEC

/// The C type of a field, for the run-time description.
enum class FramedFieldType : uint8_t {
    U8 = 0,  ///< uint8_t
    I8,      ///< int8_t
    U16,     ///< uint16_t, little-endian
    I16,     ///< int16_t, little-endian
    U32,     ///< uint32_t, little-endian
    I32,     ///< int32_t, little-endian
    Bytes,   ///< a tail of bytes
};

/// Run-time description of one field.
struct FramedFieldInfo {
    const char* name;         ///< member name
    FramedFieldType type;     ///< element type
    uint8_t count;            ///< elements (1 for a scalar; the maximum for a tail)
    const char* description;  ///< meaning and unit
};

/// Run-time description of one message type.
struct FramedMessageInfo {
    FramedType type;                ///< id
    const char* name;               ///< row name, e.g. "RawLsm6ds33"
    FramedDirection direction;      ///< sender
    uint8_t minPayload;             ///< smallest payload, bytes
    uint8_t maxPayload;             ///< largest payload, bytes
    uint8_t fieldCount;             ///< number of fields
    const FramedFieldInfo* fields;  ///< the fields in wire order
    const char* description;        ///< purpose
};

/// The table at run time, in row order (kFramedMessageCount entries).
extern const FramedMessageInfo kFramedMessages[];

/// @brief Description of message type `type`.
/// @param type id byte
/// @return the row, or null for an unknown id
const FramedMessageInfo* framedMessageInfo(uint8_t type);

/// @brief 32-bit FNV-1a of a NUL-terminated string (compile time or run time).
constexpr uint32_t fnv1a32(const char* text, uint32_t hash = 2166136261UL) {
    while (*text != '\0') {
        hash = (hash ^ uint8_t(*text)) * 16777619UL;
        ++text;
    }
    return hash;
}

#define RIMU_FRAMED_STR_S(type, name, doc) #type " " #name ";"
#define RIMU_FRAMED_STR_A(type, name, count, doc) #type " " #name "[" #count "];"
#define RIMU_FRAMED_STR_T(name, max, doc) "tail " #name "[" #max "];"
#define RIMU_FRAMED_STR_ROW(Name, id, dir, doc) \
#Name "=" #id "," #dir "{" RIMU_FRAMED_FIELDS_##Name(RIMU_FRAMED_STR_S, RIMU_FRAMED_STR_A, RIMU_FRAMED_STR_T) "}"
/// Hash of the frame format and the message table (not of the descriptions): equal hashes mean equal wire formats.
constexpr uint32_t kFramedSchemaHash = fnv1a32(
    "frame{sync B6 49;u8 length;u8 type;u16 sequence;u32 timestampUs;payload;crc16 ccitt-false}" RIMU_FRAMED_MESSAGES(
        RIMU_FRAMED_STR_ROW));
#undef RIMU_FRAMED_STR_ROW
#undef RIMU_FRAMED_STR_T
#undef RIMU_FRAMED_STR_A
#undef RIMU_FRAMED_STR_S

/// Values of HelloReply::deviceKind.
enum class FramedDeviceKind : uint8_t {
    Unknown = 0,  ///< not given
    Rimu = 1,     ///< a RIMU board
    Jig = 2,      ///< a test jig speaking the framed protocol
};

/// Bits of HelloReply::capabilities.
enum FramedCapability : uint32_t {
    kFramedCapLsm6ds33 = 1UL << 0,          ///< sends RawLsm6ds33
    kFramedCapLis3mdl = 1UL << 1,           ///< sends RawLis3mdl
    kFramedCapBno055 = 1UL << 2,            ///< sends RawBno055 and BnoCalibration
    kFramedCapBnoQuaternion = 1UL << 3,     ///< sends BnoQuaternion
    kFramedCapTemperature = 1UL << 4,       ///< sends Temperature
    kFramedCapFusedOrientation = 1UL << 5,  ///< sends FusedOrientation
    kFramedCapTrigger = 1UL << 6,           ///< Start flag bit 0 (external trigger) is supported
    kFramedCapSimulated = 1UL << 31,        ///< a simulated device, not hardware
};

/// Values of Ack::status.
enum class FramedAckStatus : uint8_t {
    Ok = 0,       ///< done
    UnknownType,  ///< the request type is unknown to the device
    BadPayload,   ///< the payload length or a value is invalid
    Unsupported,  ///< valid but not supported by this device (e.g. the acquisition mode)
    Busy,         ///< not possible now (e.g. Start while acquiring)
};

/// Values of Log::level.
enum class FramedLogLevel : uint8_t {
    Debug = 0,  ///< diagnostic detail
    Info,       ///< information
    Warning,    ///< something degraded (e.g. a sensor restarted)
    Error,      ///< something failed (e.g. a sensor does not answer)
};

/// Values of Temperature::sensor.
enum class FramedSensor : uint8_t {
    Lsm6ds33 = 0,  ///< LSM6DS33 die temperature
    Lis3mdl = 1,   ///< LIS3MDL die temperature
    Bno055 = 2,    ///< BNO055 temperature
    Mcu = 3,       ///< microcontroller
};

}  // namespace protocol
}  // namespace core
}  // namespace rimu
