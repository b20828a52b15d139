// SPDX-License-Identifier: Apache-2.0
#include "engine/io/Export.hpp"

#include "engine/Errors.hpp"
#include "engine/io/CsvImport.hpp"
#include "engine/io/MatVariables.hpp"

#include <QCoreApplication>
#include <QFileInfo>
#include <QString>
#include <QTemporaryFile>

#include <matio.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <utility>

namespace fs = std::filesystem;

namespace rimu::engine {
namespace {

using detail::MatFile;
using detail::MatMatrix;
using detail::MatVarPtr;

QString q(const std::string& s) { return QString::fromStdString(s); }

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

constexpr const char* kCsvFormat = "rimu-csv";
constexpr const char* kMatFormat = "rimu-mat";
constexpr int kFormatVersion = 1;

const char* kindName(RecordingKind k) {
    switch (k) {
        case RecordingKind::JigRun:
            return "jig_run";
        case RecordingKind::Optical:
            return "optical";
        case RecordingKind::Free:
            return "free";
    }
    return "free";
}

const char* scalingName(LabScaling s) {
    switch (s) {
        case LabScaling::None:
            return "none";
        case LabScaling::JigRun:
            return "jig_run";
        case LabScaling::AquireBno4:
            return "aquire_bno4";
    }
    return "none";
}

RecordingKind kindFromName(const std::string& s, const std::string& file) {
    for (RecordingKind k : {RecordingKind::JigRun, RecordingKind::Optical, RecordingKind::Free}) {
        if (s == kindName(k)) {
            return k;
        }
    }
    fail(QCoreApplication::translate("rimu", "%1: unknown recording kind '%2'").arg(q(file), q(s)));
}

LabScaling scalingFromName(const std::string& s, const std::string& file) {
    for (LabScaling k : {LabScaling::None, LabScaling::JigRun, LabScaling::AquireBno4}) {
        if (s == scalingName(k)) {
            return k;
        }
    }
    fail(QCoreApplication::translate("rimu", "%1: unknown lab scaling '%2'").arg(q(file), q(s)));
}

void requireExportable(const Recording& r, const std::string& target) {
    if (const auto err = checkConsistency(r)) {
        fail(QCoreApplication::translate("rimu", "%1: cannot export an inconsistent recording: %2")
                 .arg(q(target), q(*err)));
    }
}

// ------------------------------------------------------------------------------------------------------------------
// Text formatting
// ------------------------------------------------------------------------------------------------------------------

/// 17 significant digits in the C locale (what "%.17g" gives, whatever the process locale): parses back exactly.
std::string num(double v) {
    if (std::isnan(v)) {
        return "NaN";
    }
    if (std::isinf(v)) {
        return v > 0 ? "Inf" : "-Inf";
    }
    char buf[40];
    const auto res = std::to_chars(buf, buf + sizeof(buf), v, std::chars_format::general, 17);
    return std::string(buf, res.ptr);
}

/// A CSV field, quoted when it could be misread (separators, quotes, line breaks, outer blanks, a leading '#').
std::string field(const std::string& s) {
    const bool needs = s.find_first_of(",;\t\"\r\n") != std::string::npos ||
                       (!s.empty() && (s.front() == ' ' || s.back() == ' ' || s.front() == '#'));
    if (!needs) {
        return s;
    }
    std::string out = "\"";
    for (char c : s) {
        out += c;
        if (c == '"') {
            out += '"';
        }
    }
    out += '"';
    return out;
}

std::string withUnit(const char* name, const std::string& unit) {
    return unit.empty() ? std::string(name) : std::string(name) + " [" + unit + "]";
}

/// A file name for a stream key: the key itself where it is portable, otherwise with '_' for the other characters.
std::string fileStem(const std::string& key) {
    std::string s;
    for (char c : key) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '.' ||
                        c == '_' || c == '-';
        s += ok ? c : '_';
    }
    if (s.empty() || s.front() == '.') {
        s = "stream" + s;
    }
    return s;
}

// ------------------------------------------------------------------------------------------------------------------
// All-or-nothing file set
// ------------------------------------------------------------------------------------------------------------------

/// Files written under temporary names next to their targets; `commit` renames them all, the destructor removes
/// whatever was not committed.
class PendingFiles {
public:
    explicit PendingFiles(fs::path directory) : m_dir(std::move(directory)) {}
    ~PendingFiles() {
        for (const auto& p : m_files) {
            std::error_code ec;
            fs::remove(p.temp, ec);
        }
    }
    PendingFiles(const PendingFiles&) = delete;
    PendingFiles& operator=(const PendingFiles&) = delete;

    /// A new temporary file for `finalName`; returns its path (the caller writes it).
    fs::path reserve(const std::string& finalName) {
        // Refuse now what the final rename would refuse, before anything is replaced.
        std::error_code ec;
        const fs::path target = m_dir / finalName;
        if (fs::exists(target, ec) && !fs::is_regular_file(target, ec)) {
            fail(QCoreApplication::translate("rimu", "%1: exists and is not a regular file, not replaced")
                     .arg(q(target.string())));
        }
        QTemporaryFile tmp(QString::fromStdString((m_dir / ("." + finalName + ".XXXXXX")).string()));
        tmp.setAutoRemove(false);
        if (!tmp.open()) {
            fail(QCoreApplication::translate("rimu", "%1: cannot create a file there (%2)")
                     .arg(q((m_dir / finalName).string()), tmp.errorString()));
        }
        fs::path temp = tmp.fileName().toStdString();
        tmp.close();
        m_files.push_back(Entry{temp, m_dir / finalName});
        return temp;
    }

    void writeText(const std::string& finalName, const std::string& content) {
        const fs::path temp = reserve(finalName);
        QFile f(QString::fromStdString(temp.string()));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            f.write(content.data(), static_cast<qint64>(content.size())) != static_cast<qint64>(content.size()) ||
            !f.flush()) {
            fail(QCoreApplication::translate("rimu", "%1: cannot be written (%2)")
                     .arg(q((m_dir / finalName).string()), f.errorString()));
        }
        f.close();
    }

