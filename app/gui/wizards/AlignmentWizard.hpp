// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file AlignmentWizard.hpp
/// The alignment wizard: the 10° step runs of the yaw and the pitch axis (recorded, or the `yaw-steps` and
/// `pitch-steps` templates run live), then `engine::fitAlignmentSet` on each (yaw_compensation.m /
/// pitch_compensation.m): the rest points, the 4th-order fits of the yaw, roll and pitch errors against the jig angle
/// with MATLAB's 95 % prediction bands, and the coefficient table. Finish saves `engine::alignmentToJson`, which
/// `engine::loadAlignmentPolynomials` (and `rimu bench --alignment`) reads.

#include "engine/calib/Alignment.hpp"
#include "gui/wizards/WizardSupport.hpp"
#include "gui/wizards/Wizards.hpp"

#include <QWizard>

#include <array>

class QComboBox;
class QLineEdit;
class QTableWidget;

namespace rimu::gui {

/// @brief The file the alignment of `device` is saved to: `<dir>/<device>.alignment.json`.
QString alignmentPath(const QString& dir, const QString& device);

/// @brief Page 2: the two fits, their plots and table; Finish saves.
class AlignmentResultPage : public ComputePage {
    Q_OBJECT
public:
    AlignmentResultPage(const WizardContext& ctx, SourcePage* source, EvalOptionsWidget* options,
                        QComboBox* pitchProfile, QWidget* parent = nullptr);
    bool validatePage() override;
    /// @brief The yaw set (valid once isDone()).
    const engine::AlignmentSetFit& yawSet() const { return m_yaw; }
    /// @brief The pitch set (valid once isDone()).
    const engine::AlignmentSetFit& pitchSet() const { return m_pitch; }
    /// @brief The file written by Finish (empty before).
    QString savedPath() const { return m_savedPath; }

protected:
    void begin() override;
    void showResults() override;
    bool acceptable() const override;
    void clearResults() override;

private:
    void startSource(int index, std::array<QString, 2> files);
    void compute(const QString& yawFile, const QString& pitchFile);

    WizardContext m_ctx;
    SourcePage* m_source;
    EvalOptionsWidget* m_options;
    QComboBox* m_pitchProfile;
    engine::AlignmentSetFit m_yaw;
    engine::AlignmentSetFit m_pitch;
    QString m_yawFile;
    QString m_pitchFile;
    QString m_savedPath;
    std::array<QCustomPlot*, 6> m_plots{};
    QTableWidget* m_table = nullptr;
    QLabel* m_notes = nullptr;
    QLineEdit* m_device = nullptr;
};

/// @brief The wizard.
class AlignmentWizard : public QWizard {
    Q_OBJECT
public:
    explicit AlignmentWizard(const WizardContext& ctx, QWidget* parent = nullptr);
    /// @brief Page 1 (source 0: the yaw run, source 1: the pitch run).
    SourcePage* sourcePage() const { return m_source; }
    /// @brief The evaluation options of page 1.
    EvalOptionsWidget* options() const { return m_options; }
    /// @brief Page 2.
    AlignmentResultPage* resultPage() const { return m_result; }

private:
    SourcePage* m_source;
    EvalOptionsWidget* m_options;
    AlignmentResultPage* m_result;
};

}  // namespace rimu::gui
