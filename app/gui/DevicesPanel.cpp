// SPDX-License-Identifier: Apache-2.0
#include "gui/DevicesPanel.hpp"

#include "devices/link/PortSpec.hpp"
#include "devices/link/ProtocolDecoders.hpp"
#include "gui/SimulatedLab.hpp"

#include "rimu/core/protocol/RimuLegacy.hpp"

#include <QBluetoothDeviceDiscoveryAgent>
#include <QBluetoothLocalDevice>
#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSerialPortInfo>
#include <QSpinBox>
#include <QVBoxLayout>

namespace rimu::gui {

namespace {

namespace cp = core::protocol;

constexpr uint8_t kStreamingActions[] = {0xA0, 0xA1, 0xA2, 0xA3, 0xA4, 0xA5, 0xA6, 0xA7, 0xAA};

QString actionText(uint8_t action) {
    switch (action) {
        case 0xA0:
            return DevicesPanel::tr("0xA0  LSM6DS33, 500 Hz");
        case 0xA1:
            return DevicesPanel::tr("0xA1  LIS3MDL, 500 Hz");
        case 0xA2:
            return DevicesPanel::tr("0xA2  LSM6DS33 + LIS3MDL, 500 Hz");
        case 0xA3:
            return DevicesPanel::tr("0xA3  BNO055 raw, 100 Hz");
        case 0xA4:
            return DevicesPanel::tr("0xA4  all raw, 100 Hz");
        case 0xA5:
            return DevicesPanel::tr("0xA5  all raw + BNO055 quaternion, 100 Hz");
        case 0xA6:
            return DevicesPanel::tr("0xA6  LSM6DS33 500 Hz + all at 100 Hz");
        case 0xA7:
            return DevicesPanel::tr("0xA7  LSM6DS33 + LIS3MDL, 750 Hz");
        case 0xAA:
            return DevicesPanel::tr("0xAA  with temperature, 100 Hz");
        default:
            return QStringLiteral("0x%1").arg(action, 2, 16, QLatin1Char('0'));
    }
}

}  // namespace

DevicesPanel::DevicesPanel(SimulatedLab* sim, QWidget* parent) : QWidget(parent), m_sim(sim) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);

    auto* ports = new QGroupBox(tr("Ports"), this);
    auto* form = new QFormLayout(ports);
    m_rimuPort = new QComboBox(ports);
    m_rimuPort->setEditable(true);
    m_rimuPort->setObjectName(QStringLiteral("rimuPort"));
    m_rimuPort->setToolTip(tr("A tty path, bt:NAME or bt:ADDRESS"));
    m_jigPort = new QComboBox(ports);
    m_jigPort->setEditable(true);
    m_jigPort->setObjectName(QStringLiteral("jigPort"));
    auto* refresh = new QPushButton(tr("Refresh"), ports);
    auto* search = new QPushButton(tr("Search Bluetooth"), ports);
    m_btState = new QLabel(ports);
    m_btState->setObjectName(QStringLiteral("bluetoothState"));
    auto* portButtons = new QHBoxLayout;
    portButtons->addWidget(refresh);
    portButtons->addWidget(search);
    form->addRow(tr("RIMU:"), m_rimuPort);
    form->addRow(tr("Jig:"), m_jigPort);
    form->addRow(portButtons);
    form->addRow(tr("Bluetooth:"), m_btState);
    layout->addWidget(ports);
    connect(refresh, &QPushButton::clicked, this, &DevicesPanel::refreshPorts);
    connect(search, &QPushButton::clicked, this, &DevicesPanel::discoverBluetooth);

    auto* links = new QGroupBox(tr("Connections"), this);
    auto* lform = new QFormLayout(links);
    m_rimuConnect = new QPushButton(tr("Connect RIMU"), links);
    m_rimuConnect->setObjectName(QStringLiteral("rimuConnect"));
    m_jigConnect = new QPushButton(tr("Connect jig"), links);
    m_jigConnect->setObjectName(QStringLiteral("jigConnect"));
    m_rimuState = new QLabel(devices::linkStateText(devices::LinkState::Disconnected), links);
    m_rimuState->setObjectName(QStringLiteral("rimuState"));
    m_jigState = new QLabel(devices::linkStateText(devices::LinkState::Disconnected), links);
    m_jigState->setObjectName(QStringLiteral("jigState"));
    m_rimuState->setWordWrap(true);
    m_jigState->setWordWrap(true);
    lform->addRow(m_rimuConnect, m_rimuState);
    lform->addRow(m_jigConnect, m_jigState);
    layout->addWidget(links);
    connect(m_rimuConnect, &QPushButton::clicked, this, [this] { rimuConnected() ? disconnectRimu() : connectRimu(); });
    connect(m_jigConnect, &QPushButton::clicked, this, [this] { jigConnected() ? disconnectJig() : connectJig(); });

    auto* rimu = new QGroupBox(tr("RIMU acquisition"), this);
    auto* rform = new QFormLayout(rimu);
    m_action = new QComboBox(rimu);
    m_action->setObjectName(QStringLiteral("rimuAction"));
    populateActions();
    m_duration = new QSpinBox(rimu);
    m_duration->setRange(1, cp::kRimuMaxDurationS);
    m_duration->setValue(60);
    m_duration->setSuffix(tr(" s"));
    auto* start = new QPushButton(tr("Start stream"), rimu);
    auto* stop = new QPushButton(tr("Stop"), rimu);
    auto* status = new QPushButton(tr("BNO055 status"), rimu);
    m_bnoStatus = new QLabel(tr("unknown"), rimu);
    m_bnoStatus->setObjectName(QStringLiteral("bnoStatus"));
    auto* streamButtons = new QHBoxLayout;
    streamButtons->addWidget(start);
    streamButtons->addWidget(stop);
    rform->addRow(tr("Action:"), m_action);
    rform->addRow(tr("Duration:"), m_duration);
    rform->addRow(streamButtons);
    rform->addRow(status, m_bnoStatus);
    layout->addWidget(rimu);
    connect(start, &QPushButton::clicked, this, &DevicesPanel::startStream);
    connect(stop, &QPushButton::clicked, this, &DevicesPanel::stopStream);
    connect(status, &QPushButton::clicked, this, &DevicesPanel::queryBnoStatus);

    auto* stats = new QGroupBox(tr("RIMU link statistics"), this);
    auto* sform = new QFormLayout(stats);
    const std::pair<const char*, const char*> keys[] = {
        {"rate", QT_TR_NOOP("Data rate:")},        {"samples", QT_TR_NOOP("Sample rate:")},
        {"frames", QT_TR_NOOP("Frames:")},         {"errors", QT_TR_NOOP("Errors:")},
        {"resyncs", QT_TR_NOOP("Resyncs:")},       {"gaps", QT_TR_NOOP("Gaps:")},
        {"skipped", QT_TR_NOOP("Skipped bytes:")}, {"losses", QT_TR_NOOP("Connection losses:")}};
    for (const auto& k : keys) {
        auto* label = new QLabel(QStringLiteral("–"), stats);
        sform->addRow(tr(k.second), label);
        m_stats.emplace_back(QString::fromLatin1(k.first), label);
    }
    layout->addWidget(stats);
    layout->addStretch(1);

    m_statsTimer.setInterval(1000);
    connect(&m_statsTimer, &QTimer::timeout, this, &DevicesPanel::updateStatistics);
    m_statsTimer.start();

    if (QBluetoothLocalDevice::allDevices().isEmpty()) {
        m_btState->setText(tr("no adapter"));
        search->setEnabled(false);
    } else {
        m_btState->setText(tr("ready"));
    }
    refreshPorts();
}

