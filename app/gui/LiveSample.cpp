// SPDX-License-Identifier: Apache-2.0
#include "gui/LiveSample.hpp"

#include "engine/io/LegacyScaling.hpp"

namespace rimu::gui {

namespace {

namespace cp = core::protocol;
namespace lg = engine::legacy;

engine::Vec3 scaled(lg::Sensor s, const int16_t* v) {
    engine::Vec3 out{};
    for (size_t k = 0; k < 3; ++k) {
        out[static_cast<uint8_t>(k)] = lg::scaleRaw(s, engine::LabScaling::JigRun, k, static_cast<double>(v[k]));
    }
    return out;
}

}  // namespace

PhysicalSample toPhysical(const LiveSample& sample) {
    const cp::RimuSample& r = sample.raw;
    PhysicalSample p;
    p.t = sample.t;
    p.implausible = (r.flags & cp::kRimuSampleImplausible) != 0;
    if (r.has(cp::RimuField::LsmGyro) && r.has(cp::RimuField::LsmAcc)) {
        p.hasLsm = true;
        p.lsmGyrDps = scaled(lg::Sensor::LsmGyr, r.lsmGyro);
        p.lsmAccG = scaled(lg::Sensor::LsmAcc, r.lsmAcc);
    }
    if (r.has(cp::RimuField::LisMag)) {
        p.hasLis = true;
        p.lisMag = scaled(lg::Sensor::LisMag, r.lisMag);
    }
    if (r.has(cp::RimuField::BnoAcc) && r.has(cp::RimuField::BnoMag) && r.has(cp::RimuField::BnoGyro)) {
        p.hasBno = true;
        p.bnoAccG = scaled(lg::Sensor::BnoAcc, r.bnoAcc);
        p.bnoMag = scaled(lg::Sensor::BnoMag, r.bnoMag);
        p.bnoGyrDps = scaled(lg::Sensor::BnoGyr, r.bnoGyro);
    }
    if (r.has(cp::RimuField::BnoQuat)) {
        const engine::Quat q{r.bnoQuat[0] / lg::kQuatLsb, r.bnoQuat[1] / lg::kQuatLsb, r.bnoQuat[2] / lg::kQuatLsb,
                             r.bnoQuat[3] / lg::kQuatLsb};
        const double n = q.norm();
        if (n > 0.5) {
            p.hasQuat = true;
            p.bnoQuat = q / n;
        }
    }
    if (r.has(cp::RimuField::LsmTemp)) {
        p.hasTemp = true;
        p.temperatureC = lg::lsmTemperature(static_cast<double>(r.lsmTemp));
    }
    return p;
}

}  // namespace rimu::gui
