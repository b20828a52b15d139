// SPDX-License-Identifier: Apache-2.0
#pragma once
// Inputs of the wizard tests, written with the engine's .mat export from the engine tests' synthetic generators
// (GyroSim.hpp, OffsetSim.hpp, EvalTestSupport.hpp), and small helpers to drive a QWizard as a user does.
#include "EvalTestSupport.hpp"
#include "GyroSim.hpp"
#include "OffsetSim.hpp"
#include "devices/profile/MotionProfile.hpp"
#include "devices/profile/ProfileTemplates.hpp"
#include "engine/io/Export.hpp"
#include "gui/wizards/WizardSupport.hpp"

#include <QAbstractButton>
#include <QComboBox>
#include <QLabel>
#include <QLineEdit>
#include <QTableWidget>
#include <QTest>
#include <QWizard>

#include <cmath>
#include <random>
#include <string>

namespace rimu::wizardtest {

using engine::Recording;
using engine::Stream3;
using engine::Vec3;

/// A LIS3MDL on the ellipsoid m = S·u + c (S symmetric, axes 0.2 … 0.3 gauss, offset (1.5, −0.7, 0.4)), 3000
/// directions u drawn uniformly on the sphere, or only from the cap u.z > `minZ` (poor coverage).
inline Recording magRecording(const std::string& path, double minZ = -2.0, uint32_t seed = 77) {
    const double a = 30.0 * 3.14159265358979323846 / 180.0;
    const double ca = std::cos(a), sa = std::sin(a);
    const double d0 = 0.2, d1 = 0.25, d2 = 0.3;
    const double s[3][3] = {{ca * ca * d0 + sa * sa * d1, ca * sa * (d0 - d1), 0.0},
                            {ca * sa * (d0 - d1), sa * sa * d0 + ca * ca * d1, 0.0},
                            {0.0, 0.0, d2}};
    const Vec3 c{1.5, -0.7, 0.4};
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    Recording r;
    r.name = "mag";
    r.path = path;
    r.rateHz = 100.0;
    Stream3 st;
    st.unit = "gauss";
    st.rateHz = 100.0;
    int k = 0;
    while (k < 3000) {
        Vec3 u{g(rng), g(rng), g(rng)};
        u = u / u.norm();
        if (u.z <= minZ) {
            continue;
        }
        const Vec3 noise{0.001 * g(rng), 0.001 * g(rng), 0.001 * g(rng)};
        st.values.push_back(
            Vec3{s[0][0] * u.x + s[0][1] * u.y + c.x, s[1][0] * u.x + s[1][1] * u.y + c.y, s[2][2] * u.z + c.z} +
            noise);
        r.time.push_back(k / 100.0);
        ++k;
    }
    r.streams[engine::streams::kLisMag] = st;
    return r;
}

/// Writes `r` as our .mat export and returns the path.
inline QString writeMat(const Recording& r, const QString& path) {
    engine::exportMat(r, path.toStdString());
    return path;
}

/// A 10°-step run (the yaw-steps / pitch-steps template with `steps` steps) of a board mounted with a known
/// misalignment, BNO055 streams only (scenario 1).
inline Recording alignmentRun(core::motion::Motor axis, int steps, const std::string& path) {
    devices::AlignmentStepOptions o;
    o.steps = steps;
    test::OffsetRunSpec spec;
    spec.commands = devices::toJigCommands(devices::alignmentSteps(axis, o));
    spec.noise = true;
    return test::offsetJigRun(spec, path);
}

/// Types `text` into the editable combo of a source selector (replacing what is there).
inline void typeFile(QComboBox* combo, const QString& text) {
    combo->lineEdit()->clear();
    QTest::keyClicks(combo->lineEdit(), text);
}

/// A token as a number, ignoring a trailing unit ("12.5°" → 12.5); NaN when it does not start with one.
inline double tokenNumber(const QString& token) {
    int end = 0;
    while (end < token.size() &&
           (token[end].isDigit() || token[end] == QLatin1Char('.') || token[end] == QLatin1Char('-') ||
            token[end] == QLatin1Char('e') || token[end] == QLatin1Char('+'))) {
        ++end;
    }
    bool ok = false;
    const double v = token.left(end).toDouble(&ok);
    return ok ? v : std::nan("");
}

/// The first whitespace-separated token of a label as a number.
inline double leadingNumber(const QString& text) {
    return tokenNumber(text.split(QLatin1Char(' '), Qt::SkipEmptyParts).value(0));
}

/// Token `i` (0-based) of a label as a number.
inline double numberAt(const QString& text, int i) {
    return tokenNumber(text.split(QLatin1Char(' '), Qt::SkipEmptyParts).value(i));
}

/// Presses a wizard button as a user does.
inline void press(QWizard& w, QWizard::WizardButton which) { QTest::mouseClick(w.button(which), Qt::LeftButton); }

}  // namespace rimu::wizardtest
