// SPDX-License-Identifier: Apache-2.0
// The lab's MATLAB v5 workspace files (reference-hardware.md §2.3, §3.1) and the calibration inputs of the evaluation
// (LIS3MDL ellipsoid matrices, alignment polynomials). Built from app/engine/eval/sources.cmake: the evaluation owner
// maintains this importer, the io owner the other formats.
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"
#include "engine/io/LegacyScaling.hpp"
#include "engine/io/MatVariables.hpp"

#include "rimu/core/motion/JigCommand.hpp"

#include <QByteArray>
#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <matio.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rimu::engine {
namespace {

QString tr(const char* text) { return QCoreApplication::translate("rimu", text); }

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

QString q(const std::string& s) { return QString::fromStdString(s); }

/// A numeric variable as doubles, column-major as MATLAB stores it.
struct Array {
    size_t rows = 0;
    size_t cols = 0;
    std::vector<double> data;
    double at(size_t r, size_t c) const { return data[c * rows + r]; }
    size_t size() const { return data.size(); }
    bool isVector() const { return rows == 1 || cols == 1; }
};

/// What `Mat_VarReadNextInfo` tells about a variable without reading its data.
struct VarInfo {
    matio_classes cls = MAT_C_EMPTY;
    std::vector<size_t> dims;
    bool complex = false;
};

template <typename T>
void convert(const void* src, size_t n, std::vector<double>& out) {
    const T* p = static_cast<const T*>(src);
    out.resize(n);
    for (size_t i = 0; i < n; ++i) {
        out[i] = static_cast<double>(p[i]);
    }
}

/// A MATLAB v5 file is a 128-byte header and a sequence of top-level elements. libmatio stops listing variables at a
/// damaged element without saying so (a truncated file would look like a shorter workspace), imports damaged
/// compressed data, and allocates whatever a damaged size field declares: the io area's structural check walks the
/// elements first and names the problem. v7.3 files are HDF5; the HDF5 library reports their damage.
std::map<std::string, uint64_t> checkV5Structure(const std::string& path) {
    switch (detail::matHeaderVersion(path)) {
        case 0x0100:
            return detail::checkV5File(path);
        case 0x0200:
            return {};  // v7.3: HDF5
        default:
            // libmatio would try anything else as a header-less v4 file (an empty or missing file included)
            if (!QFileInfo::exists(q(path))) {
                fail(tr("%1: cannot be read as a MATLAB .mat file (missing, unreadable or not a MAT-file)")
                         .arg(q(path)));
            }
            fail(tr("%1: not a MATLAB v5 or v7.3 file").arg(q(path)));
    }
}

/// Read-only view of a MATLAB file: the variable list first (so that absent and non-numeric variables are told
/// apart without touching their data), then numeric variables on demand.
class MatFile {
public:
    explicit MatFile(const std::string& path) : m_path(path) {
        m_payloads = checkV5Structure(path);
        m_mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
        if (m_mat == nullptr) {
            fail(tr("%1: cannot be read as a MATLAB .mat file (missing, unreadable or not a MAT-file)").arg(q(path)));
        }
        while (matvar_t* v = Mat_VarReadNextInfo(m_mat)) {
            if (v->name != nullptr && v->name[0] != '\0') {
                VarInfo info;
                info.cls = v->class_type;
                info.complex = v->isComplex != 0;
                for (int i = 0; i < v->rank; ++i) {
                    info.dims.push_back(v->dims[i]);
                }
                m_vars.emplace(v->name, info);
            }
            Mat_VarFree(v);
        }
    }
    ~MatFile() {
        if (m_mat != nullptr) {
            Mat_Close(m_mat);
        }
    }
    MatFile(const MatFile&) = delete;
    MatFile& operator=(const MatFile&) = delete;

    const std::string& path() const { return m_path; }
    bool has(const std::string& name) const { return m_vars.count(name) != 0; }
    size_t variableCount() const { return m_vars.size(); }

    /// The numeric variable `name` (any real numeric or logical class, 2-D), nullopt when absent; throws when it
    /// exists but is not a real numeric matrix or cannot be read (truncated file).
    std::optional<Array> numeric(const std::string& name) const {
        const auto it = m_vars.find(name);
        if (it == m_vars.end()) {
            return std::nullopt;
        }
        const VarInfo& info = it->second;
        if (!isNumericClass(info.cls) || info.complex) {
            fail(tr("%1: variable '%2' must be a real numeric array (it is %3)")
                     .arg(q(m_path), q(name), className(info.cls, info.complex)));
        }
        if (info.dims.size() != 2) {
            fail(tr("%1: variable '%2' must be a 2-D array (it has %3 dimensions)")
                     .arg(q(m_path), q(name))
                     .arg(info.dims.size()));
        }
        requirePlausibleSize(name, info, static_cast<uint64_t>(Mat_SizeOfClass(info.cls)) * (info.complex ? 2 : 1));
        std::unique_ptr<matvar_t, void (*)(matvar_t*)> v(Mat_VarRead(m_mat, name.c_str()), &Mat_VarFree);
        if (!v || v->rank != 2) {
            fail(tr("%1: variable '%2' cannot be read (the file is truncated or corrupt)").arg(q(m_path), q(name)));
        }
        Array a;
        a.rows = v->dims[0];
        a.cols = v->dims[1];
        const size_t n = a.rows * a.cols;
        if (n > 0 && v->data == nullptr) {
            fail(tr("%1: variable '%2' cannot be read (the file is truncated or corrupt)").arg(q(m_path), q(name)));
        }
        if (n > 0 && v->nbytes < n * static_cast<size_t>(Mat_SizeOfClass(v->class_type))) {
            fail(
                tr("%1: variable '%2' holds fewer values than its size says (truncated file)").arg(q(m_path), q(name)));
        }
        switch (v->class_type) {
            case MAT_C_DOUBLE:
                convert<double>(v->data, n, a.data);
                break;
            case MAT_C_SINGLE:
                convert<float>(v->data, n, a.data);
                break;
            case MAT_C_INT8:
                convert<int8_t>(v->data, n, a.data);
                break;
            case MAT_C_UINT8:
                convert<uint8_t>(v->data, n, a.data);
                break;
            case MAT_C_INT16:
                convert<int16_t>(v->data, n, a.data);
                break;
            case MAT_C_UINT16:
                convert<uint16_t>(v->data, n, a.data);
                break;
            case MAT_C_INT32:
                convert<int32_t>(v->data, n, a.data);
                break;
            case MAT_C_UINT32:
                convert<uint32_t>(v->data, n, a.data);
                break;
            case MAT_C_INT64:
                convert<int64_t>(v->data, n, a.data);
                break;
            case MAT_C_UINT64:
                convert<uint64_t>(v->data, n, a.data);
                break;
            default:
                fail(tr("%1: variable '%2' must be a real numeric array").arg(q(m_path), q(name)));
        }
        return a;
    }

