// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file GyroCalibrationWizard.hpp
/// The gyro calibration wizard: a jig speed-step run (recorded, or the `gyro-steps` template run live), then
/// `engine::fitGyroSpeedSteps`: the bias at rest, the gain of the driven axis, the windows used and the per-axis
/// line fits, shown as a table and as the fit plot (mean reading against commanded speed). Finish saves the result
/// per device as the JSON of `rimu calibrate gyro --json`.

#include "engine/calib/GyroFit.hpp"
#include "gui/wizards/WizardSupport.hpp"
#include "gui/wizards/Wizards.hpp"

#include <QJsonObject>
#include <QWizard>

#include <string>

class QComboBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace rimu::gui {

/// @brief The gyro stream: `sensor` "lsm6ds33" or "bno055", or empty for the first of the LSM6DS33, a single IMU's
/// gyro and the BNO055 (as `rimu calibrate gyro`).
/// @return the stream name; empty with `error` set when there is none
std::string gyroStreamFor(const engine::Recording& recording, const QString& sensor, QString* error);

/// @brief The JSON of `rimu calibrate gyro --json` plus "device": bias, gain, their intervals, fits, windows …
QJsonObject gyroCalibrationJson(const engine::GyroFitResult& fit, const QString& file, const QString& device);

/// @brief The file a gyro calibration of `device` is saved to: `<dir>/<device>.gyro.json`.
QString gyroCalibrationPath(const QString& dir, const QString& device);

/// @brief Page 2 of the gyro wizard: the fit, its table and plot; Finish saves.
class GyroResultPage : public ComputePage {
    Q_OBJECT
public:
    GyroResultPage(const WizardContext& ctx, SourcePage* source, QComboBox* sensor, QWidget* parent = nullptr);
    bool validatePage() override;
    /// @brief The fit (valid once isDone()).
    const engine::GyroFitResult& result() const { return m_fit; }
    /// @brief The file written by Finish (empty before).
    QString savedPath() const { return m_savedPath; }

protected:
    void begin() override;
    void showResults() override;
    bool acceptable() const override;
    void clearResults() override;

private:
    void compute(const QString& file);

    WizardContext m_ctx;
    SourcePage* m_source;
    QComboBox* m_sensor;
    engine::GyroFitResult m_fit;
    QString m_file;
    QString m_savedPath;
    QLabel* m_bias = nullptr;
    QLabel* m_gain = nullptr;
    QLabel* m_axis = nullptr;
    QLabel* m_timing = nullptr;
    QLabel* m_ramp = nullptr;
    QLabel* m_warnings = nullptr;
    QTableWidget* m_fits = nullptr;
    QTableWidget* m_windows = nullptr;
    QCustomPlot* m_plot = nullptr;
    QLineEdit* m_device = nullptr;
};

/// @brief The wizard.
class GyroCalibrationWizard : public QWizard {
    Q_OBJECT
public:
    explicit GyroCalibrationWizard(const WizardContext& ctx, QWidget* parent = nullptr);
    /// @brief Page 1.
    SourcePage* sourcePage() const { return m_source; }
    /// @brief Page 2.
    GyroResultPage* resultPage() const { return m_result; }

private:
    SourcePage* m_source;
    GyroResultPage* m_result;
};

}  // namespace rimu::gui
