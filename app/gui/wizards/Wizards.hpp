// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Wizards.hpp
/// The entry point of the calibration, alignment, time-synchronisation and optimisation wizards (issue 5
/// "Wizards"): the main window builds a `WizardContext` and opens a wizard by its kind. Each wizard works on a
/// recorded session (one of `sessionFiles` or a file chosen in the wizard) or on a live run of a generated profile.

#include <QMap>
#include <QString>
#include <QStringList>

#include <functional>

class QWizard;
class QWidget;

namespace rimu::gui {

/// @brief What the application gives a wizard.
struct WizardContext {
    /// Recorded sessions offered first (our sessions, lab .mat files, exports), most recent first; may be empty.
    QStringList sessionFiles;
    /// Folder where the calibration wizards save their results (created when missing); empty: the working folder.
    QString calibrationDir;
    /// Called by the optimisation wizard's "Apply to live filters" button with the filter name ("madgwick", ...)
    /// and its parameters by full name ("madgwick.beta" → value, in the filter's units). May be empty (the button
    /// is then disabled).
    std::function<void(const QString& filter, const QMap<QString, double>& params)> applyParameters;
};

/// @brief Which wizard.
enum class WizardKind {
    MagCalibration,   ///< magnetometer ellipsoid calibration with sphere coverage
    GyroCalibration,  ///< gyro bias and gain from a jig speed-step run
    Alignment,        ///< misalignment polynomials from the 10° yaw and pitch step runs
    TimeSync,         ///< lag and the timing of each jig command
    Optimisation,     ///< filter parameter optimisation on training and validation sessions
};

/// @brief Creates a wizard (not shown; the caller calls show() or exec()). The wizard deletes nothing of the
/// context; it copies what it needs.
/// @param kind which wizard
/// @param ctx sessions, calibration folder and the apply callback
/// @param parent parent widget (may be null)
QWizard* createWizard(WizardKind kind, const WizardContext& ctx, QWidget* parent);

}  // namespace rimu::gui