DevicesPanel::~DevicesPanel() {
    m_rimu.reset();
    m_jig.reset();
}

void DevicesPanel::populateActions() {
    for (const uint8_t a : kStreamingActions) {
        m_action->addItem(actionText(a), a);
    }
    m_action->setCurrentIndex(m_action->findData(0xA5));
}

void DevicesPanel::refreshPorts() {
    const QString rimu = rimuPort();
    const QString jig = jigPort();
    for (QComboBox* combo : {m_rimuPort, m_jigPort}) {
        const QSignalBlocker block(combo);
        combo->clear();
    }
    if (m_sim != nullptr && m_sim->isRunning()) {
        m_rimuPort->addItem(tr("Simulated RIMU (%1)").arg(m_sim->rimuPort()), m_sim->rimuPort());
        m_jigPort->addItem(tr("Simulated jig (%1)").arg(m_sim->jigPort()), m_sim->jigPort());
    }
    for (const QSerialPortInfo& info : QSerialPortInfo::availablePorts()) {
        const QString label = info.description().isEmpty()
                                  ? info.systemLocation()
                                  : QStringLiteral("%1 (%2)").arg(info.systemLocation(), info.description());
        m_rimuPort->addItem(label, info.systemLocation());
        m_jigPort->addItem(label, info.systemLocation());
    }
    setPorts(rimu, jig);
}