    /// Renames every file into place, in the order reserved.
    std::vector<std::string> commit() {
        std::vector<std::string> written;
        for (auto& p : m_files) {
            std::error_code ec;
            fs::rename(p.temp, p.target, ec);
            if (ec) {
                fail(QCoreApplication::translate("rimu", "%1: cannot be written (%2)")
                         .arg(q(p.target.string()), q(ec.message())));
            }
            p.temp.clear();
            written.push_back(p.target.string());
        }
        m_files.clear();
        return written;
    }

private:
    struct Entry {
        fs::path temp;
        fs::path target;
    };
    fs::path m_dir;
    std::vector<Entry> m_files;
};

// ------------------------------------------------------------------------------------------------------------------
// CSV writer
// ------------------------------------------------------------------------------------------------------------------

std::string streamCsv(const Recording& r, const Stream3& s) {
    std::string out = "t [s]," + field(withUnit("x", s.unit)) + "," + field(withUnit("y", s.unit)) + "," +
                      field(withUnit("z", s.unit));
    const bool raw = !s.raw.empty();
    const bool valid = !s.valid.empty();
    if (raw) {
        out += ",raw_x [counts],raw_y [counts],raw_z [counts]";
    }
    if (valid) {
        out += ",valid";
    }
    out += '\n';
    for (size_t k = 0; k < r.size(); ++k) {
        const Vec3& v = s.values[k];
        out += num(r.time[k]) + "," + num(v.x) + "," + num(v.y) + "," + num(v.z);
        if (raw) {
            out += "," + num(s.raw[k].x) + "," + num(s.raw[k].y) + "," + num(s.raw[k].z);
        }
        if (valid) {
            out += s.valid[k] != 0 ? ",1" : ",0";
        }
        out += '\n';
    }
    return out;
}

std::string quatCsv(const Recording& r, const std::vector<Quat>& qs) {
    std::string out = "t [s],w,x,y,z\n";
    for (size_t k = 0; k < qs.size(); ++k) {
        out +=
            num(r.time[k]) + "," + num(qs[k].w) + "," + num(qs[k].x) + "," + num(qs[k].y) + "," + num(qs[k].z) + "\n";
    }
    return out;
}

void manifestRow(std::string& out, const std::string& entry, const std::string& name, const std::string& value) {
    out += field(entry) + "," + field(name) + "," + field(value) + "\n";
}

}  // namespace

std::vector<std::string> exportCsv(const Recording& r, const std::string& directory) {
    requireExportable(r, directory);
    if (r.size() == 0) {
        fail(QCoreApplication::translate("rimu", "%1: the recording has no samples, nothing to export")
                 .arg(q(directory)));
    }
    const fs::path dir(directory);
    std::error_code ec;
    if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
        fail(QCoreApplication::translate("rimu", "%1: exists and is not a directory").arg(q(directory)));
    }
    const bool created = !fs::exists(dir, ec);
    if (created && !fs::create_directories(dir, ec)) {
        fail(QCoreApplication::translate("rimu", "%1: cannot create the directory (%2)")
                 .arg(q(directory), q(ec.message())));
    }
    try {
        PendingFiles files(dir);
        std::string manifest = "entry,name,value\n";
        manifestRow(manifest, "format", kCsvFormat, std::to_string(kFormatVersion));
        manifestRow(manifest, "recording", "name", r.name);
        manifestRow(manifest, "recording", "path", r.path);
        manifestRow(manifest, "recording", "kind", kindName(r.kind));
        manifestRow(manifest, "recording", "lab_scaling", scalingName(r.labScaling));
        manifestRow(manifest, "recording", "rate_hz", num(r.rateHz));
        manifestRow(manifest, "recording", "samples", std::to_string(r.size()));
        manifestRow(manifest, "recording", "jig", r.jig ? "1" : "0");

        std::set<std::string> used = {"recording", "reference",    "bno055.quat", "temperature",
                                      "movement",  "jig_commands", "jig_replies", "jig_reference"};
        for (const auto& [key, s] : r.streams) {
            std::string stem = fileStem(key);
            for (int i = 2; used.count(stem) != 0; ++i) {
                stem = fileStem(key) + "_" + std::to_string(i);
            }
            used.insert(stem);
            files.writeText(stem + ".csv", streamCsv(r, s));
            manifestRow(manifest, "stream", key, stem + ".csv");
            manifestRow(manifest, "stream_rate_hz", key, num(s.rateHz));
        }
        if (!r.reference.empty()) {
            files.writeText("reference.csv", quatCsv(r, r.reference));
            manifestRow(manifest, "data", "reference", "reference.csv");
        }
        if (!r.bnoQuat.empty()) {
            files.writeText("bno055.quat.csv", quatCsv(r, r.bnoQuat));
            manifestRow(manifest, "data", "bno_quat", "bno055.quat.csv");
        }
        if (!r.temperature.empty()) {
            std::string out = "t [s],temperature [degC]\n";
            for (size_t k = 0; k < r.size(); ++k) {
                out += num(r.time[k]) + "," + num(r.temperature[k]) + "\n";
            }
            files.writeText("temperature.csv", out);
            manifestRow(manifest, "data", "temperature", "temperature.csv");
        }
        if (!r.movement.empty()) {
            std::string out = "t [s],movement\n";
            for (size_t k = 0; k < r.size(); ++k) {
                out += num(r.time[k]) + (r.movement[k] != 0 ? ",1\n" : ",0\n");
            }
            files.writeText("movement.csv", out);
            manifestRow(manifest, "data", "movement", "movement.csv");
        }
        if (r.jig) {
            const JigData& j = *r.jig;
            if (!j.commands.empty()) {
                std::string out = "base_speed [deg/s],base_steps,top_speed [deg/s],top_steps\n";
                for (const auto& c : j.commands) {
                    out += std::to_string(c.base.speed) + "," + std::to_string(c.base.steps) + "," +
                           std::to_string(c.top.speed) + "," + std::to_string(c.top.steps) + "\n";
                }
                files.writeText("jig_commands.csv", out);
                manifestRow(manifest, "data", "jig_commands", "jig_commands.csv");
            }
            if (!j.replyTimes.empty()) {
                std::string out = "t [s]\n";
                for (double t : j.replyTimes) {
                    out += num(t) + "\n";
                }
                files.writeText("jig_replies.csv", out);
                manifestRow(manifest, "data", "jig_replies", "jig_replies.csv");
            }
            if (!j.storedTime.empty()) {
                if (j.storedBase.size() != j.storedTime.size() || j.storedTop.size() != j.storedTime.size()) {
                    fail(QCoreApplication::translate("rimu",
                                                     "%1: cannot export: the stored jig reference has %2 "
                                                     "times but %3 base and %4 top angles")
                             .arg(q(directory))
                             .arg(j.storedTime.size())
                             .arg(j.storedBase.size())
                             .arg(j.storedTop.size()));
                }
                std::string out = "t [s],base [deg],top [deg]\n";
                for (size_t k = 0; k < j.storedTime.size(); ++k) {
                    out += num(j.storedTime[k]) + "," + num(j.storedBase[k]) + "," + num(j.storedTop[k]) + "\n";
                }
                files.writeText("jig_reference.csv", out);
                manifestRow(manifest, "data", "jig_reference", "jig_reference.csv");
            }
        }
        for (const auto& [key, value] : r.metadata) {
            manifestRow(manifest, "meta", key, value);
        }
        // The manifest goes last: an old one is removed first, so an interrupted export never looks complete.
        files.writeText(kCsvManifestFile, manifest);
        fs::remove(dir / kCsvManifestFile, ec);
        return files.commit();
    } catch (...) {
        if (created) {
            fs::remove(dir, ec);  // only succeeds when empty, i.e. nothing of ours or anyone else's is in it
        }
        throw;
    }
}

