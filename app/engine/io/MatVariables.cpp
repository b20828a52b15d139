// SPDX-License-Identifier: Apache-2.0
#include "engine/io/MatVariables.hpp"

#include "engine/Errors.hpp"

#include <QCoreApplication>
#include <QString>

#include <matio.h>
#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <map>

namespace rimu::engine::detail {
namespace {

[[noreturn]] void fail(const QString& message) { throw InputError(message.toStdString()); }

QString q(const std::string& s) { return QString::fromStdString(s); }

// Larger arrays than this are treated as a corrupt size field rather than allocated (2^31 elements = 16 GiB).
constexpr size_t kMaxElements = size_t(1) << 31;

template <typename T>
void copyAs(const void* data, size_t n, std::vector<double>& out) {
    const T* p = static_cast<const T*>(data);
    for (size_t i = 0; i < n; ++i) {
        out[i] = static_cast<double>(p[i]);
    }
}

bool elementCount(const matvar_t* var, size_t& n) {
    n = 1;
    for (int i = 0; i < var->rank; ++i) {
        const size_t d = var->dims[i];
        if (d != 0 && n > kMaxElements / d) {
            return false;
        }
        n *= d;
    }
    return n <= kMaxElements;
}

uint32_t word(const unsigned char* p, bool swap) {
    return swap ? (uint32_t(p[0]) << 24) | (uint32_t(p[1]) << 16) | (uint32_t(p[2]) << 8) | uint32_t(p[3])
                : (uint32_t(p[3]) << 24) | (uint32_t(p[2]) << 16) | (uint32_t(p[1]) << 8) | uint32_t(p[0]);
}

uint64_t saturatingMul(uint64_t a, uint64_t b) {
    constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
    return a != 0 && b > kMax / a ? kMax : a * b;
}

uint64_t saturatingAdd(uint64_t a, uint64_t b) {
    constexpr uint64_t kMax = std::numeric_limits<uint64_t>::max();
    return b > kMax - a ? kMax : a + b;
}

/// Where a subelement ends relative to its element and to the bytes at hand.
enum class Fit : uint8_t {
    Ok,       ///< inside the element and inside the bytes read
    Short,    ///< inside the element, beyond the bytes read (only a prefix of a large element is at hand)
    Overrun,  ///< beyond the end of its element: the file is damaged
};

/// The bytes of one top-level variable: its miMATRIX payload (after the 8-byte tag), all of it or a prefix.
struct Payload {
    std::vector<unsigned char> bytes;
    uint64_t size = 0;  ///< the payload's full length
    bool swap = false;
};

/// A subelement at `pos` inside an element that ends at `limit`: where its data starts, its length, and where the
/// next one starts (data padded to 8 bytes, or the small-element form with ≤ 4 bytes inside the tag).
Fit subelement(const Payload& p, uint64_t pos, uint64_t limit, uint64_t& data, uint64_t& len, uint64_t& next) {
    if (pos + 8 > limit) {
        return Fit::Overrun;
    }
    if (pos + 8 > p.bytes.size()) {
        return Fit::Short;
    }
    const uint32_t tag = word(&p.bytes[pos], p.swap);
    if ((tag >> 16) != 0) {
        len = tag >> 16;
        data = pos + 4;
        next = pos + 8;
        return len <= 4 ? Fit::Ok : Fit::Overrun;
    }
    len = word(&p.bytes[pos + 4], p.swap);
    data = pos + 8;
    next = data + (len + 7) / 8 * 8;
    if (data + len > limit) {
        return Fit::Overrun;
    }
    return data + len > p.bytes.size() ? Fit::Short : Fit::Ok;
}

/// The header of a v5 matrix element: class, dimensions, name and, for structs and objects, the number of fields.
struct MatrixHeader {
    Fit fit = Fit::Short;
    uint32_t cls = 0;
    bool complex = false;
    std::vector<int64_t> dims;
    std::string name;
    uint64_t fields = 0;
    uint64_t dataPos = 0;  ///< where the data subelements (or cells, or field values) start
};

/// Parses the header of the matrix element whose payload is p[begin, limit).
MatrixHeader parseMatrixHeader(const Payload& p, uint64_t begin, uint64_t limit) {
    MatrixHeader h;
    uint64_t data = 0;
    uint64_t len = 0;
    uint64_t next = 0;
    auto step = [&](uint64_t pos) {
        h.fit = subelement(p, pos, limit, data, len, next);
        return h.fit == Fit::Ok;
    };
    if (!step(begin)) {
        return h;
    }
    if (len < 8) {
        h.fit = Fit::Overrun;  // array flags are two words
        return h;
    }
    const uint32_t flags = word(&p.bytes[data], p.swap);
    h.cls = flags & 0xFFU;
    h.complex = (flags & 0x0800U) != 0;
    if (h.cls > MAT_C_UINT64) {
        h.dataPos = next;  // function handles and opaque (MCOS) objects have no dimensions subelement
        return h;
    }
    if (!step(next)) {
        return h;
    }
    for (uint64_t i = 0; i + 4 <= len; i += 4) {
        h.dims.push_back(static_cast<int32_t>(word(&p.bytes[data + i], p.swap)));
    }
    if (!step(next)) {
        return h;
    }
    h.name.assign(reinterpret_cast<const char*>(&p.bytes[data]), len);
    if (h.cls == MAT_C_STRUCT || h.cls == MAT_C_OBJECT) {
        if (h.cls == MAT_C_OBJECT && !step(next)) {  // the class name
            return h;
        }
        if (!step(next)) {
            return h;
        }
        if (len < 4) {
            h.fit = Fit::Overrun;
            return h;
        }
        const uint32_t nameLength = word(&p.bytes[data], p.swap);
        if (!step(next)) {
            return h;
        }
        h.fields = nameLength > 0 ? len / nameLength : 0;
    }
    h.dataPos = next;
    return h;
}

/// Smallest number of bytes one element of a class occupies in a v5 file (numeric data may be stored in 1-byte
/// types; each cell or struct field is an element with at least its 8-byte tag). 0: not checked (sparse, others).
uint64_t minStoredBytes(uint32_t cls, bool complex, uint64_t fields) {
    switch (cls) {
        case MAT_C_CELL:
            return 8;
        case MAT_C_STRUCT:
        case MAT_C_OBJECT:
            return saturatingMul(8, fields);
        case MAT_C_CHAR:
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
            return complex ? 2 : 1;
        default:
            return 0;
    }
}

constexpr int kMaxNesting = 32;  // cells and structs within each other; MATLAB files nest a few levels

/// Checks the matrix element p[begin, limit) and, when all of it is at hand, the cells and struct fields inside it:
/// every subelement ends inside its element, and the dimensions fit into the bytes (libmatio allocates by the
/// declared dimensions and lengths, while it lists the variables, before it reads a byte of data). Throws naming
/// the top-level variable `var`.
void validateMatrix(const Payload& p, uint64_t begin, uint64_t limit, int depth, const std::string& path,
                    const std::string& var) {
    auto damaged = [&](const QString& what) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 is damaged (%3)")
                 .arg(q(path), var.empty() ? QStringLiteral("?") : q(var), what));
    };
    if (depth > kMaxNesting) {
        damaged(QCoreApplication::translate("rimu", "cells or structs nested more than %1 deep").arg(kMaxNesting));
    }
    const MatrixHeader h = parseMatrixHeader(p, begin, limit);
    if (h.fit == Fit::Overrun) {
        damaged(QCoreApplication::translate("rimu", "a header field at byte %1 of it overruns its end").arg(begin));
    }
    if (h.fit == Fit::Short) {
        return;  // only a prefix of a huge variable is at hand: the header is left to libmatio
    }
    uint64_t n = 1;
    for (int64_t d : h.dims) {
        n = d < 0 ? std::numeric_limits<uint64_t>::max() : saturatingMul(n, static_cast<uint64_t>(d));
    }
    const uint64_t need = saturatingMul(n, minStoredBytes(h.cls, h.complex, h.fields));
    if (need > limit - begin) {
        damaged(QCoreApplication::translate("rimu", "its dimensions need at least %1 bytes, it holds %2")
                    .arg(need)
                    .arg(limit - begin));
    }
    if (limit > p.bytes.size()) {
        return;  // the rest is not at hand
    }
    uint64_t pos = h.dataPos;
    if (h.cls == MAT_C_CELL || h.cls == MAT_C_STRUCT || h.cls == MAT_C_OBJECT) {
        const uint64_t count = h.cls == MAT_C_CELL ? n : saturatingMul(n, h.fields);
        for (uint64_t i = 0; i < count; ++i) {
            if (pos + 8 > limit) {
                damaged(QCoreApplication::translate("rimu", "it ends after %1 of its %2 elements").arg(i).arg(count));
            }
            const uint32_t type = word(&p.bytes[pos], p.swap);
            const uint64_t bytes = word(&p.bytes[pos + 4], p.swap);
            if (type != 14 || pos + 8 + bytes > limit) {
                damaged(QCoreApplication::translate("rimu", "element %1 of %2 inside it is not a complete matrix")
                            .arg(i + 1)
                            .arg(count));
            }
            if (bytes > 0) {  // libmatio writes an empty cell as a bare tag
                validateMatrix(p, pos + 8, pos + 8 + bytes, depth + 1, path, var);
            }
            pos += 8 + (bytes + 7) / 8 * 8;
        }
        return;
    }
    // numeric, char, logical, sparse (and the parts of opaque objects): data subelements must end inside
    while (pos + 8 <= limit) {
        uint64_t data = 0;
        uint64_t len = 0;
        uint64_t next = 0;
        if (subelement(p, pos, limit, data, len, next) == Fit::Overrun) {
            damaged(QCoreApplication::translate("rimu", "its data at byte %1 overruns its end").arg(pos));
        }
        pos = next;
    }
}

