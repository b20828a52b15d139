// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared by the profile tests: known command lists and small helpers.

#include "devices/profile/MotionProfile.hpp"

#include "rimu/core/motion/JigCommand.hpp"

#include <QString>

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace rimu::devices::test {

namespace cm = core::motion;

/// The command list stored in slow_range_data.mat (com_data of the dissertation's slow run), as exported by
/// `rimu export`: {base speed °/s, base steps}, {top speed, top steps} per command.
inline const std::vector<cm::JigCommand> kSlowRangeRecorded = {
    {{0, 5000}, {0, 5000}},      {{0, 10}, {70, 800}},       {{0, 10}, {0, 2000}},      {{0, 10}, {70, 800}},
    {{0, 10}, {0, 2000}},        {{0, 10}, {70, 800}},       {{0, 10}, {0, 2000}},      {{70, 800}, {0, 10}},
    {{0, 2000}, {0, 10}},        {{70, 800}, {0, 10}},       {{0, 2000}, {0, 10}},      {{70, 800}, {0, 10}},
    {{0, 2000}, {100, 178}},     {{-100, 267}, {-100, 267}}, {{-90, 178}, {0, 1000}},   {{0, 1000}, {-100, 267}},
    {{-100, 267}, {0, 1000}},    {{0, 1000}, {-100, 267}},   {{-100, 267}, {0, 1000}},  {{0, 1000}, {-100, 267}},
    {{-150, 267}, {0, 1000}},    {{0, 1000}, {-150, 267}},   {{-150, 800}, {0, 1000}},  {{0, 1000}, {200, 133}},
    {{-150, 267}, {0, 500}},     {{0, 1000}, {200, 133}},    {{200, 133}, {0, 500}},    {{0, 500}, {200, 133}},
    {{200, 133}, {0, 500}},      {{0, 500}, {200, 133}},     {{0, 0}, {0, 500}},        {{200, 133}, {200, 133}},
    {{300, 178}, {-120, 311}},   {{-200, 133}, {0, 1500}},   {{0, 35}, {-130, 400}},    {{-200, 133}, {0, 1500}},
    {{-120, 196}, {-100, 1067}}, {{0, 1500}, {0, 1500}},     {{-130, 1067}, {100, 89}}, {{0, 1500}, {75, 178}},
    {{-100, 89}, {100, 89}},     {{100, 267}, {0, 1500}},    {{-100, 89}, {100, 89}},   {{0, 1000}, {0, 1500}},
    {{-100, 89}, {100, 89}},     {{-100, 89}, {0, 1500}},    {{0, 1000}, {100, 89}},    {{-100, 89}, {0, 1500}},
    {{0, 1000}, {100, 89}},      {{100, 89}, {0, 1500}},     {{0, 1000}, {100, 89}},    {{100, 89}, {0, 1500}},
    {{0, 1000}, {100, 89}},      {{90, 178}, {100, 89}},     {{90, 684}, {-100, 1111}}, {{0, 5000}, {0, 5000}}};

/// The slow-range lists of com_jig_rimu.m (angles in °, ms where the speed is 0; speeds signed).
struct MatlabLists {
    std::vector<double> baseAngle, baseSpeed, topAngle, topSpeed;
};
inline MatlabLists slowRangeLists() {
    return {{5000, 10,   10,   10, 10,   10,   10,   90, 2000, 90, 2000, 90, 2000, 30, 20,   1000, 30, 1000, 30,
             1000, 30,   1000, 90, 1000, 30,   1000, 15, 500,  15, 500,  0,  15,   20, 15,   35,   15, 22,   1500,
             120,  1500, 10,   30, 10,   1000, 10,   10, 1000, 10, 1000, 10, 1000, 10, 1000, 20,   77, 5000},
            {0,    0,    0,    0,    0,    0,    0,    70,   0, 70,   0, 70,  0,   -100, -90,  0,  -100, 0,    -100,
             0,    -150, 0,    -150, 0,    -150, 0,    200,  0, 200,  0, 0,   200, 300,  -200, 0,  -200, -120, 0,
             -130, 0,    -100, 100,  -100, 0,    -100, -100, 0, -100, 0, 100, 0,   100,  0,    90, 90,   0},
            {5000, 90,   2000, 90,   2000, 90,   2000, 10,   10, 10,   10, 10,   20, 30,   1000, 30, 1000, 30,  1000,
             30,   1000, 30,   1000, 15,   500,  15,   500,  15, 500,  15, 500,  15, 35,   1500, 45, 1500, 120, 1500,
             10,   20,   10,   1500, 10,   1500, 10,   1500, 10, 1500, 10, 1500, 10, 1500, 10,   10, 125,  5000},
            {0,    70, 0,    70, 0,   70, 0,   0, 0,   0, 0,   0, 100, -100, 0,   -100, 0,    -100, 0,
             -100, 0,  -150, 0,  200, 0,  200, 0, 200, 0, 200, 0, 200, -120, 0,   -130, 0,    -100, 0,
             100,  75, 100,  0,  100, 0,  100, 0, 100, 0, 100, 0, 100, 0,    100, 100,  -100, 0}};
}

inline bool sameCommand(const cm::JigCommand& a, const cm::JigCommand& b) {
    return a.base.speed == b.base.speed && a.base.steps == b.base.steps && a.top.speed == b.top.speed &&
           a.top.steps == b.top.steps;
}

/// Compares two command lists, naming the first difference.
inline ::testing::AssertionResult sameCommands(const std::vector<cm::JigCommand>& actual,
                                               const std::vector<cm::JigCommand>& expected) {
    if (actual.size() != expected.size()) {
        return ::testing::AssertionFailure() << actual.size() << " commands, expected " << expected.size();
    }
    for (size_t i = 0; i < actual.size(); ++i) {
        if (!sameCommand(actual[i], expected[i])) {
            const cm::JigCommand& a = actual[i];
            const cm::JigCommand& e = expected[i];
            return ::testing::AssertionFailure()
                   << "command " << i << ": (" << a.base.speed << "," << a.base.steps << "," << a.top.speed << ","
                   << a.top.steps << "), expected (" << e.base.speed << "," << e.base.steps << "," << e.top.speed << ","
                   << e.top.steps << ")";
        }
    }
    return ::testing::AssertionSuccess();
}

/// Issues of a code at an index.
inline std::vector<ProfileIssue> issuesOf(const std::vector<ProfileIssue>& issues, IssueCode code) {
    std::vector<ProfileIssue> out;
    for (const ProfileIssue& i : issues) {
        if (i.code == code) {
            out.push_back(i);
        }
    }
    return out;
}

/// Folder of the shipped example profiles.
inline QString profilesDir() { return QStringLiteral(RIMU_PROFILES_DIR); }

inline std::string s(const QString& q) { return q.toStdString(); }

}  // namespace rimu::devices::test
