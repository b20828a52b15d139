// SPDX-License-Identifier: Apache-2.0
// Jig legacy protocol: byte-exact encoder (comandos.txt, the MATLAB scripts, the stored runs), the device parser
// (249/250 boundary, end-marker rule, errors, differential test against a model of the 2018 firmware) and the host
// reply decoder.

#include "Datasets.hpp"
#include "MatReader.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace motion = rimu::core::motion;
namespace protocol = rimu::core::protocol;
using motion::JigCommand;
using protocol::JigDeviceEvent;
using protocol::JigDeviceParser;
using protocol::JigReply;
using protocol::JigReplyDecoder;
using protocol::JigReplyEvent;

using Bytes = std::vector<uint8_t>;

Bytes hex(const std::string& text) {
    std::istringstream in(text);
    Bytes out;
    unsigned v = 0;
    while (in >> std::hex >> v) {
        out.push_back(uint8_t(v));
    }
    return out;
}

JigCommand cmd(int16_t bs, uint16_t bn, int16_t ts, uint16_t tn) { return JigCommand{{bs, bn}, {ts, tn}}; }

bool same(const JigCommand& a, const JigCommand& b) {
    return a.base.speed == b.base.speed && a.base.steps == b.base.steps && a.top.speed == b.top.speed &&
           a.top.steps == b.top.steps;
}

Bytes encode(const std::vector<JigCommand>& commands) {
    Bytes out(protocol::jigSequenceBytes(uint16_t(commands.size())) + 16);
    const auto r =
        protocol::encodeJigSequence(commands.data(), uint16_t(commands.size()), out.data(), uint16_t(out.size()));
    EXPECT_TRUE(r.ok());
    out.resize(r.length);
    return out;
}

std::string replyText(JigReply r) {
    uint8_t n = 0;
    const uint8_t* p = protocol::jigReplyBytes(r, n);
    return p == nullptr ? std::string() : std::string(reinterpret_cast<const char*>(p), n);
}

// Feeds bytes into a parser, collecting the reply bytes and the events.
struct DeviceRun {
    JigDeviceParser parser;
    std::string replies;
    std::vector<JigDeviceEvent> events;
    void feed(const Bytes& bytes) {
        for (uint8_t b : bytes) {
            const auto r = parser.push(b);
            events.push_back(r.event);
            replies += replyText(r.reply);
        }
    }
    size_t count(JigDeviceEvent e) const {
        size_t n = 0;
        for (auto x : events) {
            n += x == e ? 1 : 0;
        }
        return n;
    }
};

// comandos.txt: "todos juntos" = +180 deg/s for 1600 steps on both, a 1000 ms wait, -180 deg/s for 1600 steps.
const char* kComandosTodos =
    "53 63 B4 00 40 06 B4 00 40 06 00 00 E8 03 00 00 E8 03 4C FF 40 06 4C FF 40 06 00 80 00 00 00 80 00 00";
const char* kComandosDiffVel =
    "53 63 B4 00 40 06 B4 00 40 26 00 00 E8 03 00 00 E8 03 4C FF 40 06 4C FF 40 26 00 80 00 00 00 80 00 00";
const std::vector<JigCommand> kTodos = {cmd(180, 1600, 180, 1600), cmd(0, 1000, 0, 1000), cmd(-180, 1600, -180, 1600)};

// ---------------------------------------------------------------------------------------------------------------
// Encoder
// ---------------------------------------------------------------------------------------------------------------

TEST(JigEncoder, ComandosTxtExample) {
    EXPECT_EQ(encode(kTodos), hex(kComandosTodos));
    uint8_t st[2] = {};
    EXPECT_EQ(protocol::encodeJigStart(st, 2), 2);
    EXPECT_EQ(Bytes(st, st + 2), hex("53 74"));
    EXPECT_EQ(protocol::encodeJigStart(st, 1), 0);
}