/// What the inflation of a compressed element gave: its bytes (all of them up to kKeepBytes, else a prefix) and the
/// total length.
struct Inflated {
    std::vector<unsigned char> bytes;
    uint64_t total = 0;
};

constexpr size_t kHeadBytes = 4096;  // enough for any real variable's header (name ≤ 63, a few dimensions)
constexpr size_t kKeepBytes = size_t(64) << 20;  // variables up to this size are checked inside as well

/// Inflates one compressed element completely (zlib checks its Adler-32 at the end): libmatio only inflates what it
/// needs and does not notice damaged data, which would import garbage values silently.
/// `input` and `output` are scratch buffers shared by all elements of a file (a fresh megabyte per element would cost
/// more than the inflation of a small variable).
Inflated checkCompressed(std::ifstream& in, uint64_t offset, uint64_t bytes, bool swap, const std::string& path,
                         std::vector<unsigned char>& input, std::vector<unsigned char>& output) {
    Inflated result;
    z_stream zs{};
    if (inflateInit(&zs) != Z_OK) {
        return result;  // no memory for zlib: leave the check to libmatio
    }
    struct End {
        z_stream* z;
        ~End() { inflateEnd(z); }
    } end{&zs};
    in.seekg(static_cast<std::streamoff>(offset));
    const auto inputSize = static_cast<size_t>(std::min<uint64_t>(std::max<uint64_t>(bytes, 1), uint64_t(1) << 20));
    if (input.size() < inputSize) {
        input.resize(inputSize);
    }
    if (output.size() < (size_t(1) << 16)) {
        output.resize(size_t(1) << 16);
    }
    std::vector<unsigned char>& kept = result.bytes;
    bool keepAll = true;
    uint64_t left = bytes;
    int ret = Z_OK;
    while (ret != Z_STREAM_END) {
        if (zs.avail_in == 0 && left > 0) {
            const auto chunk = static_cast<std::streamsize>(std::min<uint64_t>(left, input.size()));
            in.read(reinterpret_cast<char*>(input.data()), chunk);
            zs.next_in = input.data();
            zs.avail_in = static_cast<uInt>(in.gcount());
            left -= static_cast<uint64_t>(in.gcount());
            if (in.gcount() == 0) {
                break;
            }
        }
        zs.next_out = output.data();
        zs.avail_out = static_cast<uInt>(output.size());
        ret = inflate(&zs, Z_NO_FLUSH);
        const size_t produced = output.size() - zs.avail_out;
        result.total += produced;
        if (keepAll && kept.size() + produced > kKeepBytes) {
            keepAll = false;
            kept.resize(std::min(kept.size(), kHeadBytes));
        }
        const size_t room = keepAll ? produced : std::min(produced, kHeadBytes - std::min(kHeadBytes, kept.size()));
        kept.insert(kept.end(), output.begin(), output.begin() + static_cast<std::ptrdiff_t>(room));
        if (ret != Z_OK && ret != Z_STREAM_END) {
            break;
        }
        if (ret == Z_OK && zs.avail_in == 0 && left == 0 && produced < output.size()) {
            ret = Z_DATA_ERROR;  // input used up before the end of the stream
            break;
        }
    }
    if (ret != Z_STREAM_END) {
        std::string name;
        if (kept.size() > 8) {
            Payload head{std::vector<unsigned char>(kept.begin() + 8, kept.end()), kept.size() - 8, swap};
            name = parseMatrixHeader(head, 0, head.size).name;
        }
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable %2 is damaged (its compressed data at byte %3 does "
                                         "not decompress cleanly)")
                 .arg(q(path), name.empty() ? QStringLiteral("?") : q(name))
                 .arg(offset));
    }
    return result;
}

