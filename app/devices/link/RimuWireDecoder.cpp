// SPDX-License-Identifier: Apache-2.0
#include "devices/link/RimuWireDecoder.hpp"

#include <algorithm>
#include <cmath>

namespace rimu::devices {

namespace cp = core::protocol;

namespace {

DecoderCounters sum(const DecoderCounters& a, const DecoderCounters& b) {
    DecoderCounters s;
    s.bytes = a.bytes + b.bytes;
    s.frames = a.frames + b.frames;
    s.errors = a.errors + b.errors;
    s.resyncs = a.resyncs + b.resyncs;
    s.gaps = a.gaps + b.gaps;
    s.skippedBytes = a.skippedBytes + b.skippedBytes;
    return s;
}

DecoderCounters legacyCounters(const cp::RimuStreamDecoder& d) {
    const cp::RimuStreamCounters& c = d.counters();
    DecoderCounters out;
    out.bytes = c.bytes;
    out.frames = c.packets;
    out.errors = c.implausiblePackets;
    out.resyncs = c.resyncs;
    out.gaps = c.lostSamples;
    out.skippedBytes = c.discardedBytes;
    return out;
}

DecoderCounters framedCounters(const cp::FramedDecoder& d) {
    const cp::FramedCounters& c = d.counters();
    DecoderCounters out;
    out.bytes = c.bytes;
    out.frames = c.frames;
    out.errors = c.crcErrors + c.headerErrors;
    out.resyncs = c.resyncs;
    out.gaps = c.lostFrames;
    out.skippedBytes = c.discardedBytes;
    return out;
}

// The highest sample frame type the action's packets lead to (the frames of one instant come in rising type order).
uint8_t lastSampleType(uint8_t action) {
    const cp::RimuStreamLayout* layout = cp::rimuStreamLayout(action);
    if (layout == nullptr) {
        return 0;
    }
    const auto has = [&](cp::RimuField f) { return (layout->fields & cp::rimuFieldBit(f)) != 0; };
    if (has(cp::RimuField::LsmTemp)) {
        return cp::TemperatureMessage::kTypeId;
    }
    if (has(cp::RimuField::BnoQuat)) {
        return cp::BnoQuaternionMessage::kTypeId;
    }
    if (has(cp::RimuField::BnoAcc) || has(cp::RimuField::BnoMag) || has(cp::RimuField::BnoGyro)) {
        return cp::RawBno055Message::kTypeId;
    }
    if (has(cp::RimuField::LisMag)) {
        return cp::RawLis3mdlMessage::kTypeId;
    }
    return cp::RawLsm6ds33Message::kTypeId;
}

bool isSampleFrame(uint8_t type) {
    return type == cp::RawLsm6ds33Message::kTypeId || type == cp::RawLis3mdlMessage::kTypeId ||
           type == cp::RawBno055Message::kTypeId || type == cp::BnoQuaternionMessage::kTypeId ||
           type == cp::TemperatureMessage::kTypeId;
}

}  // namespace

cp::FramedFrame RimuFrameCopy::view() const {
    cp::FramedFrame f;
    f.type = type;
    f.length = length;
    f.sequence = sequence;
    f.timestampUs = timestampUs;
    f.payload = payload.data();
    return f;
}

RimuWireModeSwitch makeRimuWireModeSwitch(RimuWireMode initial) {
    return std::make_shared<std::atomic<RimuWireMode>>(initial);
}

RimuWireDecoder::RimuWireDecoder(uint8_t action, RimuWireModeSwitch mode, const cp::RimuPlausibilityParams& params)
    : m_action(action),
      m_mode(mode ? std::move(mode) : makeRimuWireModeSwitch()),
      m_active(m_mode->load()),
      m_params(params),
      m_legacy(action, params),
      m_lastSampleType(lastSampleType(action)) {}

void RimuWireDecoder::restart() {
    m_previous = counters();
    m_legacy.reset(m_action, m_params);
    m_framed.reset();
    m_clock.reset();
    m_pending = false;
    m_haveSequence = false;
    m_reportedDiscarded = 0;
    m_active = m_mode->load();
}

void RimuWireDecoder::switchTo(RimuWireMode mode) {
    // The other protocol's bytes before the switch are history: keep their counts, start the new decoder afresh.
    m_previous = counters();
    m_legacy.reset(m_action, m_params);
    m_framed.reset();
    m_pending = false;
    m_haveSequence = false;
    m_reportedDiscarded = 0;
    m_active = mode;
}

void RimuWireDecoder::feed(const uint8_t* data, size_t size, int64_t rxNs) {
    const RimuWireMode mode = m_mode->load();
    if (mode != m_active) {
        switchTo(mode);
    }
    if (m_active == RimuWireMode::Legacy) {
        m_legacy.feed(data, size, [&](const cp::RimuStreamItem& item) {
            RimuWireItem out;
            out.rxNs = rxNs;
            switch (item.kind) {
                case cp::RimuStreamItemKind::Sample:
                    out.kind = RimuWireItemKind::Sample;
                    out.sample = item.sample;
                    break;
                case cp::RimuStreamItemKind::Slip:
                    out.kind = RimuWireItemKind::Slip;
                    out.slip = item.slip;
                    break;
                case cp::RimuStreamItemKind::LostSync:
                    out.kind = RimuWireItemKind::LostSync;
                    out.slip = item.slip;
                    break;
            }
            emitItem(std::move(out));
        });
        return;
    }
    feedFramed(data, size, rxNs);
}

void RimuWireDecoder::feedFramed(const uint8_t* data, size_t size, int64_t rxNs) {
    m_framed.feed(data, size, [&](const cp::FramedFrame& frame) { takeFrame(frame, rxNs); });
}

void RimuWireDecoder::takeFrame(const cp::FramedFrame& frame, int64_t rxNs) {
    // Resyncs and gaps, from the sequence numbers and the discarded bytes before this frame. They do not end the
    // sample being assembled: the frames of one instant that did arrive still make one sample.
    const cp::FramedCounters& c = m_framed.counters();
    if (m_haveSequence) {
        const auto step = static_cast<uint16_t>(frame.sequence - m_lastSequence);
        if (step >= 2 && step < 0x8000U) {
            RimuWireItem gap;
            gap.rxNs = rxNs;
            gap.kind = RimuWireItemKind::Gap;
            gap.count = step - 1U;
            emitItem(std::move(gap));
        }
        m_sequenceBase += step < 0x8000U ? static_cast<int64_t>(step) : static_cast<int64_t>(step) - 0x10000;
    } else {
        m_sequenceBase = frame.sequence;
    }
    m_lastSequence = frame.sequence;
    m_haveSequence = true;
    if (c.discardedBytes > m_reportedDiscarded) {
        RimuWireItem resync;
        resync.rxNs = rxNs;
        resync.kind = RimuWireItemKind::Resync;
        resync.count = c.discardedBytes - m_reportedDiscarded;
        m_reportedDiscarded = c.discardedBytes;
        emitItem(std::move(resync));
    }

    if (!isSampleFrame(frame.type)) {
        flushSample(rxNs);
        RimuWireItem out;
        out.rxNs = rxNs;
        out.kind = RimuWireItemKind::Frame;
        out.frame.type = frame.type;
        out.frame.length = std::min<uint8_t>(frame.length, cp::kFramedMaxPayload);
        out.frame.sequence = frame.sequence;
        out.frame.timestampUs = frame.timestampUs;
        std::copy(frame.payload, frame.payload + out.frame.length, out.frame.payload.begin());
        emitItem(std::move(out));
        return;
    }
    // A new instant: another timestamp, or a type that does not follow the previous frame's.
    if (m_pending && (frame.timestampUs != m_pendingStamp || frame.type <= m_pendingLastType)) {
        flushSample(rxNs);
    }
    if (!m_pending) {
        m_sample = cp::RimuSample();
        m_pending = true;
        m_pendingStamp = frame.timestampUs;
        m_pendingSequence = m_sequenceBase;
    }
    m_pendingLastType = frame.type;
    cp::RawLsm6ds33Message lsm;
    cp::RawLis3mdlMessage lis;
    cp::RawBno055Message bno;
    cp::BnoQuaternionMessage quat;
    cp::TemperatureMessage temp;
    auto put = [&](cp::RimuField field, const int16_t* v, int n) {
        std::copy(v, v + n, cp::rimuFieldValues(m_sample, field));
        m_sample.fields = static_cast<uint16_t>(m_sample.fields | cp::rimuFieldBit(field));
    };
    if (frame.decode(lsm)) {
        put(cp::RimuField::LsmGyro, lsm.gyro, 3);
        put(cp::RimuField::LsmAcc, lsm.acc, 3);
    } else if (frame.decode(lis)) {
        put(cp::RimuField::LisMag, lis.mag, 3);
    } else if (frame.decode(bno)) {
        put(cp::RimuField::BnoAcc, bno.acc, 3);
        put(cp::RimuField::BnoMag, bno.mag, 3);
        put(cp::RimuField::BnoGyro, bno.gyro, 3);
    } else if (frame.decode(quat)) {
        put(cp::RimuField::BnoQuat, quat.quat, 4);
    } else if (frame.decode(temp) && temp.sensor == static_cast<uint8_t>(cp::FramedSensor::Lsm6ds33)) {
        // The frame gives 0.01 °C; the sample keeps the LSM6DS33's raw counts (16 LSB/°C, 0 at 25 °C).
        const double raw = (static_cast<double>(temp.centiCelsius) / 100.0 - double{cp::kLsmTempOffsetC}) *
                           double{cp::kLsmTempLsbPerC};
        m_sample.lsmTemp = static_cast<int16_t>(std::lround(std::clamp(raw, -32768.0, 32767.0)));
        m_sample.fields = static_cast<uint16_t>(m_sample.fields | cp::rimuFieldBit(cp::RimuField::LsmTemp));
    }
    if (frame.type >= m_lastSampleType) {
        flushSample(rxNs);  // the last frame of its instant: deliver now rather than at the next frame
    }
}

void RimuWireDecoder::flushSample(int64_t rxNs) {
    if (!m_pending) {
        return;
    }
    m_pending = false;
    RimuWireItem out;
    out.rxNs = rxNs;
    out.kind = RimuWireItemKind::Sample;
    out.sample = m_sample;
    out.sample.index = m_samples++;
    out.deviceUs = static_cast<int64_t>(m_clock.unwrap(m_pendingStamp));
    out.sequence = m_pendingSequence;
    emitItem(std::move(out));
}

DecoderCounters RimuWireDecoder::counters() const {
    return sum(m_previous, m_active == RimuWireMode::Legacy ? legacyCounters(m_legacy) : framedCounters(m_framed));
}

}  // namespace rimu::devices