void DevicesPanel::discoverBluetooth() {
    if (QBluetoothLocalDevice::allDevices().isEmpty()) {
        m_btState->setText(tr("no adapter"));
        return;
    }
    if (m_bt == nullptr) {
        m_bt = new QBluetoothDeviceDiscoveryAgent(this);
        connect(m_bt, &QBluetoothDeviceDiscoveryAgent::deviceDiscovered, this,
                [this](const QBluetoothDeviceInfo& info) {
                    const QString port = QStringLiteral("bt:%1").arg(info.address().toString());
                    if (m_rimuPort->findData(port) < 0) {
                        m_rimuPort->addItem(tr("Bluetooth %1 (%2)").arg(info.name(), info.address().toString()), port);
                    }
                });
        connect(m_bt, &QBluetoothDeviceDiscoveryAgent::finished, this, [this] {
            m_btState->setText(tr("%n device(s) found", nullptr, static_cast<int>(m_bt->discoveredDevices().size())));
        });
        connect(m_bt, &QBluetoothDeviceDiscoveryAgent::errorOccurred, this,
                [this](QBluetoothDeviceDiscoveryAgent::Error) {
                    m_btState->setText(tr("search failed: %1").arg(m_bt->errorString()));
                });
    }
    m_btState->setText(tr("searching…"));
    m_bt->start(QBluetoothDeviceDiscoveryAgent::ClassicMethod);
}

void DevicesPanel::setPorts(const QString& rimu, const QString& jig) {
    auto choose = [](QComboBox* combo, const QString& port) {
        if (port.isEmpty()) {
            if (combo->count() > 0) {
                combo->setCurrentIndex(0);
            }
            return;
        }
        const int i = combo->findData(port);
        if (i >= 0) {
            combo->setCurrentIndex(i);
        } else {
            combo->setEditText(port);
        }
    };
    choose(m_rimuPort, rimu);
    choose(m_jigPort, jig);
}

QString DevicesPanel::portOf(const QComboBox* combo) const {
    const int i = combo->findText(combo->currentText());
    if (i >= 0 && combo->itemData(i).isValid()) {
        return combo->itemData(i).toString();
    }
    return combo->currentText().trimmed();
}

QString DevicesPanel::rimuPort() const { return portOf(m_rimuPort); }

QString DevicesPanel::jigPort() const { return portOf(m_jigPort); }

uint8_t DevicesPanel::action() const { return static_cast<uint8_t>(m_action->currentData().toUInt()); }

void DevicesPanel::setAction(uint8_t action) {
    const int i = m_action->findData(action);
    if (i >= 0) {
        m_action->setCurrentIndex(i);
    }
}

int DevicesPanel::durationS() const { return m_duration->value(); }

void DevicesPanel::setDurationS(int seconds) { m_duration->setValue(seconds); }

devices::LinkState DevicesPanel::rimuState() const {
    return m_rimu ? m_rimu->state() : devices::LinkState::Disconnected;
}

devices::LinkState DevicesPanel::jigState() const { return m_jig ? m_jig->state() : devices::LinkState::Disconnected; }

void DevicesPanel::connectRimu() {
    if (m_rimu) {
        return;
    }
    const QString port = rimuPort();
    devices::PortSpec spec;
    QString error;
    if (!devices::tryParsePortSpec(port, &spec, &error)) {
        m_rimuState->setText(error);
        emit statusMessage(error);
        return;
    }
    m_linkAction = action();
    const cp::RimuStreamLayout* layout = cp::rimuStreamLayout(m_linkAction);
    m_rateHz = layout != nullptr ? layout->rateHz : 100.0;
    const uint8_t a = m_linkAction;
    m_rimu = std::make_unique<devices::DeviceLink>(
        devices::transportFactoryFor(spec, devices::SerialSettings::rimu(spec.serialPath)),
        [a] { return std::make_unique<devices::RimuLegacyStreamDecoder>(a); });
    connect(m_rimu.get(), &devices::DeviceLink::batchesReady, this, &DevicesPanel::takeRimu);
    connect(m_rimu.get(), &devices::DeviceLink::stateChanged, this,
            [this](devices::LinkState s, const QString& message) {
                m_rimuState->setText(message.isEmpty() ? devices::linkStateText(s) : message);
                emit linkStateChanged(QStringLiteral("rimu"), s, message);
            });
    m_rimuConnect->setText(tr("Disconnect RIMU"));
    m_samples = 0;
    m_samplesAtTick = 0;
    m_rimu->start();
}

