// SPDX-License-Identifier: Apache-2.0
#include "gui/RunController.hpp"

#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfilePreview.hpp"
#include "engine/Errors.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>

namespace rimu::gui {

RunController::RunController(QObject* parent) : QObject(parent) {}

RunController::~RunController() {
    if (isRunning()) {
        m_run->abort();
    }
}

bool RunController::start(const RunRequest& request, QString* error) {
    if (isRunning()) {
        *error = tr("a run is already going on");
        return false;
    }
    const core::protocol::RimuStreamLayout* layout = core::protocol::rimuStreamLayout(request.action);
    if (layout == nullptr) {
        *error = tr("RIMU action 0x%1 does not stream samples").arg(request.action, 2, 16, QLatin1Char('0'));
        return false;
    }
    if (!QDir().mkpath(request.sessionDir)) {
        *error = tr("the sessions folder %1 cannot be created").arg(request.sessionDir);
        return false;
    }
    devices::LabRunConfig config;
    try {
        config.commands = devices::toJigCommands(request.profile);
        devices::PreviewOptions options;
        options.curve = false;
        config.profileDurationS = devices::previewCommands(config.commands, options).durationS;
        config.profileJson = devices::profileToJson(request.profile).toStdString();
    } catch (const engine::InputError& e) {
        *error = QString::fromStdString(e.what());
        return false;
    }
    QString name = request.profile.name.isEmpty() ? QStringLiteral("run") : request.profile.name;
    name.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_.-]+")), QStringLiteral("_"));
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString path = QDir(request.sessionDir).filePath(QStringLiteral("%1-%2.rimu").arg(stamp, name));
    for (int k = 2; QFileInfo::exists(path); ++k) {
        path = QDir(request.sessionDir).filePath(QStringLiteral("%1-%2-%3.rimu").arg(stamp, name).arg(k));
    }
    config.rimuPort = request.rimuPort;
    config.jigPort = request.jigPort;
    config.action = request.action;
    config.durationS = request.durationS;
    config.sessionPath = path.toStdString();
    config.softwareVersion = QCoreApplication::applicationVersion().toStdString();
    config.jigResetWait = request.jigResetWait;
    config.meta = request.meta;

    m_commands = config.commands;
    m_session = path;
    m_haveOffset = false;
    m_startRxS = -1.0;
    m_run = std::make_unique<devices::LabRun>(config);
    m_tail = std::make_unique<SessionTail>(path, layout->rateHz);
    connect(m_tail.get(), &SessionTail::samplesArrived, this, &RunController::onSamples);
    connect(m_tail.get(), &SessionTail::jigArrived, this, &RunController::onJig);
    connect(m_run.get(), &devices::LabRun::progress, this, &RunController::progress);
    connect(m_run.get(), &devices::LabRun::status, this, &RunController::status);
    connect(m_run.get(), &devices::LabRun::finished, this, [this](const devices::LabRunResult& result) {
        m_tail->stop();  // one last read of what was committed at the close
        emit finished(result, m_session);
    });
    m_run->start();
    if (!m_run->isFinished()) {
        m_tail->start(100);
    }
    return true;
}

void RunController::abort() {
    if (isRunning()) {
        m_run->abort();
    }
}

void RunController::onSamples(const std::vector<LiveSample>& samples) {
    for (const LiveSample& s : samples) {
        const double offset = s.rxS - s.t;
        if (!m_haveOffset || offset < m_offsetS) {
            m_offsetS = offset;
            m_haveOffset = true;
        }
    }
    emitReference();
    emit samplesArrived(samples);
}

void RunController::onJig(const std::vector<TailJigReply>& replies) {
    for (const TailJigReply& r : replies) {
        if (r.kind == QLatin1String("S") && m_startRxS < 0.0) {
            m_startRxS = r.rxS;
        }
    }
    emitReference();
}

void RunController::emitReference() {
    if (m_startRxS >= 0.0 && m_haveOffset) {
        emit referenceStarted(m_startRxS - m_offsetS);
    }
}

}  // namespace rimu::gui