/// Walks the top-level data elements of a v5 file: each one must end inside the file (libmatio stops listing at a
/// cut-off variable without saying so, which would make a truncated file look like a shorter one), each compressed
/// one must decompress cleanly, and each variable must be consistent inside (`validateMatrix`). Returns the payload
/// bytes of each variable by name.
std::map<std::string, uint64_t> checkV5Elements(const std::string& path) {
    std::map<std::string, uint64_t> payloads;
    std::ifstream in(path, std::ios::binary);
    unsigned char header[128];
    if (!in.read(reinterpret_cast<char*>(header), sizeof(header))) {
        fail(QCoreApplication::translate("rimu", "%1: truncated inside the 128-byte MATLAB header").arg(q(path)));
    }
    in.seekg(0, std::ios::end);
    const auto size = static_cast<uint64_t>(in.tellg());
    // The endian indicator 'MI' as a 16-bit value: read back as "IM" when the file is little-endian.
    const bool swap = header[126] == 'M' && header[127] == 'I';
    uint64_t pos = 128;
    std::vector<unsigned char> input;
    std::vector<unsigned char> output;
    while (pos < size) {
        unsigned char tag[8];
        in.seekg(static_cast<std::streamoff>(pos));
        if (size - pos < 8 || !in.read(reinterpret_cast<char*>(tag), sizeof(tag))) {
            fail(QCoreApplication::translate("rimu", "%1: truncated (an incomplete variable header at byte %2)")
                     .arg(q(path))
                     .arg(pos));
        }
        const uint32_t type = word(tag, swap);
        const uint64_t declared = word(tag + 4, swap);
        uint64_t bytes = declared;
        if ((type >> 16) != 0) {
            bytes = 0;  // a "small data element" keeps its data inside the tag
        } else if (type != 15) {
            bytes = (bytes + 7) / 8 * 8;  // uncompressed elements are padded to 8 bytes
        }
        if (pos + 8 + bytes > size) {
            fail(QCoreApplication::translate("rimu",
                                             "%1: truncated (the variable at byte %2 needs %3 bytes, the file "
                                             "ends after %4)")
                     .arg(q(path))
                     .arg(pos)
                     .arg(bytes + 8)
                     .arg(size - pos));
        }
        Payload payload;
        payload.swap = swap;
        bool matrix = false;
        if (type == 15) {
            Inflated z = checkCompressed(in, pos + 8, bytes, swap, path, input, output);
            if (z.bytes.size() >= 8 && word(z.bytes.data(), swap) == 14) {
                matrix = true;
                payload.size = std::min<uint64_t>(word(z.bytes.data() + 4, swap), z.total - 8);
                payload.bytes.assign(z.bytes.begin() + 8, z.bytes.end());
                if (payload.bytes.size() > payload.size) {
                    payload.bytes.resize(static_cast<size_t>(payload.size));
                }
            }
        } else if (type == 14) {
            matrix = true;
            payload.size = declared;
            payload.bytes.resize(
                static_cast<size_t>(std::min<uint64_t>(declared, declared <= kKeepBytes ? declared : kHeadBytes)));
            in.seekg(static_cast<std::streamoff>(pos + 8));
            in.read(reinterpret_cast<char*>(payload.bytes.data()), static_cast<std::streamsize>(payload.bytes.size()));
        }
        if (matrix) {
            const MatrixHeader h = parseMatrixHeader(payload, 0, payload.size);
            validateMatrix(payload, 0, payload.size, 0, path, h.name);
            if (h.fit == Fit::Ok && !h.name.empty()) {
                payloads.emplace(h.name, payload.size);  // libmatio finds the first of equal names
            }
        }
        pos += 8 + bytes;
    }
    return payloads;
}

