// SPDX-License-Identifier: Apache-2.0
// Damaged MATLAB v5 files of the kinds MatImportFuzz found, built here byte by byte: dimensions or lengths that a
// damaged size field inflates (libmatio would allocate gigabytes, or spend seconds clearing them), a damaged header
// text over a valid version word, a version libmatio would read as header-less v4, and implausible sample rates.
// Each must be an InputError that names the file (and the variable), quickly and without a large allocation.
#include "IoTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace rimu::engine;
using rimu::test::ScratchDir;
using rimu::test::TestVar;

void put32(std::string& s, uint32_t v) {
    for (int i = 0; i < 4; ++i) {
        s.push_back(static_cast<char>((v >> (8 * i)) & 0xFFU));
    }
}

void pad8(std::string& s) {
    while (s.size() % 8 != 0) {
        s.push_back('\0');
    }
}

/// The 128-byte v5 header (little-endian) with `text` and `version`.
std::string header(const std::string& text = "MATLAB 5.0 MAT-file, written by MatRobustnessTest",
                   uint16_t version = 0x0100) {
    std::string h = text;
    h.resize(116, ' ');
    h.append(8, '\0');
    h.push_back(static_cast<char>(version & 0xFF));
    h.push_back(static_cast<char>(version >> 8));
    h += "IM";
    return h;
}

/// A miMATRIX payload (without its tag) of class double: flags, dims, name, real data; `nameLength` may lie.
std::string doubleMatrix(const std::string& name, int32_t rows, int32_t cols, const std::vector<double>& data,
                         uint32_t nameLength = 0) {
    std::string p;
    put32(p, 6);  // miUINT32 array flags
    put32(p, 8);
    put32(p, 6);  // mxDOUBLE_CLASS
    put32(p, 0);
    put32(p, 5);  // miINT32 dimensions
    put32(p, 8);
    put32(p, static_cast<uint32_t>(rows));
    put32(p, static_cast<uint32_t>(cols));
    put32(p, 1);  // miINT8 name
    put32(p, nameLength != 0 ? nameLength : static_cast<uint32_t>(name.size()));
    p += name;
    pad8(p);
    put32(p, 9);  // miDOUBLE data
    put32(p, static_cast<uint32_t>(8 * data.size()));
    for (double d : data) {
        char b[8];
        std::memcpy(b, &d, 8);
        p.append(b, 8);
    }
    return p;
}

std::string element(const std::string& payload) {
    std::string e;
    put32(e, 14);  // miMATRIX
    put32(e, static_cast<uint32_t>(payload.size()));
    return e + payload;
}

/// A 1×1 cell named `name` around `inner` (a miMATRIX payload), whose tag claims `innerClaim` bytes.
std::string cellAround(const std::string& name, const std::string& inner, uint32_t innerClaim) {
    std::string p;
    put32(p, 6);
    put32(p, 8);
    put32(p, 1);  // mxCELL_CLASS
    put32(p, 0);
    put32(p, 5);
    put32(p, 8);
    put32(p, 1);
    put32(p, 1);
    put32(p, 1);
    put32(p, static_cast<uint32_t>(name.size()));
    p += name;
    pad8(p);
    put32(p, 14);
    put32(p, innerClaim);
    p += inner;
    return p;
}