// com_jig.m (jig/): the 8-command wait/60 deg/s program, built as createComVector does. Bytes worked out by hand:
// 7000 ms = 0x1B58, 5000 ms = 0x1388, 360 deg = 3200 steps = 0x0C80, 60 = 0x003C, -60 = 0xFFC4.
TEST(JigEncoder, MatlabComJigProgram) {
    const double topAngle[] = {7000, 5000, 360, 360, 5000, 5000, 360, 360};
    const double topSpeed[] = {0, 0, 60, 60, 0, 0, -60, -60};
    const double baseAngle[] = {7000, 360, 5000, 360, 5000, 360, 5000, 360};
    const double baseSpeed[] = {0, 60, 0, -60, 0, -60, 0, 60};
    std::vector<JigCommand> c(8);
    ASSERT_EQ(motion::buildMatlabCommands(baseAngle, baseSpeed, 8, topAngle, topSpeed, 8, c.data(), 8), 8);
    const Bytes expected =
        hex("53 63"
            " 00 00 58 1B 00 00 58 1B  3C 00 80 0C 00 00 88 13  00 00 88 13 3C 00 80 0C  C4 FF 80 0C 3C 00 80 0C"
            " 00 00 88 13 00 00 88 13  C4 FF 80 0C 00 00 88 13  00 00 88 13 C4 FF 80 0C  3C 00 80 0C C4 FF 80 0C"
            " 00 80 00 00 00 80 00 00");
    EXPECT_EQ(encode(c), expected);

    // 0x80 appears as the low byte of every 3200-step count: it must not end the list.
    DeviceRun run;
    run.feed(expected);
    ASSERT_TRUE(run.parser.sequenceLoaded());
    ASSERT_EQ(run.parser.commandCount(), 8);
    for (uint16_t i = 0; i < 8; ++i) {
        EXPECT_TRUE(same(run.parser.command(i), c[i])) << i;
    }
    EXPECT_TRUE(run.parser.endMarkerCanonical());
    EXPECT_EQ(run.replies, "");
}

// com_jig_rimu.m (the gyro test): the base list is shorter and padded with (0, 0).
TEST(JigEncoder, MatlabGyroTestProgram) {
    const double baseAngle[] = {0, 0};
    const double baseSpeed[] = {0, 0};
    const double topAngle[] = {900, 1800, 2700, 3600, 4500, 7000, 7000};
    const double topSpeed[] = {60, 120, 180, 240, 360, 540, 720};
    std::vector<JigCommand> c(7);
    ASSERT_EQ(motion::buildMatlabCommands(baseAngle, baseSpeed, 2, topAngle, topSpeed, 7, c.data(), 7), 7);
    // 8000 = 0x1F40, 16000 = 0x3E80, 24000 = 0x5DC0, 32000 = 0x7D00, 40000 = 0x9C40, 7000/0.1125 = 62222 = 0xF30E.
    const Bytes expected =
        hex("53 63 00 00 00 00 3C 00 40 1F  00 00 00 00 78 00 80 3E  00 00 00 00 B4 00 C0 5D"
            " 00 00 00 00 F0 00 00 7D  00 00 00 00 68 01 40 9C  00 00 00 00 1C 02 0E F3  00 00 00 00 D0 02 0E F3"
            " 00 80 00 00 00 80 00 00");
    EXPECT_EQ(encode(c), expected);
}

