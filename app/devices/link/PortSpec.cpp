// SPDX-License-Identifier: Apache-2.0
#include "devices/link/PortSpec.hpp"

#include "engine/Errors.hpp"

#include <QCoreApplication>
#include <QRegularExpression>

namespace rimu::devices {

namespace {

bool failWith(QString* error, const QString& message) {
    if (error != nullptr) {
        *error = message;
    }
    return false;
}

}  // namespace

bool tryParsePortSpec(const QString& text, PortSpec* out, QString* error) {
    static const QRegularExpression kAddress(QStringLiteral("^[0-9A-Fa-f]{2}(:[0-9A-Fa-f]{2}){5}$"));
    // Something that is clearly meant as an address (hex pairs and colons) but is not six pairs.
    static const QRegularExpression kAddressLike(QStringLiteral("^[0-9A-Fa-f]{1,2}(:[0-9A-Fa-f]{0,2})+:?$"));
    static const QRegularExpression kChannel(QStringLiteral("^(.*)#([0-9]+)$"));

    PortSpec spec;
    spec.text = text;
    const QString trimmed = text.trimmed();
    if (trimmed.isEmpty()) {
        return failWith(error, QCoreApplication::translate("rimu", "empty port name"));
    }
    if (!trimmed.startsWith(QStringLiteral("bt:"), Qt::CaseInsensitive)) {
        spec.kind = PortSpec::Kind::Serial;
        spec.serialPath = trimmed;
        if (out != nullptr) {
            *out = spec;
        }
        return true;
    }
    spec.kind = PortSpec::Kind::Bluetooth;
    QString target = trimmed.mid(3).trimmed();
    const QRegularExpressionMatch channel = kChannel.match(target);
    if (channel.hasMatch()) {
        bool ok = false;
        const uint value = channel.captured(2).toUInt(&ok);
        if (!ok || value < 1 || value > 30) {
            return failWith(error, QCoreApplication::translate("rimu", "port '%1': RFCOMM channel '%2' is not in 1..30")
                                       .arg(text, channel.captured(2)));
        }
        spec.bluetooth.channel = static_cast<quint16>(value);
        target = channel.captured(1).trimmed();
    } else if (target.contains(QLatin1Char('#'))) {
        return failWith(
            error, QCoreApplication::translate("rimu", "port '%1': the channel after '#' must be a number").arg(text));
    }
    if (target.isEmpty()) {
        return failWith(error, QCoreApplication::translate(
                                   "rimu", "port '%1': no Bluetooth device after 'bt:' (use bt:NAME or bt:ADDRESS)")
                                   .arg(text));
    }
    if (kAddress.match(target).hasMatch()) {
        spec.bluetooth.address = QBluetoothAddress(target);
    } else if (kAddressLike.match(target).hasMatch()) {
        return failWith(error,
                        QCoreApplication::translate(
                            "rimu", "port '%1': '%2' is not a Bluetooth address (six hex pairs AA:BB:CC:DD:EE:FF)")
                            .arg(text, target));
    } else {
        spec.bluetooth.name = target;
    }
    if (out != nullptr) {
        *out = spec;
    }
    return true;
}

PortSpec parsePortSpec(const QString& text) {
    PortSpec spec;
    QString error;
    if (!tryParsePortSpec(text, &spec, &error)) {
        throw engine::InputError(error.toStdString());
    }
    return spec;
}

TransportFactory transportFactoryFor(const PortSpec& spec, SerialSettings serial, BluetoothSettings bluetooth) {
    if (spec.kind == PortSpec::Kind::Bluetooth) {
        bluetooth.target = spec.bluetooth;
        return [bluetooth]() -> std::unique_ptr<Transport> { return std::make_unique<BluetoothTransport>(bluetooth); };
    }
    serial.portName = spec.serialPath;
    return [serial]() -> std::unique_ptr<Transport> { return std::make_unique<SerialTransport>(serial); };
}

}  // namespace rimu::devices