/// The error of loadRecording and of importLabMat; both must refuse, quickly.
std::vector<std::string> errors(const std::string& path) {
    std::vector<std::string> out;
    for (int which = 0; which < 2; ++which) {
        const auto start = std::chrono::steady_clock::now();
        try {
            if (which == 0) {
                loadRecording(path);
            } else {
                importLabMat(path);
            }
            out.emplace_back();
        } catch (const InputError& e) {
            out.emplace_back(e.what());
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        EXPECT_LT(seconds, 1.0) << path << ": refusing took " << seconds << " s";
    }
    return out;
}

void expectRefused(const std::string& path, const std::vector<std::string>& parts) {
    for (const std::string& e : errors(path)) {
        ASSERT_FALSE(e.empty()) << path << " was accepted";
        EXPECT_NE(e.find(path), std::string::npos) << e;
        for (const std::string& p : parts) {
            EXPECT_NE(e.find(p), std::string::npos) << "'" << p << "' not in: " << e;
        }
    }
}

TEST(MatRobustness, TheBuilderWritesAFileLibmatioReads) {
    // the control: the same bytes with honest sizes import
    ScratchDir dir;
    const std::string path = dir.file("honest.mat");
    rimu::test::writeBytes(path, header() + element(doubleMatrix("giro_imu", 3, 2, {1, 2, 3, 4, 5, 6})) +
                                     element(doubleMatrix("t_imu", 1, 2, {0.0, 0.01})) +
                                     element(doubleMatrix("MICRO_TESLA_MAX", 1, 1, {40.0})));
    for (const Recording& r : {loadRecording(path), importLabMat(path)}) {
        ASSERT_EQ(r.size(), 2u);
        EXPECT_EQ(r.stream(streams::kLsmGyr)->raw[1].z, 6.0);
    }
}

TEST(MatRobustness, DimensionsBeyondTheStoredBytesAreRefusedBeforeAllocation) {
    ScratchDir dir;
    const std::string path = dir.file("huge_dims.mat");
    // 3 × 2^28 doubles (6 GiB) declared, 6 values stored
    rimu::test::writeBytes(path, header() + element(doubleMatrix("giro_imu", 3, 1 << 28, {1, 2, 3, 4, 5, 6})));
    expectRefused(path, {"giro_imu", "dimensions"});
    // the same under a damaged header text: libmatio reads the version word only, so must the lab importer's
    // check (the content detection already refuses the file for its text)
    const std::string text = dir.file("huge_dims_bad_text.mat");
    rimu::test::writeBytes(
        text, header("MATLAB 5.\xd0\xdf garbage") + element(doubleMatrix("giro_imu", 3, 1 << 28, {1, 2, 3, 4, 5, 6})));
    const std::vector<std::string> e = errors(text);
    EXPECT_NE(e[0].find(text), std::string::npos) << e[0];
    EXPECT_NE(e[1].find("giro_imu"), std::string::npos) << e[1];
    EXPECT_NE(e[1].find("dimensions"), std::string::npos) << e[1];
    // negative dimensions
    const std::string negative = dir.file("negative_dims.mat");
    rimu::test::writeBytes(negative, header() + element(doubleMatrix("giro_imu", 3, -2, {1, 2, 3, 4, 5, 6})));
    expectRefused(negative, {"giro_imu"});
}

TEST(MatRobustness, LengthsOverrunningTheirElementAreRefused) {
    ScratchDir dir;
    const std::string name = dir.file("long_name.mat");
    rimu::test::writeBytes(name, header() + element(doubleMatrix("giro_imu", 1, 1, {1}, 0xF8000008U)));
    expectRefused(name, {"damaged"});
    // a cell whose element claims more bytes than the cell holds
    const std::string cell = dir.file("cell_overrun.mat");
    const std::string inner = doubleMatrix("", 1, 1, {2.5});
    rimu::test::writeBytes(cell, header() + element(cellAround("acc_bno", inner, 4096)));
    expectRefused(cell, {"acc_bno", "damaged"});
    // and a cell whose element declares huge dimensions
    const std::string nested = dir.file("cell_huge_dims.mat");
    const std::string big = doubleMatrix("", 1 << 30, 4, {2.5});
    rimu::test::writeBytes(nested, header() + element(cellAround("acc_bno", big, static_cast<uint32_t>(big.size()))));
    expectRefused(nested, {"acc_bno", "dimensions"});
}

TEST(MatRobustness, VersionsOtherThanV5AndV73AreNotHandedToLibmatio) {
    // libmatio would parse them as header-less v4 files
    ScratchDir dir;
    const std::string path = dir.file("version3.mat");
    rimu::test::writeBytes(
        path, header("MATLAB 5.0 MAT-file", 0x0300) + element(doubleMatrix("giro_imu", 3, 2, {1, 2, 3, 4, 5, 6})));
    expectRefused(path, {"not a MATLAB v5 or v7.3 file"});
    const std::string noEndian = dir.file("no_endian.mat");
    std::string h = header();
    h[126] = 'X';
    rimu::test::writeBytes(noEndian, h + element(doubleMatrix("giro_imu", 3, 2, {1, 2, 3, 4, 5, 6})));
    expectRefused(noEndian, {"not a MATLAB v5 or v7.3 file"});
}

TEST(MatRobustness, ImplausibleSampleRatesAreNamed) {
    ScratchDir dir;
    const std::vector<TestVar> workspace = rimu::test::aquireTempWorkspace(20, false);
    for (const double fs : {1e-300, 2e6}) {
        // without a time variable the times would be k/fs
        std::vector<TestVar> vars = rimu::test::without(workspace, "t");
        vars = rimu::test::replaced(vars, TestVar::scalar("fs", fs));
        const std::string path = dir.file("fs.mat");
        rimu::test::writeMat(path, vars);
        expectRefused(path, {"'fs'"});
    }
}

TEST(MatRobustness, ExtremeActionCodesAndQuaternions) {
    ScratchDir dir;
    const std::vector<TestVar> workspace = rimu::test::aquireTempWorkspace(20, false);
    // an ACTION beyond int (MatImportFuzz: the conversion was undefined behaviour)
    for (const double action : {1e300, -1.0, 170.5}) {
        const std::string path = dir.file("action.mat");
        rimu::test::writeMat(path, rimu::test::replaced(workspace, TestVar::scalar("ACTION", action)));
        expectRefused(path, {"'ACTION'"});
    }
    // quaternion counts whose squares overflow or underflow still normalise (MatImportFuzz: they became zero)
    std::vector<double> q = rimu::test::findVar(workspace, "Q").data;
    for (size_t i = 0; i < 4; ++i) {
        q[i] = 1e300 * static_cast<double>(i + 1);
        q[4 + i] = 1e-300 * static_cast<double>(i + 1);
    }
    const std::string path = dir.file("extreme_q.mat");
    rimu::test::writeMat(path, rimu::test::replaced(workspace, TestVar::matrix("Q", 4, 20, q)));
    const Recording r = loadRecording(path);
    for (size_t k = 0; k < 2; ++k) {
        EXPECT_NEAR(r.bnoQuat[k].norm(), 1.0, 1e-12) << "sample " << k;
        EXPECT_NEAR(r.bnoQuat[k].x / r.bnoQuat[k].w, 2.0, 1e-12) << "sample " << k;
    }
}

}  // namespace
