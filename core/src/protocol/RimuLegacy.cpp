// SPDX-License-Identifier: Apache-2.0
#include "rimu/core/protocol/RimuLegacy.hpp"

#include "rimu/core/protocol/WireBytes.hpp"

#include <math.h>

namespace rimu {
namespace core {
namespace protocol {

namespace {

using F = RimuField;

constexpr uint16_t bit(RimuField f) { return rimuFieldBit(f); }
constexpr uint16_t kLsm = bit(F::LsmGyro) | bit(F::LsmAcc);
constexpr uint16_t kLis = bit(F::LisMag);
constexpr uint16_t kBnoRaw = bit(F::BnoAcc) | bit(F::BnoMag) | bit(F::BnoGyro);
constexpr uint16_t kQuat = bit(F::BnoQuat);

// §2.2, in the order of the MATLAB fread calls.
const RimuPacketLayout kPackets[kRimuPacketCount] = {
    {12U, 2U, {F::LsmGyro, F::LsmAcc}},
    {6U, 1U, {F::LisMag}},
    {18U, 3U, {F::LsmGyro, F::LsmAcc, F::LisMag}},
    {18U, 3U, {F::BnoAcc, F::BnoMag, F::BnoGyro}},
    {36U, 6U, {F::LsmGyro, F::LsmAcc, F::LisMag, F::BnoAcc, F::BnoMag, F::BnoGyro}},
    {44U, 7U, {F::LsmGyro, F::LsmAcc, F::LisMag, F::BnoAcc, F::BnoMag, F::BnoGyro, F::BnoQuat}},
    {40U, 7U, {F::LsmGyro, F::LsmAcc, F::LisMag, F::BnoAcc, F::BnoGyro, F::BnoQuat, F::LsmTemp}},
    {38U, 6U, {F::LsmGyro, F::LsmAcc, F::BnoAcc, F::BnoGyro, F::BnoQuat, F::BnoLinAcc}},
};

using P = RimuPacket;

// Rates as the host scripts use them (fs); 0xA7 is named 1 kHz but delivered 750 Hz (aquireIMU_750hz.m).
// The cycles of A6 (aquireIMU_500_BNO_4.m: the 5th packet is the 44-byte one) and A7 (aquireIMU_1khz.m: the
// 10th packet adds the LIS field).
const RimuStreamLayout kStreams[] = {
    {0xA0U, 500U, 1U, 12U, {P::LsmGyroAcc}, kLsm},
    {0xA1U, 500U, 1U, 6U, {P::LisMag}, kLis},
    {0xA2U, 500U, 1U, 18U, {P::Imu}, kLsm | kLis},
    {0xA3U, 100U, 1U, 18U, {P::BnoRaw}, kBnoRaw},
    {0xA4U, 100U, 1U, 36U, {P::BothRaw}, kLsm | kLis | kBnoRaw},
    {0xA5U, 100U, 1U, 44U, {P::BothRawFusion}, kLsm | kLis | kBnoRaw | kQuat},
    {0xA6U,
     500U,
     5U,
     92U,
     {P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::BothRawFusion},
     kLsm | kLis | kBnoRaw | kQuat},
    {0xA7U,
     750U,
     10U,
     126U,
     {P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc, P::LsmGyroAcc,
      P::LsmGyroAcc, P::LsmGyroAcc, P::Imu},
     kLsm | kLis},
    {0xA8U, 500U, 1U, 18U, {P::Imu}, kLsm | kLis},
    {0xA9U, 100U, 1U, 44U, {P::BothRawFusion}, kLsm | kLis | kBnoRaw | kQuat},
    {0xAAU, 100U, 1U, 40U, {P::Temperature}, kLsm | kLis | bit(F::BnoAcc) | bit(F::BnoGyro) | kQuat | bit(F::LsmTemp)},
    {0xC0U, 100U, 1U, 38U, {P::Tug}, kLsm | bit(F::BnoAcc) | bit(F::BnoGyro) | kQuat | bit(F::BnoLinAcc)},
    {0xC1U, 100U, 1U, 38U, {P::Tug}, kLsm | bit(F::BnoAcc) | bit(F::BnoGyro) | kQuat | bit(F::BnoLinAcc)},
};
constexpr uint8_t kStreamCount = uint8_t(sizeof(kStreams) / sizeof(kStreams[0]));

bool allZero(const int16_t* v, uint8_t n) {
    for (uint8_t i = 0; i < n; ++i) {
        if (v[i] != 0) {
            return false;
        }
    }
    return true;
}

bool inRange(float x, float lo, float hi) { return x >= lo && x <= hi; }

}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Command
// ---------------------------------------------------------------------------------------------------------------

bool isKnownRimuAction(uint8_t code) {
    switch (code) {
        case 0xA0U:
        case 0xA1U:
        case 0xA2U:
        case 0xA3U:
        case 0xA4U:
        case 0xA5U:
        case 0xA6U:
        case 0xA7U:
        case 0xA8U:
        case 0xA9U:
        case 0xAAU:
        case 0xB0U:
        case 0xB1U:
        case 0xB2U:
        case 0xC0U:
        case 0xC1U:
        case 0xEEU:
            return true;
        default:
            return false;
    }
}

bool encodeRimuCommand(const RimuCommand& command, uint8_t* out) {
    if (command.durationS > kRimuMaxDurationS) {
        return false;
    }
    const uint16_t high = uint16_t(command.durationS / 255U);
    out[0] = kRimuHeader1;
    out[1] = kRimuHeader2;
    out[2] = command.action;
    out[3] = uint8_t(high);
    out[4] = uint8_t(command.durationS - uint16_t(high * 255U));
    return true;
}

bool decodeRimuCommand(const uint8_t* in, RimuCommand& command) {
    if (in[0] != kRimuHeader1 || in[1] != kRimuHeader2) {
        return false;
    }
    command.action = in[2];
    command.durationS = uint16_t(uint16_t(in[3]) * 255U + in[4]);
    return true;
}

RimuCommandParser::RimuCommandParser() { reset(); }

void RimuCommandParser::reset() {
    m_command = RimuCommand();
    m_stage = 0;
    m_action = 0;
    m_high = 0;
}

RimuCommandEvent RimuCommandParser::push(uint8_t byte) {
    switch (m_stage) {
        case 0:
            if (byte != kRimuHeader1) {
                return RimuCommandEvent::HeaderError;
            }
            m_stage = 1;
            return RimuCommandEvent::None;
        case 1:
            if (byte == kRimuHeader2) {
                m_stage = 2;
                return RimuCommandEvent::None;
            }
            if (byte == kRimuHeader1) {
                return RimuCommandEvent::None;  // "53 53 AC …": the second 0x53 may start the command
            }
            m_stage = 0;
            return RimuCommandEvent::HeaderError;
        case 2:
            m_action = byte;
            m_stage = 3;
            return RimuCommandEvent::None;
        case 3:
            m_high = byte;
            m_stage = 4;
            return RimuCommandEvent::None;
        default:
            m_command.action = m_action;
            m_command.durationS = uint16_t(uint16_t(m_high) * 255U + byte);
            m_stage = 0;
            return RimuCommandEvent::Command;
    }
}

// ---------------------------------------------------------------------------------------------------------------
// BNO status
// ---------------------------------------------------------------------------------------------------------------

void encodeBnoStatus(const BnoStatus& status, uint8_t* out) {
    out[0] = kRimuHeader1;
    out[1] = kBnoStatusHeader;
    out[2] = status.echo;
    out[3] = status.calibStat;
    out[4] = status.selfTest;
    out[5] = status.sysStatus;
    out[6] = status.sysClkStatus;
}

bool decodeBnoStatus(const uint8_t* in, BnoStatus& status) {
    if (in[0] != kRimuHeader1 || in[1] != kBnoStatusHeader) {
        return false;
    }
    status.echo = in[2];
    status.calibStat = in[3];
    status.selfTest = in[4];
    status.sysStatus = in[5];
    status.sysClkStatus = in[6];
    return true;
}

// ---------------------------------------------------------------------------------------------------------------
// Layouts and packets
// ---------------------------------------------------------------------------------------------------------------

const RimuPacketLayout& rimuPacketLayout(RimuPacket packet) {
    const uint8_t i = uint8_t(packet);
    return kPackets[i < kRimuPacketCount ? i : 0U];
}

const RimuStreamLayout* rimuStreamLayout(uint8_t action) {
    for (uint8_t i = 0; i < kStreamCount; ++i) {
        if (kStreams[i].action == action) {
            return &kStreams[i];
        }
    }
    return nullptr;
}

int16_t* rimuFieldValues(RimuSample& sample, RimuField field) {
    switch (field) {
        case F::LsmGyro:
            return sample.lsmGyro;
        case F::LsmAcc:
            return sample.lsmAcc;
        case F::LisMag:
            return sample.lisMag;
        case F::BnoAcc:
            return sample.bnoAcc;
        case F::BnoMag:
            return sample.bnoMag;
        case F::BnoGyro:
            return sample.bnoGyro;
        case F::BnoQuat:
            return sample.bnoQuat;
        case F::LsmTemp:
            return &sample.lsmTemp;
        case F::BnoLinAcc:
            break;
    }
    return sample.bnoLinAcc;
}

const int16_t* rimuFieldValues(const RimuSample& sample, RimuField field) {
    return rimuFieldValues(const_cast<RimuSample&>(sample), field);
}

void decodeRimuPacket(RimuPacket packet, const uint8_t* in, RimuSample& out) {
    const RimuPacketLayout& layout = rimuPacketLayout(packet);
    out.fields = 0;
    for (uint8_t f = 0; f < layout.fieldCount; ++f) {
        const RimuField field = layout.fields[f];
        int16_t* values = rimuFieldValues(out, field);
        const uint8_t n = rimuFieldComponents(field);
        for (uint8_t i = 0; i < n; ++i) {
            values[i] = getI16(in);
            in += 2;
        }
        out.fields = uint16_t(out.fields | rimuFieldBit(field));
    }
    out.packetBytes = layout.bytes;
}

uint8_t encodeRimuPacket(RimuPacket packet, const RimuSample& sample, uint8_t* out) {
    const RimuPacketLayout& layout = rimuPacketLayout(packet);
    for (uint8_t f = 0; f < layout.fieldCount; ++f) {
        const RimuField field = layout.fields[f];
        const int16_t* values = rimuFieldValues(sample, field);
        const uint8_t n = rimuFieldComponents(field);
        for (uint8_t i = 0; i < n; ++i) {
            putI16(out, values[i]);
            out += 2;
        }
    }
    return layout.bytes;
}

RimuStreamEncoder::RimuStreamEncoder() : m_layout(nullptr), m_phase(0) {}

bool RimuStreamEncoder::reset(uint8_t action) {
    m_layout = rimuStreamLayout(action);
    m_phase = 0;
    return m_layout != nullptr;
}

RimuPacket RimuStreamEncoder::nextPacket() const {
    return m_layout != nullptr ? m_layout->cycle[m_phase] : RimuPacket::LsmGyroAcc;
}

uint8_t RimuStreamEncoder::encode(const RimuSample& sample, uint8_t* out, uint16_t capacity) {
    if (m_layout == nullptr || capacity < rimuPacketLayout(nextPacket()).bytes) {
        return 0;
    }
    const uint8_t n = encodeRimuPacket(nextPacket(), sample, out);
    m_phase = uint8_t((m_phase + 1U) % m_layout->cycleLength);
    return n;
}

// ---------------------------------------------------------------------------------------------------------------
// Plausibility
// ---------------------------------------------------------------------------------------------------------------

namespace {

float norm2(const int16_t* v, uint8_t n) {
    float s = 0.0f;
    for (uint8_t i = 0; i < n; ++i) {
        const float x = float(v[i]);
        s += x * x;
    }
    return s;
}

// ‖v‖ within [lo, hi] (in units of `lsb` LSB), compared squared: no square root on the common path.
bool normInRange(const int16_t* v, uint8_t n, float lsb, float lo, float hi) {
    const float s = norm2(v, n);
    const float a = lo * lsb;
    const float b = hi * lsb;
    return s >= a * a && s <= b * b;
}

// The checks of rimuFailedChecks(); with `stopAtFirst` it returns as soon as one fails (the decoder's search only
// needs to know whether a packet is plausible).
uint16_t failedChecks(const RimuSample& s, const RimuPlausibilityParams& p, bool stopAtFirst) {
    uint16_t failed = 0;
    const auto fail = [&failed](uint16_t bit) { failed = uint16_t(failed | bit); };
    if (s.has(F::BnoQuat) && !allZero(s.bnoQuat, 4) &&
        !normInRange(s.bnoQuat, 4, kBnoQuatLsb, 1.0f - p.quatNormTolerance, 1.0f + p.quatNormTolerance)) {
        fail(kRimuCheckQuatNorm);
        if (stopAtFirst) {
            return failed;
        }
    }
    const bool lsmAcc = s.has(F::LsmAcc);
    if (lsmAcc && !normInRange(s.lsmAcc, 3, kLsmAccLsbPerG, p.accMinG, p.accMaxG)) {
        fail(kRimuCheckLsmAccRange);
        if (stopAtFirst) {
            return failed;
        }
    }
    // An all-zero BNO vector means the BNO055 is not delivering yet: no evidence either way.
    const bool bnoAcc = s.has(F::BnoAcc) && !allZero(s.bnoAcc, 3);
    const bool bnoActive = s.has(F::BnoAcc) ? bnoAcc : true;
    if (bnoAcc) {
        if (!normInRange(s.bnoAcc, 3, kBnoAccLsbPerG, p.accMinG, p.accMaxG)) {
            fail(kRimuCheckBnoAccRange);
            if (stopAtFirst) {
                return failed;
            }
        }
        if (lsmAcc) {
            const float g = sqrtf(norm2(s.bnoAcc, 3)) / kBnoAccLsbPerG;
            const float lsm = sqrtf(norm2(s.lsmAcc, 3)) / kLsmAccLsbPerG;
            if (!(fabsf(lsm - g) <= p.accCrossToleranceG)) {
                fail(kRimuCheckAccCross);
                if (stopAtFirst) {
                    return failed;
                }
            }
        }
    }
    if (s.has(F::BnoMag) && !allZero(s.bnoMag, 3) &&
        !normInRange(s.bnoMag, 3, kBnoMagLsbPerUt, p.magMinUt, p.magMaxUt)) {
        fail(kRimuCheckBnoMagRange);
        if (stopAtFirst) {
            return failed;
        }
    }
    if (s.has(F::LsmTemp) && !inRange(float(s.lsmTemp) / kLsmTempLsbPerC + kLsmTempOffsetC, p.tempMinC, p.tempMaxC)) {
        fail(kRimuCheckTempRange);
        if (stopAtFirst) {
            return failed;
        }
    }
    if (s.has(F::BnoLinAcc) && !normInRange(s.bnoLinAcc, 3, kBnoAccLsbPerG, 0.0f, p.accMaxG)) {
        fail(kRimuCheckLinAccRange);
        if (stopAtFirst) {
            return failed;
        }
    }
    if (s.has(F::LsmGyro) && s.has(F::BnoGyro) && bnoActive) {
        const float lsm = sqrtf(norm2(s.lsmGyro, 3)) / kLsmGyroLsbPerDps;
        const float bno = sqrtf(norm2(s.bnoGyro, 3)) / kBnoGyroLsbPerDps;
        const float larger = lsm > bno ? lsm : bno;
        if (!(fabsf(lsm - bno) <= p.gyroCrossToleranceDps + p.gyroCrossRelative * larger)) {
            fail(kRimuCheckGyroCross);
        }
    }
    return failed;
}

}  // namespace

uint16_t rimuFailedChecks(const RimuSample& s, const RimuPlausibilityParams& p) { return failedChecks(s, p, false); }

// ---------------------------------------------------------------------------------------------------------------
// Stream decoder
// ---------------------------------------------------------------------------------------------------------------

RimuStreamDecoder::RimuStreamDecoder() { reset(0); }

RimuStreamDecoder::RimuStreamDecoder(uint8_t action, const RimuPlausibilityParams& params) { reset(action, params); }

bool RimuStreamDecoder::reset(uint8_t action, const RimuPlausibilityParams& params) {
    m_params = params;
    if (m_params.confirmPackets < 1U) {
        m_params.confirmPackets = 1;
    }
    if (m_params.confirmPackets > kMaxConfirmPackets) {
        m_params.confirmPackets = kMaxConfirmPackets;
    }
    m_counters = RimuStreamCounters();
    m_layout = rimuStreamLayout(action);
    m_offset = 0;
    m_nominal = 0;
    m_head = 0;
    m_tail = 0;
    m_phase = 0;
    m_pendingFlags = 0;
    m_syncLost = false;
    m_emitFlagged = false;
    m_finishing = false;
    uint8_t start = 0;
    for (uint8_t i = 0; i < kRimuMaxCycle; ++i) {
        m_starts[i] = start;
        if (m_layout != nullptr && i < m_layout->cycleLength) {
            start = uint8_t(start + rimuPacketLayout(m_layout->cycle[i]).bytes);
        }
    }
    return m_layout != nullptr;
}

void RimuStreamDecoder::compact() {
    const uint16_t n = buffered();
    for (uint16_t i = 0; i < n; ++i) {
        m_buf[i] = m_buf[m_head + i];
    }
    m_head = 0;
    m_tail = n;
}

uint16_t RimuStreamDecoder::write(const uint8_t* data, uint16_t length) {
    if (m_finishing) {
        return 0;
    }
    if (m_layout == nullptr) {
        // Nothing to decode: count the bytes so that the counters stay consistent.
        m_counters.bytes += length;
        m_counters.discardedBytes += length;
        return length;
    }
    if (uint32_t(m_tail) + length > kWindowBytes && m_head > 0) {
        compact();
    }
    const uint16_t room = uint16_t(kWindowBytes - m_tail);
    const uint16_t n = length < room ? length : room;
    for (uint16_t i = 0; i < n; ++i) {
        m_buf[m_tail + i] = data[i];
    }
    m_tail = uint16_t(m_tail + n);
    m_counters.bytes += n;
    return n;
}

void RimuStreamDecoder::finish() { m_finishing = true; }

uint8_t RimuStreamDecoder::packetBytes(uint8_t phase) const { return rimuPacketLayout(m_layout->cycle[phase]).bytes; }

bool RimuStreamDecoder::decodeAt(uint16_t position, uint8_t phase, RimuSample& sample, bool quick) const {
    const RimuPacket packet = m_layout->cycle[phase];
    if (uint32_t(position) + rimuPacketLayout(packet).bytes > buffered()) {
        return false;
    }
    decodeRimuPacket(packet, m_buf + m_head + position, sample);
    sample.failedChecks = failedChecks(sample, m_params, quick);
    return true;
}

uint32_t RimuStreamDecoder::sampleIndex(uint32_t nominal, uint8_t phase) const {
    return (nominal / m_layout->cycleBytes) * m_layout->cycleLength + phase;
}

RimuStreamDecoder::Verdict RimuStreamDecoder::tryAlignment(uint8_t shift, uint16_t badBytes, uint16_t& resume,
                                                           uint8_t& resumePhase) const {
    const uint8_t cycleBytes = m_layout->cycleBytes;
    const uint8_t cycleLength = m_layout->cycleLength;
    uint16_t x = 0;
    uint8_t phase = 0;
    if (shift == 0) {
        // The current alignment: the packets after the implausible one must be plausible.
        x = badBytes;
        phase = uint8_t((m_phase + 1U) % cycleLength);
    } else {
        // The grid moved by `shift` bytes: byte x is at cycle position (c0 + x − shift) mod C. Find its first
        // packet start at or after the implausible packet.
        const uint8_t position0 = uint8_t((uint16_t(m_starts[m_phase]) + cycleBytes - shift) % cycleBytes);
        uint16_t best = cycleBytes;
        for (uint8_t i = 0; i < cycleLength; ++i) {
            const uint16_t distance = uint16_t((uint16_t(m_starts[i]) + cycleBytes - position0) % cycleBytes);
            if (distance < best) {
                best = distance;
                phase = i;
            }
        }
        x = best;
    }
    // A shifted grid may begin with a packet that straddles the slip: one leading failure is forgiven there.
    // The confirmation spans a whole cycle at least, so that it includes the cycle's strongest packet (in 0xA6 the
    // 12-byte LSM packets carry little evidence; the 44-byte one decides).
    const uint8_t needed = m_params.confirmPackets > cycleLength ? m_params.confirmPackets : cycleLength;
    bool skipped = shift == 0;
    uint8_t good = 0;
    for (;;) {
        RimuSample s;
        if (!decodeAt(x, phase, s, true)) {
            return Verdict::Undecided;
        }
        if (s.failedChecks == 0) {
            if (good == 0) {
                resume = x;
                resumePhase = phase;
            }
            if (++good >= needed) {
                return Verdict::Accept;
            }
        } else if (!skipped && good == 0) {
            skipped = true;
        } else {
            return Verdict::Reject;
        }
        x = uint16_t(x + packetBytes(phase));
        phase = uint8_t((phase + 1U) % cycleLength);
    }
}

void RimuStreamDecoder::deliver(RimuStreamItem& item, const RimuSample& sample) {
    item.kind = RimuStreamItemKind::Sample;
    item.sample = sample;
    item.sample.index = sampleIndex(m_nominal, m_phase);
    item.sample.offset = m_offset;
    item.sample.flags = uint8_t(item.sample.flags | m_pendingFlags);
    if (sample.failedChecks != 0) {
        item.sample.flags = uint8_t(item.sample.flags | kRimuSampleImplausible);
        ++m_counters.implausiblePackets;
    }
    m_pendingFlags = 0;
    const uint8_t n = packetBytes(m_phase);
    ++m_counters.packets;
    m_counters.packetBytes += n;
    m_head = uint16_t(m_head + n);
    m_offset += n;
    m_nominal += n;
    m_phase = uint8_t((m_phase + 1U) % m_layout->cycleLength);
    if (m_head == m_tail) {
        m_head = 0;
        m_tail = 0;
    }
}

bool RimuStreamDecoder::next(RimuStreamItem& item) {
    if (m_layout == nullptr) {
        return false;
    }
    RimuSample s;
    if (!decodeAt(0, m_phase, s)) {
        if (m_finishing && buffered() > 0) {  // a trailing incomplete packet
            m_counters.discardedBytes += buffered();
            m_offset += buffered();
            m_head = 0;
            m_tail = 0;
        }
        return false;
    }
    if (s.failedChecks == 0 || m_emitFlagged) {
        if (s.failedChecks == 0) {
            m_syncLost = false;
        }
        m_emitFlagged = false;
        deliver(item, s);
        return true;
    }

    // Implausible on the current alignment: a glitch, a slip, or no sync at all. With the window full or at the
    // end of the stream, a candidate that cannot be decided counts as rejected, so the decoder always progresses.
    const bool decideNow = m_finishing || buffered() == kWindowBytes;
    const uint16_t bad = packetBytes(m_phase);
    uint16_t resume = 0;
    uint8_t resumePhase = 0;
    Verdict v = tryAlignment(0, bad, resume, resumePhase);
    if (v == Verdict::Undecided) {
        if (!decideNow) {
            return false;
        }
        v = Verdict::Accept;  // not enough evidence for a shift: keep the alignment
    }
    if (v == Verdict::Accept) {
        m_syncLost = false;
        deliver(item, s);
        return true;
    }
    // Candidate shifts, the smallest first; a dropped byte (UART overrun, lost radio packet) before an inserted one.
    const uint8_t cycleBytes = m_layout->cycleBytes;
    bool accepted = false;
    for (uint8_t d = 1; d < cycleBytes && !accepted; ++d) {
        const uint8_t candidates[2] = {uint8_t(cycleBytes - d), d};
        const uint8_t count = uint8_t(2U * d == cycleBytes ? 1U : 2U);
        for (uint8_t c = 0; c < count && !accepted; ++c) {
            const Verdict w = tryAlignment(candidates[c], bad, resume, resumePhase);
            if (w == Verdict::Undecided && !decideNow) {
                return false;
            }
            accepted = w == Verdict::Accept;
        }
    }
    if (!accepted) {
        if (!m_syncLost) {
            m_syncLost = true;
            ++m_counters.slips;
            m_emitFlagged = true;
            item.kind = RimuStreamItemKind::LostSync;
            item.slip = RimuSlip();
            item.slip.offset = m_offset;
            item.slip.resumeOffset = m_offset;
            item.slip.failedChecks = s.failedChecks;
            return true;
        }
        deliver(item, s);
        return true;
    }

    // Resynchronise: skip `resume` bytes; the resumed packet's nominal position is the one of its cycle phase nearest
    // to where the bytes put it, never before the implausible packet's.
    const uint32_t cycle = cycleBytes;
    const uint32_t base = m_nominal + resume;
    const uint32_t target = m_starts[resumePhase];
    const uint32_t below = (base % cycle + cycle - target) % cycle;  // base − below ≡ target
    const uint32_t above = (cycle - below) % cycle;                  // base + above ≡ target
    uint32_t nominal = base + above;
    if (below <= base && base - below >= m_nominal && below <= above) {
        nominal = base - below;
    }
    const uint32_t lost = sampleIndex(nominal, resumePhase) - sampleIndex(m_nominal, m_phase);
    item.kind = RimuStreamItemKind::Slip;
    item.slip = RimuSlip();
    item.slip.offset = m_offset;
    item.slip.resumeOffset = m_offset + resume;
    item.slip.shiftBytes = int16_t(int32_t(resume) - int32_t(nominal - m_nominal));
    item.slip.discardedBytes = resume;
    item.slip.lostSamples = lost;
    item.slip.failedChecks = s.failedChecks;
    if (!m_syncLost) {
        ++m_counters.slips;
    }
    ++m_counters.resyncs;
    m_counters.discardedBytes += resume;
    m_counters.lostSamples += lost;
    m_head = uint16_t(m_head + resume);
    m_offset += resume;
    m_nominal = nominal;
    m_phase = resumePhase;
    m_syncLost = false;
    m_emitFlagged = false;
    m_pendingFlags = kRimuSampleAfterResync;
    return true;
}

}  // namespace protocol
}  // namespace core
}  // namespace rimu