// The stored lab runs: the uint16 words MATLAB wrote (com_vector2) are exactly our bytes, and they parse back to
// the command list.
TEST(JigEncoder, StoredRunsByteExact) {
    for (const char* file :
         {"slow_range_data.mat", "giro_test_filt2.mat", "yaw_comp_data.mat", "pitch_comp_data.mat"}) {
        RIMU_REQUIRE_DATASET(path, std::string("rimu/") + file);
        rimu::test::MatReader mat(path);
        ASSERT_TRUE(mat.isOpen()) << file;
        const auto words = mat.numeric("com_vector2");
        const auto ba = mat.numeric("base_angle");
        const auto bs = mat.numeric("base_speed");
        const auto ta = mat.numeric("top_angle");
        const auto ts = mat.numeric("top_speed");
        ASSERT_TRUE(words && ba && bs && ta && ts) << file;
        Bytes sent = {0x53, 0x63};
        for (double w : words->data) {
            sent.push_back(uint8_t(uint32_t(w) & 0xFFU));
            sent.push_back(uint8_t(uint32_t(w) >> 8U));
        }
        const uint16_t nb = uint16_t(ba->size());
        const uint16_t nt = uint16_t(ta->size());
        std::vector<JigCommand> c(nb > nt ? nb : nt);
        ASSERT_EQ(motion::buildMatlabCommands(ba->data.data(), bs->data.data(), nb, ta->data.data(), ts->data.data(),
                                              nt, c.data(), uint16_t(c.size())),
                  c.size());
        EXPECT_EQ(encode(c), sent) << file;

        DeviceRun run;
        run.feed(sent);
        ASSERT_TRUE(run.parser.sequenceLoaded()) << file;
        ASSERT_EQ(run.parser.commandCount(), c.size()) << file;
        for (uint16_t i = 0; i < c.size(); ++i) {
            EXPECT_TRUE(same(run.parser.command(i), c[i])) << file << " " << i;
        }
        run.feed(hex("53 74"));
        EXPECT_EQ(run.replies, "S") << file;
    }
}

TEST(JigEncoder, RefusesWhatWouldNotRunAsWritten) {
    Bytes out(3000);
    EXPECT_EQ(protocol::encodeJigSequence(nullptr, 0, out.data(), 3000).status, protocol::JigEncodeStatus::Empty);
    std::vector<JigCommand> many(250, JigCommand::wait(10));
    EXPECT_EQ(protocol::encodeJigSequence(many.data(), 250, out.data(), 3000).status,
              protocol::JigEncodeStatus::TooManyCommands);
    const auto full = protocol::encodeJigSequence(many.data(), 249, out.data(), 3000);
    EXPECT_TRUE(full.ok());
    EXPECT_EQ(full.length, protocol::kJigMaxSequenceBytes);
    EXPECT_EQ(protocol::encodeJigSequence(many.data(), 249, out.data(), 2001).status,
              protocol::JigEncodeStatus::BufferTooSmall);

    std::vector<JigCommand> c = kTodos;
    c[1].base.speed = int16_t(-32513);  // 0x80FF: high byte 0x80 would end the list here
    auto r = protocol::encodeJigSequence(c.data(), 3, out.data(), 3000);
    EXPECT_EQ(r.status, protocol::JigEncodeStatus::EndMarkerCollision);
    EXPECT_EQ(r.commandIndex, 1);
    c[1].base.speed = int16_t(-32512);  // 0x8100 is fine for the parser
    EXPECT_TRUE(protocol::encodeJigSequence(c.data(), 3, out.data(), 3000).ok());
    c[2].top.speed = motion::kEndMarkerSpeed;  // the firmware would end the run at this command
    r = protocol::encodeJigSequence(c.data(), 3, out.data(), 3000);
    EXPECT_EQ(r.status, protocol::JigEncodeStatus::EndMarkerCollision);
    EXPECT_EQ(r.commandIndex, 2);
}

TEST(JigEncoder, EndMarkerSpeedIsIntWidthIndependent) {
    EXPECT_TRUE(motion::isEndMarkerSpeed(motion::decodeCommand(hex("00 80 00 00 00 80 00 00").data()).base.speed));
    EXPECT_TRUE(motion::isEndMarkerSpeed(motion::decodeCommand(hex("00 80 00 00 00 80 00 00").data()).top.speed));
    EXPECT_FALSE(motion::isEndMarkerSpeed(int16_t(-32767)));
    EXPECT_FALSE(motion::isEndMarkerSpeed(32767));
    // What `prog_speed == 0x8000` does with a 32-bit int: never true. Our test does not depend on it.
    const int16_t marker = motion::kEndMarkerSpeed;
    EXPECT_NE(int32_t(marker), int32_t(0x8000));
}

