// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file MatVariables.hpp
/// Private helpers of the io area around libmatio: an owning file handle and conversions of MATLAB variables to
/// plain C++ values, each failure reported as an `InputError` that names the file and the variable. Not part of the
/// engine's public API (the matio types stay out of every other header).

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

struct _mat_t;    // NOLINT(bugprone-reserved-identifier): libmatio's own name for mat_t
struct matvar_t;  // libmatio's variable

namespace rimu::engine::detail {

/// @brief A real numeric MATLAB array converted to double, column-major as MATLAB stores it.
struct MatMatrix {
    size_t rows = 0;
    size_t cols = 0;
    std::vector<double> data;  ///< element (r, c) is data[c * rows + r]
    bool logical = false;      ///< stored as a MATLAB logical array

    double at(size_t r, size_t c) const { return data[c * rows + r]; }
    size_t size() const { return data.size(); }
    /// "R×C", for messages.
    std::string shape() const;
};

/// @brief A MATLAB file opened read-only (v5 or v7.3); closes it on destruction.
class MatFile {
public:
    /// @brief Opens `path`; throws `InputError` when libmatio cannot read it (missing, truncated header, not MATLAB).
    explicit MatFile(const std::string& path);
    ~MatFile();
    MatFile(const MatFile&) = delete;
    MatFile& operator=(const MatFile&) = delete;

    /// @brief Names of the variables in file order (objects without a name, e.g. MCOS subsystems, are skipped).
    /// Throws `InputError` when the file is cut off inside the variable directory.
    const std::vector<std::string>& variableNames();
    /// @brief True when a variable of that name exists.
    bool has(const std::string& name);
    /// @brief The real numeric or logical 2-D variable `name` as double, or nullopt when absent. Throws
    /// `InputError` (naming the file and the variable) for a non-numeric, complex, sparse, N-D or unreadable one.
    std::optional<MatMatrix> numeric(const std::string& name);
    /// @brief The char variable `name` as UTF-8 (rows joined by '\n'), or nullopt when absent; throws for a variable
    /// that is not text.
    std::optional<std::string> text(const std::string& name);
    /// @brief The whole variable `name` (data read), or nullptr when absent; the caller owns it (`Mat_VarFree`).
    /// Throws `InputError` when it cannot be read.
    matvar_t* readVariable(const std::string& name);
    /// @brief The file name, for messages.
    const std::string& path() const { return m_path; }

private:
    matvar_t* readInfo(const std::string& name);

    std::string m_path;
    _mat_t* m_mat = nullptr;
    std::optional<std::vector<std::string>> m_names;
    std::map<std::string, uint64_t> m_payloads;  ///< v5: stored bytes of each variable (checkV5File)
};

/// @brief Converts an already read variable (or struct field) to a numeric matrix; throws `InputError` naming
/// `file` and `what` when it is not real numeric/logical 2-D data.
MatMatrix toMatrix(const matvar_t* var, const std::string& file, const std::string& what);
/// @brief Converts an already read char variable to UTF-8; throws `InputError` when it is not text.
std::string toText(const matvar_t* var, const std::string& file, const std::string& what);

/// @brief Owns a variable returned by libmatio.
class MatVarPtr {
public:
    explicit MatVarPtr(matvar_t* v = nullptr) : m_var(v) {}
    ~MatVarPtr();
    MatVarPtr(const MatVarPtr&) = delete;
    MatVarPtr& operator=(const MatVarPtr&) = delete;
    MatVarPtr(MatVarPtr&& o) noexcept : m_var(o.m_var) { o.m_var = nullptr; }
    MatVarPtr& operator=(MatVarPtr&& o) noexcept;
    matvar_t* get() const { return m_var; }
    matvar_t* release() {
        matvar_t* v = m_var;
        m_var = nullptr;
        return v;
    }
    explicit operator bool() const { return m_var != nullptr; }

private:
    matvar_t* m_var;
};

/// @brief The structural check of a MATLAB v5 file: every top-level element ends inside the file, every compressed
/// one decompresses cleanly (zlib's checksum), and every variable's dimensions fit into its stored bytes. libmatio
/// checks none of this: it lists fewer variables of a cut-off file, imports damaged compressed data, and allocates
/// whatever a damaged size field says.
/// @return the payload bytes (decompressed) of each top-level variable by name
/// @throws InputError naming the file (and the variable, where known)
std::map<std::string, uint64_t> checkV5File(const std::string& path);

/// @brief The MAT-file version libmatio will read `path` as, decided as `Mat_Open` decides it from bytes 124–127 of
/// the 128-byte header (version word under a valid endian indicator, the descriptive text is not looked at):
/// 0x0100 (v5), 0x0200 (v7.3, HDF5), or 0 (anything else, which libmatio would try to parse as a header-less v4
/// file; we never let it).
int matHeaderVersion(const std::string& path);

/// @brief False when a variable declares more memory (`declaredBytes`, from its dimensions and class) than
/// `payloadBytes` stored bytes can describe: each stored element takes at least one byte and at most 16 in memory.
bool plausibleMemory(uint64_t declaredBytes, uint64_t payloadBytes);

/// @brief Quick content check of a file's first bytes: true for a MATLAB v5 header or a v7.3 (HDF5) file.
bool looksLikeMatFile(const std::string& head);

}  // namespace rimu::engine::detail