void DevicesPanel::disconnectRimu() {
    if (!m_rimu) {
        return;
    }
    m_rimu->stop();
    takeRimu();
    m_rimu.reset();
    m_rimuConnect->setText(tr("Connect RIMU"));
    m_rimuState->setText(devices::linkStateText(devices::LinkState::Disconnected));
    m_sampleRateHz = 0.0;
    emit linkStateChanged(QStringLiteral("rimu"), devices::LinkState::Disconnected, QString());
}

void DevicesPanel::connectJig() {
    if (m_jig) {
        return;
    }
    const QString port = jigPort();
    devices::PortSpec spec;
    QString error;
    if (!devices::tryParsePortSpec(port, &spec, &error)) {
        m_jigState->setText(error);
        emit statusMessage(error);
        return;
    }
    devices::SerialSettings serial = devices::SerialSettings::jig(spec.serialPath);
    if (m_sim != nullptr && m_sim->owns(port)) {
        serial.resetWaitMs = 0;  // the simulated jig does not reboot when its port opens
    }
    m_jig = std::make_unique<devices::DeviceLink>(devices::transportFactoryFor(spec, serial),
                                                  [] { return std::make_unique<devices::JigReplyStreamDecoder>(); });
    connect(m_jig.get(), &devices::DeviceLink::batchesReady, this, [this] {
        if (m_jig) {
            m_jig->takeBatches();  // replies outside a run carry nothing the panel shows
        }
    });
    connect(m_jig.get(), &devices::DeviceLink::stateChanged, this,
            [this](devices::LinkState s, const QString& message) {
                m_jigState->setText(message.isEmpty() ? devices::linkStateText(s) : message);
                emit linkStateChanged(QStringLiteral("jig"), s, message);
            });
    m_jigConnect->setText(tr("Disconnect jig"));
    m_jig->start();
}

void DevicesPanel::disconnectJig() {
    if (!m_jig) {
        return;
    }
    m_jig->stop();
    m_jig.reset();
    m_jigConnect->setText(tr("Connect jig"));
    m_jigState->setText(devices::linkStateText(devices::LinkState::Disconnected));
    emit linkStateChanged(QStringLiteral("jig"), devices::LinkState::Disconnected, QString());
}

void DevicesPanel::startStream() {
    if (m_rimu && m_linkAction != action()) {
        disconnectRimu();  // the decoder is made for one action
    }
    if (!m_rimu) {
        connectRimu();
    }
    if (!m_rimu) {
        return;
    }
    uint8_t command[cp::kRimuCommandBytes];
    cp::encodeRimuCommand(cp::RimuCommand{action(), static_cast<uint16_t>(durationS())}, command);
    m_rimu->write(QByteArray(reinterpret_cast<const char*>(command), sizeof command));
    m_rimu->setStreamingExpected(true);
    emit statusMessage(tr("RIMU: %1 for %2 s").arg(actionText(action())).arg(durationS()));
}

void DevicesPanel::stopStream() {
    if (!m_rimu) {
        return;
    }
    uint8_t command[cp::kRimuCommandBytes];
    cp::encodeRimuCommand(cp::RimuCommand{static_cast<uint8_t>(cp::RimuAction::Stop), 0}, command);
    m_rimu->write(QByteArray(reinterpret_cast<const char*>(command), sizeof command));
    m_rimu->setStreamingExpected(false);
}

void DevicesPanel::queryBnoStatus() {
    if (!m_rimu) {
        connectRimu();
    }
    if (!m_rimu) {
        return;
    }
    uint8_t command[cp::kRimuCommandBytes];
    cp::encodeRimuCommand(cp::RimuCommand{static_cast<uint8_t>(cp::RimuAction::BnoStatus), 0}, command);
    m_awaitStatus = true;
    m_statusBuffer.clear();
    m_bnoStatus->setText(tr("asking…"));
    m_rimu->write(QByteArray(reinterpret_cast<const char*>(command), sizeof command));
}