// ------------------------------------------------------------------------------------------------------------------
// CSV reader
// ------------------------------------------------------------------------------------------------------------------

namespace {

struct CsvFile {
    std::string path;
    CsvTable table;
};

CsvFile readCsv(const fs::path& dir, const std::string& name) {
    if (name.empty() || name.find('/') != std::string::npos || name.find('\\') != std::string::npos || name == "." ||
        name == "..") {
        fail(QCoreApplication::translate("rimu", "%1: the manifest names an invalid file '%2'")
                 .arg(q((dir / kCsvManifestFile).string()), q(name)));
    }
    CsvFile f;
    f.path = (dir / name).string();
    f.table = parseCsv(readTextFile(f.path), f.path);
    return f;
}

double number(const CsvFile& f, size_t row, size_t col) {
    double v = 0.0;
    if (!parseCsvNumber(f.table.rows[row][col], false, v)) {
        fail(QCoreApplication::translate("rimu", "%1: line %2, column %3: '%4' is not a number")
                 .arg(q(f.path))
                 .arg(f.table.rowLines[row])
                 .arg(col + 1)
                 .arg(q(f.table.rows[row][col])));
    }
    return v;
}

/// Splits "x [deg/s]" into its name and unit.
std::pair<std::string, std::string> nameAndUnit(const std::string& h) {
    const size_t open = h.find(" [");
    if (open != std::string::npos && !h.empty() && h.back() == ']') {
        return {h.substr(0, open), h.substr(open + 2, h.size() - open - 3)};
    }
    return {h, std::string()};
}

void expectColumns(const CsvFile& f, const std::vector<std::string>& names) {
    bool ok = f.table.header.size() == names.size();
    for (size_t i = 0; ok && i < names.size(); ++i) {
        ok = nameAndUnit(f.table.header[i]).first == names[i];
    }
    if (!ok) {
        std::string want;
        for (const auto& n : names) {
            want += (want.empty() ? "" : ",") + n;
        }
        fail(QCoreApplication::translate("rimu", "%1: line %2: unexpected header, expected the columns %3")
                 .arg(q(f.path))
                 .arg(f.table.headerLine)
                 .arg(q(want)));
    }
}

/// Checks the file's sample count and its time column (column 0) against the recording's time.
void checkTime(const CsvFile& f, Recording& r, size_t samples) {
    if (f.table.rows.size() != samples) {
        fail(QCoreApplication::translate("rimu", "%1: %2 samples, the manifest says %3")
                 .arg(q(f.path))
                 .arg(f.table.rows.size())
                 .arg(samples));
    }
    const bool first = r.time.empty();
    if (first) {
        r.time.resize(samples);
    }
    for (size_t k = 0; k < samples; ++k) {
        const double t = number(f, k, 0);
        if (first) {
            r.time[k] = t;
        } else if (!(t == r.time[k])) {
            fail(QCoreApplication::translate("rimu", "%1: line %2: time %3 differs from the other files' %4")
                     .arg(q(f.path))
                     .arg(f.table.rowLines[k])
                     .arg(q(num(t)), q(num(r.time[k]))));
        }
    }
}

uint8_t flag(const CsvFile& f, size_t row, size_t col) {
    const double v = number(f, row, col);
    if (v != 0.0 && v != 1.0) {
        fail(QCoreApplication::translate("rimu", "%1: line %2, column %3: expected 0 or 1, found '%4'")
                 .arg(q(f.path))
                 .arg(f.table.rowLines[row])
                 .arg(col + 1)
                 .arg(q(f.table.rows[row][col])));
    }
    return v == 1.0 ? 1 : 0;
}

std::vector<Quat> readQuats(const CsvFile& f, Recording& r, size_t samples) {
    expectColumns(f, {"t", "w", "x", "y", "z"});
    checkTime(f, r, samples);
    std::vector<Quat> out(samples);
    for (size_t k = 0; k < samples; ++k) {
        out[k] = Quat{number(f, k, 1), number(f, k, 2), number(f, k, 3), number(f, k, 4)};
    }
    return out;
}

double manifestNumber(const std::string& text, const std::string& file, const std::string& what) {
    double v = 0.0;
    if (!parseCsvNumber(text, false, v)) {
        fail(QCoreApplication::translate("rimu", "%1: %2 '%3' is not a number").arg(q(file), q(what), q(text)));
    }
    return v;
}

template <typename Int>
Int integerIn(const CsvFile& f, size_t row, size_t col) {
    const double v = number(f, row, col);
    if (!(v == std::floor(v)) || v < static_cast<double>(std::numeric_limits<Int>::min()) ||
        v > static_cast<double>(std::numeric_limits<Int>::max())) {
        fail(QCoreApplication::translate("rimu", "%1: line %2, column %3: '%4' is not a valid integer here")
                 .arg(q(f.path))
                 .arg(f.table.rowLines[row])
                 .arg(col + 1)
                 .arg(q(f.table.rows[row][col])));
    }
    return static_cast<Int>(v);
}

}  // namespace

