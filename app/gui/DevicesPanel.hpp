// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file DevicesPanel.hpp
/// The devices panel: serial ports (QSerialPortInfo) and Bluetooth devices (QBluetoothDeviceDiscoveryAgent; "no
/// adapter" is a state, not an error), the simulated lab's pseudo-terminals, connect/disconnect of the RIMU and the
/// jig (devices::DeviceLink on worker threads), the RIMU action and duration with start/stop of a stream, live link
/// statistics (rate, frames, errors, resyncs, gaps) and the BNO055 calibration status (action 0xB0).

#include "devices/link/DeviceLink.hpp"
#include "gui/LiveSample.hpp"

#include <QString>
#include <QTimer>
#include <QWidget>

#include <cstdint>
#include <memory>
#include <vector>

class QBluetoothDeviceDiscoveryAgent;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace rimu::gui {

class SimulatedLab;

/// @brief The devices panel.
class DevicesPanel : public QWidget {
    Q_OBJECT
public:
    /// @param sim the simulated lab whose pseudo-terminals are offered (may be null)
    explicit DevicesPanel(SimulatedLab* sim, QWidget* parent = nullptr);
    ~DevicesPanel() override;

    /// @brief Lists the serial ports and the simulated lab again (keeps the current choice when still there).
    void refreshPorts();
    /// @brief Starts a Bluetooth search (or reports that there is no adapter).
    void discoverBluetooth();
    /// @brief Chooses the ports (a tty path, `bt:NAME`, or a simulated pseudo-terminal).
    void setPorts(const QString& rimu, const QString& jig);
    /// @brief The chosen RIMU port.
    QString rimuPort() const;
    /// @brief The chosen jig port.
    QString jigPort() const;
    /// @brief The chosen RIMU action code.
    uint8_t action() const;
    /// @brief Chooses the RIMU action code (a streaming action).
    void setAction(uint8_t action);
    /// @brief The chosen RIMU acquisition time, s.
    int durationS() const;
    /// @brief Chooses the acquisition time, s.
    void setDurationS(int seconds);

    /// @brief Opens the RIMU link with a decoder for the chosen action.
    void connectRimu();
    /// @brief Closes the RIMU link.
    void disconnectRimu();
    /// @brief Opens the jig link.
    void connectJig();
    /// @brief Closes the jig link.
    void disconnectJig();
    /// @brief True when the RIMU link is open (or opening).
    bool rimuConnected() const { return m_rimu != nullptr; }
    /// @brief True when the jig link is open (or opening).
    bool jigConnected() const { return m_jig != nullptr; }
    /// @brief The RIMU link state (Disconnected when there is none).
    devices::LinkState rimuState() const;
    /// @brief The jig link state.
    devices::LinkState jigState() const;
    /// @brief Sends the RIMU the chosen action and duration (connects first if needed).
    void startStream();
    /// @brief Sends the RIMU the stop action.
    void stopStream();
    /// @brief Asks the BNO055 for its calibration status (action 0xB0).
    void queryBnoStatus();
    /// @brief Closes both links so that a lab run can open the ports; returns which were open (restorePorts()).
    void releasePorts();
    /// @brief Reopens the links closed by releasePorts().
    void restorePorts();
    /// @brief The RIMU link's samples per second over the last second.
    double sampleRateHz() const { return m_sampleRateHz; }
    /// @brief The RIMU link's statistics (zero when there is no link).
    devices::LinkStatistics rimuStatistics() const;
    /// @brief Text of the statistics labels (for tests): "frames", "errors", ...
    QString statisticText(const QString& key) const;
    /// @brief The Bluetooth state line.
    QString bluetoothState() const;

signals:
    /// @brief Decoded RIMU samples of a connected link (not of a lab run: that comes through the session).
    void samplesArrived(const std::vector<rimu::gui::LiveSample>& samples);
    /// @brief A link changed state. @param device "rimu" or "jig"
    void linkStateChanged(const QString& device, rimu::devices::LinkState state, const QString& message);
    /// @brief A line for the status bar.
    void statusMessage(const QString& text);

private:
    void takeRimu();
    void updateStatistics();
    void populateActions();
    void checkBnoStatus(const QByteArray& bytes);
    QString portOf(const QComboBox* combo) const;

    SimulatedLab* m_sim;
    QComboBox* m_rimuPort = nullptr;
    QComboBox* m_jigPort = nullptr;
    QComboBox* m_action = nullptr;
    QSpinBox* m_duration = nullptr;
    QPushButton* m_rimuConnect = nullptr;
    QPushButton* m_jigConnect = nullptr;
    QLabel* m_rimuState = nullptr;
    QLabel* m_jigState = nullptr;
    QLabel* m_btState = nullptr;
    QLabel* m_bnoStatus = nullptr;
    std::vector<std::pair<QString, QLabel*>> m_stats;
    std::unique_ptr<devices::DeviceLink> m_rimu;
    std::unique_ptr<devices::DeviceLink> m_jig;
    QBluetoothDeviceDiscoveryAgent* m_bt = nullptr;
    QTimer m_statsTimer;
    uint8_t m_linkAction = 0;  // action the RIMU decoder was made for
    uint64_t m_samples = 0;
    uint64_t m_samplesAtTick = 0;
    double m_sampleRateHz = 0.0;
    double m_rateHz = 100.0;
    bool m_awaitStatus = false;
    QByteArray m_statusBuffer;
    bool m_restoreRimu = false;
    bool m_restoreJig = false;
};

}  // namespace rimu::gui
