// SPDX-License-Identifier: Apache-2.0
// Writes the seed corpus of MatImportFuzz: small synthetic MATLAB v5 files in each layout the importers read (a
// com_jig_rimu jig run with com_vector or with the user lists, aquireIMU_BNO_4 and its 0xAA temperature variant, an
// aquire_long_term file, a BROAD trial, our .mat export, a LIS3MDL calibration, and variables of unusual classes),
// uncompressed and zlib-compressed. Made-up numbers only, 8 samples each, so that the fuzzer's mutations reach the
// structure rather than bulk data. The committed tests/fuzz/corpus/mat/ was written by
//   build/host-fuzz/bin/MatFuzzCorpus tests/fuzz/corpus/mat
#include <matio.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace {

constexpr size_t kN = 8;

class Writer {
public:
    Writer(const std::string& path, bool compress) : m_path(path), m_compress(compress) {
        m_mat = Mat_CreateVer(path.c_str(), nullptr, MAT_FT_MAT5);
    }
    ~Writer() {
        if (m_mat != nullptr) {
            Mat_Close(m_mat);
        }
    }
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;
    bool ok() const { return m_mat != nullptr && m_ok; }

    void put(matvar_t* v) {
        if (v == nullptr || Mat_VarWrite(m_mat, v, m_compress ? MAT_COMPRESSION_ZLIB : MAT_COMPRESSION_NONE) != 0) {
            m_ok = false;
        }
        Mat_VarFree(v);
    }
    /// rows×cols doubles, column-major.
    void matrix(const char* name, size_t rows, size_t cols, std::vector<double> data) {
        put(doubles(name, rows, cols, data));
    }
    void scalar(const char* name, double v) { matrix(name, 1, 1, {v}); }
    void row(const char* name, const std::vector<double>& v) { matrix(name, 1, v.size(), v); }
    void text(const char* name, const std::string& s) { put(chars(name, s)); }

    /// A matvar that copies its data (MAT_F_DONT_COPY_DATA is not set), so the temporaries may go.
    static matvar_t* doubles(const char* name, size_t rows, size_t cols, std::vector<double>& data) {
        size_t dims[2] = {rows, cols};
        return Mat_VarCreate(name, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, data.data(), 0);
    }
    static matvar_t* chars(const char* name, std::string s) {
        size_t dims[2] = {1, s.size()};
        return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT8, 2, dims, s.data(), 0);
    }
    /// Text as UTF-16 code units, as our exporter writes it (libmatio loses the struct fields that follow a UTF-8
    /// char field when it reads them back).
    static matvar_t* wideChars(const char* name, const std::string& s) {
        std::vector<uint16_t> units(s.begin(), s.end());
        size_t dims[2] = {1, units.size()};
        return Mat_VarCreate(name, MAT_C_CHAR, MAT_T_UINT16, 2, dims, units.data(), 0);
    }

private:
    std::string m_path;
    bool m_compress;
    bool m_ok = true;
    mat_t* m_mat = nullptr;
};

/// Deterministic counts around `centre` (3×kN or 4×kN), the last sample all zero when `zeroLast`.
std::vector<double> counts(size_t rows, double centre, int seed, bool zeroLast) {
    std::vector<double> v(rows * kN);
    uint32_t x = static_cast<uint32_t>(seed) * 2654435761U + 1U;
    for (size_t c = 0; c < kN; ++c) {
        for (size_t r = 0; r < rows; ++r) {
            x = x * 1664525U + 1013904223U;
            const double d = static_cast<double>(static_cast<int>(x >> 24) - 128);
            v[c * rows + r] = zeroLast && c + 1 == kN ? 0.0 : centre + d;
        }
    }
    return v;
}

std::vector<double> scaled(std::vector<double> v, double f) {
    for (double& x : v) {
        x *= f;
    }
    return v;
}

std::vector<double> imuTime() {
    std::vector<double> t(kN);
    for (size_t k = 0; k < kN; ++k) {
        t[k] = static_cast<double>(k) / 100.0;
    }
    return t;
}

struct Imu {
    std::vector<double> giroImu, accImu, magImu, accBno, magBno, giroBno, q;
};

