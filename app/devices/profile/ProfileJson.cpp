// SPDX-License-Identifier: Apache-2.0
#include "devices/profile/ProfileJson.hpp"

#include "engine/Errors.hpp"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QSaveFile>

#include <cmath>

namespace rimu::devices {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

[[noreturn]] void fail(const QString& message) { throw engine::InputError(message.toStdString()); }

QString typeName(const QJsonValue& v) {
    switch (v.type()) {
        case QJsonValue::Null:
            return tr("null");
        case QJsonValue::Bool:
            return tr("a boolean");
        case QJsonValue::Double:
            return tr("a number");
        case QJsonValue::String:
            return tr("a string");
        case QJsonValue::Array:
            return tr("an array");
        case QJsonValue::Object:
            return tr("an object");
        case QJsonValue::Undefined:
            break;
    }
    return tr("nothing");
}

/// Parses one command object; `where` is "SOURCE: commands[K]".
class CommandParser {
public:
    explicit CommandParser(QString where) : m_where(std::move(where)) {}

    ProfileCommand parse(const QJsonValue& value) const {
        if (!value.isObject()) {
            fail(tr("%1: expected an object ({\"wait_ms\": N} or {\"base\": [...], \"top\": [...]}), got %2")
                     .arg(m_where, typeName(value)));
        }
        const QJsonObject o = value.toObject();
        for (auto it = o.begin(); it != o.end(); ++it) {
            const QString& key = it.key();
            if (key != QLatin1String("wait_ms") && key != QLatin1String("base") && key != QLatin1String("top")) {
                fail(tr("%1: unknown key \"%2\" (a command has \"wait_ms\", or \"base\" and \"top\")")
                         .arg(m_where, key));
            }
        }
        if (o.contains(QLatin1String("wait_ms"))) {
            if (o.contains(QLatin1String("base")) || o.contains(QLatin1String("top"))) {
                fail(tr("%1: key \"wait_ms\" cannot be combined with \"base\"/\"top\" (give a motor its own wait as "
                        "\"base\": {\"wait_ms\": N})")
                         .arg(m_where));
            }
            return ProfileCommand::wait(waitValue(o.value(QLatin1String("wait_ms")), QStringLiteral("wait_ms")));
        }
        for (const char* key : {"base", "top"}) {
            if (!o.contains(QLatin1String(key))) {
                fail(tr("%1: missing key \"%2\" (a motor that stays still has [0, 0])")
                         .arg(m_where, QLatin1String(key)));
            }
        }
        return ProfileCommand::move(part(o.value(QLatin1String("base")), QStringLiteral("base")),
                                    part(o.value(QLatin1String("top")), QStringLiteral("top")));
    }

private:
    double waitValue(const QJsonValue& v, const QString& key) const {
        if (!v.isDouble()) {
            fail(tr("%1: key \"%2\": expected a number of milliseconds, got %3").arg(m_where, key, typeName(v)));
        }
        return v.toDouble();
    }

    MotorPart part(const QJsonValue& v, const QString& key) const {
        if (v.isObject()) {
            const QJsonObject o = v.toObject();
            for (auto it = o.begin(); it != o.end(); ++it) {
                if (it.key() != QLatin1String("wait_ms")) {
                    fail(tr("%1: key \"%2\": unknown key \"%3\" (a motor's wait is {\"wait_ms\": N})")
                             .arg(m_where, key, it.key()));
                }
            }
            if (!o.contains(QLatin1String("wait_ms"))) {
                fail(tr("%1: key \"%2\": missing key \"wait_ms\"").arg(m_where, key));
            }
            return MotorPart::wait(waitValue(o.value(QLatin1String("wait_ms")), key + QStringLiteral(".wait_ms")));
        }
        if (!v.isArray()) {
            fail(tr("%1: key \"%2\": expected [ANGLE_DEG, SPEED_DPS] or {\"wait_ms\": N}, got %3")
                     .arg(m_where, key, typeName(v)));
        }
        const QJsonArray a = v.toArray();
        if (a.size() != 2) {
            fail(tr("%1: key \"%2\": expected [ANGLE_DEG, SPEED_DPS], two numbers, got %3 elements")
                     .arg(m_where, key)
                     .arg(a.size()));
        }
        for (qsizetype i = 0; i < 2; ++i) {
            if (!a.at(i).isDouble()) {
                fail(tr("%1: key \"%2\": element %3 (%4) must be a number, got %5")
                         .arg(m_where, key)
                         .arg(i)
                         .arg(i == 0 ? tr("angle, °") : tr("speed, °/s"))
                         .arg(typeName(a.at(i))));
            }
        }
        return MotorPart::move(a.at(0).toDouble(), a.at(1).toDouble());
    }

