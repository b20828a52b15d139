// SPDX-License-Identifier: Apache-2.0
// Writes the seed corpora of the four protocol fuzz targets with our own encoders: the comandos.txt and MATLAB jig
// programs, the 249-command maximum and a 250-command list, header errors; jig reply streams; a short synthetic
// stream of every RIMU streaming action (clean, one byte dropped, one byte inserted); framed streams with every
// message type, garbage and false headers. The committed tests/fuzz/corpus/{jig_device,jig_reply,rimu_legacy,framed}
// were written by
//   build/host-fuzz/bin/ProtocolFuzzCorpus tests/fuzz/corpus
#include "ProtocolFuzzSupport.hpp"

#include "rimu/core/motion/JigCommand.hpp"
#include "rimu/core/protocol/FramedProtocol.hpp"
#include "rimu/core/protocol/JigProtocol.hpp"
#include "rimu/core/protocol/RimuLegacy.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace {

namespace protocol = rimu::core::protocol;
namespace motion = rimu::core::motion;
using Bytes = std::vector<uint8_t>;

std::string g_root;
int g_files = 0;

void put(const std::string& dir, const std::string& name, const Bytes& bytes) {
    const std::string path = g_root + "/" + dir + "/" + name;
    FILE* f = std::fopen(path.c_str(), "wb");
    if (f == nullptr) {
        std::fprintf(stderr, "cannot write %s (does the folder exist?)\n", path.c_str());
        std::exit(1);
    }
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
    ++g_files;
}

Bytes cat(std::initializer_list<Bytes> parts) {
    Bytes out;
    for (const auto& p : parts) {
        out.insert(out.end(), p.begin(), p.end());
    }
    return out;
}

Bytes sequence(const std::vector<motion::JigCommand>& c) {
    Bytes out(protocol::jigSequenceBytes(uint16_t(c.size())));
    const auto r = protocol::encodeJigSequence(c.data(), uint16_t(c.size()), out.data(), uint16_t(out.size()));
    if (!r.ok()) {
        std::fprintf(stderr, "encode failed\n");
        std::exit(1);
    }
    return out;
}

const Bytes kStart = {0x53, 0x74};

void jigDevice() {
    const std::vector<motion::JigCommand> todos = {
        {{180, 1600}, {180, 1600}}, {{0, 1000}, {0, 1000}}, {{-180, 1600}, {-180, 1600}}};
    put("jig_device", "comandos_todos", cat({{0x04}, sequence(todos), kStart}));
    const double ta[] = {7000, 5000, 360, 360, 5000, 5000, 360, 360};
    const double ts[] = {0, 0, 60, 60, 0, 0, -60, -60};
    const double ba[] = {7000, 360, 5000, 360, 5000, 360, 5000, 360};
    const double bs[] = {0, 60, 0, -60, 0, -60, 0, 60};
    std::vector<motion::JigCommand> c(8);
    motion::buildMatlabCommands(ba, bs, 8, ta, ts, 8, c.data(), 8);
    put("jig_device", "com_jig_m", cat({{0x20}, sequence(c), kStart, kStart, sequence(todos)}));
    std::vector<motion::JigCommand> many;
    for (int i = 0; i < 249; ++i) {
        many.push_back({{int16_t(10 + i), uint16_t(i)}, {int16_t(-10 - i), uint16_t(3 * i)}});
    }
    put("jig_device", "max_249", cat({{0x3F}, sequence(many), kStart}));
    Bytes over = sequence(many);
    over.insert(over.end() - 8, {0x01, 0x00, 0x02, 0x00, 0x03, 0x00, 0x04, 0x00});  // command 250
    put("jig_device", "over_250", cat({{0x01}, over, kStart}));
    put("jig_device", "errors",
        {0x00, 'x', 'S', 'S', 'c', 'S', 't', 'S', 'c', 0x00, 0x80, 0, 0, 0, 0x80, 0, 0, 'S', 'q', 'S',
         'c',  1,   2,   3,   4,   5,   6,   7,   8,   0xFF, 0x80, 9, 9, 9, 9,    9, 9, 'S', 't'});
}

void jigReply() {
    auto text = [](protocol::JigReply r) {
        uint8_t n = 0;
        const uint8_t* p = protocol::jigReplyBytes(r, n);
        return Bytes(p, p + n);
    };
    put("jig_reply", "run", {0x00, 'S', 'N', 'N', 'N', 'E'});
    put("jig_reply", "texts",
        cat({{0x05},
             text(protocol::JigReply::HeaderError),
             text(protocol::JigReply::NotLoaded),
             {'S', 'N', 'E'},
             text(protocol::JigReply::TooManyCommands),
             text(protocol::JigReply::EmptySequence)}));
    put("jig_reply", "broken", {0x03, 'H', 'e', 'N', 'C',  'o', 'm', 'a', 'n', 'd', 'o',
                                's',  ' ', 'x', 'S', 0x80, 'L', 'i', 's', 't', 'a', 'E'});
}

