// SPDX-License-Identifier: Apache-2.0
#include "gui/wizards/Wizards.hpp"

#include "gui/wizards/AlignmentWizard.hpp"
#include "gui/wizards/GyroCalibrationWizard.hpp"
#include "gui/wizards/MagCalibrationWizard.hpp"
#include "gui/wizards/OptimisationWizard.hpp"
#include "gui/wizards/TimeSyncWizard.hpp"

namespace rimu::gui {

QWizard* createWizard(WizardKind kind, const WizardContext& ctx, QWidget* parent) {
    switch (kind) {
        case WizardKind::MagCalibration:
            return new MagCalibrationWizard(ctx, parent);
        case WizardKind::GyroCalibration:
            return new GyroCalibrationWizard(ctx, parent);
        case WizardKind::Alignment:
            return new AlignmentWizard(ctx, parent);
        case WizardKind::TimeSync:
            return new TimeSyncWizard(ctx, parent);
        case WizardKind::Optimisation:
            return new OptimisationWizard(ctx, parent);
    }
    return nullptr;
}

}  // namespace rimu::gui