// ---------------------------------------------------------------------------------------------------------------
// Device parser
// ---------------------------------------------------------------------------------------------------------------

TEST(JigDeviceParser, ParsesComandosAndRunsTheSession) {
    DeviceRun run;
    run.feed(hex(kComandosTodos));
    EXPECT_EQ(run.events.back(), JigDeviceEvent::SequenceLoaded);
    EXPECT_EQ(run.count(JigDeviceEvent::SequenceLoaded), 1u);
    ASSERT_EQ(run.parser.commandCount(), 3);
    for (uint16_t i = 0; i < 3; ++i) {
        EXPECT_TRUE(same(run.parser.command(i), kTodos[i]));
    }
    EXPECT_TRUE(motion::isEndMarkerSpeed(run.parser.command(3).base.speed));  // beyond the list: the marker
    EXPECT_EQ(std::memcmp(run.parser.commandBytes(), hex(kComandosTodos).data() + 2, 24), 0);
    EXPECT_EQ(run.replies, "");

    run.feed(hex("53 74"));
    EXPECT_EQ(run.events.back(), JigDeviceEvent::StartAccepted);
    EXPECT_EQ(run.replies, "S");
    EXPECT_TRUE(run.parser.running());
    EXPECT_EQ(run.parser.commandCount(), 3);  // still readable by the executor

    run.feed(hex(kComandosDiffVel));  // while rotating: discarded, as the old firmware
    EXPECT_EQ(run.events.back(), JigDeviceEvent::Discarded);
    EXPECT_EQ(run.replies, "S");
    EXPECT_TRUE(same(run.parser.command(0), kTodos[0]));

    run.parser.endRun();
    EXPECT_FALSE(run.parser.hasCommands());
    run.feed(hex("53 74"));  // no sequence any more
    EXPECT_EQ(run.events.back(), JigDeviceEvent::StartWithoutSequence);
    EXPECT_EQ(run.replies, "SComandos nao enviados\r\n");

    run.feed(hex(kComandosDiffVel));
    ASSERT_EQ(run.parser.commandCount(), 3);
    EXPECT_EQ(run.parser.command(0).top.steps, 0x2640);
    EXPECT_EQ(run.parser.command(2).top.steps, 0x2640);
}

std::vector<JigCommand> programOf(size_t n) {
    std::vector<JigCommand> c;
    for (size_t i = 0; i < n; ++i) {
        c.push_back(cmd(int16_t(i % 2 == 0 ? 10 + int(i) : -10 - int(i)), uint16_t(100 + i), int16_t(i % 700),
                        uint16_t(7 * i)));
    }
    return c;
}

// The parser inside guard bytes: a write past its buffer would show up here (and under ASan).
struct GuardedParser {
    uint8_t before[64];
    JigDeviceParser parser;
    uint8_t after[64];
    GuardedParser() {
        std::memset(before, 0xA5, sizeof(before));
        std::memset(after, 0x5A, sizeof(after));
    }
    bool intact() const {
        for (size_t i = 0; i < 64; ++i) {
            if (before[i] != 0xA5 || after[i] != 0x5A) {
                return false;
            }
        }
        return true;
    }
};

