// SPDX-License-Identifier: Apache-2.0
#include "gui/GuiSettings.hpp"

#include <QApplication>
#include <QDir>
#include <QLibraryInfo>
#include <QPalette>
#include <QSettings>
#include <QStandardPaths>
#include <QStyle>
#include <QStyleFactory>
#include <QTranslator>

#include <memory>

namespace rimu::gui {

namespace {

constexpr int kMaxRecent = 10;

// The translators live as long as the application; replacing them removes the old ones first.
std::unique_ptr<QTranslator>& appTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}
std::unique_ptr<QTranslator>& qtTranslator() {
    static std::unique_ptr<QTranslator> t;
    return t;
}

QString dataDirectory(const char* key, const QString& leaf) {
    const QString configured = QSettings().value(QLatin1String(key)).toString();
    if (!configured.isEmpty()) {
        return configured;
    }
    return QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation) + QLatin1Char('/') + leaf;
}

}  // namespace

QString paletteName(PaletteKind kind) {
    return kind == PaletteKind::Dark ? QStringLiteral("dark") : QStringLiteral("light");
}

PaletteKind paletteFromName(const QString& name) {
    return name == QLatin1String("dark") ? PaletteKind::Dark : PaletteKind::Light;
}

void applyPalette(QApplication& app, PaletteKind kind) {
    QApplication::setStyle(QStyleFactory::create(QStringLiteral("Fusion")));
    if (kind == PaletteKind::Light) {
        app.setPalette(QApplication::style()->standardPalette());
        return;
    }
    QPalette p;
    const QColor window(45, 45, 48);
    const QColor base(30, 30, 32);
    const QColor text(225, 225, 225);
    const QColor disabled(120, 120, 120);
    const QColor highlight(42, 130, 218);
    p.setColor(QPalette::Window, window);
    p.setColor(QPalette::WindowText, text);
    p.setColor(QPalette::Base, base);
    p.setColor(QPalette::AlternateBase, window);
    p.setColor(QPalette::ToolTipBase, window);
    p.setColor(QPalette::ToolTipText, text);
    p.setColor(QPalette::PlaceholderText, disabled);
    p.setColor(QPalette::Text, text);
    p.setColor(QPalette::Button, window);
    p.setColor(QPalette::ButtonText, text);
    p.setColor(QPalette::BrightText, Qt::red);
    p.setColor(QPalette::Link, highlight);
    p.setColor(QPalette::Highlight, highlight);
    p.setColor(QPalette::HighlightedText, Qt::black);
    p.setColor(QPalette::Disabled, QPalette::Text, disabled);
    p.setColor(QPalette::Disabled, QPalette::ButtonText, disabled);
    p.setColor(QPalette::Disabled, QPalette::WindowText, disabled);
    app.setPalette(p);
}

QStringList availableLanguages() { return {QStringLiteral("en"), QStringLiteral("pt_BR")}; }

QString languageDisplayName(const QString& code) {
    if (code == QLatin1String("pt_BR")) {
        return QStringLiteral("Português (Brasil)");
    }
    return QStringLiteral("English");
}

bool installTranslations(QCoreApplication& app, const QString& code) {
    for (auto* holder : {&appTranslator(), &qtTranslator()}) {
        if (*holder) {
            QCoreApplication::removeTranslator(holder->get());
            holder->reset();
        }
    }
    (void)app;
    if (code.isEmpty() || code == QLatin1String("en")) {
        return true;
    }
    auto ours = std::make_unique<QTranslator>();
    if (!ours->load(QStringLiteral(":/i18n/rimu_%1.qm").arg(code))) {
        return false;
    }
    QCoreApplication::installTranslator(ours.get());
    appTranslator() = std::move(ours);
    // Qt's own strings (standard buttons, file dialogs) when the system has them; not an error otherwise.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QStringLiteral("qtbase_%1").arg(code), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        qtTranslator() = std::move(qt);
    }
    return true;
}

QString sessionsDirectory() { return dataDirectory(settingskey::kSessionsDir, QStringLiteral("sessions")); }

QString calibrationDirectory() { return dataDirectory(settingskey::kCalibrationDir, QStringLiteral("calibration")); }

QStringList recentSessions() { return QSettings().value(QLatin1String(settingskey::kRecent)).toStringList(); }

void addRecentSession(const QString& path) {
    QStringList list = recentSessions();
    const QString abs = QDir::cleanPath(QDir().absoluteFilePath(path));
    list.removeAll(abs);
    list.prepend(abs);
    while (list.size() > kMaxRecent) {
        list.removeLast();
    }
    QSettings().setValue(QLatin1String(settingskey::kRecent), list);
}

}  // namespace rimu::gui