    /// A char variable as text, nullopt when absent or not char.
    std::optional<std::string> text(const std::string& name) const {
        const auto it = m_vars.find(name);
        if (it == m_vars.end() || it->second.cls != MAT_C_CHAR || it->second.dims.size() != 2) {
            return std::nullopt;
        }
        requirePlausibleSize(name, it->second, 2);
        std::unique_ptr<matvar_t, void (*)(matvar_t*)> v(Mat_VarRead(m_mat, name.c_str()), &Mat_VarFree);
        if (!v || v->data == nullptr || v->rank != 2) {
            return std::nullopt;
        }
        const size_t n = v->dims[0] * v->dims[1];
        std::string out;
        if (v->data_type == MAT_T_UINT8 || v->data_type == MAT_T_UTF8) {
            const auto* p = static_cast<const char*>(v->data);
            out.assign(p, p + std::min(n, v->nbytes));
        } else if (v->data_type == MAT_T_UINT16 || v->data_type == MAT_T_UTF16) {
            const auto* p = static_cast<const uint16_t*>(v->data);
            const size_t count = std::min(n, v->nbytes / 2);
            QString s;
            for (size_t i = 0; i < count; ++i) {
                s.append(QChar(p[i]));
            }
            out = s.toStdString();
        }
        return out;
    }

    /// A scalar numeric variable, nullopt when absent; throws when it is not a finite scalar.
    std::optional<double> scalar(const std::string& name) const {
        const auto a = numeric(name);
        if (!a) {
            return std::nullopt;
        }
        if (a->size() != 1 || !std::isfinite(a->data[0])) {
            fail(tr("%1: variable '%2' must be a finite scalar").arg(q(m_path), q(name)));
        }
        return a->data[0];
    }

private:
    /// Refuses a variable whose dimensions declare more memory than its stored bytes can hold, before libmatio
    /// allocates it (a damaged size field would otherwise ask for gigabytes).
    void requirePlausibleSize(const std::string& name, const VarInfo& info, uint64_t bytesPerElement) const {
        const auto payload = m_payloads.find(name);
        if (payload == m_payloads.end()) {
            return;
        }
        uint64_t n = 1;
        for (size_t d : info.dims) {
            n = d != 0 && n > std::numeric_limits<uint64_t>::max() / d ? std::numeric_limits<uint64_t>::max() : n * d;
        }
        const uint64_t need = bytesPerElement != 0 && n > std::numeric_limits<uint64_t>::max() / bytesPerElement
                                  ? std::numeric_limits<uint64_t>::max()
                                  : n * bytesPerElement;
        if (!detail::plausibleMemory(need, payload->second)) {
            fail(tr("%1: variable '%2' declares %3 elements but stores only %4 bytes (the file is corrupt)")
                     .arg(q(m_path), q(name))
                     .arg(n)
                     .arg(payload->second));
        }
    }

    static bool isNumericClass(matio_classes c) {
        switch (c) {
            case MAT_C_DOUBLE:
            case MAT_C_SINGLE:
            case MAT_C_INT8:
            case MAT_C_UINT8:
            case MAT_C_INT16:
            case MAT_C_UINT16:
            case MAT_C_INT32:
            case MAT_C_UINT32:
            case MAT_C_INT64:
            case MAT_C_UINT64:
                return true;
            default:
                return false;
        }
    }
    static QString className(matio_classes c, bool complex) {
        if (complex) {
            return tr("complex");
        }
        switch (c) {
            case MAT_C_CHAR:
                return tr("text");
            case MAT_C_STRUCT:
                return tr("a struct");
            case MAT_C_CELL:
                return tr("a cell array");
            case MAT_C_SPARSE:
                return tr("sparse");
            case MAT_C_EMPTY:
                return tr("empty");
            default:
                return tr("an object");
        }
    }

