// SPDX-License-Identifier: Apache-2.0
// libFuzzer target: arbitrary bytes as a MATLAB file through the content detection (`loadRecording`, which runs the
// v5 structural check of the io area), and directly through the lab importer (with its own structural walk), the
// BROAD importer and the LIS3MDL calibration reader. The importers take a path, so each input is written to one
// temporary file first.
//
// Invariants checked on every input (a violation aborts, which libFuzzer reports as a crash):
// 1. The only exception that leaves an importer is InputError, and its message names the file.
// 2. A recording that is returned passes checkConsistency, has a finite time that never decreases and a finite rate;
//    the lab importer's BNO055 quaternions are unit or NaN (it normalises Q as the scripts do).
// 3. A calibration that is returned is finite.
//
// v7.3 inputs are not fuzzed: a v7.3 file is HDF5, and libhdf5 1.10 (Debian 12) reads out of bounds on damaged HDF5
// files, a known defect of that third-party library (see tests/lsan.supp and the v7.3 corruption test in
// tests/engine/io/BroadImportTest.cpp). The guard below sits in this fuzzer only: the product still reads v7.3.
#include "engine/Errors.hpp"
#include "engine/io/Import.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace {

using namespace rimu::engine;

// Aborts with the broken invariant named (libFuzzer then stores the input as a crash).
#define require(ok) requireAt((ok), #ok, __LINE__)

void requireAt(bool ok, const char* what, int line) {
    if (!ok) {
        std::fprintf(stderr, "MatImportFuzz.cpp:%d: invariant violated: %s\n", line, what);
        std::abort();
    }
}

/// The temporary input file, removed when the fuzzer exits.
struct InputFile {
    std::string path;
    InputFile() {
        path =
            (std::filesystem::temp_directory_path() / ("rimu-matfuzz-" + std::to_string(getpid()) + ".mat")).string();
    }
    ~InputFile() {
        std::error_code ec;
        std::filesystem::remove(path, ec);
    }
    InputFile(const InputFile&) = delete;
    InputFile& operator=(const InputFile&) = delete;
};

const InputFile& inputFile() {
    static const InputFile file;
    return file;
}

/// True when libmatio would hand the file to libhdf5: the 128-byte header's version field is 0x0200 (v7.3) under a
/// valid endian indicator, read exactly as `Mat_Open` reads it.
bool opensAsHdf5(const uint8_t* data, size_t size) {
    if (size < 128) {
        return false;
    }
    const auto version = static_cast<uint16_t>(data[124] | (data[125] << 8));  // native (little-endian) read
    const auto swapped = static_cast<uint16_t>((data[124] << 8) | data[125]);
    if (data[126] == 'I' && data[127] == 'M') {
        return version == 0x0200;
    }
    if (data[126] == 'M' && data[127] == 'I') {
        return swapped == 0x0200;
    }
    return false;
}

void checkRecording(const Recording& r, bool unitQuaternions = false) {
    require(!checkConsistency(r).has_value());
    require(std::isfinite(r.rateHz));
    for (size_t k = 0; k < r.time.size(); ++k) {
        require(std::isfinite(r.time[k]));
        require(k == 0 || r.time[k] >= r.time[k - 1]);
    }
    for (const Quat& q : r.bnoQuat) {
        const double n = q.norm();
        require(!unitQuaternions || std::isnan(n) || std::fabs(n - 1.0) < 1e-9);
    }
    for (const auto& [name, s] : r.streams) {
        require(!name.empty());
        for (uint8_t v : s.valid) {
            require(v == 0 || v == 1);
        }
    }
}

template <typename F>
void guarded(F&& f) {
    try {
        f();
    } catch (const InputError& e) {
        if (std::string(e.what()).find("rimu-matfuzz-") == std::string::npos) {
            std::fprintf(stderr, "InputError without the file name: %s\n", e.what());
            std::abort();
        }
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (opensAsHdf5(data, size)) {
        return 0;  // libhdf5's own defect, see the file comment
    }
    const std::string& path = inputFile().path;
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        require(out.good());
    }
    guarded([&] { checkRecording(loadRecording(path)); });
    guarded([&] { checkRecording(importLabMat(path), true); });  // quatnormalize(Q')
    guarded([&] { checkRecording(importBroadMat(path)); });
    guarded([&] {
        const MagCalibration c = loadMagCalibration(path);
        for (uint8_t i = 0; i < 3; ++i) {
            require(std::isfinite(c.cb[i]));
            for (uint8_t j = 0; j < 3; ++j) {
                require(std::isfinite(c.ca(i, j)));
            }
        }
    });
    return 0;
}
