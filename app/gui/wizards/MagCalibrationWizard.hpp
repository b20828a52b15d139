// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file MagCalibrationWizard.hpp
/// The magnetometer calibration wizard (MotionCal's idea on the engine's ellipsoid fit): a recorded session or a
/// live rotation profile on the jig, then the fit (`engine::fitMagCalibration`) with the coverage of the sphere of
/// equal-area regions drawn as a latitude/longitude map, the residual, the largest gap and the field norm before and
/// after. Finish is enabled only when coverage and fit pass `MagAcceptance`; it saves the calibration per device as
/// the JSON of `rimu calibrate mag --json`, which `engine::loadMagCalibration` reads.

#include "engine/calib/MagFit.hpp"
#include "gui/wizards/WizardSupport.hpp"
#include "gui/wizards/Wizards.hpp"

#include <QJsonObject>
#include <QStringList>
#include <QWizard>

#include <string>
#include <vector>

class QComboBox;
class QCPColorMap;
class QLabel;
class QLineEdit;

namespace rimu::gui {

/// @brief When a magnetometer calibration is good enough to save.
struct MagAcceptance {
    double minCoverage = 0.8;  ///< share of the equal-area regions holding a sample, 0…1. Default 0.8
    double maxGapDeg = 40.0;   ///< largest cap of the sphere without a sample, °. Default 40
    /// RMS of |m_cal| − 1 (unit sphere). Default 0.05: the lab's own LIS3MDL calibration run fits to 0.042
    double maxResidual = 0.05;
};

/// @brief The reasons a fit fails `acceptance` (translated, one sentence each); empty when it passes.
/// @param fit the fit
/// @param acceptance thresholds
QStringList magAcceptanceProblems(const engine::MagFitResult& fit, const MagAcceptance& acceptance);

/// @brief The stream a magnetometer calibration uses: `sensor` "lis3mdl" or "bno055", or empty for the first of
/// the LIS3MDL, a single IMU's magnetometer and the BNO055 that the recording has (as `rimu calibrate mag`).
/// @return the stream name; empty with `error` set when there is none
std::string magStreamFor(const engine::Recording& recording, const QString& sensor, QString* error);

/// @brief The JSON `rimu calibrate mag --json` writes, plus "device": Ca (3×3, rows), Cb, residual, coverage …
/// @param fit the fit
/// @param file the recording's file name
/// @param stream the stream fitted
/// @param unit its unit
/// @param device the device id
QJsonObject magCalibrationJson(const engine::MagFitResult& fit, const QString& file, const std::string& stream,
                               const std::string& unit, const QString& device);

/// @brief The file a calibration of `device` is saved to: `<dir>/<device>.mag.json`.
QString magCalibrationPath(const QString& dir, const QString& device);

/// @brief The profile of a live magnetometer run: the top turns in 20° steps through a full circle, the base
/// turns a full circle (alternating direction) at every step, so the field sweeps the whole sphere (≈ 50 s).
devices::MotionProfile magRotationProfile();

/// @brief What the result page computed.
struct MagWizardResult {
    engine::MagFitResult fit;
    QString file;                ///< recording
    std::string stream;          ///< stream fitted
    std::string unit;            ///< its unit
    std::vector<double> time;    ///< sample times of the fitted samples, s
    std::vector<double> before;  ///< |m|, in the stream's unit
    std::vector<double> after;   ///< |Ca·m + Cb|
};

/// @brief Page 1: where the data come from and which magnetometer.
class MagSourcePage : public QWizardPage {
    Q_OBJECT
public:
    MagSourcePage(const WizardContext& ctx, QWidget* parent = nullptr);
    bool isComplete() const override;
    /// @brief The source selector.
    SourceSelector* source() const { return m_source; }
    /// @brief "" (automatic), "lis3mdl" or "bno055".
    QString sensor() const;

private:
    SourceSelector* m_source = nullptr;
    QComboBox* m_sensor = nullptr;
    QLabel* m_problem = nullptr;
};

/// @brief Page 2: the fit, coverage, residual and norms; device id and acceptance; Finish saves.
class MagResultPage : public ComputePage {
    Q_OBJECT
public:
    MagResultPage(const WizardContext& ctx, MagSourcePage* source, QWidget* parent = nullptr);
    bool validatePage() override;
    /// @brief The result (valid once isDone()).
    const MagWizardResult& result() const { return m_result; }
    /// @brief The thresholds; changing them re-evaluates Finish.
    void setAcceptance(const MagAcceptance& acceptance);
    /// @brief The thresholds in use.
    const MagAcceptance& acceptance() const { return m_acceptance; }
    /// @brief The file written by the last successful Finish (empty before).
    QString savedPath() const { return m_savedPath; }

protected:
    void begin() override;
    void showResults() override;
    bool acceptable() const override;
    void clearResults() override;

private:
    void compute(const QString& file);
    void updateAcceptance();

    WizardContext m_ctx;
    MagSourcePage* m_sourcePage;
    MagAcceptance m_acceptance;
    MagWizardResult m_result;
    QString m_savedPath;
    QLabel* m_coverage = nullptr;
    QLabel* m_gap = nullptr;
    QLabel* m_residual = nullptr;
    QLabel* m_samples = nullptr;
    QLabel* m_matrix = nullptr;
    QLabel* m_verdict = nullptr;
    QLabel* m_target = nullptr;
    QLineEdit* m_device = nullptr;
    QCustomPlot* m_map = nullptr;
    QCPColorMap* m_colorMap = nullptr;
    QCustomPlot* m_before = nullptr;
    QCustomPlot* m_norms = nullptr;
};

/// @brief The wizard.
class MagCalibrationWizard : public QWizard {
    Q_OBJECT
public:
    /// @param ctx sessions and calibration folder
    /// @param parent parent widget
    explicit MagCalibrationWizard(const WizardContext& ctx, QWidget* parent = nullptr);
    /// @brief Page 1.
    MagSourcePage* sourcePage() const { return m_source; }
    /// @brief Page 2.
    MagResultPage* resultPage() const { return m_result; }

private:
    MagSourcePage* m_source;
    MagResultPage* m_result;
};

}  // namespace rimu::gui
