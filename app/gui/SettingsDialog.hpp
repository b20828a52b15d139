// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file SettingsDialog.hpp
/// The settings dialog: language (English, Português (Brasil); takes effect at the next start), palette (light,
/// dark; at once), default ports (empty: the simulated lab), the sessions folder, streaming on the simulated lab.

#include <QDialog>

class QCheckBox;
class QComboBox;
class QLineEdit;

namespace rimu::gui {

/// @brief The settings dialog; accept() writes QSettings.
class SettingsDialog : public QDialog {
    Q_OBJECT
public:
    explicit SettingsDialog(QWidget* parent = nullptr);

    /// @brief Writes the settings (also done by accept()).
    void save();
    /// @brief The language combo (for tests).
    QComboBox* languageBox() const { return m_language; }
    /// @brief The palette combo (for tests).
    QComboBox* paletteBox() const { return m_palette; }

    void accept() override;

signals:
    /// @brief The palette setting changed (the main window applies it).
    void paletteChanged(const QString& name);
    /// @brief The language setting changed (effective at the next start).
    void languageChanged(const QString& code);

private:
    QComboBox* m_language = nullptr;
    QComboBox* m_palette = nullptr;
    QLineEdit* m_rimuPort = nullptr;
    QLineEdit* m_jigPort = nullptr;
    QLineEdit* m_sessions = nullptr;
    QCheckBox* m_simStream = nullptr;
};

}  // namespace rimu::gui