    std::string m_path;
    mat_t* m_mat = nullptr;
    std::map<std::string, VarInfo> m_vars;
    std::map<std::string, uint64_t> m_payloads;  ///< v5: stored bytes of each variable
};

// ---------------------------------------------------------------------------------------------------------------
// Scalings of reference-hardware.md §2.3: LegacyScaling.hpp, shared with the session importer.
using legacy::scaleRaw;
using legacy::Sensor;
using legacy::unitOf;

struct StreamSpec {
    Sensor sensor;
    const char* key;
    const char* rawVar;
    const char* scaledVar;
};

constexpr StreamSpec kStreams[] = {
    {Sensor::LsmGyr, streams::kLsmGyr, "giro_imu", "giro_imu_dps"},
    {Sensor::LsmAcc, streams::kLsmAcc, "acc_imu", "acc_imu_g"},
    {Sensor::LisMag, streams::kLisMag, "mag_imu", "mag_imu_gaus"},
    {Sensor::BnoAcc, streams::kBnoAcc, "acc_bno", "acc_bno_g"},
    {Sensor::BnoMag, streams::kBnoMag, "mag_bno", "mag_bno_gaus"},
    {Sensor::BnoGyr, streams::kBnoGyr, "giro_bno", "giro_bno_dps"},
};

const char* familyName(LabScaling f) {
    return f == LabScaling::AquireBno4 ? "aquireIMU_BNO_4 (LIS x4/32768, BNO mag 1300/2500)"
                                       : "com_jig_rimu (LIS x40/32768, BNO mag raw/409.6)";
}

bool closeTo(double a, double b) { return std::fabs(a - b) <= 1e-9 * std::max(1.0, std::fabs(b)); }

/// True when every element of `scaled` is the family's scaling of `raw` (both 3×N).
bool matchesFamily(Sensor s, LabScaling family, const Array& raw, const Array& scaled) {
    for (size_t c = 0; c < raw.cols; ++c) {
        for (size_t r = 0; r < 3; ++r) {
            if (!closeTo(scaleRaw(s, family, r, raw.at(r, c)), scaled.at(r, c))) {
                return false;
            }
        }
    }
    return true;
}

/// The family that `scaled` = f(`raw`) identifies: nullopt when both or neither fit (e.g. an all-zero stream).
std::optional<LabScaling> familyFromPair(Sensor s, const Array& raw, const Array& scaled) {
    const bool jig = matchesFamily(s, LabScaling::JigRun, raw, scaled);
    const bool aquire = matchesFamily(s, LabScaling::AquireBno4, raw, scaled);
    if (jig == aquire) {
        return std::nullopt;
    }
    return jig ? LabScaling::JigRun : LabScaling::AquireBno4;
}

void requireFinite(const MatFile& f, const std::string& name, const Array& a) {
    for (size_t i = 0; i < a.size(); ++i) {
        if (!std::isfinite(a.data[i])) {
            fail(tr("%1: variable '%2' has a non-finite value (NaN or Inf) at element %3")
                     .arg(q(f.path()), q(name))
                     .arg(i + 1));
        }
    }
}

std::optional<Array> readRows(const MatFile& f, const std::string& name, size_t rows) {
    auto a = f.numeric(name);
    if (!a) {
        return a;
    }
    if (a->rows != rows) {
        fail(tr("%1: variable '%2' must have %3 rows (it is %4×%5)")
                 .arg(q(f.path()), q(name))
                 .arg(rows)
                 .arg(a->rows)
                 .arg(a->cols));
    }
    requireFinite(f, name, *a);
    return a;
}

std::optional<std::vector<double>> readVector(const MatFile& f, const std::string& name) {
    auto a = f.numeric(name);
    if (!a) {
        return std::nullopt;
    }
    if (!a->isVector() && a->size() != 0) {
        fail(
            tr("%1: variable '%2' must be a vector (it is %3×%4)").arg(q(f.path()), q(name)).arg(a->rows).arg(a->cols));
    }
    requireFinite(f, name, *a);
    return a->data;
}

void requireIncreasing(const MatFile& f, const std::string& name, const std::vector<double>& v, bool strict) {
    for (size_t i = 1; i < v.size(); ++i) {
        if (strict ? !(v[i] > v[i - 1]) : !(v[i] >= v[i - 1])) {
            fail(tr("%1: variable '%2' must increase (element %3 is %4 after %5)")
                     .arg(q(f.path()), q(name))
                     .arg(i + 1)
                     .arg(v[i])
                     .arg(v[i - 1]));
        }
    }
}

[[noreturn]] void lengthMismatch(const MatFile& f, const std::string& name, size_t got, const std::string& other,
                                 size_t want) {
    fail(tr("%1: variable '%2' has %3 samples but '%4' has %5 (mismatched lengths)")
             .arg(q(f.path()), q(name))
             .arg(got)
             .arg(q(other))
             .arg(want));
}

/// Streams an action code delivers (reference-hardware.md §2.2); empty for an unknown code.
std::vector<Sensor> streamsOfAction(int action, bool& withQuaternion) {
    withQuaternion = false;
    switch (action) {
        case 0xA0:
            return {Sensor::LsmGyr, Sensor::LsmAcc};
        case 0xA1:
            return {Sensor::LisMag};
        case 0xA2:
        case 0xA8:
            return {Sensor::LsmGyr, Sensor::LsmAcc, Sensor::LisMag};
        case 0xA3:
            return {Sensor::BnoAcc, Sensor::BnoMag, Sensor::BnoGyr};
        case 0xA4:
            return {Sensor::LsmGyr, Sensor::LsmAcc, Sensor::LisMag, Sensor::BnoAcc, Sensor::BnoMag, Sensor::BnoGyr};
        case 0xA5:
        case 0xA6:
        case 0xA9:
            withQuaternion = true;
            return {Sensor::LsmGyr, Sensor::LsmAcc, Sensor::LisMag, Sensor::BnoAcc, Sensor::BnoMag, Sensor::BnoGyr};
        case 0xAA:
            withQuaternion = true;
            return {Sensor::LsmGyr, Sensor::LsmAcc, Sensor::LisMag, Sensor::BnoAcc, Sensor::BnoGyr};
        default:
            return {};
    }
}

/// The scaling family, decided by content: the stored scaled variables when they pin it down, then the full-scale
/// constants the script saved, then which time variable the workspace has.
LabScaling decideFamily(const MatFile& f, const std::map<Sensor, Array>& raw, const std::map<Sensor, Array>& scaled) {
    std::optional<LabScaling> fromData;
    std::string fromVar;
    for (const StreamSpec& s : kStreams) {
        if (s.sensor != Sensor::LisMag && s.sensor != Sensor::BnoMag) {
            continue;  // only the magnetometers differ between the families
        }
        const auto r = raw.find(s.sensor);
        const auto c = scaled.find(s.sensor);
        if (r == raw.end() || c == scaled.end()) {
            continue;
        }
        const auto fam = familyFromPair(s.sensor, r->second, c->second);
        if (!fam) {
            continue;
        }
        if (fromData && *fromData != *fam) {
            fail(tr("%1: '%2' follows the %3 scaling but '%4' the %5 scaling")
                     .arg(q(f.path()), q(fromVar), tr(familyName(*fromData)), q(s.scaledVar), tr(familyName(*fam))));
        }
        fromData = fam;
        fromVar = s.scaledVar;
    }
    if (fromData) {
        return *fromData;
    }
    if (f.has("MICRO_TESLA_XY_MAX") || f.has("MICRO_TESLA_Z_MAX")) {
        return LabScaling::AquireBno4;
    }
    if (f.has("MICRO_TESLA_MAX") || f.has("t_imu") || f.has("com_vector") || f.has("t_rec")) {
        return LabScaling::JigRun;
    }
    if (f.has("t")) {
        return LabScaling::AquireBno4;  // aquireIMU_BNO_4 saves its IMU time as `t`
    }
    fail(tr("%1: cannot tell which lab script wrote the file (no MICRO_TESLA_MAX, MICRO_TESLA_XY_MAX, t_imu or t)")
             .arg(q(f.path())));
}

/// Jig commands from `com_vector` ([b_speed b_steps t_speed t_steps]×n, end marker −32768 0 −32768 0).
std::vector<core::motion::JigCommand> commandsFromComVector(const MatFile& f, const std::vector<double>& v) {
    if (v.size() < 4 || v.size() % 4 != 0) {
        fail(tr("%1: variable 'com_vector' must hold 4 values per command plus the 4-value end marker (it has %2)")
                 .arg(q(f.path()))
                 .arg(v.size()));
    }
    std::vector<core::motion::JigCommand> out;
    const size_t n = v.size() / 4;
    for (size_t k = 0; k < n; ++k) {
        int32_t w[4];
        for (size_t i = 0; i < 4; ++i) {
            const double x = v[4 * k + i];
            const bool speed = i % 2 == 0;
            const double lo = speed ? -32768.0 : 0.0;
            const double hi = 65535.0;
            if (x != std::floor(x) || x < lo || x > hi) {
                fail(tr("%1: variable 'com_vector', command %2: %3 is not a valid %4")
                         .arg(q(f.path()))
                         .arg(k + 1)
                         .arg(x)
                         .arg(speed ? tr("speed") : tr("step count")));
            }
            w[i] = static_cast<int32_t>(x);
        }
        // On the wire each value is its low 16 bits (typecast(int32(com_vector), 'uint16')).
        core::motion::JigCommand c;
        c.base.speed = static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint32_t>(w[0]) & 0xFFFFU));
        c.base.steps = static_cast<uint16_t>(w[1]);
        c.top.speed = static_cast<int16_t>(static_cast<uint16_t>(static_cast<uint32_t>(w[2]) & 0xFFFFU));
        c.top.steps = static_cast<uint16_t>(w[3]);
        if (core::motion::isEndMarkerBaseSpeed(c.base.speed)) {
            if (k + 1 != n) {
                fail(tr("%1: variable 'com_vector' has its end marker at command %2 but %3 values follow")
                         .arg(q(f.path()))
                         .arg(k + 1)
                         .arg(4 * (n - k - 1)));
            }
            return out;
        }
        out.push_back(c);
    }
    fail(tr("%1: variable 'com_vector' does not end with the end marker -32768 0 -32768 0").arg(q(f.path())));
}

