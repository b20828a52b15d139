// SPDX-License-Identifier: Apache-2.0
// Profile files: the exact text of product.md's format, round trips, every malformed input with a message that
// names the file, the command and the key, and the shipped example profiles.
#include "ProfileTestSupport.hpp"
#include "devices/profile/ProfileJson.hpp"
#include "devices/profile/ProfileScript.hpp"
#include "engine/Errors.hpp"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <limits>

namespace rimu::devices::test {
namespace {

using MP = MotorPart;
using PC = ProfileCommand;

MotionProfile sample() {
    MotionProfile p;
    p.name = QStringLiteral("test \"quoted\" ü");
    p.notes = QStringLiteral("two\nlines, a tab\t and a backslash \\");
    p.commands = {PC::wait(5000), PC::move(MP::move(10, 60), MP::still()),
                  PC::move(MP::move(-20.025, 100), MP::move(0.1125, 10.5)), PC::move(MP::wait(1500), MP::move(30, 100)),
                  PC::move(MP::still(), MP::wait(12.5))};
    return p;
}

/// The message of the InputError `parseProfileJson(text)` throws ("" when it does not throw).
std::string parseError(const QByteArray& text, const QString& source = QStringLiteral("p.json")) {
    try {
        parseProfileJson(text, source);
    } catch (const engine::InputError& e) {
        return e.what();
    }
    return std::string();
}

TEST(ProfileJson, ExactText) {
    MotionProfile p;
    p.name = QStringLiteral("demo");
    p.commands = {PC::wait(5000), PC::move(MP::move(-90, 120), MP::still()),
                  PC::move(MP::wait(1500), MP::move(22.5, 75.5))};
    EXPECT_EQ(profileToJson(p).toStdString(),
              "{\n"
              "  \"version\": 1,\n"
              "  \"name\": \"demo\",\n"
              "  \"commands\": [\n"
              "    {\"wait_ms\": 5000},\n"
              "    {\"base\": [-90, 120], \"top\": [0, 0]},\n"
              "    {\"base\": {\"wait_ms\": 1500}, \"top\": [22.5, 75.5]}\n"
              "  ]\n"
              "}\n");
    EXPECT_EQ(profileToJson(MotionProfile()).toStdString(), "{\n  \"version\": 1,\n  \"commands\": []\n}\n");
}

TEST(ProfileJson, RoundTrip) {
    const MotionProfile p = sample();
    const QByteArray text = profileToJson(p);
    const MotionProfile back = parseProfileJson(text, QStringLiteral("mem"));
    EXPECT_EQ(back, p);
    EXPECT_EQ(profileToJson(back), text);
    EXPECT_TRUE(sameCommands(toJigCommands(back), toJigCommands(p)));
    // numbers keep every bit (shortest exact form)
    MotionProfile odd;
    odd.commands = {PC::move(MP::move(0.1 + 0.2, 1.0 / 3.0), MP::move(-1e-300, 123456.789))};
    EXPECT_EQ(parseProfileJson(profileToJson(odd), QStringLiteral("mem")), odd);
}

TEST(ProfileJson, SaveAndLoadFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("p.json"));
    saveProfileJson(sample(), path);
    EXPECT_EQ(loadProfileJson(path), sample());
    EXPECT_EQ(loadProfileFile(path), sample());
    // a directory that does not exist: an error naming the file, and nothing written
    const QString bad = dir.filePath(QStringLiteral("missing/p.json"));
    try {
        saveProfileJson(sample(), bad);
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing/p.json"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(QFile::exists(bad));
    try {
        loadProfileJson(dir.filePath(QStringLiteral("absent.json")));
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("absent.json: cannot read"), std::string::npos) << e.what();
    }
}

TEST(ProfileJson, NonFiniteNumbersCannotBeWritten) {
    MotionProfile p;
    p.commands = {PC::wait(1), PC::move(MP::move(std::numeric_limits<double>::infinity(), 60), MP::still())};
    try {
        profileToJson(p);
        ADD_FAILURE() << "no error";
    } catch (const engine::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("command 1"), std::string::npos) << e.what();
    }
}

struct BadInput {
    const char* text;
    const char* expected;  // substring of the message
};