bool isCsvExportDirectory(const std::string& directory) {
    std::error_code ec;
    const fs::path manifest = fs::path(directory) / kCsvManifestFile;
    if (!fs::is_regular_file(manifest, ec)) {
        return false;
    }
    try {
        const CsvTable t = parseCsv(readTextFile(manifest.string()), manifest.string());
        return !t.rows.empty() && t.rows[0].size() == 3 && t.rows[0][0] == "format" && t.rows[0][1] == kCsvFormat;
    } catch (const InputError&) {
        return false;
    }
}

Recording importCsvExport(const std::string& directory) {
    const fs::path dir(directory);
    const std::string manifestPath = (dir / kCsvManifestFile).string();
    std::error_code ec;
    if (!fs::is_regular_file(manifestPath, ec)) {
        fail(QCoreApplication::translate("rimu", "%1: no %2 here, so this is not a complete CSV export")
                 .arg(q(directory), QString::fromLatin1(kCsvManifestFile)));
    }
    const CsvTable manifest = parseCsv(readTextFile(manifestPath), manifestPath);
    if (manifest.header != std::vector<std::string>{"entry", "name", "value"}) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: not a RIMU export manifest (header 'entry,name,value' "
                                         "expected)")
                 .arg(q(manifestPath)));
    }
    const auto& rows = manifest.rows;
    if (rows.empty() || rows[0][0] != "format" || rows[0][1] != kCsvFormat) {
        fail(QCoreApplication::translate("rimu", "%1: the first entry must be 'format,%2,%3'")
                 .arg(q(manifestPath), QString::fromLatin1(kCsvFormat))
                 .arg(kFormatVersion));
    }
    if (rows[0][2] != std::to_string(kFormatVersion)) {
        fail(QCoreApplication::translate("rimu", "%1: format version %2 is not supported (this version reads %3)")
                 .arg(q(manifestPath), q(rows[0][2]))
                 .arg(kFormatVersion));
    }

    Recording r;
    std::optional<size_t> samples;
    bool jig = false;
    std::vector<std::pair<std::string, std::string>> streamFiles;  // key, file (manifest order)
    std::map<std::string, double> streamRates;
    std::map<std::string, std::string> dataFiles;
    for (size_t i = 1; i < rows.size(); ++i) {
        const std::string& entry = rows[i][0];
        const std::string& name = rows[i][1];
        const std::string& value = rows[i][2];
        if (entry == "recording") {
            if (name == "name") {
                r.name = value;
            } else if (name == "path") {
                r.path = value;
            } else if (name == "kind") {
                r.kind = kindFromName(value, manifestPath);
            } else if (name == "lab_scaling") {
                r.labScaling = scalingFromName(value, manifestPath);
            } else if (name == "rate_hz") {
                r.rateHz = manifestNumber(value, manifestPath, "rate_hz");
            } else if (name == "samples") {
                const double n = manifestNumber(value, manifestPath, "samples");
                if (!(n >= 1.0) || n != std::floor(n) || n > 1e12) {
                    fail(QCoreApplication::translate("rimu", "%1: invalid sample count '%2'")
                             .arg(q(manifestPath), q(value)));
                }
                samples = static_cast<size_t>(n);
            } else if (name == "jig") {
                jig = value == "1";
            }
        } else if (entry == "stream") {
            streamFiles.emplace_back(name, value);
        } else if (entry == "stream_rate_hz") {
            streamRates[name] = manifestNumber(value, manifestPath, "stream_rate_hz");
        } else if (entry == "data") {
            dataFiles[name] = value;
        } else if (entry == "meta") {
            r.metadata[name] = value;
        } else {
            fail(QCoreApplication::translate("rimu", "%1: line %2: unknown entry '%3'")
                     .arg(q(manifestPath))
                     .arg(manifest.rowLines[i])
                     .arg(q(entry)));
        }
    }
    if (!samples) {
        fail(QCoreApplication::translate("rimu", "%1: the sample count (recording,samples) is missing")
                 .arg(q(manifestPath)));
    }
    const size_t n = *samples;

    for (const auto& [key, file] : streamFiles) {
        const CsvFile f = readCsv(dir, file);
        const auto& h = f.table.header;
        const size_t cols = h.size();
        const bool raw = cols >= 7 && nameAndUnit(h[4]).first == "raw_x";
        const bool valid = !h.empty() && h.back() == "valid";
        std::vector<std::string> expect = {"t", "x", "y", "z"};
        if (raw) {
            expect.insert(expect.end(), {"raw_x", "raw_y", "raw_z"});
        }
        if (valid) {
            expect.emplace_back("valid");
        }
        expectColumns(f, expect);
        checkTime(f, r, n);
        Stream3 s;
        s.unit = nameAndUnit(h[1]).second;
        const auto rate = streamRates.find(key);
        s.rateHz = rate == streamRates.end() ? r.rateHz : rate->second;
        s.values.resize(n);
        for (size_t k = 0; k < n; ++k) {
            s.values[k] = Vec3{number(f, k, 1), number(f, k, 2), number(f, k, 3)};
        }
        if (raw) {
            s.raw.resize(n);
            for (size_t k = 0; k < n; ++k) {
                s.raw[k] = Vec3{number(f, k, 4), number(f, k, 5), number(f, k, 6)};
            }
        }
        if (valid) {
            s.valid.resize(n);
            for (size_t k = 0; k < n; ++k) {
                s.valid[k] = flag(f, k, cols - 1);
            }
        }
        r.streams[key] = std::move(s);
    }
    if (const auto it = dataFiles.find("reference"); it != dataFiles.end()) {
        r.reference = readQuats(readCsv(dir, it->second), r, n);
    }
    if (const auto it = dataFiles.find("bno_quat"); it != dataFiles.end()) {
        r.bnoQuat = readQuats(readCsv(dir, it->second), r, n);
    }
    if (const auto it = dataFiles.find("temperature"); it != dataFiles.end()) {
        const CsvFile f = readCsv(dir, it->second);
        expectColumns(f, {"t", "temperature"});
        checkTime(f, r, n);
        r.temperature.resize(n);
        for (size_t k = 0; k < n; ++k) {
            r.temperature[k] = number(f, k, 1);
        }
    }
    if (const auto it = dataFiles.find("movement"); it != dataFiles.end()) {
        const CsvFile f = readCsv(dir, it->second);
        expectColumns(f, {"t", "movement"});
        checkTime(f, r, n);
        r.movement.resize(n);
        for (size_t k = 0; k < n; ++k) {
            r.movement[k] = flag(f, k, 1);
        }
    }
    if (r.time.empty()) {
        fail(QCoreApplication::translate("rimu", "%1: the export lists no file with samples").arg(q(manifestPath)));
    }
    if (jig) {
        JigData j;
        if (const auto it = dataFiles.find("jig_commands"); it != dataFiles.end()) {
            const CsvFile f = readCsv(dir, it->second);
            expectColumns(f, {"base_speed", "base_steps", "top_speed", "top_steps"});
            for (size_t k = 0; k < f.table.rows.size(); ++k) {
                core::motion::JigCommand c;
                c.base.speed = integerIn<int16_t>(f, k, 0);
                c.base.steps = integerIn<uint16_t>(f, k, 1);
                c.top.speed = integerIn<int16_t>(f, k, 2);
                c.top.steps = integerIn<uint16_t>(f, k, 3);
                j.commands.push_back(c);
            }
        }
        if (const auto it = dataFiles.find("jig_replies"); it != dataFiles.end()) {
            const CsvFile f = readCsv(dir, it->second);
            expectColumns(f, {"t"});
            for (size_t k = 0; k < f.table.rows.size(); ++k) {
                j.replyTimes.push_back(number(f, k, 0));
            }
        }
        if (const auto it = dataFiles.find("jig_reference"); it != dataFiles.end()) {
            const CsvFile f = readCsv(dir, it->second);
            expectColumns(f, {"t", "base", "top"});
            for (size_t k = 0; k < f.table.rows.size(); ++k) {
                j.storedTime.push_back(number(f, k, 0));
                j.storedBase.push_back(number(f, k, 1));
                j.storedTop.push_back(number(f, k, 2));
            }
        }
        r.jig = std::move(j);
    }
    if (const auto err = checkConsistency(r)) {
        fail(QCoreApplication::translate("rimu", "%1: %2").arg(q(directory), q(*err)));
    }
    return r;
}