/// Jig commands from the user lists through the MATLAB builder rules.
std::vector<core::motion::JigCommand> commandsFromLists(const MatFile& f) {
    const char* names[] = {"base_angle", "base_speed", "top_angle", "top_speed"};
    std::vector<double> lists[4];
    for (size_t i = 0; i < 4; ++i) {
        auto v = readVector(f, names[i]);
        if (!v) {
            fail(tr("%1: variable '%2' is missing (needed with the other jig lists when 'com_vector' is absent)")
                     .arg(q(f.path()), q(names[i])));
        }
        lists[i] = std::move(*v);
    }
    if (lists[0].size() != lists[1].size()) {
        lengthMismatch(f, "base_speed", lists[1].size(), "base_angle", lists[0].size());
    }
    if (lists[2].size() != lists[3].size()) {
        lengthMismatch(f, "top_speed", lists[3].size(), "top_angle", lists[2].size());
    }
    const size_t count = std::max(lists[0].size(), lists[2].size());
    if (count > 0xFFFFU) {
        fail(tr("%1: the jig lists have %2 commands, more than the jig accepts").arg(q(f.path())).arg(count));
    }
    std::vector<core::motion::JigCommand> out(count);
    const uint16_t built = core::motion::buildMatlabCommands<double>(
        lists[0].data(), lists[1].data(), static_cast<uint16_t>(lists[0].size()), lists[2].data(), lists[3].data(),
        static_cast<uint16_t>(lists[2].size()), out.data(), static_cast<uint16_t>(out.size()));
    out.resize(built);
    return out;
}

std::optional<JigData> readJig(const MatFile& f) {
    const bool hasLists = f.has("base_angle") || f.has("base_speed") || f.has("top_angle") || f.has("top_speed");
    if (!f.has("com_vector") && !hasLists && !f.has("t_rec")) {
        return std::nullopt;
    }
    JigData jig;
    if (auto cv = readVector(f, "com_vector")) {
        jig.commands = commandsFromComVector(f, *cv);
    } else if (hasLists) {
        jig.commands = commandsFromLists(f);
    } else {
        fail(tr("%1: 't_rec' is present but the jig commands are not ('com_vector' or base_angle/base_speed/"
                "top_angle/top_speed)")
                 .arg(q(f.path())));
    }
    if (jig.commands.empty()) {
        fail(tr("%1: the jig command list is empty").arg(q(f.path())));
    }
    const size_t n = jig.commands.size();
    if (auto rec = readVector(f, "t_rec")) {
        // [0 placeholder, 'S', 'N'…, 'E']: one reply per command plus the end, after the placeholder.
        if (rec->size() != n + 2) {
            fail(tr("%1: variable 't_rec' has %2 values, expected %3 (the placeholder, 'S', %4 'N' and 'E' for %5 "
                    "commands; mismatched lengths)")
                     .arg(q(f.path()))
                     .arg(rec->size())
                     .arg(n + 2)
                     .arg(n - 1)
                     .arg(n));
        }
        jig.replyTimes.assign(rec->begin() + 1, rec->end());
        requireIncreasing(f, "t_rec", jig.replyTimes, false);
    }
    if (auto cd = f.numeric("com_data")) {
        if (cd->rows != 3 || cd->cols != n) {
            fail(tr("%1: variable 'com_data' is %2×%3, expected 3×%4 (one column per jig command)")
                     .arg(q(f.path()))
                     .arg(cd->rows)
                     .arg(cd->cols)
                     .arg(n));
        }
    }
    const bool hasB = f.has("real_base_angle");
    const bool hasT = f.has("real_top_angle");
    // `t` is the jig reference time only next to the reconstructed angles (aquireIMU_BNO_4 uses `t` for the IMU).
    if (hasB || hasT) {
        const char* names[] = {"t", "real_base_angle", "real_top_angle"};
        std::vector<double>* dest[] = {&jig.storedTime, &jig.storedBase, &jig.storedTop};
        for (size_t i = 0; i < 3; ++i) {
            auto v = readVector(f, names[i]);
            if (!v) {
                fail(tr("%1: variable '%2' is missing (the stored jig reference needs t, real_base_angle and "
                        "real_top_angle)")
                         .arg(q(f.path()), q(names[i])));
            }
            *dest[i] = std::move(*v);
        }
        if (jig.storedBase.size() != jig.storedTime.size()) {
            lengthMismatch(f, "real_base_angle", jig.storedBase.size(), "t", jig.storedTime.size());
        }
        if (jig.storedTop.size() != jig.storedTime.size()) {
            lengthMismatch(f, "real_top_angle", jig.storedTop.size(), "t", jig.storedTime.size());
        }
        if (jig.storedTime.empty()) {
            fail(tr("%1: the stored jig reference 't' is empty").arg(q(f.path())));
        }
        requireIncreasing(f, "t", jig.storedTime, true);
    }
    return jig;
}