TEST(JigDeviceParser, Boundary249Accepted250Rejected) {
    const auto c249 = programOf(249);
    GuardedParser g;
    std::string replies;
    for (uint8_t b : encode(c249)) {
        replies += replyText(g.parser.push(b).reply);
    }
    EXPECT_EQ(replies, "");
    ASSERT_TRUE(g.parser.sequenceLoaded());
    ASSERT_EQ(g.parser.commandCount(), 249);
    for (uint16_t i = 0; i < 249; ++i) {
        ASSERT_TRUE(same(g.parser.command(i), c249[i])) << i;
    }

    // 250 commands, written by hand (our encoder refuses them): rejected when the marker arrives, never truncated.
    auto c250 = programOf(250);
    Bytes sent = {0x53, 0x63};
    for (const auto& c : c250) {
        uint8_t b[8];
        motion::encodeCommand(c, b);
        sent.insert(sent.end(), b, b + 8);
    }
    const Bytes marker = hex("00 80 00 00 00 80 00 00");
    sent.insert(sent.end(), marker.begin(), marker.end());
    protocol::JigDeviceResult last;
    replies.clear();
    for (uint8_t b : sent) {
        last = g.parser.push(b);
        replies += replyText(last.reply);
    }
    EXPECT_EQ(last.event, JigDeviceEvent::SequenceRejected);
    EXPECT_EQ(replies, "Comandos demais\r\n");
    EXPECT_FALSE(g.parser.sequenceLoaded());  // the earlier 249 are gone too: the buffer was being overwritten
    EXPECT_EQ(g.parser.commandCount(), 0);
    EXPECT_EQ(g.parser.rejectedCount(), 250);
    EXPECT_EQ(g.parser.stage(), protocol::JigParserStage::WaitHeader);
    EXPECT_TRUE(g.intact());
    replies.clear();
    for (uint8_t b : hex("53 74")) {
        replies += replyText(g.parser.push(b).reply);
    }
    EXPECT_EQ(replies, "Comandos nao enviados\r\n");

    // A huge sequence (10000 commands) is rejected the same way and the next valid one loads.
    Bytes huge = {0x53, 0x63};
    for (int i = 0; i < 10000 * 8; ++i) {
        huge.push_back(uint8_t(i % 8 == 1 ? 0x7F : i * 37));
    }
    huge.insert(huge.end(), marker.begin(), marker.end());
    for (uint8_t b : huge) {
        last = g.parser.push(b);
    }
    EXPECT_EQ(last.reply, JigReply::TooManyCommands);
    EXPECT_EQ(g.parser.rejectedCount(), 10000);
    EXPECT_TRUE(g.intact());
    for (uint8_t b : hex(kComandosTodos)) {
        last = g.parser.push(b);
    }
    EXPECT_EQ(last.event, JigDeviceEvent::SequenceLoaded);
    EXPECT_EQ(g.parser.commandCount(), 3);
}

TEST(JigDeviceParser, EndMarkerRuleOfTheOldFirmware) {
    // Any base speed with high byte 0x80 ends the list; the other 7 bytes may be anything.
    DeviceRun run;
    run.feed(hex("53 63 B4 00 40 06 B4 00 40 06 FF 80 12 34 56 78 9A BC"));
    EXPECT_EQ(run.events.back(), JigDeviceEvent::SequenceLoaded);
    EXPECT_EQ(run.parser.commandCount(), 1);
    EXPECT_FALSE(run.parser.endMarkerCanonical());
    // A top speed of 0x8000 and 0x80 bytes elsewhere do not end it.
    DeviceRun run2;
    run2.feed(hex("53 63 80 00 80 80 00 80 00 80 00 80 00 00 00 80 00 00"));
    EXPECT_EQ(run2.count(JigDeviceEvent::SequenceLoaded), 1u);
    EXPECT_EQ(run2.parser.commandCount(), 1);
    EXPECT_EQ(run2.parser.command(0).base.speed, 0x0080);
    EXPECT_EQ(run2.parser.command(0).top.speed, motion::kEndMarkerSpeed);
    EXPECT_TRUE(run2.parser.endMarkerCanonical());
}

TEST(JigDeviceParser, HeaderErrorsAndEmptySequence) {
    DeviceRun run;
    run.feed(hex("78"));  // not 'S'
    EXPECT_EQ(run.replies, "Header errado\r\n");
    EXPECT_EQ(run.parser.stage(), protocol::JigParserStage::WaitHeader);
    run.replies.clear();
    run.feed(hex("53 53 63"));  // 'S','S': wrong second byte, back to waiting; then 'c' is a wrong first byte
    EXPECT_EQ(run.replies, "Header errado\r\nHeader errado\r\n");
    EXPECT_EQ(run.parser.stage(), protocol::JigParserStage::WaitHeader);
    run.replies.clear();
    run.feed(hex("53 63 00 80 00 00 00 80 00 00"));  // "Sc" + marker only
    EXPECT_EQ(run.events.back(), JigDeviceEvent::SequenceRejected);
    EXPECT_EQ(run.replies, "Lista vazia\r\n");
    EXPECT_FALSE(run.parser.sequenceLoaded());

    // A header error between load and start keeps the loaded sequence (as the old firmware).
    run.feed(hex(kComandosTodos));
    run.replies.clear();
    run.feed(hex("53 41 53 74"));
    EXPECT_EQ(run.replies, "Header errado\r\nS");
    EXPECT_TRUE(run.parser.running());
}