// ------------------------------------------------------------------------------------------------------------------
// MATLAB writer
// ------------------------------------------------------------------------------------------------------------------

namespace {

/// Builders of libmatio variables; each returns an owned variable (names may be null for struct fields/cells).
matvar_t* matDouble(const char* name, size_t rows, size_t cols, const std::vector<double>& columnMajor) {
    size_t dims[2] = {rows, cols};
    return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims,
                         columnMajor.empty() ? nullptr : const_cast<double*>(columnMajor.data()), 0);
}

matvar_t* matScalar(const char* name, double v) { return matDouble(name, 1, 1, std::vector<double>{v}); }

matvar_t* matLogical(const char* name, const std::vector<uint8_t>& flags) {
    size_t dims[2] = {flags.size(), 1};
    std::vector<uint8_t> data(flags.size());
    for (size_t i = 0; i < flags.size(); ++i) {
        data[i] = flags[i] != 0 ? 1 : 0;
    }
    return Mat_VarCreate(name, MAT_C_UINT8, MAT_T_UINT8, 2, dims, data.empty() ? nullptr : data.data(), MAT_F_LOGICAL);
}

/// Text as UTF-16 (MATLAB's own char encoding; one element per code unit, so any text survives).
matvar_t* matText(const char* name, const std::string& text) {
    const QString s = QString::fromStdString(text);
    std::vector<uint16_t> units(static_cast<size_t>(s.size()));
    for (qsizetype i = 0; i < s.size(); ++i) {
        units[static_cast<size_t>(i)] = s.at(i).unicode();
    }
    size_t dims[2] = {1, units.size()};
    return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.empty() ? nullptr : units.data(), 0);
}

std::vector<double> columnMajor(const std::vector<Vec3>& v) {
    const size_t n = v.size();
    std::vector<double> out(3 * n);
    for (size_t k = 0; k < n; ++k) {
        out[k] = v[k].x;
        out[n + k] = v[k].y;
        out[2 * n + k] = v[k].z;
    }
    return out;
}