bool allZero(const Array& a) {
    return std::all_of(a.data.begin(), a.data.end(), [](double v) { return v == 0.0; });
}

/// LSM6DS33 temperature of action 0xAA (aquireIMU_BNO_4_temp.m): the raw counts `temperature` (1×N) and/or the
/// script's `temperature_C = temperature.*0.0625 + 25` (reference-hardware.md §2.3), in °C. Empty when the file has
/// neither. Throws naming the variable for a non-vector, a non-finite value, a wrong length or a scaled variable
/// that is not the scaling of the raw one.
std::vector<double> readTemperature(const MatFile& f, size_t n, const std::string& nFrom, bool& rawZeroLast) {
    const std::optional<std::vector<double>> raw = readVector(f, "temperature");
    const std::optional<std::vector<double>> scaled = readVector(f, "temperature_C");
    if (raw && raw->size() != n) {
        lengthMismatch(f, "temperature", raw->size(), nFrom, n);
    }
    if (scaled && scaled->size() != n) {
        lengthMismatch(f, "temperature_C", scaled->size(), nFrom, n);
    }
    std::vector<double> out;
    if (raw) {
        out.resize(n);
        for (size_t k = 0; k < n; ++k) {
            out[k] = legacy::lsmTemperature((*raw)[k]);  // as the script computes it
        }
        if (scaled) {
            for (size_t k = 0; k < n; ++k) {
                if (!closeTo(out[k], (*scaled)[k])) {
                    fail(tr("%1: variable 'temperature_C' does not match 'temperature'·0.0625 + 25 (sample %2: %3 "
                            "stored, %4 from the raw counts)")
                             .arg(q(f.path()))
                             .arg(k + 1)
                             .arg((*scaled)[k], 0, 'g', 17)
                             .arg(out[k], 0, 'g', 17));
                }
            }
        }
        rawZeroLast = n > 0 && (*raw)[n - 1] == 0.0;
    } else if (scaled) {
        out = *scaled;
        rawZeroLast = n > 0 && out[n - 1] == 25.0;  // raw 0
    }
    return out;
}

}  // namespace