TEST(JigDeviceParser, ASecondLoadReplacesTheFirst) {
    DeviceRun run;
    run.feed(hex(kComandosTodos));
    run.feed(encode({cmd(90, 800, -90, 800)}));
    ASSERT_EQ(run.parser.commandCount(), 1);
    EXPECT_TRUE(same(run.parser.command(0), cmd(90, 800, -90, 800)));
}

// A model of the 2018 firmware's treatSerialIncome() + the main loop's flag handling (reference-hardware §1.2–1.3),
// kept deliberately literal: 2000-byte buffer, index clamped at 1999, 'S' at an accepted "St".
struct OldFirmware {
    uint8_t buf[2000] = {};
    int cRec = 0;
    int p = 0;
    int cEnd = 0;
    bool ready = false;
    bool rotating = false;
    bool overflowed = false;
    std::string out;
    bool loadedNow = false;

    void feed(uint8_t d) {
        loadedNow = false;
        if (rotating) {
            return;
        }
        if (cRec == 0) {
            if (d == 'S') {
                cRec = 1;
            } else {
                out += "Header errado\r\n";
            }
        } else if (cRec == 1) {
            if (d == 'c') {
                cRec = 2;
            } else if (d == 't') {
                cRec = 0;
                if (ready) {
                    out += 'S';
                    ready = false;
                    rotating = true;
                } else {
                    out += "Comandos nao enviados\r\n";
                }
            } else {
                cRec = 0;
                p = 0;
                cEnd = 0;
                out += "Header errado\r\n";
            }
        } else {
            buf[p] = d;
            if (p % 8 == 1 && d == 0x80) {
                cEnd = 2;
            } else if (cEnd != 0) {
                if (++cEnd == 8) {
                    p = 0;
                    cEnd = 0;
                    cRec = 0;
                    ready = true;
                    loadedNow = true;
                    return;
                }
            }
            if (++p >= 2000) {
                p = 1999;
                overflowed = true;
            }
        }
    }
    // The list as the executor reads it: 8-byte groups up to the one whose byte 1 is 0x80.
    std::vector<JigCommand> commands() const {
        std::vector<JigCommand> c;
        for (int k = 0; k + 8 <= 2000 && buf[k + 1] != 0x80; k += 8) {
            c.push_back(motion::decodeCommand(buf + k));
        }
        return c;
    }
};

