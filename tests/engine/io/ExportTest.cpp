// SPDX-License-Identifier: Apache-2.0
// CSV and MATLAB exports: export → import gives the same recording to the last bit (NaN, ±Inf, −0, subnormals,
// 17-digit values, text with separators, quotes, line breaks and non-ASCII), and nothing is left half-written.
#include "IoTestSupport.hpp"
#include "MatReader.hpp"
#include "engine/Errors.hpp"
#include "engine/io/CsvImport.hpp"
#include "engine/io/Export.hpp"
#include "engine/io/Import.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>

namespace {

using namespace rimu::engine;
using rimu::test::ScratchDir;
namespace fs = std::filesystem;

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

void expectSame(const std::vector<double>& a, const std::vector<double>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(same(a[i], b[i])) << what << "[" << i << "]: " << a[i] << " vs " << b[i];
    }
}

void expectSame(const std::vector<Vec3>& a, const std::vector<Vec3>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(same(a[i].x, b[i].x) && same(a[i].y, b[i].y) && same(a[i].z, b[i].z)) << what << "[" << i << "]";
    }
}

void expectSame(const std::vector<Quat>& a, const std::vector<Quat>& b, const char* what) {
    ASSERT_EQ(a.size(), b.size()) << what;
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_TRUE(same(a[i].w, b[i].w) && same(a[i].x, b[i].x) && same(a[i].y, b[i].y) && same(a[i].z, b[i].z))
            << what << "[" << i << "]";
    }
}

void expectSameRecording(const Recording& a, const Recording& b) {
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.labScaling, b.labScaling);
    EXPECT_TRUE(same(a.rateHz, b.rateHz));
    expectSame(a.time, b.time, "time");
    ASSERT_EQ(a.streams.size(), b.streams.size());
    for (const auto& [key, s] : a.streams) {
        const Stream3* t = b.stream(key);
        ASSERT_NE(t, nullptr) << key;
        EXPECT_EQ(s.unit, t->unit) << key;
        EXPECT_TRUE(same(s.rateHz, t->rateHz)) << key;
        expectSame(s.values, t->values, key.c_str());
        expectSame(s.raw, t->raw, key.c_str());
        EXPECT_EQ(s.valid, t->valid) << key;
    }
    expectSame(a.bnoQuat, b.bnoQuat, "bnoQuat");
    expectSame(a.reference, b.reference, "reference");
    expectSame(a.temperature, b.temperature, "temperature");
    EXPECT_EQ(a.movement, b.movement);
    EXPECT_EQ(a.metadata, b.metadata);
    ASSERT_EQ(a.jig.has_value(), b.jig.has_value());
    if (a.jig) {
        ASSERT_EQ(a.jig->commands.size(), b.jig->commands.size());
        for (size_t i = 0; i < a.jig->commands.size(); ++i) {
            EXPECT_EQ(a.jig->commands[i].base.speed, b.jig->commands[i].base.speed);
            EXPECT_EQ(a.jig->commands[i].base.steps, b.jig->commands[i].base.steps);
            EXPECT_EQ(a.jig->commands[i].top.speed, b.jig->commands[i].top.speed);
            EXPECT_EQ(a.jig->commands[i].top.steps, b.jig->commands[i].top.steps);
        }
        expectSame(a.jig->replyTimes, b.jig->replyTimes, "replyTimes");
        expectSame(a.jig->storedTime, b.jig->storedTime, "storedTime");
        expectSame(a.jig->storedBase, b.jig->storedBase, "storedBase");
        expectSame(a.jig->storedTop, b.jig->storedTop, "storedTop");
    }
}

