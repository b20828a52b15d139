// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file PortSpec.hpp
/// The port syntax of the `rimu` tool: a tty path, or `bt:NAME` / `bt:AA:BB:CC:DD:EE:FF` for Bluetooth SPP.

#include "devices/link/BluetoothTransport.hpp"
#include "devices/link/SerialTransport.hpp"
#include "devices/link/Transport.hpp"

#include <QString>

namespace rimu::devices {

/// @brief A parsed port argument.
struct PortSpec {
    /// @brief Which kind of transport the text names.
    enum class Kind {
        Serial,     ///< a tty: serialPath
        Bluetooth,  ///< an RFCOMM socket: bluetooth
    };
    Kind kind = Kind::Serial;   ///< what the text names
    QString text;               ///< the text as given
    QString serialPath;         ///< for Serial: the path or port name
    BluetoothTarget bluetooth;  ///< for Bluetooth: name or address, and channel
};

/// @brief Parses a port argument without throwing.
///
/// Syntax: `bt:TARGET[#CHANNEL]` for Bluetooth ("bt:" in any case), where TARGET is an address of six
/// colon-separated hex pairs or else a device name, and CHANNEL an RFCOMM channel 1..30 (default: look up the SPP
/// service). Anything else is a serial port (a path such as /dev/ttyUSB0 or /dev/rfcomm0, or a name such as
/// ttyUSB0).
/// @param text the argument
/// @param error receives a translated message naming `text` when parsing fails (may be null)
/// @return true and `*out` filled, or false
bool tryParsePortSpec(const QString& text, PortSpec* out, QString* error);

/// @brief Parses a port argument.
/// @throws engine::InputError naming the argument when it is malformed (empty, "bt:" without a target, a
///         malformed address or channel)
PortSpec parsePortSpec(const QString& text);

/// @brief A factory for DeviceLink that opens `spec`.
/// @param spec the parsed port
/// @param serial the serial settings to use for a tty (its portName is replaced by the spec's path)
/// @param bluetooth the Bluetooth timeouts (its target is replaced by the spec's target)
TransportFactory transportFactoryFor(const PortSpec& spec, SerialSettings serial,
                                     BluetoothSettings bluetooth = BluetoothSettings());

}  // namespace rimu::devices