/// Memory libmatio allocates for `var` and what it holds (read with Mat_VarReadInfo: cells and struct fields are
/// known, their data is not read yet), in bytes; saturates.
uint64_t declaredMemory(const matvar_t* var, int depth) {
    if (var == nullptr || depth > 64) {
        return 0;
    }
    uint64_t n = 1;
    for (int i = 0; i < var->rank; ++i) {
        n = saturatingMul(n, var->dims[i]);
    }
    switch (var->class_type) {
        case MAT_C_CELL:
        case MAT_C_STRUCT: {
            const uint64_t per =
                var->class_type == MAT_C_CELL ? 1 : Mat_VarGetNumberOfFields(const_cast<matvar_t*>(var));
            const uint64_t count = saturatingMul(n, per);
            uint64_t total = saturatingMul(count, sizeof(matvar_t*));
            const auto* children = static_cast<matvar_t* const*>(var->data);
            if (children != nullptr && count <= var->nbytes / sizeof(matvar_t*)) {
                for (uint64_t i = 0; i < count; ++i) {
                    total = saturatingAdd(total, declaredMemory(children[i], depth + 1));
                }
            }
            return total;
        }
        case MAT_C_SPARSE:
            return 0;  // sized by its stored non-zeros, not by its dimensions
        default: {
            const size_t size = Mat_SizeOfClass(var->class_type);
            return saturatingMul(saturatingMul(n, size == 0 ? 1 : size), var->isComplex != 0 ? 2 : 1);
        }
    }
}

}  // namespace