std::vector<double> columnMajor(const std::vector<Quat>& v) {
    const size_t n = v.size();
    std::vector<double> out(4 * n);
    for (size_t k = 0; k < n; ++k) {
        out[k] = v[k].w;
        out[n + k] = v[k].x;
        out[2 * n + k] = v[k].y;
        out[3 * n + k] = v[k].z;
    }
    return out;
}

/// A 1×1 struct variable with the given fields (ownership of the field variables passes to the struct).
class StructBuilder {
public:
    void add(const std::string& field, matvar_t* value) {
        m_names.push_back(field);
        m_values.push_back(value);
    }
    ~StructBuilder() {
        for (matvar_t* v : m_values) {
            Mat_VarFree(v);
        }
    }
    StructBuilder() = default;
    StructBuilder(const StructBuilder&) = delete;
    StructBuilder& operator=(const StructBuilder&) = delete;

    matvar_t* build(const std::string& name) {
        std::vector<const char*> fields;
        for (const auto& n : m_names) {
            fields.push_back(n.c_str());
        }
        fields.push_back(nullptr);  // libmatio counts the names up to a null
        size_t dims[2] = {1, 1};
        matvar_t* s = Mat_VarCreateStruct2(name.c_str(), 2, dims, fields.data());
        if (s == nullptr) {
            return nullptr;
        }
        for (size_t i = 0; i < m_values.size(); ++i) {
            Mat_VarSetStructFieldByName(s, m_names[i].c_str(), 0, m_values[i]);
            m_values[i] = nullptr;
        }
        return s;
    }

private:
    std::vector<std::string> m_names;
    std::vector<matvar_t*> m_values;
};

/// A MATLAB identifier for a stream key: letters, digits and '_', starting with a letter, at most 63 characters.
std::string matName(const std::string& key) {
    std::string s;
    for (char c : key) {
        const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
        s += ok ? c : '_';
    }
    if (s.empty() || !((s[0] >= 'a' && s[0] <= 'z') || (s[0] >= 'A' && s[0] <= 'Z'))) {
        s = "s_" + s;
    }
    return s.substr(0, 56);  // room for a "_N" suffix within MATLAB's 63
}

void writeVar(mat_t* mat, matvar_t* var, const std::string& path, const std::string& name) {
    MatVarPtr owned(var);
    if (var == nullptr || Mat_VarWrite(mat, var, MAT_COMPRESSION_ZLIB) != 0) {
        fail(QCoreApplication::translate("rimu", "%1: cannot write variable %2").arg(q(path), q(name)));
    }
}

}  // namespace

void exportMat(const Recording& r, const std::string& path) {
    requireExportable(r, path);
    const fs::path target(path);
    const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) {
        fail(QCoreApplication::translate("rimu", "%1: the directory %2 does not exist").arg(q(path), q(dir.string())));
    }
    PendingFiles files(dir);
    const fs::path temp = files.reserve(target.filename().string());
    {
        mat_t* mat = Mat_CreateVer(temp.string().c_str(), nullptr, MAT_FT_MAT5);
        if (mat == nullptr) {
            fail(QCoreApplication::translate("rimu", "%1: cannot be created").arg(q(path)));
        }
        struct Closer {
            mat_t* m;
            ~Closer() { Mat_Close(m); }
        } closer{mat};

        const size_t n = r.size();
        {
            StructBuilder s;
            s.add("name", matText(nullptr, r.name));
            s.add("path", matText(nullptr, r.path));
            s.add("kind", matText(nullptr, kindName(r.kind)));
            s.add("lab_scaling", matText(nullptr, scalingName(r.labScaling)));
            s.add("rate_hz", matScalar(nullptr, r.rateHz));
            s.add("t", matDouble(nullptr, n, 1, r.time));
            writeVar(mat, s.build("recording"), path, "recording");
        }
        std::set<std::string> used = {kMatExportMarker, "recording", "reference", "bno_quat",
                                      "temperature",    "movement",  "jig",       "metadata"};
        for (const auto& [key, st] : r.streams) {
            std::string name = matName(key);
            for (int i = 2; used.count(name) != 0; ++i) {
                name = matName(key) + "_" + std::to_string(i);
            }
            used.insert(name);
            StructBuilder s;
            s.add("stream", matText(nullptr, key));
            s.add("unit", matText(nullptr, st.unit));
            s.add("rate_hz", matScalar(nullptr, st.rateHz));
            s.add("t", matDouble(nullptr, n, 1, r.time));
            s.add("values", matDouble(nullptr, n, 3, columnMajor(st.values)));
            if (!st.raw.empty()) {
                s.add("raw", matDouble(nullptr, n, 3, columnMajor(st.raw)));
            }
            if (!st.valid.empty()) {
                s.add("valid", matLogical(nullptr, st.valid));
            }
            writeVar(mat, s.build(name), path, name);
        }
        if (!r.reference.empty()) {
            writeVar(mat, matDouble("reference", n, 4, columnMajor(r.reference)), path, "reference");
        }
        if (!r.bnoQuat.empty()) {
            writeVar(mat, matDouble("bno_quat", n, 4, columnMajor(r.bnoQuat)), path, "bno_quat");
        }
        if (!r.temperature.empty()) {
            writeVar(mat, matDouble("temperature", n, 1, r.temperature), path, "temperature");
        }
        if (!r.movement.empty()) {
            writeVar(mat, matLogical("movement", r.movement), path, "movement");
        }
        if (r.jig) {
            const JigData& j = *r.jig;
            const size_t c = j.commands.size();
            std::vector<double> cmds(4 * c);
            for (size_t k = 0; k < c; ++k) {
                cmds[k] = j.commands[k].base.speed;
                cmds[c + k] = j.commands[k].base.steps;
                cmds[2 * c + k] = j.commands[k].top.speed;
                cmds[3 * c + k] = j.commands[k].top.steps;
            }
            StructBuilder s;
            s.add("commands", matDouble(nullptr, c, 4, cmds));
            s.add("reply_times", matDouble(nullptr, j.replyTimes.size(), 1, j.replyTimes));
            s.add("t", matDouble(nullptr, j.storedTime.size(), 1, j.storedTime));
            s.add("base", matDouble(nullptr, j.storedBase.size(), 1, j.storedBase));
            s.add("top", matDouble(nullptr, j.storedTop.size(), 1, j.storedTop));
            writeVar(mat, s.build("jig"), path, "jig");
        }
        if (!r.metadata.empty()) {
            const size_t m = r.metadata.size();
            std::vector<matvar_t*> cells(2 * m, nullptr);
            size_t i = 0;
            for (const auto& [key, value] : r.metadata) {
                cells[i] = matText(nullptr, key);
                cells[m + i] = matText(nullptr, value);
                ++i;
            }
            size_t dims[2] = {m, 2};
            matvar_t* cell = Mat_VarCreate("metadata", MAT_C_CELL, MAT_T_CELL, 2, dims, cells.data(), 0);
            if (cell == nullptr) {
                for (matvar_t* v : cells) {
                    Mat_VarFree(v);
                }
            }
            writeVar(mat, cell, path, "metadata");
        }
        // The marker goes last: a file cut off between two variables is then not taken for a complete export.
        writeVar(mat, matText(kMatExportMarker, std::string(kMatFormat) + " " + std::to_string(kFormatVersion)), path,
                 kMatExportMarker);
    }
    files.commit();
}