Imu imu(bool zeroLast) {
    Imu m;
    m.giroImu = counts(3, 10.0, 1, zeroLast);
    m.accImu = counts(3, 4000.0, 2, zeroLast);
    m.magImu = counts(3, 15000.0, 3, zeroLast);
    m.accBno = counts(3, 980.0, 4, zeroLast);
    m.magBno = counts(3, 300.0, 5, zeroLast);
    m.giroBno = counts(3, 0.0, 6, zeroLast);
    m.q = counts(4, 0.0, 7, zeroLast);
    for (size_t c = 0; c + 1 < kN || (!zeroLast && c < kN); ++c) {
        m.q[c * 4] = 16000.0;
    }
    return m;
}

void writeRaw(Writer& w, const Imu& m, bool withBnoMag) {
    w.matrix("giro_imu", 3, kN, m.giroImu);
    w.matrix("acc_imu", 3, kN, m.accImu);
    w.matrix("mag_imu", 3, kN, m.magImu);
    w.matrix("acc_bno", 3, kN, m.accBno);
    w.matrix("mag_bno", 3, kN, withBnoMag ? m.magBno : std::vector<double>(3 * kN, 0.0));
    w.matrix("giro_bno", 3, kN, m.giroBno);
    w.matrix("Q", 4, kN, m.q);
}

bool jigRun(const std::string& dir, bool compress, bool lists) {
    Writer w(dir + (lists ? "/jig_run_lists" : "/jig_run_a5") + (compress ? "_z.mat" : ".mat"), compress);
    const Imu m = imu(true);
    writeRaw(w, m, true);
    w.matrix("giro_imu_dps", 3, kN, scaled(m.giroImu, 1000.0 / 32768.0));
    w.matrix("acc_imu_g", 3, kN, scaled(m.accImu, 8.0 / 32768.0));
    w.matrix("mag_imu_gaus", 3, kN, scaled(m.magImu, 40.0 / 32768.0));
    w.matrix("acc_bno_g", 3, kN, scaled(m.accBno, 8.0 / 8192.0));
    w.matrix("mag_bno_gaus", 3, kN, scaled(m.magBno, 40.0 / 16384.0));
    w.matrix("giro_bno_dps", 3, kN, scaled(m.giroBno, 2000.0 / 32768.0));
    w.row("t_imu", imuTime());
    w.scalar("fs", 100.0);
    w.scalar("ACTION", 165.0);
    w.scalar("MICRO_TESLA_MAX", 40.0);
    w.row("msg", {83, 172, 165, 0, 1});
    if (lists) {
        w.row("base_angle", {5000, 90, 0});
        w.row("base_speed", {0, 30, 0});
        w.row("top_angle", {5000, 0, 45});
        w.row("top_speed", {0, 0, 20});
    } else {
        w.row("com_vector", {0, 5000, 0, 5000, 30, 800, 0, 0, -32768, 0, -32768, 0});
        w.matrix("com_data", 3, 2, {0.0, 0.0, 0.0, 5.0028, 0.0, 0.0});
        w.row("t", {0.0, 1.0 / 360.0, 2.0 / 360.0});
        w.row("real_base_angle", {0.0, 0.0, 0.0});
        w.row("real_top_angle", {0.0, 0.0, 0.0});
    }
    w.row("t_rec",
          lists ? std::vector<double>{0.0, 0.01, 0.02, 0.03, 0.04} : std::vector<double>{0.0, 0.01, 0.02, 0.03});
    w.scalar("jig_rec", 69.0);
    w.text("description", "fuzz seed");
    return w.ok();
}

