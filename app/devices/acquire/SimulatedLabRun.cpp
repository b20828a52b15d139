// SPDX-License-Identifier: Apache-2.0
#include "devices/acquire/SimulatedLabRun.hpp"

#include "devices/link/ProtocolDecoders.hpp"
#include "devices/link/RimuWireDecoder.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <memory>

namespace rimu::devices {

namespace cp = core::protocol;
namespace es = engine::session;

namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

int64_t toNs(double s) { return static_cast<int64_t>(std::llround(s * 1e9)); }

QByteArray bytesOf(const uint8_t* data, size_t n) {
    return QByteArray(reinterpret_cast<const char*>(data), static_cast<qsizetype>(n));
}

}  // namespace

LabRunResult runSimulatedLab(const SimulatedLabRunConfig& config) {
    LabRunResult result;
    const cp::RimuStreamLayout* layout = cp::rimuStreamLayout(config.action);
    if (layout == nullptr) {
        result.message = tr("RIMU action 0x%1 does not stream samples").arg(config.action, 2, 16, QLatin1Char('0'));
        return result;
    }
    if (config.commands.empty() || config.commands.size() > core::motion::kMaxCommands) {
        result.message = tr("the jig sequence must have 1 to %1 commands, it has %2")
                             .arg(core::motion::kMaxCommands)
                             .arg(config.commands.size());
        return result;
    }
    const double profileS = previewCommands(config.commands).durationS;
    uint16_t durationS = config.durationS;
    if (durationS == 0) {
        durationS = static_cast<uint16_t>(std::min<double>(std::ceil(profileS) + 2.0, cp::kRimuMaxDurationS));
    }
    result.expectedSamples = uint64_t{layout->rateHz} * durationS;

    std::unique_ptr<SessionWriter> session;
    try {
        SessionWriterOptions options;
        options.softwareVersion = config.softwareVersion;
        session = std::make_unique<SessionWriter>(config.sessionPath, options);
    } catch (const engine::InputError& e) {
        result.message = QString::fromStdString(e.what());
        return result;
    }
    QJsonArray commandsJson;
    for (const auto& c : config.commands) {
        commandsJson.append(QJsonArray{c.base.speed, c.base.steps, c.top.speed, c.top.steps});
    }
    session->setMeta(es::metakey::kRimuAction, std::to_string(config.action));
    session->setMeta(es::metakey::kRimuRateHz, std::to_string(layout->rateHz));
    session->setMeta(es::metakey::kRimuDurationS, std::to_string(durationS));
    session->setMeta(es::metakey::kLabScaling, "jig_run");
    session->setMeta(es::metakey::kJigCommands,
                     QJsonDocument(commandsJson).toJson(QJsonDocument::Compact).toStdString());
    if (!config.profileJson.empty()) {
        session->setMeta(es::metakey::kProfile, config.profileJson);
    }
    session->setMeta("simulated", "in-process, seed " + std::to_string(config.seed));

    sim::SimLab lab(config.lab, config.seed);
    const RimuWireModeSwitch mode = makeRimuWireModeSwitch(config.framed ? RimuWireMode::Framed : RimuWireMode::Legacy);
    RimuWireDecoder rimuDecoder(config.action, mode);
    JigReplyStreamDecoder jigDecoder;
    double t = 0.0;
    const double step = std::max(1e-4, config.stepS);

    auto sendRimu = [&](const QByteArray& bytes) {
        lab.rimu().write(bytes);
        session->appendRaw("rimu/tx", toNs(t), reinterpret_cast<const uint8_t*>(bytes.constData()),
                           static_cast<size_t>(bytes.size()));
    };
    auto sendJig = [&](const QByteArray& bytes) {
        lab.jig().write(bytes);
        session->appendRaw("jig/tx", toNs(t), reinterpret_cast<const uint8_t*>(bytes.constData()),
                           static_cast<size_t>(bytes.size()));
    };

    cp::FramedHandshakeParams hp;
    cp::FramedHandshake handshake(hp);
    RimuProtocol protocol = config.framed ? RimuProtocol::Unknown : RimuProtocol::Legacy;
    bool jigReady = false;
    bool running = false;
    double startT = -1.0;
    double endT = -1.0;
    double lastRimuT = 0.0;
    QString failure;

    auto takeJigItems = [&](const std::vector<JigReplyItem>& items) {
        const int count = static_cast<int>(config.commands.size());
        for (const JigReplyItem& it : items) {
            const int64_t rx = it.rxNs;
            switch (it.event.kind) {
                case cp::JigReply::Start:
                case cp::JigReply::Next: {
                    const int index = static_cast<int>(result.replies++);
                    session->appendJig(
                        rx, it.event.kind == cp::JigReply::Start ? es::jigkind::kReplyS : es::jigkind::kReplyN, index,
                        jigReplyName(it.event.kind));
                    break;
                }
                case cp::JigReply::End:
                    ++result.replies;
                    endT = static_cast<double>(rx) * 1e-9;
                    session->appendJig(rx, es::jigkind::kReplyE, count - 1, "E");
                    break;
                case cp::JigReply::Unrecognised:
                    session->appendEvent(rx, "jig", "unrecognised",
                                         tr("%1 unrecognised bytes at offset %2")
                                             .arg(it.event.length)
                                             .arg(it.event.offset)
                                             .toStdString());
                    break;
                case cp::JigReply::NotLoaded:
                    if (!jigReady) {
                        jigReady = true;
                        session->appendEvent(rx, "jig", "ready", "the jig answered the probe");
                        break;
                    }
                    [[fallthrough]];
                default:
                    session->appendJig(rx, es::jigkind::kError, -1, jigReplyName(it.event.kind));
                    if (running && failure.isEmpty()) {
                        failure = tr("the simulated jig replied \"%1\"")
                                      .arg(QString::fromLatin1(jigReplyName(it.event.kind)));
                    }
                    break;
            }
        }
    };

    std::vector<SessionSample> samples;
    auto pump = [&] {
        lab.advanceTo(t);
        for (const sim::TimedBytes& b : lab.jig().readTimed()) {
            const int64_t rx = toNs(b.time);
            session->appendRaw("jig", rx, reinterpret_cast<const uint8_t*>(b.bytes.constData()),
                               static_cast<size_t>(b.bytes.size()));
            jigDecoder.feed(reinterpret_cast<const uint8_t*>(b.bytes.constData()), static_cast<size_t>(b.bytes.size()),
                            rx);
        }
        if (const auto items = jigDecoder.takeItems()) {
            takeJigItems(static_cast<const DecodedVector<JigReplyItem>&>(*items).items);
        }
        for (const sim::TimedBytes& b : lab.rimu().readTimed()) {
            const int64_t rx = toNs(b.time);
            session->appendRaw("rimu", rx, reinterpret_cast<const uint8_t*>(b.bytes.constData()),
                               static_cast<size_t>(b.bytes.size()));
            result.rimuBytes += static_cast<uint64_t>(b.bytes.size());
            lastRimuT = b.time;
            rimuDecoder.feed(reinterpret_cast<const uint8_t*>(b.bytes.constData()), static_cast<size_t>(b.bytes.size()),
                             rx);
        }
        if (const auto items = rimuDecoder.takeItems()) {
            samples.clear();
            for (const RimuWireItem& it : static_cast<const DecodedVector<RimuWireItem>&>(*items).items) {
                if (it.kind == RimuWireItemKind::Frame) {
                    if (protocol == RimuProtocol::Unknown && handshake.onFrame(it.frame.view())) {
                        protocol = handshake.versionCompatible() && handshake.schemaMatches() ? RimuProtocol::Framed
                                                                                              : RimuProtocol::Legacy;
                    }
                    continue;
                }
                if (protocol == RimuProtocol::Unknown) {
                    continue;  // noise before the decision
                }
                recordRimuItem(*session, it, it.rxNs, samples, result);
            }
            result.samples += samples.size();
            session->appendSamples("rimu", samples);
        }
    };

    // The ports open: the jig's Arduino resets (its firmware then answers a probe), the RIMU gets the Hello.
    lab.jig().hostOpened();
    lab.rimu().hostOpened();
    const auto nowMs = [&] { return static_cast<uint32_t>(std::llround(t * 1000.0)); };
    if (protocol == RimuProtocol::Unknown) {
        uint8_t hello[32];
        sendRimu(bytesOf(hello, handshake.start(nowMs(), 0x1234, hello, sizeof hello)));
    }
    double lastProbe = -1.0;
    const double connectLimit = 40.0;
    while (!running && t < connectLimit) {
        if (protocol == RimuProtocol::Unknown) {
            uint8_t hello[32];
            const uint16_t n = handshake.poll(nowMs(), hello, sizeof hello);
            if (n > 0) {
                sendRimu(bytesOf(hello, n));
            }
            if (handshake.state() == cp::FramedHandshakeState::Legacy) {
                protocol = RimuProtocol::Legacy;
            }
        }
        if (protocol != RimuProtocol::Unknown && !jigReady && (lastProbe < 0.0 || t - lastProbe > 0.3)) {
            uint8_t st[2];
            cp::encodeJigStart(st, sizeof st);
            sendJig(bytesOf(st, sizeof st));
            lastProbe = t;
        }
        if (protocol != RimuProtocol::Unknown && jigReady) {
            // Decided before any command is written: the board's answer is decoded in the protocol chosen.
            mode->store(protocol == RimuProtocol::Framed ? RimuWireMode::Framed : RimuWireMode::Legacy);
            result.protocol = protocol;
            session->setMeta(es::metakey::kRimuProtocol, rimuProtocolName(protocol));
            session->setMeta(
                es::metakey::kDevices,
                QJsonDocument(QJsonObject{{"rimu", "simulated"},
                                          {"jig", "simulated"},
                                          {"rimu_device",
                                           QJsonObject{{"protocol", QString::fromLatin1(rimuProtocolName(protocol))}}}})
                    .toJson(QJsonDocument::Compact)
                    .toStdString());
            std::vector<uint8_t> seq(cp::jigSequenceBytes(static_cast<uint16_t>(config.commands.size())));
            const cp::JigEncodeResult encoded =
                cp::encodeJigSequence(config.commands.data(), static_cast<uint16_t>(config.commands.size()), seq.data(),
                                      static_cast<uint16_t>(seq.size()));
            if (!encoded.ok()) {
                failure = tr("jig command %1 cannot be sent: its speed collides with the end marker")
                              .arg(encoded.commandIndex);
                break;
            }
            sendJig(bytesOf(seq.data(), encoded.length));
            session->appendJig(toNs(t), es::jigkind::kSent, -1,
                               bytesOf(seq.data(), encoded.length).toHex().toStdString());
            if (protocol == RimuProtocol::Framed) {
                cp::StartMessage start;
                start.action = config.action;
                start.durationMs = uint32_t{durationS} * 1000U;
                uint8_t frame[cp::kFramedMaxFrameBytes];
                cp::FramedSender sender(1);
                sendRimu(bytesOf(frame, sender.encode(start, nowMs() * 1000U, frame, sizeof frame)));
            } else {
                uint8_t command[cp::kRimuCommandBytes];
                cp::encodeRimuCommand(cp::RimuCommand{config.action, durationS}, command);
                sendRimu(bytesOf(command, sizeof command));
            }
            uint8_t st[2];
            cp::encodeJigStart(st, sizeof st);
            sendJig(bytesOf(st, sizeof st));
            session->appendJig(toNs(t), es::jigkind::kStartSent, -1, "St");
            startT = t;
            running = true;
            break;
        }
        t += step;
        pump();
    }
    if (!running && failure.isEmpty()) {
        failure = tr("the simulated devices did not get ready within %1 s").arg(connectLimit);
    }
    // The run: until the jig's 'E' and then the RIMU's last samples (as LabRun's end rules).
    const double limit = profileS * 1.2 + 10.0;
    while (running && failure.isEmpty()) {
        t += step;
        pump();
        if (endT < 0.0) {
            if (t - startT > limit) {
                failure = tr("the simulated jig did not report the end within %1 s").arg(limit, 0, 'f', 1);
            }
            continue;
        }
        const bool all = result.samples >= result.expectedSamples;
        const bool quiet = t - std::max(lastRimuT, endT) > 0.5;
        const bool drained = t - endT > 3.0;
        if (all || quiet || drained) {
            break;
        }
    }
    result.seconds = startT >= 0.0 ? t - startT : 0.0;
    result.outcome = failure.isEmpty() ? LabRunOutcome::Completed : LabRunOutcome::Failed;
    result.message = failure.isEmpty()
                         ? tr("completed: %1 samples, %2 jig replies").arg(result.samples).arg(result.replies)
                         : failure;
    session->setMeta(es::metakey::kEndReason,
                     failure.isEmpty() ? std::string("completed") : "failed: " + failure.toStdString());
    if (!session->close()) {
        result.outcome = LabRunOutcome::Failed;
        result.message = tr("%1; the session %2 could not be completed: %3")
                             .arg(result.message, QString::fromStdString(config.sessionPath),
                                  QString::fromStdString(session->lastError()));
    }
    return result;
}

}  // namespace rimu::devices
