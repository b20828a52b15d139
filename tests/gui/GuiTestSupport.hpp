// SPDX-License-Identifier: Apache-2.0
#pragma once
// Helpers of the GUI tests: settings in a temporary INI file (never the user's), a temporary sessions folder, and the
// simulated stream at start-up switched off unless a test wants it.
#include "gui/GuiSettings.hpp"

#include <QCoreApplication>
#include <QSettings>
#include <QString>
#include <QTemporaryDir>

#include <memory>

namespace rimu::test {

/// Redirects QSettings to a fresh temporary folder for the lifetime of the object.
class TemporarySettings {
public:
    explicit TemporarySettings(bool simulatedStream = false) {
        QCoreApplication::setOrganizationName(QStringLiteral("RIMU-test"));
        QCoreApplication::setApplicationName(QStringLiteral("rimu-workbench-test"));
        QSettings::setDefaultFormat(QSettings::IniFormat);
        QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, m_dir.path());
        QSettings settings;
        settings.clear();
        settings.setValue(QLatin1String(gui::settingskey::kSessionsDir), m_dir.filePath(QStringLiteral("sessions")));
        settings.setValue(QLatin1String(gui::settingskey::kSimulatedStream), simulatedStream);
        settings.sync();
    }
    /// The temporary folder (settings file and sessions).
    QString path() const { return m_dir.path(); }
    /// The sessions folder the application writes to.
    QString sessions() const { return m_dir.filePath(QStringLiteral("sessions")); }

private:
    QTemporaryDir m_dir;
};

}  // namespace rimu::test