// ------------------------------------------------------------------------------------------------------------------
// MATLAB reader
// ------------------------------------------------------------------------------------------------------------------

namespace {

const matvar_t* structField(const matvar_t* s, const char* field, const std::string& file, const std::string& var,
                            bool required = true) {
    matvar_t* f = Mat_VarGetStructFieldByName(const_cast<matvar_t*>(s), field, 0);
    if (f == nullptr && required) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 lacks the field %3")
                 .arg(q(file), q(var), QString::fromLatin1(field)));
    }
    return f;
}

std::vector<double> vectorOf(const MatMatrix& m, size_t n, const std::string& file, const std::string& what) {
    if (m.size() != n || (m.rows != n && m.cols != n && n != 0)) {
        fail(QCoreApplication::translate("rimu", "%1: %2 must have %3 values, it is %4")
                 .arg(q(file), q(what))
                 .arg(n)
                 .arg(q(m.shape())));
    }
    return m.data;
}

MatMatrix matrixOf(const matvar_t* v, size_t rows, size_t cols, const std::string& file, const std::string& what) {
    MatMatrix m = detail::toMatrix(v, file, what);
    if (m.rows != rows || m.cols != cols) {
        fail(QCoreApplication::translate("rimu", "%1: %2 must be %3×%4, it is %5")
                 .arg(q(file), q(what))
                 .arg(rows)
                 .arg(cols)
                 .arg(q(m.shape())));
    }
    return m;
}

std::vector<uint8_t> flagsOf(const MatMatrix& m, size_t n, const std::string& file, const std::string& what) {
    const std::vector<double> d = vectorOf(m, n, file, what);
    std::vector<uint8_t> out(n);
    for (size_t k = 0; k < n; ++k) {
        if (d[k] != 0.0 && d[k] != 1.0) {
            fail(QCoreApplication::translate("rimu", "%1: %2 must hold 0 or 1, element %3 is %4")
                     .arg(q(file), q(what))
                     .arg(k + 1)
                     .arg(d[k]));
        }
        out[k] = d[k] == 1.0 ? 1 : 0;
    }
    return out;
}

std::vector<Vec3> vec3Rows(const MatMatrix& m) {
    std::vector<Vec3> out(m.rows);
    for (size_t k = 0; k < m.rows; ++k) {
        out[k] = Vec3{m.at(k, 0), m.at(k, 1), m.at(k, 2)};
    }
    return out;
}

std::vector<Quat> quatRows(const MatMatrix& m) {
    std::vector<Quat> out(m.rows);
    for (size_t k = 0; k < m.rows; ++k) {
        out[k] = Quat{m.at(k, 0), m.at(k, 1), m.at(k, 2), m.at(k, 3)};
    }
    return out;
}

double scalarOf(const matvar_t* v, const std::string& file, const std::string& what) {
    const MatMatrix m = detail::toMatrix(v, file, what);
    if (m.size() != 1) {
        fail(QCoreApplication::translate("rimu", "%1: %2 must be a scalar, it is %3")
                 .arg(q(file), q(what), q(m.shape())));
    }
    return m.data[0];
}

}  // namespace