/// A recording using every part of the model, with awkward values.
Recording richRecording() {
    Recording r;
    r.name = "slow range, take 2";
    r.path = "/data/slow_range_data.mat";
    r.kind = RecordingKind::JigRun;
    r.labScaling = LabScaling::JigRun;
    r.rateHz = 100.0;
    const size_t n = 257;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1000.0, 1000.0);
    for (size_t k = 0; k < n; ++k) {
        r.time.push_back(static_cast<double>(k) / 100.0);
    }
    const double special[] = {0.1,
                              1.0 / 3.0,
                              -0.0,
                              5e-324,
                              2.2250738585072014e-308,
                              std::numeric_limits<double>::max(),
                              -std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::infinity(),
                              std::numeric_limits<double>::quiet_NaN(),
                              123456789012345678.0};
    auto vecs = [&](bool withSpecial) {
        std::vector<Vec3> v(n);
        for (size_t k = 0; k < n; ++k) {
            v[k] = Vec3{u(rng), u(rng) * 1e-9, u(rng) * 1e9};
        }
        if (withSpecial) {
            for (size_t i = 0; i < std::size(special); ++i) {
                v[i].x = special[i];
            }
        }
        return v;
    };
    Stream3 gyr{"deg/s", 100.0, vecs(true), vecs(false), std::vector<uint8_t>(n, 1)};
    gyr.valid[n - 1] = 0;
    r.streams[streams::kLsmGyr] = gyr;
    r.streams[streams::kLisMag] = Stream3{"gauss", 100.0, vecs(false), vecs(false), {}};
    r.streams[streams::kBnoAcc] = Stream3{"g", 100.0, vecs(false), {}, {}};
    r.streams["odd name/with, separators"] = Stream3{"", 25.0, vecs(false), {}, {}};
    for (size_t k = 0; k < n; ++k) {
        r.bnoQuat.push_back(Quat{u(rng), u(rng), u(rng), u(rng)}.normalized());
        r.reference.push_back(k % 50 == 3 ? Quat{NAN, NAN, NAN, NAN} : Quat{u(rng), u(rng), u(rng), u(rng)});
        r.temperature.push_back(25.0 + u(rng) * 0.01);
        r.movement.push_back(k % 3 == 0 ? 0 : 1);
    }
    JigData j;
    j.commands.push_back(rimu::core::motion::JigCommand::wait(1500));
    rimu::core::motion::JigCommand c;
    c.base.speed = -720;
    c.base.steps = 65535;
    c.top.speed = 32767;
    c.top.steps = 0;
    j.commands.push_back(c);
    j.replyTimes = {0.0, 1.5000000000000002, 4.25};
    j.storedTime = {0.0, 1.0 / 360.0, 2.0 / 360.0};
    j.storedBase = {0.0, 0.1, -0.2};
    j.storedTop = {0.0, 1e-17, 3.0};
    r.jig = j;
    r.metadata["info"] = "line one, with a comma\nline \"two\"; semicolon\tand tab";
    r.metadata["unit"] = "\xC2\xB5T and m/s\xC2\xB2";
    r.metadata["#starts with hash"] = " padded ";
    r.metadata["empty"] = "";
    return r;
}

TEST(Export, CsvRoundTripIsExact) {
    ScratchDir dir;
    const Recording original = richRecording();
    const std::string out = dir.file("export");
    const std::vector<std::string> files = exportCsv(original, out);
    ASSERT_FALSE(files.empty());
    EXPECT_EQ(fs::path(files.back()).filename().string(), kCsvManifestFile);  // written last
    for (const auto& entry : fs::directory_iterator(out)) {
        EXPECT_NE(entry.path().filename().string().front(), '.') << "temporary file left: " << entry.path();
    }
    // Units are in the headers.
    const std::string gyrCsv = rimu::test::readBytes(out + "/lsm6ds33.gyr.csv");
    EXPECT_EQ(gyrCsv.substr(0, gyrCsv.find('\n')),
              "t [s],x [deg/s],y [deg/s],z [deg/s],raw_x [counts],raw_y [counts],raw_z [counts],valid");
    EXPECT_NE(gyrCsv.find("\n0.01,"), std::string::npos);
    const Recording back = importCsvExport(out);
    expectSameRecording(original, back);
    EXPECT_EQ(back.path, original.path);
    expectSameRecording(original, loadRecording(out));
}

TEST(Export, MatRoundTripIsExact) {
    ScratchDir dir;
    const Recording original = richRecording();
    const std::string out = dir.file("export.mat");
    exportMat(original, out);
    const Recording back = importMatExport(out);
    expectSameRecording(original, back);
    expectSameRecording(original, loadRecording(out));
    // One struct variable per stream, as MATLAB users see it.
    rimu::test::MatReader mat(out);
    const auto values = mat.structField("lsm6ds33_gyr", "values");
    ASSERT_TRUE(values.has_value());
    EXPECT_EQ(values->rows, original.size());
    EXPECT_EQ(values->cols, 3u);
    EXPECT_EQ(values->at(1, 0), original.stream(streams::kLsmGyr)->values[1].x);
    EXPECT_TRUE(mat.structField("lis3mdl_mag", "t").has_value());
}

TEST(Export, MatImportPathIsTheFileRead) {
    // The exporter stores the path the recording came from; reading the export back names the file read, as
    // Recording::path promises, so that every later message names the file the user chose.
    ScratchDir dir;
    Recording original = richRecording();
    original.path = "/data/slow_range_data.mat";
    const std::string out = dir.file("copy of export.mat");
    exportMat(original, out);
    EXPECT_EQ(importMatExport(out).path, out);
    EXPECT_EQ(loadRecording(out).path, out);
}

TEST(Export, SingleStreamFileReadsOnItsOwnInSi) {
    ScratchDir dir;
    const Recording original = richRecording();
    exportCsv(original, dir.file("e"));
    const Recording gyr = importCsv(dir.file("e/lsm6ds33.gyr.csv"));
    const Stream3* g = gyr.stream(streams::kImuGyr);
    ASSERT_NE(g, nullptr);
    EXPECT_DOUBLE_EQ(g->values[20].x, original.stream(streams::kLsmGyr)->values[20].x * 3.14159265358979323846 / 180);
    EXPECT_NEAR(gyr.rateHz, 100.0, 1e-9);  // estimated from the time column
    const Recording ref = importCsv(dir.file("e/reference.csv"));
    EXPECT_EQ(ref.kind, RecordingKind::Optical);
    expectSame(ref.reference, original.reference, "reference");
}