TEST(JigDeviceParser, MatchesTheOldFirmwareOnRandomStreams) {
    std::mt19937 rng(2018);
    const uint8_t interesting[] = {0x53, 0x63, 0x74, 0x80, 0x00};
    size_t loads = 0;
    size_t starts = 0;
    size_t compared = 0;
    for (int trial = 0; trial < 3000; ++trial) {
        OldFirmware old;
        JigDeviceParser ours;
        std::string ourOut;
        const size_t length = 1 + rng() % 400;
        for (size_t i = 0; i < length; ++i) {
            // Biased bytes: headers, 0x80 and zeros are frequent so that every branch is taken.
            const uint8_t b = rng() % 3 == 0 ? uint8_t(rng()) : interesting[rng() % 5];
            old.feed(b);
            const auto r = ours.push(b);
            ourOut += replyText(r.reply);
            if (old.overflowed) {
                break;  // beyond 249 commands the behaviours differ by design (see the Boundary test)
            }
            if (old.loadedNow) {
                const auto expected = old.commands();
                if (expected.empty()) {
                    // The old firmware "loads" an empty list and runs undefined commands; we reject it.
                    ASSERT_EQ(r.event, JigDeviceEvent::SequenceRejected);
                    ASSERT_EQ(r.reply, JigReply::EmptySequence);
                    old.ready = false;
                    old.out += "Lista vazia\r\n";
                } else {
                    ++loads;
                    ASSERT_EQ(r.event, JigDeviceEvent::SequenceLoaded) << trial << " " << i;
                    ASSERT_EQ(ours.commandCount(), expected.size());
                    for (uint16_t k = 0; k < expected.size(); ++k) {
                        ASSERT_TRUE(same(ours.command(k), expected[k]));
                    }
                }
            }
            if (r.event == JigDeviceEvent::StartAccepted) {
                ++starts;
            }
            ASSERT_EQ(ourOut, old.out) << "trial " << trial << " byte " << i;
            ASSERT_EQ(ours.running(), old.rotating);
            if (old.rotating && rng() % 20 == 0) {  // the run ends ('E')
                old.rotating = false;
                ours.endRun();
            }
            ++compared;
        }
    }
    EXPECT_GT(loads, 300u);
    EXPECT_GT(starts, 100u);
    EXPECT_GT(compared, 100000u);
}

// ---------------------------------------------------------------------------------------------------------------
// Reply decoder
// ---------------------------------------------------------------------------------------------------------------

std::vector<JigReplyEvent> decodeAll(const std::string& text, bool flush = true) {
    JigReplyDecoder d;
    std::vector<JigReplyEvent> out;
    JigReplyEvent ev[JigReplyDecoder::kMaxEventsPerByte];
    for (char c : text) {
        const uint8_t n = d.push(uint8_t(c), ev);
        out.insert(out.end(), ev, ev + n);
    }
    if (flush) {
        const uint8_t n = d.flush(ev);
        out.insert(out.end(), ev, ev + n);
    }
    return out;
}

TEST(JigReplyDecoder, RunRepliesWithOffsets) {
    const auto e = decodeAll("SNNE");
    ASSERT_EQ(e.size(), 4u);
    EXPECT_EQ(e[0].kind, JigReply::Start);
    EXPECT_EQ(e[1].kind, JigReply::Next);
    EXPECT_EQ(e[2].kind, JigReply::Next);
    EXPECT_EQ(e[3].kind, JigReply::End);
    for (uint32_t i = 0; i < 4; ++i) {
        EXPECT_EQ(e[i].offset, i);
        EXPECT_EQ(e[i].length, 1);
    }
}

TEST(JigReplyDecoder, EveryReplyTextRoundTrips) {
    std::string stream;
    std::vector<JigReply> kinds;
    for (JigReply r :
         {JigReply::HeaderError, JigReply::Start, JigReply::NotLoaded, JigReply::Next, JigReply::TooManyCommands,
          JigReply::End, JigReply::EmptySequence, JigReply::BaseLimit, JigReply::HeaderError}) {
        stream += replyText(r);
        kinds.push_back(r);
    }
    const auto e = decodeAll(stream);
    ASSERT_EQ(e.size(), kinds.size());
    uint32_t offset = 0;
    for (size_t i = 0; i < e.size(); ++i) {
        EXPECT_EQ(e[i].kind, kinds[i]) << i;
        EXPECT_EQ(e[i].offset, offset);
        EXPECT_EQ(e[i].length, replyText(kinds[i]).size());
        offset += e[i].length;
    }
}

// The decoder re-decodes only the byte that breaks a text: valid only if no text holds, after its first byte, a
// byte that starts a reply. Checked here for every text.
TEST(JigReplyDecoder, TextsCannotHideAReplyStart) {
    const JigReply texts[] = {JigReply::HeaderError, JigReply::NotLoaded, JigReply::TooManyCommands,
                              JigReply::EmptySequence, JigReply::BaseLimit};
    std::string starts = "SNE";
    for (JigReply t : texts) {
        starts += replyText(t)[0];
    }
    for (JigReply t : texts) {
        const std::string s = replyText(t);
        EXPECT_GE(s.size(), 2u);
        EXPECT_EQ(s.substr(s.size() - 2), "\r\n");
        EXPECT_EQ(s.find_first_of(starts, 1), std::string::npos) << s;
        EXPECT_EQ(std::string("SNE").find(s[0]), std::string::npos) << s;
    }
}

