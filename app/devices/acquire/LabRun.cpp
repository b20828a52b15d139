// SPDX-License-Identifier: Apache-2.0
#include "devices/acquire/LabRun.hpp"

#include "devices/link/PortSpec.hpp"
#include "devices/link/ProtocolDecoders.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QCoreApplication>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <filesystem>
#include <utility>

namespace rimu::devices {

namespace cp = core::protocol;
namespace es = engine::session;

namespace {

std::string commandsJson(const std::vector<core::motion::JigCommand>& commands) {
    QJsonArray a;
    for (const auto& c : commands) {
        a.append(QJsonArray{c.base.speed, c.base.steps, c.top.speed, c.top.steps});
    }
    return QJsonDocument(a).toJson(QJsonDocument::Compact).toStdString();
}

const char* outcomeName(LabRunOutcome o) {
    switch (o) {
        case LabRunOutcome::Completed:
            return "completed";
        case LabRunOutcome::Aborted:
            return "aborted";
        case LabRunOutcome::Failed:
            return "failed";
    }
    return "failed";
}

}  // namespace

SessionSample toSessionSample(const RimuWireItem& item, int64_t rxNs) {
    const cp::RimuSample& s = item.sample;
    SessionSample out;
    out.rxNs = rxNs;
    out.seq = item.deviceUs >= 0 ? item.sequence : s.index;
    out.deviceUs = item.deviceUs;
    out.present = s.fields;
    out.flags = s.flags;
    for (int g = 0; g < es::kGroupCount; ++g) {
        const auto field = static_cast<cp::RimuField>(g);
        if (!s.has(field)) {
            continue;
        }
        const es::GroupSpan span = es::kGroupFields[g];
        const int16_t* v = cp::rimuFieldValues(s, field);
        for (uint8_t k = 0; k < span.count; ++k) {
            out.values[static_cast<size_t>(span.first) + k] = v[k];
        }
    }
    return out;
}

bool recordRimuItem(SessionWriter& session, const RimuWireItem& it, int64_t rxNs, std::vector<SessionSample>& samples,
                    LabRunResult& result) {
    const auto tr = [](const char* text) { return QCoreApplication::translate("rimu", text); };
    switch (it.kind) {
        case RimuWireItemKind::Sample:
            samples.push_back(toSessionSample(it, rxNs));
            return true;
        case RimuWireItemKind::Slip:
        case RimuWireItemKind::LostSync: {
            ++result.slips;
            const cp::RimuSlip& s = it.slip;
            const bool lost = it.kind == RimuWireItemKind::LostSync;
            session.appendEvent(rxNs, "rimu", lost ? "lost_sync" : "slip",
                                (lost ? tr("no plausible alignment at byte %1")
                                      : tr("byte slip at %1: %2 bytes skipped, shift %3, %4 samples lost"))
                                    .arg(s.offset)
                                    .arg(s.discardedBytes)
                                    .arg(s.shiftBytes)
                                    .arg(s.lostSamples)
                                    .toStdString());
            return true;
        }
        case RimuWireItemKind::Resync:
            ++result.slips;
            session.appendEvent(rxNs, "rimu", "resync",
                                tr("%1 bytes discarded before a valid frame").arg(it.count).toStdString());
            return true;
        case RimuWireItemKind::Gap:
            result.lostFrames += it.count;
            session.appendEvent(rxNs, "rimu", "gap", tr("%1 frames lost").arg(it.count).toStdString());
            return true;
        case RimuWireItemKind::Frame:
            break;
    }
    return false;
}

LabRun::LabRun(LabRunConfig config, QObject* parent) : QObject(parent), m_config(std::move(config)) {
    m_timer.setSingleShot(false);
    m_timer.setInterval(50);
    connect(&m_timer, &QTimer::timeout, this, &LabRun::checkEnd);
}

LabRun::~LabRun() {
    if (!m_finished && m_session) {
        finish(LabRunOutcome::Aborted, tr("the run was destroyed before it ended"));
    }
}

int64_t LabRun::now() const { return steadyClockNs() - m_t0; }

void LabRun::start() {
    m_t0 = steadyClockNs();
    const cp::RimuStreamLayout* layout = cp::rimuStreamLayout(m_config.action);
    if (layout == nullptr) {
        finish(LabRunOutcome::Failed,
               tr("RIMU action 0x%1 does not stream samples").arg(m_config.action, 2, 16, QLatin1Char('0')));
        return;
    }
    m_rateHz = layout->rateHz;
    if (m_config.commands.empty() || m_config.commands.size() > core::motion::kMaxCommands) {
        finish(LabRunOutcome::Failed, tr("the jig sequence must have 1 to %1 commands, it has %2")
                                          .arg(core::motion::kMaxCommands)
                                          .arg(m_config.commands.size()));
        return;
    }
    if (m_config.durationS == 0) {
        const double t = std::ceil(m_config.profileDurationS) + 2.0;
        m_config.durationS = static_cast<uint16_t>(std::min<double>(t, cp::kRimuMaxDurationS));
    }
    m_result.expectedSamples = uint64_t{m_rateHz} * m_config.durationS;

    PortSpec rimuSpec;
    PortSpec jigSpec;
    QString error;
    if (!tryParsePortSpec(m_config.rimuPort, &rimuSpec, &error) ||
        !tryParsePortSpec(m_config.jigPort, &jigSpec, &error)) {
        finish(LabRunOutcome::Failed, error);
        return;
    }
    try {
        SessionWriterOptions options;
        options.softwareVersion = m_config.softwareVersion;
        m_session = std::make_unique<SessionWriter>(m_config.sessionPath, options);
    } catch (const engine::InputError& e) {
        finish(LabRunOutcome::Failed, QString::fromStdString(e.what()));
        return;
    }
    m_session->setMeta(es::metakey::kRimuAction, std::to_string(m_config.action));
    m_session->setMeta(es::metakey::kRimuRateHz, std::to_string(m_rateHz));
    m_session->setMeta(es::metakey::kRimuDurationS, std::to_string(m_config.durationS));
    m_session->setMeta(es::metakey::kRimuProtocol, rimuProtocolName(RimuProtocol::Unknown));
    m_session->setMeta(es::metakey::kLabScaling, "jig_run");
    m_session->setMeta(es::metakey::kJigCommands, commandsJson(m_config.commands));
    if (!m_config.profileJson.empty()) {
        m_session->setMeta(es::metakey::kProfile, m_config.profileJson);
    }
    const QJsonObject devices{{"rimu", m_config.rimuPort}, {"jig", m_config.jigPort}};
    m_session->setMeta(es::metakey::kDevices, QJsonDocument(devices).toJson(QJsonDocument::Compact).toStdString());
    for (const auto& kv : m_config.meta) {
        m_session->setMeta(kv.first, kv.second);
    }
    for (const std::string& note : m_config.notes) {
        m_session->addNote(note);
    }

    m_rimu = std::make_unique<RimuConnector>(transportFactoryFor(rimuSpec, SerialSettings::rimu(rimuSpec.serialPath)),
                                             m_config.action, m_config.rimu);
    SerialSettings jigSerial = SerialSettings::jig(jigSpec.serialPath);
    if (!m_config.jigResetWait) {
        jigSerial.resetWaitMs = 0;
    }
    m_jig = std::make_unique<DeviceLink>(transportFactoryFor(jigSpec, jigSerial),
                                         [] { return std::make_unique<JigReplyStreamDecoder>(); });
    connect(m_rimu.get(), &RimuConnector::dataReady, this, &LabRun::takeRimu);
    connect(m_rimu.get(), &RimuConnector::ready, this, &LabRun::onRimuReady);
    connect(m_rimu.get(), &RimuConnector::bytesSent, this, [this](const QByteArray& bytes) {
        if (m_session) {
            m_session->appendRaw("rimu/tx", now(), reinterpret_cast<const uint8_t*>(bytes.constData()),
                                 static_cast<size_t>(bytes.size()));
        }
    });
    connect(m_jig.get(), &DeviceLink::batchesReady, this, &LabRun::takeJig);
    connect(m_rimu.get(), &RimuConnector::stateChanged, this,
            [this](LinkState s, const QString& m) { onLinkState("rimu", s, m); });
    connect(m_jig.get(), &DeviceLink::stateChanged, this,
            [this](LinkState s, const QString& m) { onLinkState("jig", s, m); });
    emit status(tr("connecting to the RIMU (%1) and the jig (%2)").arg(m_config.rimuPort, m_config.jigPort));
    m_rimu->start();
    m_jig->start();
    m_timer.start();
}

void LabRun::onLinkState(const char* device, LinkState state, const QString& message) {
    if (m_session) {
        m_session->appendEvent(now(), device, "link", message.toStdString());
    }
    if (m_finished) {
        return;
    }
    if (state == LinkState::Failed || state == LinkState::Disconnected) {
        // A lost link ends the run; every byte received before the loss has been delivered already.
        finish(LabRunOutcome::Failed, message);
        return;
    }
    if (!m_running && m_lastProbeNs == 0 && linksReady()) {
        probeJig();
    }
}

bool LabRun::linksReady() const {
    return m_rimu && m_jig && m_rimu->isReady() && m_rimu->state() == LinkState::Connected &&
           m_jig->state() == LinkState::Connected;
}

void LabRun::onRimuReady(RimuProtocol protocol, const QString& reason) {
    m_result.protocol = protocol;
    if (m_session) {
        m_session->appendEvent(now(), "rimu", "protocol", reason.toStdString());
        m_session->setMeta(es::metakey::kRimuProtocol, rimuProtocolName(protocol));
        const QJsonObject devices{
            {"rimu", m_config.rimuPort}, {"jig", m_config.jigPort}, {"rimu_device", m_rimu->deviceInfoJson()}};
        m_session->setMeta(es::metakey::kDevices, QJsonDocument(devices).toJson(QJsonDocument::Compact).toStdString());
    }
    emit status(reason);
    if (!m_finished && !m_running && m_lastProbeNs == 0 && linksReady()) {
        probeJig();
    }
}

void LabRun::probeJig() {
    // A bare "St" is answered "Comandos nao enviados" by an idle firmware and lost while the Arduino boots after
    // the reset that opening its port causes; it starts nothing. So it tells when the jig is ready.
    uint8_t st[2];
    cp::encodeJigStart(st, sizeof st);
    m_jig->write(QByteArray(reinterpret_cast<const char*>(st), sizeof st));
    m_lastProbeNs = now();
    m_session->appendRaw("jig/tx", m_lastProbeNs, st, sizeof st);
    emit status(tr("waiting for the jig on %1 to answer").arg(m_config.jigPort));
}

void LabRun::beginRun() {
    m_running = true;
    // 1. The jig sequence ("Sc" + commands + end marker): the firmware parses it and waits for "St".
    std::vector<uint8_t> bytes(cp::jigSequenceBytes(static_cast<uint16_t>(m_config.commands.size())));
    const cp::JigEncodeResult encoded =
        cp::encodeJigSequence(m_config.commands.data(), static_cast<uint16_t>(m_config.commands.size()), bytes.data(),
                              static_cast<uint16_t>(bytes.size()));
    if (!encoded.ok()) {
        finish(LabRunOutcome::Failed,
               tr("jig command %1 cannot be sent: its speed collides with the end marker").arg(encoded.commandIndex));
        return;
    }
    const QByteArray sequence(reinterpret_cast<const char*>(bytes.data()), encoded.length);
    emit status(tr("loading %1 commands into the jig").arg(m_config.commands.size()));
    m_jig->write(sequence);
    m_session->appendRaw("jig/tx", now(), bytes.data(), encoded.length);
    m_session->appendJig(now(), es::jigkind::kSent, -1, sequence.toHex().toStdString());

    // 2. The RIMU command, then 3. "St" — the order of com_jig_rimu.m. The jig's parser needs no time: it has the
    // sequence before "St" arrives because the link keeps the order of the bytes.
    m_rimu->startAcquisition(m_config.durationS);  // recorded as rimu/tx through bytesSent

    uint8_t st[2];
    cp::encodeJigStart(st, sizeof st);
    m_jig->write(QByteArray(reinterpret_cast<const char*>(st), sizeof st));
    m_startNs = now();
    m_session->appendRaw("jig/tx", m_startNs, st, sizeof st);
    m_session->appendJig(m_startNs, es::jigkind::kStartSent, -1, "St");
    emit status(
        tr("running: RIMU action 0x%1 for %2 s").arg(m_config.action, 2, 16, QLatin1Char('0')).arg(m_config.durationS));
}

void LabRun::takeRimu() {
    if (!m_rimu || !m_session) {
        return;
    }
    RimuIncoming in = m_rimu->take();
    for (const RxChunk& chunk : in.chunks) {
        m_session->appendRaw("rimu", chunk.rxNs - m_t0, reinterpret_cast<const uint8_t*>(chunk.bytes.constData()),
                             static_cast<size_t>(chunk.bytes.size()));
        m_result.rimuBytes += static_cast<uint64_t>(chunk.bytes.size());
        m_lastRimuNs = chunk.rxNs - m_t0;
    }
    std::vector<SessionSample> samples;
    samples.reserve(in.items.size());
    auto flushSamples = [&] {
        m_result.samples += samples.size();
        m_session->appendSamples("rimu", samples);
        samples.clear();
    };
    for (const RimuWireItem& it : in.items) {
        const int64_t t = it.rxNs - m_t0;
        if (!recordRimuItem(*m_session, it, t, samples, m_result)) {
            // A frame may end the run (a refused Start), which closes the session: what came before it is kept.
            flushSamples();
            takeRimuFrame(it.frame, t);
            if (!m_session) {
                return;
            }
        }
    }
    flushSamples();
}

void LabRun::takeRimuFrame(const RimuFrameCopy& frame, int64_t t) {
    cp::AckMessage ack;
    cp::LogMessage log;
    if (frame.decode(ack)) {
        if (ack.status != static_cast<uint8_t>(cp::FramedAckStatus::Ok)) {
            const QString text = tr("the RIMU on %1 refused request 0x%2 (status %3)")
                                     .arg(m_config.rimuPort)
                                     .arg(ack.messageType, 2, 16, QLatin1Char('0'))
                                     .arg(ack.status);
            m_session->appendEvent(t, "rimu", "refused", text.toStdString());
            if (m_running && ack.messageType == cp::StartMessage::kTypeId) {
                finish(LabRunOutcome::Failed, text);
            }
        }
    } else if (frame.decode(log)) {
        m_session->appendEvent(
            t, "rimu", "log",
            std::string(reinterpret_cast<const char*>(log.text), std::min<size_t>(log.textLength, sizeof log.text)));
    }
}

void LabRun::takeJig() {
    if (!m_jig || !m_session) {
        return;
    }
    for (LinkBatch& batch : m_jig->takeBatches()) {
        for (const RxChunk& chunk : batch.chunks) {
            m_session->appendRaw("jig", chunk.rxNs - m_t0, reinterpret_cast<const uint8_t*>(chunk.bytes.constData()),
                                 static_cast<size_t>(chunk.bytes.size()));
        }
        const auto* items = batch.itemsAs<JigReplyItem>();
        if (items == nullptr) {
            continue;
        }
        for (const JigReplyItem& it : *items) {
            const int64_t t = it.rxNs - m_t0;
            const int count = static_cast<int>(m_config.commands.size());
            switch (it.event.kind) {
                case cp::JigReply::Start:
                case cp::JigReply::Next: {
                    const int index = static_cast<int>(m_result.replies);
                    ++m_result.replies;
                    m_session->appendJig(
                        t, it.event.kind == cp::JigReply::Start ? es::jigkind::kReplyS : es::jigkind::kReplyN, index,
                        jigReplyName(it.event.kind));
                    emit progress(index, count);
                    break;
                }
                case cp::JigReply::End:
                    ++m_result.replies;
                    m_endNs = t;
                    m_session->appendJig(t, es::jigkind::kReplyE, count - 1, "E");
                    emit progress(count, count);
                    emit status(tr("the jig reported the end; collecting the last RIMU samples"));
                    break;
                case cp::JigReply::Unrecognised:
                    m_session->appendEvent(t, "jig", "unrecognised",
                                           tr("%1 unrecognised bytes at offset %2")
                                               .arg(it.event.length)
                                               .arg(it.event.offset)
                                               .toStdString());
                    break;
                case cp::JigReply::NotLoaded:
                    if (!m_jigReady && !m_running) {
                        m_jigReady = true;
                        m_session->appendEvent(t, "jig", "ready", "the jig answered the probe");
                        beginRun();
                        break;
                    }
                    [[fallthrough]];
                default:
                    // An error text: the firmware did not accept the sequence or the start.
                    m_session->appendJig(t, es::jigkind::kError, -1, jigReplyName(it.event.kind));
                    if (m_startNs != 0 && !m_finished) {
                        finish(LabRunOutcome::Failed,
                               tr("the jig on %1 replied \"%2\"")
                                   .arg(m_config.jigPort, QString::fromLatin1(jigReplyName(it.event.kind))));
                        return;
                    }
                    break;
            }
        }
    }
}

void LabRun::checkEnd() {
    if (m_finished) {
        return;
    }
    const int64_t t = now();
    if (!m_running) {
        const bool connected = linksReady();
        if (connected && m_lastProbeNs != 0 && t - m_lastProbeNs > int64_t{300} * 1'000'000) {
            probeJig();
        }
        if (t > int64_t{m_config.connectTimeoutMs} * 1'000'000) {
            if (connected) {
                finish(LabRunOutcome::Failed, tr("the jig on %1 does not answer: no reply to \"St\" within %2 s")
                                                  .arg(m_config.jigPort)
                                                  .arg(m_config.connectTimeoutMs / 1000));
            } else {
                finish(LabRunOutcome::Failed,
                       tr("the devices did not connect within %1 s (RIMU: %2, jig: %3)")
                           .arg(m_config.connectTimeoutMs / 1000)
                           .arg(m_rimu ? m_rimu->link().message() : QString(), m_jig ? m_jig->message() : QString()));
            }
        }
        return;
    }
    if (m_endNs == 0) {
        // The jig must end within its planned duration plus a generous margin (replies can be late, never early).
        const double limitS = m_config.profileDurationS * 1.2 + 10.0;
        if (static_cast<double>(t - m_startNs) * 1e-9 > limitS) {
            finish(LabRunOutcome::Failed,
                   tr("the jig on %1 did not report the end within %2 s").arg(m_config.jigPort).arg(limitS, 0, 'f', 1));
        }
        return;
    }
    const bool allSamples = m_result.samples >= m_result.expectedSamples;
    const bool rimuQuiet = t - std::max(m_lastRimuNs, m_endNs) > int64_t{500} * 1'000'000;
    const bool drained = t - m_endNs > int64_t{m_config.drainTimeoutMs} * 1'000'000;
    if (allSamples || rimuQuiet || drained) {
        finish(LabRunOutcome::Completed,
               allSamples ? tr("completed: %1 samples, %2 jig replies").arg(m_result.samples).arg(m_result.replies)
                          : tr("completed: the jig ended; the RIMU sent %1 of %2 samples")
                                .arg(m_result.samples)
                                .arg(m_result.expectedSamples));
    }
}

void LabRun::abort() {
    if (m_finished) {
        return;
    }
    if (m_rimu && m_running) {
        m_rimu->stopAcquisition(true);  // recorded as rimu/tx through bytesSent
    }
    if (m_session) {
        m_session->appendJig(now(), es::jigkind::kAbort, -1, "");
    }
    finish(LabRunOutcome::Aborted, tr("aborted by the operator"));
}

void LabRun::finish(LabRunOutcome outcome, const QString& message) {
    if (m_finished) {
        return;
    }
    m_finished = true;
    m_timer.stop();
    // Stop the links first: they deliver what they have received, which is still recorded below.
    if (m_jig) {
        m_jig->stop();
    }
    if (m_rimu) {
        m_rimu->stop();
    }
    takeRimu();
    takeJig();
    m_result.outcome = outcome;
    m_result.message = message;
    m_result.seconds = m_startNs != 0 ? static_cast<double>(now() - m_startNs) * 1e-9 : 0.0;
    if (m_session) {
        std::string reason = outcomeName(outcome);
        if (outcome != LabRunOutcome::Completed) {
            reason += ": " + message.toStdString();
        }
        m_session->setMeta(es::metakey::kEndReason, reason);
        if (!m_session->close()) {
            m_result.outcome = LabRunOutcome::Failed;
            m_result.message = tr("%1; the session %2 could not be completed: %3")
                                   .arg(message, QString::fromStdString(m_config.sessionPath),
                                        QString::fromStdString(m_session->lastError()));
        }
        m_session.reset();
        if (!m_running) {
            // Nothing was sent to a device, so nothing was recorded: leave no session file behind.
            std::error_code ec;
            std::filesystem::remove(m_config.sessionPath, ec);
            std::filesystem::remove(m_config.sessionPath + "-wal", ec);
            std::filesystem::remove(m_config.sessionPath + "-shm", ec);
        }
    }
    emit status(m_result.message);
    emit finished(m_result);
}

LabRunResult LabRun::runBlocking() {
    QEventLoop loop;
    connect(this, &LabRun::finished, &loop, &QEventLoop::quit);
    start();
    if (!m_finished) {
        loop.exec();
    }
    return m_result;
}

}  // namespace rimu::devices