TEST(Export, BroadTrialRoundTripsThroughBothFormats) {
    ScratchDir dir;
    const auto trial = rimu::test::makeSyntheticTrial(2.0);
    auto ref = trial.truth;
    ref[4] = Quat{NAN, NAN, NAN, NAN};
    const std::string src = dir.file("02_synthetic.mat");
    rimu::test::writeMat(src, rimu::test::broadVars(trial, ref));
    const Recording original = importBroadMat(src);
    exportCsv(original, dir.file("csv"));
    exportMat(original, dir.file("copy.mat"));
    expectSameRecording(original, loadRecording(dir.file("csv")));
    expectSameRecording(original, loadRecording(dir.file("copy.mat")));
}

TEST(Export, FailuresLeaveNoPartialOutput) {
    ScratchDir dir;
    Recording bad = richRecording();
    bad.reference.pop_back();  // inconsistent: one reference sample short
    EXPECT_THROW(exportCsv(bad, dir.file("bad_csv")), InputError);
    EXPECT_FALSE(fs::exists(dir.file("bad_csv")));
    EXPECT_THROW(exportMat(bad, dir.file("bad.mat")), InputError);
    EXPECT_FALSE(fs::exists(dir.file("bad.mat")));

    // A directory in the way of the .mat target: nothing is written, the directory is untouched.
    fs::create_directories(dir.file("taken.mat"));
    EXPECT_THROW(exportMat(richRecording(), dir.file("taken.mat")), InputError);
    EXPECT_TRUE(fs::is_directory(dir.file("taken.mat")));
    // A missing parent directory.
    EXPECT_THROW(exportMat(richRecording(), dir.file("no/such/dir/x.mat")), InputError);

    // A directory in the way of one CSV file: the export fails before anything is renamed into place, so the
    // older export in that directory stays as it was (its manifest and its other files).
    const std::string out = dir.file("csv_out");
    Recording first = richRecording();
    first.name = "first";
    exportCsv(first, out);
    const std::string oldGyr = rimu::test::readBytes(out + "/lsm6ds33.gyr.csv");
    fs::remove(out + "/reference.csv");
    fs::create_directories(out + "/reference.csv");
    Recording second = richRecording();
    second.name = "second";
    second.streams[streams::kLsmGyr].values[100].x = 42.0;
    try {
        exportCsv(second, out);
        FAIL() << "export over a directory succeeded";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reference.csv: exists and is not a regular file"), std::string::npos)
            << e.what();
    }
    size_t temporaries = 0;
    for (const auto& entry : fs::directory_iterator(out)) {
        temporaries += entry.path().filename().string().front() == '.' ? 1u : 0u;
    }
    EXPECT_EQ(temporaries, 0u);
    EXPECT_EQ(rimu::test::readBytes(out + "/lsm6ds33.gyr.csv"), oldGyr);
    EXPECT_NE(rimu::test::readBytes(out + "/recording.csv").find("recording,name,first"), std::string::npos);

    Recording empty;
    EXPECT_THROW(exportCsv(empty, dir.file("empty")), InputError);
    EXPECT_FALSE(fs::exists(dir.file("empty")));
}

TEST(Export, DamagedExportsAreRefusedWithTheFileNamed) {
    ScratchDir dir;
    const std::string out = dir.file("e");
    exportCsv(richRecording(), out);
    // A changed number in one file.
    std::string gyr = rimu::test::readBytes(out + "/lsm6ds33.gyr.csv");
    const size_t line3 = gyr.find('\n', gyr.find('\n', gyr.find('\n') + 1) + 1) + 1;
    gyr.replace(gyr.find(',', line3) + 1, 1, "x");
    rimu::test::writeBytes(out + "/lsm6ds33.gyr.csv", gyr);
    try {
        importCsvExport(out);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("lsm6ds33.gyr.csv: line 4, column 2"), std::string::npos) << e.what();
    }
    // A file with fewer rows than the manifest says.
    exportCsv(richRecording(), out);
    std::string ref = rimu::test::readBytes(out + "/reference.csv");
    ref.erase(ref.rfind('\n', ref.size() - 2) + 1);
    rimu::test::writeBytes(out + "/reference.csv", ref);
    try {
        importCsvExport(out);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("reference.csv: 256 samples, the manifest says 257"), std::string::npos)
            << e.what();
    }
    // A manifest pointing outside the directory.
    exportCsv(richRecording(), out);
    std::string manifest = rimu::test::readBytes(out + "/recording.csv");
    manifest.replace(manifest.find("reference.csv"), 13, "../x.csv");
    rimu::test::writeBytes(out + "/recording.csv", manifest);
    EXPECT_THROW(importCsvExport(out), InputError);
    // A .mat export with a wrong-length stream.
    const std::string mat = dir.file("x.mat");
    exportMat(richRecording(), mat);
    const std::string bytes = rimu::test::readBytes(mat);
    rimu::test::writeBytes(mat, bytes.substr(0, bytes.size() / 2));
    try {
        loadRecording(mat);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("x.mat"), std::string::npos) << e.what();
    }
}

}  // namespace
