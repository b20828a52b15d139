// SPDX-License-Identifier: Apache-2.0
#include "gui/SettingsDialog.hpp"

#include "gui/GuiSettings.hpp"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSettings>
#include <QVBoxLayout>

namespace rimu::gui {

SettingsDialog::SettingsDialog(QWidget* parent) : QDialog(parent) {
    setWindowTitle(tr("Settings"));
    QSettings settings;
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    m_language = new QComboBox(this);
    m_language->setObjectName(QStringLiteral("settingsLanguage"));
    for (const QString& code : availableLanguages()) {
        m_language->addItem(languageDisplayName(code), code);
    }
    m_language->setCurrentIndex(
        std::max(0, m_language->findData(settings.value(QLatin1String(settingskey::kLanguage), QStringLiteral("en")))));
    m_palette = new QComboBox(this);
    m_palette->setObjectName(QStringLiteral("settingsPalette"));
    m_palette->addItem(tr("Light"), QStringLiteral("light"));
    m_palette->addItem(tr("Dark"), QStringLiteral("dark"));
    m_palette->setCurrentIndex(std::max(
        0, m_palette->findData(settings.value(QLatin1String(settingskey::kPalette), QStringLiteral("light")))));
    m_rimuPort = new QLineEdit(settings.value(QLatin1String(settingskey::kRimuPort)).toString(), this);
    m_rimuPort->setPlaceholderText(tr("empty: the simulated lab when no hardware is attached"));
    m_jigPort = new QLineEdit(settings.value(QLatin1String(settingskey::kJigPort)).toString(), this);
    m_jigPort->setPlaceholderText(tr("empty: the simulated lab when no hardware is attached"));
    m_sessions = new QLineEdit(sessionsDirectory(), this);
    auto* browse = new QPushButton(tr("…"), this);
    auto* sessionsRow = new QHBoxLayout;
    sessionsRow->addWidget(m_sessions, 1);
    sessionsRow->addWidget(browse);
    m_simStream = new QCheckBox(tr("Stream the simulated RIMU at start-up"), this);
    m_simStream->setChecked(settings.value(QLatin1String(settingskey::kSimulatedStream), true).toBool());
    form->addRow(tr("Language:"), m_language);
    form->addRow(QString(), new QLabel(tr("The language takes effect at the next start."), this));
    form->addRow(tr("Palette:"), m_palette);
    form->addRow(tr("Default RIMU port:"), m_rimuPort);
    form->addRow(tr("Default jig port:"), m_jigPort);
    form->addRow(tr("Sessions folder:"), sessionsRow);
    form->addRow(QString(), m_simStream);
    layout->addLayout(form);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    layout->addWidget(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &SettingsDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &SettingsDialog::reject);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir = QFileDialog::getExistingDirectory(this, tr("Sessions folder"), m_sessions->text());
        if (!dir.isEmpty()) {
            m_sessions->setText(dir);
        }
    });
}

void SettingsDialog::save() {
    QSettings settings;
    const QString language = m_language->currentData().toString();
    const QString palette = m_palette->currentData().toString();
    const bool languageChange = settings.value(QLatin1String(settingskey::kLanguage), QStringLiteral("en")) != language;
    const bool paletteChange = settings.value(QLatin1String(settingskey::kPalette), QStringLiteral("light")) != palette;
    settings.setValue(QLatin1String(settingskey::kLanguage), language);
    settings.setValue(QLatin1String(settingskey::kPalette), palette);
    settings.setValue(QLatin1String(settingskey::kRimuPort), m_rimuPort->text().trimmed());
    settings.setValue(QLatin1String(settingskey::kJigPort), m_jigPort->text().trimmed());
    settings.setValue(QLatin1String(settingskey::kSessionsDir), m_sessions->text().trimmed());
    settings.setValue(QLatin1String(settingskey::kSimulatedStream), m_simStream->isChecked());
    if (paletteChange) {
        emit paletteChanged(palette);
    }
    if (languageChange) {
        emit languageChanged(language);
    }
}

void SettingsDialog::accept() {
    save();
    QDialog::accept();
}

}  // namespace rimu::gui