std::map<std::string, uint64_t> checkV5File(const std::string& path) { return checkV5Elements(path); }

int matHeaderVersion(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    unsigned char h[128];
    if (!in.read(reinterpret_cast<char*>(h), sizeof(h))) {
        return 0;
    }
    int version = 0;
    if (h[126] == 'I' && h[127] == 'M') {
        version = h[124] | (h[125] << 8);
    } else if (h[126] == 'M' && h[127] == 'I') {
        version = (h[124] << 8) | h[125];
    }
    return version == 0x0100 || version == 0x0200 ? version : 0;
}

bool plausibleMemory(uint64_t declaredBytes, uint64_t payloadBytes) {
    // Every stored element takes at least one byte of the payload and at most 16 bytes of memory (complex double).
    return declaredBytes <= saturatingAdd(saturatingMul(payloadBytes, 16), 65536);
}

std::string MatMatrix::shape() const { return std::to_string(rows) + "×" + std::to_string(cols); }

MatVarPtr::~MatVarPtr() { Mat_VarFree(m_var); }

MatVarPtr& MatVarPtr::operator=(MatVarPtr&& o) noexcept {
    if (this != &o) {
        Mat_VarFree(m_var);
        m_var = o.m_var;
        o.m_var = nullptr;
    }
    return *this;
}

bool looksLikeMatFile(const std::string& head) {
    static const char kV5[] = "MATLAB 5.0 MAT-file";
    static const char kV73[] = "MATLAB 7.3 MAT-file";
    static const char kHdf5[] = "\x89HDF\r\n\x1a\n";
    if (head.compare(0, sizeof(kV5) - 1, kV5) == 0 || head.compare(0, sizeof(kV73) - 1, kV73) == 0) {
        return true;
    }
    // A v7.3 file is HDF5 with a 512-byte user block; HDF5 looks for its signature at 0, 512, 1024, ...
    for (size_t offset : {size_t(0), size_t(512)}) {
        if (head.size() >= offset + 8 && head.compare(offset, 8, kHdf5, 8) == 0) {
            return true;
        }
    }
    return false;
}

