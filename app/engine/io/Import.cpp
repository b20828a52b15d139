// SPDX-License-Identifier: Apache-2.0
// loadRecording: the format is decided by the content, never by the file name.
#include "engine/io/Import.hpp"

#include "engine/Errors.hpp"
#include "engine/io/CsvImport.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/MatVariables.hpp"
#include "engine/io/SessionImport.hpp"

#include <QCoreApplication>
#include <QString>
#include <QStringList>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <initializer_list>

namespace rimu::engine {
namespace {

QString q(const std::string& s) { return QString::fromStdString(s); }

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

bool hasAny(detail::MatFile& mat, std::initializer_list<const char*> names) {
    return std::any_of(names.begin(), names.end(), [&mat](const char* n) { return mat.has(n); });
}

/// The first bytes of a file (enough for the MATLAB and HDF5 signatures and a text check).
std::string head(const std::string& path, size_t bytes) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        fail(QCoreApplication::translate("rimu", "%1: cannot be opened").arg(q(path)));
    }
    std::string buf(bytes, '\0');
    in.read(buf.data(), static_cast<std::streamsize>(bytes));
    buf.resize(static_cast<size_t>(in.gcount()));
    return buf;
}

/// Text: no NUL byte and (almost) no control characters other than tab, CR, LF in the first block.
bool looksLikeText(const std::string& h) {
    if (h.empty()) {
        return false;
    }
    size_t control = 0;
    for (char ch : h) {
        const auto c = static_cast<unsigned char>(ch);
        if (c == 0) {
            return false;
        }
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f') {
            ++control;
        }
    }
    return control * 100 <= h.size();
}

Recording loadMat(const std::string& path) {
    std::vector<std::string> names;
    {
        detail::MatFile mat(path);
        names = mat.variableNames();
        if (mat.has(kMatExportMarker)) {
            return importMatExport(path);
        }
        // BROAD first: its variable names are specific, and a file with only some of them is a damaged trial whose
        // importer names the missing variable.
        if (hasAny(mat, {"imu_gyr", "imu_acc", "imu_mag", "opt_quat"})) {
            return importBroadMat(path);
        }
        if (hasAny(mat, {"giro_imu", "acc_imu", "mag_imu", "giro_imu_dps", "acc_imu_g", "mag_imu_gaus", "giro_bno",
                         "acc_bno", "mag_bno", "acc_bno_g", "Q"})) {
            return importLabMat(path);
        }
        if (hasAny(mat, {"Ca", "Cb", "Ca_imu", "Cb_imu"})) {
            fail(QCoreApplication::translate("rimu",
                                             "%1: this is a magnetometer calibration (Ca, Cb), not a "
                                             "recording")
                     .arg(q(path)));
        }
    }
    QStringList shown;
    for (size_t i = 0; i < names.size() && i < 12; ++i) {
        shown << q(names[i]);
    }
    if (names.size() > 12) {
        shown << QStringLiteral("…");
    }
    fail(QCoreApplication::translate("rimu",
                                     "%1: a MATLAB file, but neither a BROAD trial (imu_gyr, imu_acc, imu_mag, "
                                     "opt_quat, movement, sampling_rate), a lab recording (giro_imu, acc_bno, "
                                     "...) nor a RIMU export; its variables: %2")
             .arg(q(path), shown.isEmpty() ? QCoreApplication::translate("rimu", "none") : shown.join(", ")));
}

}  // namespace

Recording loadRecording(const std::string& path) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        if (isCsvExportDirectory(path)) {
            return importCsvExport(path);
        }
        fail(QCoreApplication::translate("rimu", "%1: a directory without a RIMU CSV export (no %2 manifest)")
                 .arg(q(path), QString::fromLatin1(kCsvManifestFile)));
    }
    if (!std::filesystem::exists(path, ec)) {
        fail(QCoreApplication::translate("rimu", "%1: no such file").arg(q(path)));
    }
    if (looksLikeSqlite(path)) {
        return importSession(path);
    }
    const std::string h = head(path, 4096);
    if (detail::looksLikeMatFile(h)) {
        return loadMat(path);
    }
    if (looksLikeText(h)) {
        return importCsv(path);
    }
    fail(QCoreApplication::translate(
             "rimu", "%1: unknown format: neither a MATLAB file (v5 or v7.3) , a RIMU session nor CSV text%2")
             .arg(q(path), h.empty() ? QCoreApplication::translate("rimu", " (the file is empty)") : QString()));
}

}  // namespace rimu::engine