Recording importMatExport(const std::string& path) {
    MatFile mat(path);
    const std::optional<std::string> marker = mat.text(kMatExportMarker);
    const std::string expected = std::string(kMatFormat) + " " + std::to_string(kFormatVersion);
    if (!marker || *marker != expected) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 must read '%3' (found '%4')")
                 .arg(q(path), QString::fromLatin1(kMatExportMarker), q(expected), q(marker.value_or(""))));
    }
    Recording r;
    MatVarPtr rec(mat.readVariable("recording"));
    if (!rec || rec.get()->class_type != MAT_C_STRUCT) {
        fail(QCoreApplication::translate("rimu", "%1: variable recording is missing or not a struct").arg(q(path)));
    }
    r.name = detail::toText(structField(rec.get(), "name", path, "recording"), path, "recording.name");
    // The exporter stores the path it exported from; the recording read here comes from `path` (Export.hpp).
    (void)detail::toText(structField(rec.get(), "path", path, "recording"), path, "recording.path");
    r.path = path;
    r.kind =
        kindFromName(detail::toText(structField(rec.get(), "kind", path, "recording"), path, "recording.kind"), path);
    r.labScaling = scalingFromName(
        detail::toText(structField(rec.get(), "lab_scaling", path, "recording"), path, "recording.lab_scaling"), path);
    r.rateHz = scalarOf(structField(rec.get(), "rate_hz", path, "recording"), path, "recording.rate_hz");
    {
        const MatMatrix t = detail::toMatrix(structField(rec.get(), "t", path, "recording"), path, "recording.t");
        if (t.cols != 1 && t.size() != 0) {
            fail(QCoreApplication::translate("rimu", "%1: recording.t must be N×1, it is %2")
                     .arg(q(path), q(t.shape())));
        }
        r.time = t.data;
    }
    const size_t n = r.time.size();

    for (const std::string& var : mat.variableNames()) {
        if (var == kMatExportMarker || var == "recording") {
            continue;
        }
        if (var == "reference" || var == "bno_quat") {
            const MatMatrix m = *mat.numeric(var);
            if (m.rows != n || m.cols != 4) {
                fail(QCoreApplication::translate("rimu", "%1: variable %2 must be %3×4, it is %4")
                         .arg(q(path), q(var))
                         .arg(n)
                         .arg(q(m.shape())));
            }
            (var == "reference" ? r.reference : r.bnoQuat) = quatRows(m);
        } else if (var == "temperature") {
            r.temperature = vectorOf(*mat.numeric(var), n, path, var);
        } else if (var == "movement") {
            r.movement = flagsOf(*mat.numeric(var), n, path, var);
        } else if (var == "metadata") {
            MatVarPtr cell(mat.readVariable(var));
            if (cell.get()->class_type != MAT_C_CELL || cell.get()->rank != 2 || cell.get()->dims[1] != 2) {
                fail(QCoreApplication::translate("rimu", "%1: variable metadata must be an n×2 cell array")
                         .arg(q(path)));
            }
            const size_t m = cell.get()->dims[0];
            for (size_t i = 0; i < m; ++i) {
                const matvar_t* k = Mat_VarGetCell(cell.get(), static_cast<int>(i));
                const matvar_t* v = Mat_VarGetCell(cell.get(), static_cast<int>(m + i));
                r.metadata[detail::toText(k, path, "metadata")] = detail::toText(v, path, "metadata");
            }
        } else if (var == "jig") {
            MatVarPtr s(mat.readVariable(var));
            if (s.get()->class_type != MAT_C_STRUCT) {
                fail(QCoreApplication::translate("rimu", "%1: variable jig must be a struct").arg(q(path)));
            }
            JigData j;
            const MatMatrix cmds = detail::toMatrix(structField(s.get(), "commands", path, var), path, "jig.commands");
            if (cmds.size() != 0 && cmds.cols != 4) {
                fail(QCoreApplication::translate("rimu", "%1: jig.commands must be n×4, it is %2")
                         .arg(q(path), q(cmds.shape())));
            }
            for (size_t k = 0; k < cmds.rows && cmds.size() != 0; ++k) {
                core::motion::JigCommand c;
                const double v[4] = {cmds.at(k, 0), cmds.at(k, 1), cmds.at(k, 2), cmds.at(k, 3)};
                const bool ok = v[0] == std::floor(v[0]) && v[2] == std::floor(v[2]) && v[1] == std::floor(v[1]) &&
                                v[3] == std::floor(v[3]) && std::fabs(v[0]) <= 32767 && std::fabs(v[2]) <= 32767 &&
                                v[1] >= 0 && v[1] <= 65535 && v[3] >= 0 && v[3] <= 65535;
                if (!ok) {
                    fail(QCoreApplication::translate("rimu", "%1: jig.commands row %2 is not a valid wire command")
                             .arg(q(path))
                             .arg(k + 1));
                }
                c.base.speed = static_cast<int16_t>(v[0]);
                c.base.steps = static_cast<uint16_t>(v[1]);
                c.top.speed = static_cast<int16_t>(v[2]);
                c.top.steps = static_cast<uint16_t>(v[3]);
                j.commands.push_back(c);
            }
            j.replyTimes =
                detail::toMatrix(structField(s.get(), "reply_times", path, var), path, "jig.reply_times").data;
            j.storedTime = detail::toMatrix(structField(s.get(), "t", path, var), path, "jig.t").data;
            j.storedBase = detail::toMatrix(structField(s.get(), "base", path, var), path, "jig.base").data;
            j.storedTop = detail::toMatrix(structField(s.get(), "top", path, var), path, "jig.top").data;
            r.jig = std::move(j);
        } else {
            MatVarPtr s(mat.readVariable(var));
            if (s.get()->class_type != MAT_C_STRUCT || structField(s.get(), "stream", path, var, false) == nullptr) {
                continue;  // not ours (a user may add variables); ignored
            }
            const std::string key = detail::toText(structField(s.get(), "stream", path, var), path, var + ".stream");
            Stream3 st;
            st.unit = detail::toText(structField(s.get(), "unit", path, var), path, var + ".unit");
            st.rateHz = scalarOf(structField(s.get(), "rate_hz", path, var), path, var + ".rate_hz");
            st.values = vec3Rows(matrixOf(structField(s.get(), "values", path, var), n, 3, path, var + ".values"));
            if (const matvar_t* raw = structField(s.get(), "raw", path, var, false)) {
                st.raw = vec3Rows(matrixOf(raw, n, 3, path, var + ".raw"));
            }
            if (const matvar_t* valid = structField(s.get(), "valid", path, var, false)) {
                st.valid = flagsOf(detail::toMatrix(valid, path, var + ".valid"), n, path, var + ".valid");
            }
            r.streams[key] = std::move(st);
        }
    }
    if (const auto err = checkConsistency(r)) {
        fail(QCoreApplication::translate("rimu", "%1: %2").arg(q(path), q(*err)));
    }
    return r;
}

}  // namespace rimu::engine