bool aquire(const std::string& dir, bool compress, bool temperatureVariant) {
    Writer w(dir + (temperatureVariant ? "/aquire_temp_aa" : "/aquire_bno4") + (compress ? "_z.mat" : ".mat"),
             compress);
    const Imu m = imu(temperatureVariant);
    writeRaw(w, m, !temperatureVariant);
    w.matrix("giro_imu_dps", 3, kN, scaled(m.giroImu, 1000.0 / 32768.0));
    w.matrix("acc_imu_g", 3, kN, scaled(m.accImu, 8.0 / 32768.0));
    w.matrix("mag_imu_gaus", 3, kN, scaled(m.magImu, 4.0 / 32768.0));
    w.matrix("acc_bno_g", 3, kN, scaled(m.accBno, 8.0 / 8192.0));
    w.matrix("giro_bno_dps", 3, kN, scaled(m.giroBno, 2000.0 / 32768.0));
    if (temperatureVariant) {
        std::vector<double> raw = counts(1, 90.0, 8, true);
        w.row("temperature", raw);
        for (double& x : raw) {
            x = x * 0.0625 + 25.0;
        }
        w.row("temperature_C", raw);
        w.scalar("ACTION", 170.0);
    } else {
        std::vector<double> mag = m.magBno;
        for (size_t c = 0; c < kN; ++c) {
            mag[c * 3] *= 1300.0 / 8192.0 / 100.0;
            mag[c * 3 + 1] *= 1300.0 / 8192.0 / 100.0;
            mag[c * 3 + 2] *= 2500.0 / 32768.0 / 100.0;
        }
        w.matrix("mag_bno_gaus", 3, kN, mag);
        w.scalar("ACTION", 165.0);
    }
    w.row("t", imuTime());
    w.scalar("fs", 100.0);
    w.scalar("MICRO_TESLA_XY_MAX", 1300.0);
    w.scalar("MICRO_TESLA_Z_MAX", 2500.0);
    w.scalar("GAUSS_MAX_IMU", 4.0);
    return w.ok();
}

bool longTerm(const std::string& dir) {
    Writer w(dir + "/long_term_z.mat", true);
    const Imu m = imu(false);
    w.matrix("acc_bno_g", 3, kN, scaled(m.accBno, 8.0 / 8192.0));
    w.matrix("acc_imu_g", 3, kN, scaled(m.accImu, 8.0 / 32768.0));
    w.matrix("giro_bno_dps", 3, kN, scaled(m.giroBno, 2000.0 / 32768.0));
    w.matrix("giro_imu_dps", 3, kN, scaled(m.giroImu, 1000.0 / 32768.0));
    w.scalar("i", 3.0);
    w.matrix("mag_imu_gaus", 3, kN, scaled(m.magImu, 4.0 / 32768.0));
    w.scalar("MICRO_TESLA_XY_MAX", 1300.0);
    w.scalar("MICRO_TESLA_Z_MAX", 2500.0);
    w.scalar("time_sample", 0.08);
    std::vector<double> t = counts(1, 90.0, 9, false);
    for (double& x : t) {
        x = x * 0.0625 + 25.0;
    }
    w.row("temperature_C", t);
    w.row("t", imuTime());
    w.matrix("Q", 4, kN, m.q);
    return w.ok();
}

bool broad(const std::string& dir, bool compress) {
    Writer w(dir + (compress ? "/broad_trial_z.mat" : "/broad_trial.mat"), compress);
    // N×3 / N×4 / N×1 as in the BROAD files
    auto transpose = [](const std::vector<double>& v, size_t rows) {
        std::vector<double> out(v.size());
        for (size_t c = 0; c < kN; ++c) {
            for (size_t r = 0; r < rows; ++r) {
                out[r * kN + c] = v[c * rows + r];
            }
        }
        return out;
    };
    w.matrix("imu_gyr", kN, 3, scaled(transpose(counts(3, 0.0, 10, false), 3), 0.001));
    w.matrix("imu_acc", kN, 3, scaled(transpose(counts(3, 9000.0, 11, false), 3), 0.001));
    w.matrix("imu_mag", kN, 3, scaled(transpose(counts(3, 40.0, 12, false), 3), 0.1));
    std::vector<double> q(4 * kN, 0.0);
    for (size_t k = 0; k < kN; ++k) {
        q[k] = 1.0;  // w column
    }
    q[kN + 3] = std::numeric_limits<double>::quiet_NaN();  // a lost optical sample
    w.matrix("opt_quat", kN, 4, q);
    std::vector<uint8_t> movement(kN, 1);
    movement[0] = 0;
    size_t dims[2] = {kN, 1};
    w.put(Mat_VarCreate("movement", MAT_C_UINT8, MAT_T_UINT8, 2, dims, movement.data(), MAT_F_LOGICAL));
    w.scalar("sampling_rate", 285.71428571428572);
    w.text("info", "synthetic trial");
    return w.ok();
}