TEST(JigReplyDecoder, BrokenTextsAndUnknownBytes) {
    auto e = decodeAll("HeN");  // a text that turns into 'N'
    ASSERT_EQ(e.size(), 2u);
    EXPECT_EQ(e[0].kind, JigReply::Unrecognised);
    EXPECT_EQ(e[0].offset, 0u);
    EXPECT_EQ(e[0].length, 2);
    EXPECT_EQ(e[1].kind, JigReply::Next);
    EXPECT_EQ(e[1].offset, 2u);

    e = decodeAll("xComandos nao enviadoS");  // unknown byte, a text cut by an 'S'
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[0].kind, JigReply::Unrecognised);
    EXPECT_EQ(e[0].length, 1);
    EXPECT_EQ(e[1].kind, JigReply::Unrecognised);
    EXPECT_EQ(e[1].offset, 1u);
    EXPECT_EQ(e[1].length, 20);
    EXPECT_EQ(e[2].kind, JigReply::Start);

    e = decodeAll("Header err", true);  // pending at the end: flushed as Unrecognised
    ASSERT_EQ(e.size(), 1u);
    EXPECT_EQ(e[0].kind, JigReply::Unrecognised);
    EXPECT_EQ(e[0].length, 10);
    EXPECT_TRUE(decodeAll("Header err", false).empty());
}

TEST(JigReplyDecoder, SplitAnywhereAndCounters) {
    const std::string stream = "S" + replyText(JigReply::HeaderError) + "NNxE" + replyText(JigReply::NotLoaded) +
                               "Comandos demaiS" + replyText(JigReply::EmptySequence) + "E";
    const auto whole = decodeAll(stream);
    // The decoder is byte-wise: flushing state between any two bytes must not happen, so we check that decoding in
    // two runs with a copy of the state at every split point gives the same events.
    for (size_t split = 0; split <= stream.size(); ++split) {
        JigReplyDecoder d;
        std::vector<JigReplyEvent> out;
        JigReplyEvent ev[2];
        for (size_t i = 0; i < split; ++i) {
            const uint8_t n = d.push(uint8_t(stream[i]), ev);
            out.insert(out.end(), ev, ev + n);
        }
        JigReplyDecoder copy = d;
        for (size_t i = split; i < stream.size(); ++i) {
            const uint8_t n = copy.push(uint8_t(stream[i]), ev);
            out.insert(out.end(), ev, ev + n);
        }
        const uint8_t n = copy.flush(ev);
        out.insert(out.end(), ev, ev + n);
        ASSERT_EQ(out.size(), whole.size()) << split;
        for (size_t i = 0; i < out.size(); ++i) {
            ASSERT_EQ(out[i].kind, whole[i].kind);
            ASSERT_EQ(out[i].offset, whole[i].offset);
        }
    }
    JigReplyDecoder d;
    JigReplyEvent ev[2];
    uint32_t covered = 0;
    for (char c : stream) {
        const uint8_t n = d.push(uint8_t(c), ev);
        for (uint8_t i = 0; i < n; ++i) {
            covered += ev[i].length;
        }
        ASSERT_EQ(d.counters().bytes, covered + d.pendingBytes());
    }
    EXPECT_EQ(d.counters().starts, 2u);
    EXPECT_EQ(d.counters().nexts, 2u);
    EXPECT_EQ(d.counters().ends, 2u);
    EXPECT_EQ(d.counters().texts, 3u);
    EXPECT_EQ(d.counters().unrecognised, 2u);  // "x" and "Comandos demai"
    EXPECT_EQ(d.counters().unrecognisedBytes, 15u);
}

}  // namespace
