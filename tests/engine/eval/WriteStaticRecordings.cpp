// SPDX-License-Identifier: Apache-2.0
// Test fixture of `rimu analyze` and `rimu report --static/--longterm/--disturbance`: writes synthetic recordings of a
// resting board (our .mat export) and the matching LIS3MDL calibration to the directory given as the only argument.
//   static_rests.mat   ten 8 s rests 10° apart (1° short after the first), 2 s turns
//   longterm.mat       120 s, the board turning 0.01 °/s, temperature rising 0.05 °C/s
//   disturbance.mat    40 s at rest, the field turning 15° from 10 s to 27 s
//   unit_cal.csv       Ca = I/23.6, Cb = 0
#include "StaticTestSupport.hpp"
#include "engine/Errors.hpp"
#include "engine/io/Export.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

int main(int argc, char** argv) {
    using namespace rimu;
    if (argc != 2) {
        std::fprintf(stderr, "usage: WriteStaticRecordings DIR\n");
        return 2;
    }
    const std::filesystem::path dir(argv[1]);
    std::filesystem::create_directories(dir);
    try {
        std::vector<test::Rest> rests;
        for (int i = 0; i < 10; ++i) {
            rests.push_back(test::Rest{i == 0 ? 0.0 : 10.0 * i, 10.0 * i + 8.0, -10.0 * i + (i > 0 ? 1.0 : 0.0)});
        }
        engine::Recording steps = test::boardRecording(
            test::yawTrajectory(
                test::quasiStaticStart(), [&](double t) { return test::scheduleYaw(rests, t); }, 98.0, 100.0),
            test::BoardSpec{});
        steps.name = "static_rests";
        engine::exportMat(steps, (dir / "static_rests.mat").string());

        test::BoardSpec warm;
        warm.temperatureC = [](double t) { return 20.0 + 0.05 * t; };
        engine::Recording longTerm =
            test::boardRecording(test::yawTrajectory(
                                     test::quasiStaticStart(), [](double t) { return 0.01 * t; }, 120.0, 100.0),
                                 warm);
        longTerm.name = "longterm";
        engine::exportMat(longTerm, (dir / "longterm.mat").string());

        test::BoardSpec disturbed;
        disturbed.fieldRotationDeg = [](double t) { return t >= 10.0 && t <= 27.0 ? 15.0 : 0.0; };
        engine::Recording disturbance =
            test::boardRecording(test::yawTrajectory(
                                     test::magneticTestStart(), [](double) { return 0.0; }, 40.0, 100.0),
                                 disturbed);
        disturbance.name = "disturbance";
        engine::exportMat(disturbance, (dir / "disturbance.mat").string());

        std::ofstream cal(dir / "unit_cal.csv");
        cal << "term,c1,c2,c3\nCa_row1,0.0423728813559322,0,0\nCa_row2,0,0.0423728813559322,0\n"
               "Ca_row3,0,0,0.0423728813559322\nCb,0,0,0\n";
    } catch (const engine::InputError& e) {
        std::fprintf(stderr, "WriteStaticRecordings: %s\n", e.what());
        return 1;
    }
    return 0;
}