/// Our export (Export.hpp): struct per stream, recording, jig, metadata cell, the marker last.
bool ourExport(const std::string& dir) {
    Writer w(dir + "/rimu_export_z.mat", true);
    const std::vector<double> t = imuTime();
    {
        const char* fields[] = {"stream", "unit", "rate_hz", "t", "values", "valid"};
        size_t one[2] = {1, 1};
        matvar_t* s = Mat_VarCreateStruct("lsm6ds33_gyr", 2, one, fields, 6);
        std::vector<double> tc = t;
        std::vector<double> values = counts(3, 0.0, 13, false);
        std::vector<double> rate{100.0};
        Mat_VarSetStructFieldByName(s, "stream", 0, Writer::wideChars("stream", "lsm6ds33.gyr"));
        Mat_VarSetStructFieldByName(s, "unit", 0, Writer::wideChars("unit", "deg/s"));
        Mat_VarSetStructFieldByName(s, "rate_hz", 0, Writer::doubles("rate_hz", 1, 1, rate));
        Mat_VarSetStructFieldByName(s, "t", 0, Writer::doubles("t", kN, 1, tc));
        Mat_VarSetStructFieldByName(s, "values", 0, Writer::doubles("values", kN, 3, values));
        std::vector<uint8_t> valid(kN, 1);
        valid[kN - 1] = 0;
        size_t vd[2] = {kN, 1};
        Mat_VarSetStructFieldByName(
            s, "valid", 0, Mat_VarCreate("valid", MAT_C_UINT8, MAT_T_UINT8, 2, vd, valid.data(), MAT_F_LOGICAL));
        w.put(s);
    }
    {
        const char* fields[] = {"name", "path", "kind", "lab_scaling", "rate_hz", "t"};
        size_t one[2] = {1, 1};
        matvar_t* s = Mat_VarCreateStruct("recording", 2, one, fields, 6);
        std::vector<double> tc = t;
        std::vector<double> rate{100.0};
        Mat_VarSetStructFieldByName(s, "name", 0, Writer::wideChars("name", "seed"));
        Mat_VarSetStructFieldByName(s, "path", 0, Writer::wideChars("path", "seed.mat"));
        Mat_VarSetStructFieldByName(s, "kind", 0, Writer::wideChars("kind", "jig_run"));
        Mat_VarSetStructFieldByName(s, "lab_scaling", 0, Writer::wideChars("lab_scaling", "jig_run"));
        Mat_VarSetStructFieldByName(s, "rate_hz", 0, Writer::doubles("rate_hz", 1, 1, rate));
        Mat_VarSetStructFieldByName(s, "t", 0, Writer::doubles("t", kN, 1, tc));
        w.put(s);
    }
    {
        std::vector<double> temp(kN, 31.5);
        w.matrix("temperature", kN, 1, temp);
        std::vector<double> q(4 * kN, 0.0);
        for (size_t k = 0; k < kN; ++k) {
            q[k] = 1.0;
        }
        w.matrix("bno_quat", kN, 4, q);
    }
    {
        const char* fields[] = {"commands", "reply_times", "t", "base", "top"};
        size_t one[2] = {1, 1};
        matvar_t* s = Mat_VarCreateStruct("jig", 2, one, fields, 5);
        std::vector<double> cmds{0, 30, 5000, 800, 0, 0, 5000, 0};  // 2×4, column-major
        std::vector<double> replies{0.0, 5.0, 8.0};
        std::vector<double> rt{0.0, 1.0}, rb{0.0, 0.0}, rp{0.0, 0.0};
        Mat_VarSetStructFieldByName(s, "commands", 0, Writer::doubles("commands", 2, 4, cmds));
        Mat_VarSetStructFieldByName(s, "reply_times", 0, Writer::doubles("reply_times", 3, 1, replies));
        Mat_VarSetStructFieldByName(s, "t", 0, Writer::doubles("t", 2, 1, rt));
        Mat_VarSetStructFieldByName(s, "base", 0, Writer::doubles("base", 2, 1, rb));
        Mat_VarSetStructFieldByName(s, "top", 0, Writer::doubles("top", 2, 1, rp));
        w.put(s);
    }
    {
        size_t dims[2] = {1, 2};
        matvar_t* cell = Mat_VarCreate("metadata", MAT_C_CELL, MAT_T_CELL, 2, dims, nullptr, 0);
        Mat_VarSetCell(cell, 0, Writer::wideChars("", "source"));
        Mat_VarSetCell(cell, 1, Writer::wideChars("", "fuzz seed"));
        w.put(cell);
    }
    w.put(Writer::wideChars("rimu_export", "rimu-mat 1"));
    return w.ok();
}

