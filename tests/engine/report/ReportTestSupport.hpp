// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file ReportTestSupport.hpp
/// What the `rimu report` tests share: one QApplication per suite (the report renders widgets offscreen), runs of the
/// tool named by RIMU_EXE, an output folder under RIMU_REPORT_DIR, and the figures embedded in an HTML report.

#include "ToolRun.hpp"

#include <QApplication>
#include <QByteArray>
#include <QDir>
#include <QImage>
#include <QRegularExpression>
#include <QString>
#include <QStringList>

#include <gtest/gtest.h>

#include <vector>

namespace rimu::engine::test {

inline QString env(const char* name) { return qEnvironmentVariable(name); }

/// @brief Fixture base of the report suites.
class ReportToolTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        static int argc = 1;
        static char name[] = "ReportTest";
        static char* argv[] = {name, nullptr};
        if (QCoreApplication::instance() == nullptr) {
            s_app = new QApplication(argc, argv);
        }
    }
    /// Runs rimu with `args`; returns the exit code (−1 when it did not run to its end).
    static int rimu(const QStringList& args, QString* out = nullptr, QString* err = nullptr) {
        const ::rimu::test::ToolRun r = ::rimu::test::runTool(env("RIMU_EXE"), args, 280000);
        if (out != nullptr) {
            *out = QString::fromUtf8(r.out);
        }
        if (err != nullptr) {
            *err = QString::fromUtf8(r.err);
        }
        return r.exitCode;
    }
    /// RIMU_REPORT_DIR/`name`, created.
    static QString outDir(const QString& name) {
        const QString d = env("RIMU_REPORT_DIR") + QLatin1Char('/') + name;
        QDir().mkpath(d);
        return d;
    }
    static inline QApplication* s_app = nullptr;
};

/// @brief The images of the HTML's data URIs, in order.
inline std::vector<QImage> dataUriImages(const QString& html) {
    std::vector<QImage> out;
    const QRegularExpression re(QStringLiteral("src=\"data:image/png;base64,([A-Za-z0-9+/=]+)\""));
    for (auto it = re.globalMatch(html); it.hasNext();) {
        out.push_back(QImage::fromData(QByteArray::fromBase64(it.next().captured(1).toLatin1()), "PNG"));
    }
    return out;
}

}  // namespace rimu::engine::test