// A slowly turning, plausible RIMU.
protocol::RimuSample sample(uint32_t k, double rate) {
    const double t = k / rate;
    const double pitch = 0.5 * std::sin(0.5 * t);
    const double yaw = 1.5 * std::sin(0.3 * t);
    const double rateDps = 26.0 * std::cos(0.5 * t);
    protocol::RimuSample s;
    const double g[3] = {-std::sin(pitch), 0.0, std::cos(pitch)};
    for (int i = 0; i < 3; ++i) {
        s.lsmAcc[i] = int16_t(std::lround(g[i] * double(protocol::kLsmAccLsbPerG)));
        s.bnoAcc[i] = int16_t(std::lround(g[i] * double(protocol::kBnoAccLsbPerG)));
        s.bnoLinAcc[i] = int16_t(i);
        s.lisMag[i] = int16_t(1000 * (i + 1) + int(k % 7));
        s.bnoMag[i] = int16_t(200 + 100 * i);
    }
    s.lsmGyro[1] = int16_t(std::lround(rateDps * double(protocol::kLsmGyroLsbPerDps)));
    s.bnoGyro[1] = int16_t(std::lround(rateDps * double(protocol::kBnoGyroLsbPerDps)));
    s.bnoQuat[0] = int16_t(std::lround(16384.0 * std::cos(yaw / 2)));
    s.bnoQuat[3] = int16_t(std::lround(16384.0 * std::sin(yaw / 2)));
    s.lsmTemp = 96;
    return s;
}

void rimuLegacy() {
    for (size_t a = 0; a < rimu::fuzz::kStreamingActionCount; ++a) {
        const uint8_t action = rimu::fuzz::kStreamingActions[a];
        protocol::RimuStreamEncoder enc;
        enc.reset(action);
        Bytes stream;
        for (uint32_t k = 0; k < 2u * enc.layout()->cycleLength + 6u; ++k) {
            uint8_t out[64];
            const uint8_t n = enc.encode(sample(k, enc.layout()->rateHz), out, 64);
            stream.insert(stream.end(), out, out + n);
        }
        char name[32];
        std::snprintf(name, sizeof(name), "a%02X_clean", action);
        put("rimu_legacy", name, cat({{uint8_t(a), 60}, stream}));
        Bytes dropped = stream;
        dropped.erase(dropped.begin() + long(stream.size() / 3));
        std::snprintf(name, sizeof(name), "a%02X_dropped", action);
        put("rimu_legacy", name, cat({{uint8_t(a), 7}, dropped}));
        if (action == 0xA5 || action == 0xA7) {
            Bytes inserted = stream;
            inserted.insert(inserted.begin() + long(stream.size() / 2), {0x53, 0xAC, 0xA5});
            std::snprintf(name, sizeof(name), "a%02X_inserted", action);
            put("rimu_legacy", name, cat({{uint8_t(a), 96}, inserted}));
        }
    }
}

template <typename Message>
void addFrame(Bytes& out, protocol::FramedSender& sender, const Message& m, uint32_t ts) {
    uint8_t f[protocol::kFramedMaxFrameBytes];
    const uint16_t n = sender.encode(m, ts, f, sizeof(f));
    out.insert(out.end(), f, f + n);
}

void framed() {
    using namespace rimu::core::protocol;
    Bytes all = {0x0B};
    FramedSender sender;
    uint32_t ts = 1000;
#define RIMU_CORPUS_ROW(Name, id, dir, doc) addFrame(all, sender, Name##Message(), ts += 1000);
    RIMU_FRAMED_MESSAGES(RIMU_CORPUS_ROW)
#undef RIMU_CORPUS_ROW
    put("framed", "every_type", all);

    Bytes samples = {0x30};
    FramedSender s2(65530);
    for (uint32_t k = 0; k < 12; ++k) {
        RawLsm6ds33Message lsm;
        lsm.acc[2] = 4098;
        lsm.gyro[0] = int16_t(k * 100);
        addFrame(samples, s2, lsm, k * 1000);
        if (k % 4 == 0) {
            BnoQuaternionMessage q;
            q.quat[0] = 16384;
            addFrame(samples, s2, q, k * 1000 + 10);
        }
    }
    LogMessage log;
    log.level = 3;
    log.textLength = 11;
    for (int i = 0; i < 11; ++i) {
        log.text[i] = uint8_t("BNO055 lost"[i]);
    }
    addFrame(samples, s2, log, 20000);
    put("framed", "samples", samples);

    Bytes garbage = {0x05, 0xB6, 0x49, 0x40, 0x7F, 0, 0, 0, 0, 0, 0, 0xB6, 0xB6, 0x49, 0x03, 0x01, 0x12};
    garbage.insert(garbage.end(), samples.begin() + 1, samples.begin() + 40);
    uint8_t hello[20];
    uint16_t nonce = 0;
    encodeHelloFrame(77, hello, sizeof(hello), nonce);
    garbage.insert(garbage.end(), hello, hello + 20);
    put("framed", "garbage_then_frames", garbage);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: %s CORPUS_ROOT (writes jig_device/, jig_reply/, rimu_legacy/, framed/)\n",
                     argv[0]);
        return 2;
    }
    g_root = argv[1];
    jigDevice();
    jigReply();
    rimuLegacy();
    framed();
    std::printf("wrote %d seed files under %s\n", g_files, g_root.c_str());
    return 0;
}