MatFile::MatFile(const std::string& path) : m_path(path) {
    if (matHeaderVersion(path) == 0) {
        // libmatio would fall back to the header-less v4 format for anything else, an empty file included
        std::ifstream probe(path, std::ios::binary);
        fail(probe ? QCoreApplication::translate("rimu", "%1: not a MATLAB v5 or v7.3 file").arg(q(path))
                   : QCoreApplication::translate("rimu",
                                                 "%1: not a readable MATLAB file (truncated or damaged "
                                                 "header)")
                         .arg(q(path)));
    }
    m_mat = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
    if (m_mat == nullptr) {
        fail(QCoreApplication::translate("rimu", "%1: not a readable MATLAB file (truncated or damaged header)")
                 .arg(q(path)));
    }
    if (Mat_GetVersion(m_mat) != MAT_FT_MAT5 && Mat_GetVersion(m_mat) != MAT_FT_MAT73) {
        // libmatio falls back to the header-less v4 format for anything else, an empty file included.
        Mat_Close(m_mat);
        m_mat = nullptr;
        fail(QCoreApplication::translate("rimu", "%1: not a MATLAB v5 or v7.3 file").arg(q(path)));
    }
    if (Mat_GetVersion(m_mat) == MAT_FT_MAT5) {
        try {
            m_payloads = checkV5Elements(path);
        } catch (...) {
            Mat_Close(m_mat);
            m_mat = nullptr;
            throw;
        }
    }
}

MatFile::~MatFile() {
    if (m_mat != nullptr) {
        Mat_Close(m_mat);
    }
}

const std::vector<std::string>& MatFile::variableNames() {
    if (!m_names) {
        std::vector<std::string> names;
        if (Mat_Rewind(m_mat) != 0) {
            fail(QCoreApplication::translate("rimu", "%1: cannot read the variable directory").arg(q(m_path)));
        }
        // libmatio stops at the first entry it cannot parse; a cut-off file therefore lists fewer variables, and
        // the importers report the first one that is missing.
        while (matvar_t* v = Mat_VarReadNextInfo(m_mat)) {
            if (v->name != nullptr && v->name[0] != '\0') {
                names.emplace_back(v->name);
            }
            Mat_VarFree(v);
        }
        m_names = std::move(names);
    }
    return *m_names;
}

bool MatFile::has(const std::string& name) {
    for (const auto& n : variableNames()) {
        if (n == name) {
            return true;
        }
    }
    return false;
}

matvar_t* MatFile::readInfo(const std::string& name) {
    if (!has(name)) {
        return nullptr;
    }
    matvar_t* v = Mat_VarReadInfo(m_mat, name.c_str());
    if (v == nullptr) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 cannot be read (file truncated or damaged)")
                 .arg(q(m_path), q(name)));
    }
    return v;
}

matvar_t* MatFile::readVariable(const std::string& name) {
    MatVarPtr info(readInfo(name));
    if (!info) {
        return nullptr;
    }
    size_t n = 0;
    const auto payload = m_payloads.find(name);
    if (!elementCount(info.get(), n) ||
        (payload != m_payloads.end() && !plausibleMemory(declaredMemory(info.get(), 0), payload->second))) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 declares an impossible size (file damaged)")
                 .arg(q(m_path), q(name)));
    }
    matvar_t* v = Mat_VarRead(m_mat, name.c_str());
    if (v == nullptr) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 cannot be read (file truncated or damaged)")
                 .arg(q(m_path), q(name)));
    }
    return v;
}

std::optional<MatMatrix> MatFile::numeric(const std::string& name) {
    MatVarPtr v(readVariable(name));
    if (!v) {
        return std::nullopt;
    }
    return toMatrix(v.get(), m_path, name);
}

std::optional<std::string> MatFile::text(const std::string& name) {
    MatVarPtr v(readVariable(name));
    if (!v) {
        return std::nullopt;
    }
    return toText(v.get(), m_path, name);
}

