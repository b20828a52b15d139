// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file GuiSettings.hpp
/// The application's persistent settings (QSettings keys and defaults in one place), the light and dark palettes,
/// and the translations (English source strings, Brazilian Portuguese from :/i18n/rimu_pt_BR.qm).

#include <QString>
#include <QStringList>

class QApplication;
class QCoreApplication;

namespace rimu::gui {

/// Keys of the QSettings entries (organisation "RIMU", application "rimu-workbench").
namespace settingskey {
inline constexpr const char* kLanguage = "ui/language";               ///< "en" or "pt_BR"
inline constexpr const char* kPalette = "ui/palette";                 ///< "light" or "dark"
inline constexpr const char* kGeometry = "ui/geometry";               ///< QMainWindow::saveGeometry()
inline constexpr const char* kState = "ui/state";                     ///< QMainWindow::saveState()
inline constexpr const char* kRimuPort = "devices/rimuPort";          ///< default RIMU port; empty: the simulated lab
inline constexpr const char* kJigPort = "devices/jigPort";            ///< default jig port; empty: the simulated lab
inline constexpr const char* kAction = "devices/action";              ///< default RIMU action code (int)
inline constexpr const char* kSimulatedStream = "devices/simStream";  ///< start streaming on the simulated lab
inline constexpr const char* kSessionsDir = "sessions/directory";     ///< where new sessions are written
inline constexpr const char* kRecent = "sessions/recent";             ///< recent session files, newest first
inline constexpr const char* kCalibrationDir = "calibration/directory";  ///< per-device calibration results
}  // namespace settingskey

/// The two palettes.
enum class PaletteKind { Light, Dark };

/// @brief "light" or "dark".
QString paletteName(PaletteKind kind);
/// @brief The palette of a name (anything but "dark" is light).
PaletteKind paletteFromName(const QString& name);
/// @brief Sets the Fusion style and the palette on the application.
void applyPalette(QApplication& app, PaletteKind kind);

/// @brief Language codes offered in the settings: "en", "pt_BR".
QStringList availableLanguages();
/// @brief Display name of a language code in that language ("English", "Português (Brasil)").
QString languageDisplayName(const QString& code);
/// @brief Installs the translators of `code` (ours and Qt's own) on `app`, replacing earlier ones.
/// @return false when the translation could not be loaded (English needs none and always succeeds)
bool installTranslations(QCoreApplication& app, const QString& code);

/// @brief The sessions directory from the settings, or the default under the user's application data.
QString sessionsDirectory();
/// @brief The calibration directory from the settings, or the default under the user's application data.
QString calibrationDirectory();

/// @brief The recent session files, newest first (at most 10).
QStringList recentSessions();
/// @brief Puts `path` first in the recent sessions.
void addRecentSession(const QString& path);

}  // namespace rimu::gui