Recording importLabMat(const std::string& path) {
    const MatFile f(path);
    if (f.variableCount() == 0) {
        fail(tr("%1: the MATLAB file holds no readable variable (empty or truncated)").arg(q(path)));
    }
    Recording rec;
    rec.path = path;
    rec.name = QFileInfo(q(path)).completeBaseName().toStdString();

    // Raw counts and scaled values of each sensor, 3×N.
    std::map<Sensor, Array> raw;
    std::map<Sensor, Array> scaled;
    size_t n = 0;
    std::string nFrom;
    auto checkCount = [&](const std::string& name, size_t cols) {
        if (nFrom.empty()) {
            n = cols;
            nFrom = name;
        } else if (cols != n) {
            lengthMismatch(f, name, cols, nFrom, n);
        }
    };
    for (const StreamSpec& s : kStreams) {
        if (auto a = readRows(f, s.rawVar, 3)) {
            checkCount(s.rawVar, a->cols);
            raw.emplace(s.sensor, std::move(*a));
        }
        if (auto a = readRows(f, s.scaledVar, 3)) {
            checkCount(s.scaledVar, a->cols);
            scaled.emplace(s.sensor, std::move(*a));
        }
    }
    std::optional<Array> quat = readRows(f, "Q", 4);
    if (quat) {
        checkCount("Q", quat->cols);
    }

    int action = -1;
    if (auto a = f.scalar("ACTION")) {
        if (*a != std::floor(*a) || *a < 0.0 || *a > 255.0) {
            fail(tr("%1: variable 'ACTION' must be a RIMU action code 0–255 (it is %2)").arg(q(path)).arg(*a));
        }
        action = static_cast<int>(*a);
        rec.metadata["action"] =
            "0x" + QStringLiteral("%1").arg(action, 2, 16, QLatin1Char('0')).toUpper().toStdString();
    }
    // Action 0xAA (aquireIMU_BNO_4_temp.m) sends 40-byte packets without the BNO055 magnetometer: the script still
    // preallocates `mag_bno = zeros(3, n)` and never fills it, so all-zero BNO mag data is no stream at all. (An
    // earlier revision of the script read a 46-byte packet with the BNO mag; such data is kept.)
    const bool temperatureLayout = action == 0xAA || f.has("temperature") || f.has("temperature_C");
    if (temperatureLayout) {
        const auto r = raw.find(Sensor::BnoMag);
        const auto c = scaled.find(Sensor::BnoMag);
        const bool rawZero = r == raw.end() || allZero(r->second);
        const bool scaledZero = c == scaled.end() || allZero(c->second);
        if ((r != raw.end() || c != scaled.end()) && rawZero && scaledZero) {
            raw.erase(Sensor::BnoMag);
            scaled.erase(Sensor::BnoMag);
            rec.metadata["bno055.mag"] =
                "not recorded (action 0xAA packets carry no BNO055 magnetometer; 'mag_bno' holds only zeros)";
        }
    }
    bool needsQuat = false;
    const std::vector<Sensor> required = streamsOfAction(action, needsQuat);
    for (Sensor s : required) {
        if (!raw.count(s) && !scaled.count(s)) {
            const StreamSpec& spec = kStreams[static_cast<size_t>(s)];
            fail(tr("%1: variable '%2' (or '%3') is missing; action 0x%4 records it")
                     .arg(q(path), q(spec.rawVar), q(spec.scaledVar))
                     .arg(action, 2, 16, QLatin1Char('0')));
        }
    }
    if (needsQuat && !quat) {
        fail(tr("%1: variable 'Q' (BNO055 quaternion) is missing; action 0x%2 records it")
                 .arg(q(path))
                 .arg(action, 2, 16, QLatin1Char('0')));
    }
    if (raw.empty() && scaled.empty()) {
        fail(tr("%1: no IMU variable found (giro_imu, acc_imu, mag_imu, acc_bno, mag_bno, giro_bno or their scaled "
                "forms); not a lab recording")
                 .arg(q(path)));
    }
    if (n == 0) {
        fail(tr("%1: variable '%2' holds no samples").arg(q(path), q(nFrom)));
    }

    const LabScaling family = decideFamily(f, raw, scaled);
    rec.labScaling = family;
    rec.metadata["scaling"] = familyName(family);
    rec.metadata["source"] = "MATLAB workspace (reference-hardware.md §3)";
    if (auto d = f.text("description")) {
        rec.metadata["description"] = *d;
    }

    // Time: t_imu in jig runs, `t` in aquireIMU_BNO_4 runs (where `t` is not the 360 Hz jig reference).
    const double fs = f.scalar("fs").value_or(0.0);
    // fs ≤ 0 says nothing (the time variables decide); a positive fs must be a plausible rate, or k/fs overflows.
    if (fs > 0.0 && (fs < 1e-3 || fs > 1e6)) {
        fail(tr("%1: variable 'fs' must be a sample rate in Hz between 0.001 and 1e6 (it is %2)")
                 .arg(q(path))
                 .arg(fs, 0, 'g', 17));
    }
    std::optional<std::vector<double>> time = readVector(f, "t_imu");
    std::string timeVar = "t_imu";
    if (!time && !f.has("real_base_angle")) {
        time = readVector(f, "t");
        timeVar = "t";
    }
    if (time) {
        if (time->size() != n) {
            lengthMismatch(f, timeVar, time->size(), nFrom, n);
        }
        requireIncreasing(f, timeVar, *time, true);
        rec.time = std::move(*time);
        rec.metadata["time"] = timeVar;
    } else {
        if (!(fs > 0.0)) {
            fail(tr("%1: variable 't_imu' is missing and 'fs' does not give the sample rate").arg(q(path)));
        }
        rec.time.resize(n);
        for (size_t k = 0; k < n; ++k) {
            rec.time[k] = static_cast<double>(k) / fs;  // the host's synthetic (k−1)/fs, 1-based
        }
        rec.metadata["time"] = "synthetic k/fs (no t_imu in the file)";
    }
    if (fs > 0.0) {
        rec.rateHz = fs;
    } else if (n > 1) {
        rec.rateHz = static_cast<double>(n - 1) / (rec.time.back() - rec.time.front());
        if (!std::isfinite(rec.rateHz) || rec.rateHz > 1e6) {
            fail(tr("%1: variable '%2' gives no plausible sample rate (%3 samples in %4 s)")
                     .arg(q(path), q(timeVar))
                     .arg(n)
                     .arg(rec.time.back() - rec.time.front(), 0, 'g', 17));
        }
    }

    // The host's read loop often never fills the last sample: every field of it stays zero.
    bool lastZero = true;
    auto lastIsZero = [&](const Array& a) {
        for (size_t r = 0; r < a.rows; ++r) {
            if (a.at(r, n - 1) != 0.0) {
                return false;
            }
        }
        return true;
    };
    for (const StreamSpec& s : kStreams) {
        if (raw.count(s.sensor)) {
            lastZero = lastZero && lastIsZero(raw.at(s.sensor));
        } else if (scaled.count(s.sensor)) {
            lastZero = lastZero && lastIsZero(scaled.at(s.sensor));
        }
    }
    if (quat) {
        lastZero = lastZero && lastIsZero(*quat);
    }
    bool temperatureZeroLast = true;
    rec.temperature = readTemperature(f, n, nFrom, temperatureZeroLast);
    if (!rec.temperature.empty()) {
        lastZero = lastZero && temperatureZeroLast;
        rec.metadata["temperature"] = f.has("temperature")
                                          ? "LSM6DS33, raw 'temperature'·0.0625 + 25 °C (reference-hardware.md §2.3)"
                                          : "LSM6DS33, 'temperature_C' as stored, °C";
    }

    for (const StreamSpec& s : kStreams) {
        const auto r = raw.find(s.sensor);
        const auto c = scaled.find(s.sensor);
        if (r == raw.end() && c == scaled.end()) {
            continue;
        }
        Stream3 st;
        st.unit = unitOf(s.sensor, family);
        st.rateHz = rec.rateHz;
        st.values.resize(n);
        if (r != raw.end()) {
            st.raw.resize(n);
            for (size_t k = 0; k < n; ++k) {
                for (uint8_t a = 0; a < 3; ++a) {
                    st.raw[k][a] = r->second.at(a, k);
                    st.values[k][a] = scaleRaw(s.sensor, family, a, r->second.at(a, k));
                }
            }
            if (c != scaled.end()) {
                for (size_t k = 0; k < n; ++k) {
                    for (uint8_t a = 0; a < 3; ++a) {
                        if (!closeTo(st.values[k][a], c->second.at(a, k))) {
                            fail(tr("%1: variable '%2' does not match '%3' with the %4 scaling (sample %5, axis %6: "
                                    "%7 stored, %8 from the raw counts)")
                                     .arg(q(path), q(s.scaledVar), q(s.rawVar), tr(familyName(family)))
                                     .arg(k + 1)
                                     .arg(a + 1)
                                     .arg(c->second.at(a, k), 0, 'g', 17)
                                     .arg(st.values[k][a], 0, 'g', 17));
                        }
                    }
                }
            }
        } else {
            for (size_t k = 0; k < n; ++k) {
                for (uint8_t a = 0; a < 3; ++a) {
                    st.values[k][a] = c->second.at(a, k);
                }
            }
        }
        if (lastZero) {
            st.valid.assign(n, 1);
            st.valid[n - 1] = 0;
        }
        rec.streams.emplace(s.key, std::move(st));
    }
    if (quat) {
        rec.bnoQuat.resize(n);
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (size_t k = 0; k < n; ++k) {
            double w = quat->at(0, k);
            double x = quat->at(1, k);
            double y = quat->at(2, k);
            double z = quat->at(3, k);
            double norm = std::sqrt(w * w + x * x + y * y + z * z);
            const double scale = std::max({std::fabs(w), std::fabs(x), std::fabs(y), std::fabs(z)});
            if (scale > 0.0 && !(norm > 1e-150 && std::isfinite(norm))) {
                // squares of extreme values overflow or underflow: scale by the largest component first (the
                // ordinary path stays MATLAB's w/norm, bit for bit)
                w /= scale;
                x /= scale;
                y /= scale;
                z /= scale;
                norm = std::sqrt(w * w + x * x + y * y + z * z);
            }
            // quatnormalize(Q'): divide by the norm; a zero quaternion has no orientation (NaN, as in MATLAB)
            rec.bnoQuat[k] = norm > 0.0 ? Quat{w / norm, x / norm, y / norm, z / norm} : Quat{nan, nan, nan, nan};
        }
    }
    if (lastZero) {
        rec.metadata["invalid_samples"] = "last sample all zero (never received)";
    }

    if (auto jig = readJig(f)) {
        rec.jig = std::move(*jig);
        rec.kind = RecordingKind::JigRun;
    } else {
        rec.kind = RecordingKind::Free;
    }
    if (auto problem = checkConsistency(rec)) {
        fail(tr("%1: %2").arg(q(path), q(*problem)));
    }
    return rec;
}