bool calibration(const std::string& dir) {
    Writer w(dir + "/lis_calibration.mat", false);
    w.matrix("Ca_imu", 3, 3, {0.48, 0.004, -0.003, 0.004, 0.48, -0.0006, -0.003, -0.0006, 0.5});
    w.matrix("Cb_imu", 3, 1, {-9.3, -5.1, -1.7});
    return w.ok();
}

/// Lab variable names with classes the importers must convert or refuse: int16 counts, single, complex, a cell, a
/// struct, text where numbers belong, an empty matrix and a 3-D array.
bool oddClasses(const std::string& dir, bool compress) {
    Writer w(dir + (compress ? "/odd_classes_z.mat" : "/odd_classes.mat"), compress);
    size_t dims[2] = {3, kN};
    std::vector<int16_t> gyro(3 * kN);
    for (size_t i = 0; i < gyro.size(); ++i) {
        gyro[i] = static_cast<int16_t>(static_cast<int>(i) * 37 - 300);
    }
    w.put(Mat_VarCreate("giro_imu", MAT_C_INT16, MAT_T_INT16, 2, dims, gyro.data(), 0));
    std::vector<float> acc(3 * kN, 0.5F);
    w.put(Mat_VarCreate("acc_imu", MAT_C_SINGLE, MAT_T_SINGLE, 2, dims, acc.data(), 0));
    std::vector<double> re(3 * kN, 1.0), im(3 * kN, 2.0);
    mat_complex_split_t z{re.data(), im.data()};
    w.put(Mat_VarCreate("mag_imu", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, &z, MAT_F_COMPLEX));
    size_t cd[2] = {1, 1};
    matvar_t* cell = Mat_VarCreate("acc_bno", MAT_C_CELL, MAT_T_CELL, 2, cd, nullptr, 0);
    std::vector<double> inner{1, 2, 3};
    Mat_VarSetCell(cell, 0, Writer::doubles("", 3, 1, inner));
    w.put(cell);
    const char* fields[] = {"x"};
    matvar_t* s = Mat_VarCreateStruct("giro_bno", 2, cd, fields, 1);
    std::vector<double> x{4.0};
    Mat_VarSetStructFieldByName(s, "x", 0, Writer::doubles("x", 1, 1, x));
    w.put(s);
    w.text("Q", "not numbers");
    w.matrix("t_imu", 0, 0, {});
    size_t d3[3] = {2, 2, 2};
    std::vector<double> cube(8, 1.0);
    w.put(Mat_VarCreate("fs", MAT_C_DOUBLE, MAT_T_DOUBLE, 3, d3, cube.data(), 0));
    return w.ok();
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: MatFuzzCorpus DIRECTORY\n");
        return 2;
    }
    const std::string dir = argv[1];
    bool ok = true;
    for (const bool z : {false, true}) {
        ok = jigRun(dir, z, false) && ok;
        ok = aquire(dir, z, false) && ok;
        ok = aquire(dir, z, true) && ok;
        ok = broad(dir, z) && ok;
        ok = oddClasses(dir, z) && ok;
    }
    ok = jigRun(dir, false, true) && ok;
    ok = longTerm(dir) && ok;
    ok = ourExport(dir) && ok;
    ok = calibration(dir) && ok;
    if (!ok) {
        std::fprintf(stderr, "MatFuzzCorpus: writing into %s failed\n", dir.c_str());
        return 1;
    }
    return 0;
}