void DevicesPanel::checkBnoStatus(const QByteArray& bytes) {
    m_statusBuffer += bytes;
    const qsizetype at = m_statusBuffer.indexOf(QByteArray("\x53\xCA", 2));
    if (at < 0 || m_statusBuffer.size() - at < 7) {
        if (m_statusBuffer.size() > 4096) {
            m_statusBuffer = m_statusBuffer.right(8);
        }
        return;
    }
    cp::BnoStatus status;
    if (cp::decodeBnoStatus(reinterpret_cast<const uint8_t*>(m_statusBuffer.constData()) + at, status)) {
        m_bnoStatus->setText(tr("system %1/3, gyro %2/3, acc %3/3, mag %4/3; self-test 0x%5")
                                 .arg(status.sysCalibration())
                                 .arg(status.gyroCalibration())
                                 .arg(status.accCalibration())
                                 .arg(status.magCalibration())
                                 .arg(status.selfTest, 1, 16));
        m_awaitStatus = false;
    }
}

void DevicesPanel::takeRimu() {
    if (!m_rimu) {
        return;
    }
    std::vector<LiveSample> samples;
    for (const devices::LinkBatch& batch : m_rimu->takeBatches()) {
        if (m_awaitStatus) {
            for (const devices::RxChunk& c : batch.chunks) {
                checkBnoStatus(c.bytes);
            }
        }
        const auto* items = batch.itemsAs<devices::RimuLegacyItem>();
        if (items == nullptr) {
            continue;
        }
        for (const devices::RimuLegacyItem& it : *items) {
            if (it.item.kind != cp::RimuStreamItemKind::Sample) {
                continue;
            }
            LiveSample s;
            s.raw = it.item.sample;
            s.t = static_cast<double>(s.raw.index) / m_rateHz;
            s.rxS = static_cast<double>(it.rxNs) * 1e-9;
            samples.push_back(s);
        }
    }
    m_samples += samples.size();
    if (!samples.empty()) {
        emit samplesArrived(samples);
    }
}

devices::LinkStatistics DevicesPanel::rimuStatistics() const {
    return m_rimu ? m_rimu->statistics() : devices::LinkStatistics();
}

void DevicesPanel::updateStatistics() {
    m_sampleRateHz = static_cast<double>(m_samples - m_samplesAtTick) * 1000.0 / m_statsTimer.interval();
    m_samplesAtTick = m_samples;
    const devices::LinkStatistics s = rimuStatistics();
    for (auto& [key, label] : m_stats) {
        if (key == QLatin1String("rate")) {
            label->setText(tr("%1 kB/s").arg(s.rateBytesPerSecond / 1000.0, 0, 'f', 1));
        } else if (key == QLatin1String("samples")) {
            label->setText(tr("%1 Hz").arg(m_sampleRateHz, 0, 'f', 0));
        } else if (key == QLatin1String("frames")) {
            label->setText(QString::number(s.decoder.frames));
        } else if (key == QLatin1String("errors")) {
            label->setText(QString::number(s.decoder.errors));
        } else if (key == QLatin1String("resyncs")) {
            label->setText(QString::number(s.decoder.resyncs));
        } else if (key == QLatin1String("gaps")) {
            label->setText(QString::number(s.decoder.gaps));
        } else if (key == QLatin1String("skipped")) {
            label->setText(QString::number(s.decoder.skippedBytes));
        } else if (key == QLatin1String("losses")) {
            label->setText(QString::number(s.losses));
        }
    }
}

QString DevicesPanel::statisticText(const QString& key) const {
    for (const auto& [k, label] : m_stats) {
        if (k == key) {
            return label->text();
        }
    }
    return {};
}

QString DevicesPanel::bluetoothState() const { return m_btState->text(); }

void DevicesPanel::releasePorts() {
    m_restoreRimu = rimuConnected();
    m_restoreJig = jigConnected();
    stopStream();  // a RIMU still streaming would greet the run's link with a stream it did not ask for
    disconnectRimu();
    disconnectJig();
}

void DevicesPanel::restorePorts() {
    if (m_restoreRimu) {
        connectRimu();
    }
    if (m_restoreJig) {
        connectJig();
    }
    m_restoreRimu = m_restoreJig = false;
}

}  // namespace rimu::gui