MatMatrix toMatrix(const matvar_t* var, const std::string& file, const std::string& what) {
    if (var == nullptr) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 is missing").arg(q(file), q(what)));
    }
    if (var->isComplex != 0 || var->class_type == MAT_C_SPARSE) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 must be a real, full numeric array")
                 .arg(q(file), q(what)));
    }
    if (var->rank != 2) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 must be a 2-D array, it has %3 dimensions")
                 .arg(q(file), q(what))
                 .arg(var->rank));
    }
    MatMatrix m;
    m.rows = var->dims[0];
    m.cols = var->dims[1];
    m.logical = var->isLogical != 0;
    size_t n = 0;
    if (!elementCount(var, n)) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 declares an impossible size (file damaged)")
                 .arg(q(file), q(what)));
    }
    if (var->class_type == MAT_C_EMPTY || n == 0) {
        m.rows = var->class_type == MAT_C_EMPTY ? 0 : m.rows;
        m.cols = var->class_type == MAT_C_EMPTY ? 0 : m.cols;
        return m;
    }
    size_t elementSize = 0;
    switch (var->class_type) {
        case MAT_C_DOUBLE:
            elementSize = sizeof(double);
            break;
        case MAT_C_SINGLE:
            elementSize = sizeof(float);
            break;
        case MAT_C_INT8:
        case MAT_C_UINT8:
            elementSize = 1;
            break;
        case MAT_C_INT16:
        case MAT_C_UINT16:
            elementSize = 2;
            break;
        case MAT_C_INT32:
        case MAT_C_UINT32:
            elementSize = 4;
            break;
        case MAT_C_INT64:
        case MAT_C_UINT64:
            elementSize = 8;
            break;
        default:
            fail(QCoreApplication::translate("rimu",
                                             "%1: variable %2 must be numeric (it is a cell, struct, text or "
                                             "object)")
                     .arg(q(file), q(what)));
    }
    if (var->data == nullptr || var->nbytes < n * elementSize) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable %2 has fewer data bytes than its size needs (file "
                                         "truncated or damaged)")
                 .arg(q(file), q(what)));
    }
    m.data.resize(n);
    switch (var->class_type) {
        case MAT_C_DOUBLE:
            copyAs<double>(var->data, n, m.data);
            break;
        case MAT_C_SINGLE:
            copyAs<float>(var->data, n, m.data);
            break;
        case MAT_C_INT8:
            copyAs<int8_t>(var->data, n, m.data);
            break;
        case MAT_C_UINT8:
            copyAs<uint8_t>(var->data, n, m.data);
            break;
        case MAT_C_INT16:
            copyAs<int16_t>(var->data, n, m.data);
            break;
        case MAT_C_UINT16:
            copyAs<uint16_t>(var->data, n, m.data);
            break;
        case MAT_C_INT32:
            copyAs<int32_t>(var->data, n, m.data);
            break;
        case MAT_C_UINT32:
            copyAs<uint32_t>(var->data, n, m.data);
            break;
        case MAT_C_INT64:
            copyAs<int64_t>(var->data, n, m.data);
            break;
        case MAT_C_UINT64:
            copyAs<uint64_t>(var->data, n, m.data);
            break;
        default:
            break;
    }
    return m;
}

std::string toText(const matvar_t* var, const std::string& file, const std::string& what) {
    if (var == nullptr) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 is missing").arg(q(file), q(what)));
    }
    if (var->class_type == MAT_C_EMPTY) {
        return std::string();
    }
    if (var->class_type != MAT_C_CHAR || var->rank != 2) {
        fail(QCoreApplication::translate("rimu", "%1: variable %2 must be text (a char array)").arg(q(file), q(what)));
    }
    const size_t rows = var->dims[0];
    const size_t cols = var->dims[1];
    if (var->data == nullptr || rows == 0 || cols == 0) {
        return std::string();
    }
    if (var->data_type == MAT_T_UTF8) {
        // UTF-8 text has no fixed bytes per character, so only a single row can be split safely.
        std::string s(static_cast<const char*>(var->data), var->nbytes);
        const size_t nul = s.find('\0');
        return nul == std::string::npos ? s : s.substr(0, nul);
    }
    const size_t n = rows * cols;
    QString out;
    const bool wide = var->data_type == MAT_T_UINT16 || var->data_type == MAT_T_UTF16 || var->data_type == MAT_T_INT16;
    const size_t unit = wide ? 2 : 1;
    if (var->nbytes < n * unit) {
        fail(QCoreApplication::translate("rimu",
                                         "%1: variable %2 has fewer data bytes than its size needs (file "
                                         "truncated or damaged)")
                 .arg(q(file), q(what)));
    }
    for (size_t r = 0; r < rows; ++r) {
        if (r > 0) {
            out += QLatin1Char('\n');
        }
        QString row;
        for (size_t c = 0; c < cols; ++c) {
            const size_t i = c * rows + r;
            if (wide) {
                uint16_t u = 0;
                std::memcpy(&u, static_cast<const char*>(var->data) + 2 * i, 2);
                row += QChar(u);
            } else {
                row += QLatin1Char(static_cast<const char*>(var->data)[i]);
            }
        }
        out += row;
    }
    return out.toStdString();
}

}  // namespace rimu::engine::detail