    QString m_where;
};

QByteArray number(double v) { return QByteArray::number(v, 'g', QLocale::FloatingPointShortest); }

QByteArray jsonString(const QString& s) {
    // QJsonDocument escapes correctly; strip the brackets of a one-element array
    const QByteArray a = QJsonDocument(QJsonArray{s}).toJson(QJsonDocument::Compact);
    return a.mid(1, a.size() - 2);
}

void checkFinite(double v, size_t index) {
    if (!std::isfinite(v)) {
        fail(tr("cannot write command %1: %2 is not a finite number").arg(index).arg(v));
    }
}

QByteArray partJson(const MotorPart& p, size_t index) {
    if (p.kind == MotorPart::Kind::Wait) {
        checkFinite(p.waitMs, index);
        return "{\"wait_ms\": " + number(p.waitMs) + "}";
    }
    checkFinite(p.angleDeg, index);
    checkFinite(p.speedDps, index);
    return "[" + number(p.angleDeg) + ", " + number(p.speedDps) + "]";
}

}  // namespace

ProfileCommand parseProfileCommand(const QJsonValue& value, const QString& where) {
    return CommandParser(where).parse(value);
}

MotionProfile parseProfileJson(const QByteArray& bytes, const QString& source) {
    QJsonParseError error{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &error);
    if (error.error != QJsonParseError::NoError) {
        const qsizetype offset = std::min<qsizetype>(error.offset, bytes.size());
        const QByteArray before = bytes.left(offset);
        const qsizetype line = before.count('\n') + 1;
        const qsizetype column = offset - (before.lastIndexOf('\n') + 1) + 1;
        fail(tr("%1:%2:%3: not a valid JSON profile: %4").arg(source).arg(line).arg(column).arg(error.errorString()));
    }
    if (!doc.isObject()) {
        fail(tr("%1: a profile is a JSON object {\"version\": 1, \"commands\": [...]}").arg(source));
    }
    const QJsonObject root = doc.object();
    for (auto it = root.begin(); it != root.end(); ++it) {
        const QString& key = it.key();
        if (key != QLatin1String("version") && key != QLatin1String("commands") && key != QLatin1String("name") &&
            key != QLatin1String("notes")) {
            fail(tr("%1: unknown key \"%2\" (a profile has \"version\", \"commands\", \"name\" and \"notes\")")
                     .arg(source, key));
        }
    }
    if (!root.contains(QLatin1String("version"))) {
        fail(tr("%1: missing key \"version\" (this program reads version %2)").arg(source).arg(kProfileFormatVersion));
    }
    const QJsonValue version = root.value(QLatin1String("version"));
    if (!version.isDouble()) {
        fail(tr("%1: key \"version\": expected a number, got %2").arg(source, typeName(version)));
    }
    if (version.toDouble() != double(kProfileFormatVersion)) {
        fail(tr("%1: key \"version\": unsupported version %2 (this program reads version %3)")
                 .arg(source)
                 .arg(version.toDouble())
                 .arg(kProfileFormatVersion));
    }
    MotionProfile profile;
    const auto text = [&](const char* key, QString& target) {
        if (!root.contains(QLatin1String(key))) {
            return;
        }
        const QJsonValue v = root.value(QLatin1String(key));
        if (!v.isString()) {
            fail(tr("%1: key \"%2\": expected a string, got %3").arg(source, QLatin1String(key), typeName(v)));
        }
        target = v.toString();
    };
    text("name", profile.name);
    text("notes", profile.notes);
    if (!root.contains(QLatin1String("commands"))) {
        fail(tr("%1: missing key \"commands\"").arg(source));
    }
    const QJsonValue commands = root.value(QLatin1String("commands"));
    if (!commands.isArray()) {
        fail(tr("%1: key \"commands\": expected an array, got %2").arg(source, typeName(commands)));
    }
    const QJsonArray list = commands.toArray();
    profile.commands.reserve(size_t(list.size()));
    for (qsizetype i = 0; i < list.size(); ++i) {
        profile.commands.push_back(CommandParser(tr("%1: commands[%2]").arg(source).arg(i)).parse(list.at(i)));
    }
    return profile;
}

MotionProfile loadProfileJson(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        fail(tr("%1: cannot read: %2").arg(path, file.errorString()));
    }
    return parseProfileJson(file.readAll(), path);
}

QByteArray profileToJson(const MotionProfile& profile) {
    QByteArray out = "{\n  \"version\": " + QByteArray::number(kProfileFormatVersion);
    if (!profile.name.isEmpty()) {
        out += ",\n  \"name\": " + jsonString(profile.name);
    }
    if (!profile.notes.isEmpty()) {
        out += ",\n  \"notes\": " + jsonString(profile.notes);
    }
    out += ",\n  \"commands\": [";
    for (size_t i = 0; i < profile.commands.size(); ++i) {
        const ProfileCommand& c = profile.commands[i];
        out += i == 0 ? "\n    " : ",\n    ";
        if (c.kind == ProfileCommand::Kind::Wait) {
            checkFinite(c.waitMs, i);
            out += "{\"wait_ms\": " + number(c.waitMs) + "}";
        } else {
            out += "{\"base\": " + partJson(c.base, i) + ", \"top\": " + partJson(c.top, i) + "}";
        }
    }
    out += profile.commands.empty() ? "]\n}\n" : "\n  ]\n}\n";
    return out;
}

void saveProfileJson(const MotionProfile& profile, const QString& path) {
    const QByteArray bytes = profileToJson(profile);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit()) {
        fail(tr("%1: cannot write: %2").arg(path, file.errorString()));
    }
}

}  // namespace rimu::devices