// ---------------------------------------------------------------------------------------------------------------
// Calibration inputs

namespace {

enum class TextKind : uint8_t { Mat, Json, Csv };

QByteArray readAll(const std::string& path) {
    QFile file(q(path));
    if (!file.open(QIODevice::ReadOnly)) {
        fail(tr("%1: cannot open (%2)").arg(q(path), file.errorString()));
    }
    return file.readAll();
}

TextKind kindOf(const QByteArray& bytes) {
    if (bytes.startsWith("MATLAB")) {
        return TextKind::Mat;
    }
    if (bytes.trimmed().startsWith('{')) {
        return TextKind::Json;
    }
    return TextKind::Csv;
}

/// Comma-separated rows: the first field names the row, the others are numbers. Header rows (whose fields are not
/// numbers) are skipped; every other malformed line is an error naming the line.
std::map<std::string, std::vector<double>> readNamedRows(const std::string& path, const QByteArray& bytes) {
    std::map<std::string, std::vector<double>> rows;
    const QList<QByteArray> lines = bytes.split('\n');
    bool headerSeen = false;
    for (int i = 0; i < lines.size(); ++i) {
        const QString line = QString::fromUtf8(lines[i]).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#'))) {
            continue;
        }
        const QStringList fields = line.split(QLatin1Char(','));
        std::vector<double> values;
        bool numeric = fields.size() > 1;
        for (int j = 1; j < fields.size() && numeric; ++j) {
            bool ok = false;
            const double v = fields[j].trimmed().toDouble(&ok);
            numeric = ok && std::isfinite(v);
            values.push_back(v);
        }
        if (!numeric) {
            if (!headerSeen && rows.empty()) {
                headerSeen = true;
                continue;
            }
            fail(tr("%1: line %2 is not 'name,number,...': %3").arg(q(path)).arg(i + 1).arg(line));
        }
        rows[fields[0].trimmed().toStdString()] = values;
    }
    return rows;
}

QJsonObject readJsonObject(const std::string& path, const QByteArray& bytes) {
    QJsonParseError err{};
    const QJsonDocument doc = QJsonDocument::fromJson(bytes, &err);
    if (err.error != QJsonParseError::NoError || !doc.isObject()) {
        fail(tr("%1: not a JSON object (%2 at offset %3)").arg(q(path), err.errorString()).arg(err.offset));
    }
    return doc.object();
}

std::vector<double> jsonNumbers(const std::string& path, const QJsonValue& v, const QString& what) {
    std::vector<double> out;
    if (!v.isArray()) {
        fail(tr("%1: '%2' must be an array of numbers").arg(q(path), what));
    }
    for (const auto& e : v.toArray()) {
        if (e.isArray()) {
            for (const auto& x : e.toArray()) {
                if (!x.isDouble()) {
                    fail(tr("%1: '%2' must hold numbers only").arg(q(path), what));
                }
                out.push_back(x.toDouble());
            }
        } else if (e.isDouble()) {
            out.push_back(e.toDouble());
        } else {
            fail(tr("%1: '%2' must hold numbers only").arg(q(path), what));
        }
    }
    return out;
}

MagCalibration magFromValues(const std::string& path, const std::vector<double>& caRowMajor,
                             const std::vector<double>& cb, const QString& caName, const QString& cbName) {
    if (caRowMajor.size() != 9) {
        fail(tr("%1: '%2' must be 3×3 (%3 values found)").arg(q(path), caName).arg(caRowMajor.size()));
    }
    if (cb.size() != 3) {
        fail(tr("%1: '%2' must have 3 values (%3 found)").arg(q(path), cbName).arg(cb.size()));
    }
    MagCalibration cal;
    for (uint8_t r = 0; r < 3; ++r) {
        for (uint8_t c = 0; c < 3; ++c) {
            const double v = caRowMajor[static_cast<size_t>(r * 3 + c)];
            if (!std::isfinite(v)) {
                fail(tr("%1: '%2' has a non-finite value").arg(q(path), caName));
            }
            cal.ca(r, c) = v;
        }
        if (!std::isfinite(cb[r])) {
            fail(tr("%1: '%2' has a non-finite value").arg(q(path), cbName));
        }
        cal.cb[r] = cb[r];
    }
    cal.source = QFileInfo(q(path)).fileName().toStdString();
    return cal;
}

}  // namespace