TEST(ProfileJson, EveryMalformedInputIsNamed) {
    const BadInput cases[] = {
        {"{\"version\": 1,\n \"commands\": [}", "p.json:2:"},
        {"{\"version\": 1, \"commands\": []} x", "p.json:1:"},
        {"", "p.json:1:1: not a valid JSON profile"},
        {"[1, 2]", "p.json: a profile is a JSON object"},
        {"{\"commands\": []}", "p.json: missing key \"version\""},
        {"{\"version\": 2, \"commands\": []}", "key \"version\": unsupported version 2"},
        {"{\"version\": \"1\", \"commands\": []}", "key \"version\": expected a number, got a string"},
        {"{\"version\": 1, \"commands\": [], \"speed\": 3}", "p.json: unknown key \"speed\""},
        {"{\"version\": 1, \"commands\": [], \"name\": 3}", "key \"name\": expected a string, got a number"},
        {"{\"version\": 1, \"commands\": [], \"notes\": null}", "key \"notes\": expected a string, got null"},
        {"{\"version\": 1}", "p.json: missing key \"commands\""},
        {"{\"version\": 1, \"commands\": {}}", "key \"commands\": expected an array, got an object"},
        {"{\"version\": 1, \"commands\": [{\"wait_ms\": 1}, 5]}", "p.json: commands[1]: expected an object"},
        {"{\"version\": 1, \"commands\": [{\"wait\": 1}]}", "commands[0]: unknown key \"wait\""},
        {"{\"version\": 1, \"commands\": [{\"wait_ms\": \"5\"}]}",
         "commands[0]: key \"wait_ms\": expected a number of milliseconds, got a string"},
        {"{\"version\": 1, \"commands\": [{\"wait_ms\": 5, \"base\": [0, 0]}]}",
         "commands[0]: key \"wait_ms\" cannot be combined"},
        {"{\"version\": 1, \"commands\": [{\"wait_ms\": 5}, {\"base\": [10, 60]}]}",
         "commands[1]: missing key \"top\""},
        {"{\"version\": 1, \"commands\": [{\"top\": [10, 60]}]}", "commands[0]: missing key \"base\""},
        {"{\"version\": 1, \"commands\": [{\"base\": 10, \"top\": [0, 0]}]}",
         "commands[0]: key \"base\": expected [ANGLE_DEG, SPEED_DPS] or {\"wait_ms\": N}, got a number"},
        {"{\"version\": 1, \"commands\": [{\"base\": [0, 0], \"top\": [1, 2, 3]}]}",
         "commands[0]: key \"top\": expected [ANGLE_DEG, SPEED_DPS], two numbers, got 3 elements"},
        {"{\"version\": 1, \"commands\": [{\"base\": [10, \"60\"], \"top\": [0, 0]}]}",
         "commands[0]: key \"base\": element 1 (speed, °/s) must be a number, got a string"},
        {"{\"version\": 1, \"commands\": [{\"base\": [null, 60], \"top\": [0, 0]}]}",
         "key \"base\": element 0 (angle, °) must be a number, got null"},
        {"{\"version\": 1, \"commands\": [{\"base\": {\"ms\": 1}, \"top\": [0, 0]}]}",
         "commands[0]: key \"base\": unknown key \"ms\""},
        {"{\"version\": 1, \"commands\": [{\"base\": {}, \"top\": [0, 0]}]}",
         "commands[0]: key \"base\": missing key \"wait_ms\""},
        {"{\"version\": 1, \"commands\": [{\"base\": [0, 0], \"top\": {\"wait_ms\": true}}]}",
         "key \"top.wait_ms\": expected a number of milliseconds, got a boolean"},
    };
    for (const BadInput& c : cases) {
        const std::string message = parseError(QByteArray(c.text));
        EXPECT_NE(message.find(c.expected), std::string::npos) << "input: " << c.text << "\nmessage: " << message;
        EXPECT_EQ(message.rfind("p.json", 0), 0U) << message;  // always starts with the file name
    }
}

TEST(ProfileJson, ParsedValuesReachValidation) {
    // well-formed but out of the jig's limits: parsing accepts it, validation names command and motor
    const MotionProfile p = parseProfileJson(
        "{\"version\": 1, \"commands\": [{\"wait_ms\": 10}, {\"base\": [90, 800], \"top\": [0, 0]}]}", "p.json");
    const std::vector<ProfileIssue> issues = validateProfile(p);
    ASSERT_EQ(issues.size(), 1U);
    EXPECT_EQ(s(issues[0].toString(QStringLiteral("p.json"))),
              "p.json: command 1 (base): error: speed 800 °/s is above the jig's maximum of 720 °/s");
}

TEST(ProfileJson, ShippedProfilesAreValid) {
    const QStringList files = QDir(profilesDir()).entryList({QStringLiteral("*.json"), QStringLiteral("*.js")});
    ASSERT_GE(files.size(), 5) << s(profilesDir());
    bool haveScript = false;
    for (const QString& f : files) {
        const QString path = QDir(profilesDir()).filePath(f);
        haveScript = haveScript || f.endsWith(QLatin1String(".js"));
        MotionProfile p;
        try {
            p = loadProfileFile(path);
        } catch (const engine::InputError& e) {
            ADD_FAILURE() << e.what();
            continue;
        }
        EXPECT_FALSE(p.name.isEmpty()) << s(f);
        const std::vector<ProfileIssue> issues = validateProfile(p);
        EXPECT_FALSE(hasErrors(issues)) << s(f) << ": " << s(issues.front().toString(f));
        if (f.endsWith(QLatin1String(".json"))) {
            EXPECT_EQ(profileToJson(p),
                      [&] {
                          QFile file(path);
                          file.open(QIODevice::ReadOnly);
                          return file.readAll();
                      }())
                << s(f) << " is not in the writer's canonical form";
        }
    }
    EXPECT_TRUE(haveScript);
}

TEST(ProfileJson, ShippedSlowRangeIsTheRecordedList) {
    const MotionProfile p = loadProfileJson(QDir(profilesDir()).filePath(QStringLiteral("slow-range.json")));
    EXPECT_TRUE(sameCommands(toJigCommands(p), kSlowRangeRecorded));
}

}  // namespace
}  // namespace rimu::devices::test