MagCalibration loadMagCalibration(const std::string& path) {
    const QByteArray bytes = readAll(path);
    switch (kindOf(bytes)) {
        case TextKind::Mat: {
            const MatFile f(path);
            // LIS_cal_mat.mat names them Ca_imu/Cb_imu; a fresh `magCalibration` output is Ca/Cb.
            const std::string caName = f.has("Ca_imu") ? "Ca_imu" : "Ca";
            const std::string cbName = f.has("Cb_imu") ? "Cb_imu" : "Cb";
            const auto ca = f.numeric(caName);
            const auto cb = f.numeric(cbName);
            if (!ca) {
                fail(tr("%1: variable 'Ca_imu' (or 'Ca') is missing").arg(q(path)));
            }
            if (!cb) {
                fail(tr("%1: variable 'Cb_imu' (or 'Cb') is missing").arg(q(path)));
            }
            if (ca->rows != 3 || ca->cols != 3) {
                fail(tr("%1: variable '%2' must be 3×3 (it is %3×%4)")
                         .arg(q(path), q(caName))
                         .arg(ca->rows)
                         .arg(ca->cols));
            }
            if (!cb->isVector() || cb->size() != 3) {
                fail(tr("%1: variable '%2' must be 3×1 (it is %3×%4)")
                         .arg(q(path), q(cbName))
                         .arg(cb->rows)
                         .arg(cb->cols));
            }
            std::vector<double> rowMajor(9);
            for (size_t r = 0; r < 3; ++r) {
                for (size_t c = 0; c < 3; ++c) {
                    rowMajor[r * 3 + c] = ca->at(r, c);
                }
            }
            return magFromValues(path, rowMajor, cb->data, q(caName), q(cbName));
        }
        case TextKind::Json: {
            const QJsonObject o = readJsonObject(path, bytes);
            if (!o.contains(QLatin1String("Ca")) || !o.contains(QLatin1String("Cb"))) {
                fail(tr("%1: the JSON object needs 'Ca' (3×3) and 'Cb' (3)").arg(q(path)));
            }
            MagCalibration cal =
                magFromValues(path, jsonNumbers(path, o.value(QLatin1String("Ca")), QStringLiteral("Ca")),
                              jsonNumbers(path, o.value(QLatin1String("Cb")), QStringLiteral("Cb")),
                              QStringLiteral("Ca"), QStringLiteral("Cb"));
            cal.residual = o.value(QLatin1String("residual")).toDouble(0.0);
            return cal;
        }
        case TextKind::Csv:
            break;
    }
    const auto rows = readNamedRows(path, bytes);
    std::vector<double> ca;
    const char* caRows[] = {"Ca_row1", "Ca_row2", "Ca_row3"};
    for (const char* r : caRows) {
        const auto it = rows.find(r);
        if (it == rows.end()) {
            fail(tr("%1: row '%2' is missing (expected Ca_row1, Ca_row2, Ca_row3 and Cb)").arg(q(path), q(r)));
        }
        if (it->second.size() != 3) {
            fail(tr("%1: row '%2' must have 3 values (%3 found)").arg(q(path), q(r)).arg(it->second.size()));
        }
        ca.insert(ca.end(), it->second.begin(), it->second.end());
    }
    const auto cb = rows.find("Cb");
    if (cb == rows.end()) {
        fail(tr("%1: row 'Cb' is missing (expected Ca_row1, Ca_row2, Ca_row3 and Cb)").arg(q(path)));
    }
    return magFromValues(path, ca, cb->second, QStringLiteral("Ca"), QStringLiteral("Cb"));
}

AlignmentPolynomials loadAlignmentPolynomials(const std::string& path) {
    const QByteArray bytes = readAll(path);
    const char* names[] = {"pol_yaw", "pol_roll", "pol_pitch", "pitch_pol_yaw", "pitch_pol_roll", "pitch_pol_pitch"};
    AlignmentPolynomials out;
    Poly4* dest[] = {&out.yawSetYaw,   &out.yawSetRoll,   &out.yawSetPitch,
                     &out.pitchSetYaw, &out.pitchSetRoll, &out.pitchSetPitch};
    std::map<std::string, std::vector<double>> rows;
    bool offsetOnly = false;
    switch (kindOf(bytes)) {
        case TextKind::Json: {
            // {"pol_yaw": [p1..p5], ...} or {"pol_yaw": {"coefficients": [p1..p5], ...}, ...}, and/or the constant
            // offset of `rimu align --offset`: {"offset": {"quaternion": [w, x, y, z], ...}}
            const QJsonObject o = readJsonObject(path, bytes);
            if (o.contains(QLatin1String("offset"))) {
                const QJsonValue quat = o.value(QLatin1String("offset")).toObject().value(QLatin1String("quaternion"));
                const std::vector<double> v = jsonNumbers(path, quat, QStringLiteral("offset.quaternion"));
                const double norm = v.size() == 4 ? std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3])
                                                  : std::numeric_limits<double>::quiet_NaN();
                // a unit quaternion written with 17 digits; anything far from unit length is not a rotation
                if (!std::isfinite(norm) || std::fabs(norm - 1.0) > 1e-6) {
                    fail(tr("%1: 'offset.quaternion' must be a unit quaternion [w, x, y, z]").arg(q(path)));
                }
                out.constantOffset = core::Quaternion<double>{v[0] / norm, v[1] / norm, v[2] / norm, v[3] / norm};
                offsetOnly = true;
                for (const char* name : names) {
                    offsetOnly = offsetOnly && !o.contains(QLatin1String(name));
                }
            }
            for (const char* name : names) {
                QJsonValue v = o.value(QLatin1String(name));
                if (v.isObject()) {
                    v = v.toObject().value(QLatin1String("coefficients"));
                }
                if (!v.isUndefined()) {
                    rows[name] = jsonNumbers(path, v, QString::fromLatin1(name));
                }
            }
            break;
        }
        case TextKind::Mat:
            fail(tr("%1: a MATLAB file; alignment polynomials are read from alignment_polynomials.csv or our JSON "
                    "export")
                     .arg(q(path)));
        case TextKind::Csv:
            rows = readNamedRows(path, bytes);
            break;
    }
    for (size_t i = 0; i < 6 && !offsetOnly; ++i) {  // an offset alone leaves the polynomials at zero
        const auto it = rows.find(names[i]);
        if (it == rows.end()) {
            fail(tr("%1: polynomial '%2' is missing (expected pol_yaw, pol_roll, pol_pitch, pitch_pol_yaw, "
                    "pitch_pol_roll, pitch_pol_pitch)")
                     .arg(q(path), q(names[i])));
        }
        if (it->second.size() < 5) {
            fail(tr("%1: polynomial '%2' needs the 5 coefficients p1 (x⁴) … p5 (%3 found)")
                     .arg(q(path), q(names[i]))
                     .arg(it->second.size()));
        }
        for (size_t c = 0; c < 5; ++c) {
            dest[i]->p[c] = it->second[c];  // further columns (sse, dfe, xlim) are informative
        }
    }
    out.source = QFileInfo(q(path)).fileName().toStdString();
    return out;
}

}  // namespace rimu::engine
