// SPDX-License-Identifier: Apache-2.0
#include "gui/LiveFusion.hpp"

#include "sim/SyntheticImu.hpp"

#include "rimu/core/fusion/FilterCommon.hpp"
#include "rimu/core/math/AngleMath.hpp"
#include "rimu/core/math/Euler.hpp"
#include "rimu/core/motion/ReferenceKinematics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rimu::gui {

namespace {

using engine::Quat;
using engine::Vec3;

constexpr double kDegPerRad = 57.29577951308232;

Vec3 eulerDeg(const Quat& q) {
    const Vec3 e = core::quatToEuler(q, core::EulerSequence::Zxy);
    return Vec3{e.x * kDegPerRad, e.y * kDegPerRad, e.z * kDegPerRad};
}

}  // namespace

struct LiveFusion::Entry {
    std::unique_ptr<bench::OrientationFilter> filter;
    Quat q0{1, 0, 0, 0};
    Quat back{1, 0, 0, 0};  // filter frame → ENU
};

Quat triadEnu(const Vec3& acc, const Vec3& mag) {
    const Vec3 up = acc.normalized();
    Vec3 east = mag.cross(up);
    if (!(east.norm() > 1e-9)) {
        east = Vec3{1.0, 0.0, 0.0}.cross(up);
    }
    east = east.normalized();
    const Vec3 north = up.cross(east);
    core::Matrix3<double> r{};
    for (uint8_t j = 0; j < 3; ++j) {
        r.m[0][j] = east[j];
        r.m[1][j] = north[j];
        r.m[2][j] = up[j];
    }
    return Quat::fromDcm(r);
}

LiveFusion::LiveFusion() {
    m_names.push_back("bno");
    for (const std::string& name : bench::filterNames()) {
        auto e = std::make_unique<Entry>();
        e->filter = bench::createFilter(name);
        if (!e->filter) {
            continue;
        }
        e->back = core::fusion::frameChange<double>(e->filter->frame(), core::EarthFrame::Enu);
        m_names.push_back(name);
        m_entries.push_back(std::move(e));
    }
}

LiveFusion::~LiveFusion() = default;

void LiveFusion::reset() {
    m_initialised = false;
    m_firstT = -1.0;
    m_restCount = 0;
    m_gyrSum = m_accSum = m_magSum = Vec3{};
    m_bnoQ0Set = false;
}

int LiveFusion::setParameters(const std::string& filter, const std::map<std::string, double>& params) {
    int accepted = 0;
    for (auto& e : m_entries) {
        if (e->filter->name() != filter) {
            continue;
        }
        for (const auto& kv : params) {
            accepted += e->filter->setParameter(kv.first, kv.second) ? 1 : 0;
        }
    }
    return accepted;
}

double LiveFusion::parameter(const std::string& filter, const std::string& name) const {
    for (const auto& e : m_entries) {
        if (e->filter->name() == filter) {
            return e->filter->parameter(name).value_or(std::numeric_limits<double>::quiet_NaN());
        }
    }
    return std::numeric_limits<double>::quiet_NaN();
}

void LiveFusion::setProfile(const std::vector<core::motion::JigCommand>& commands) {
    m_refTime.clear();
    m_refBase.clear();
    m_refTop.clear();
    m_refStart = -1.0;
    if (commands.empty()) {
        return;
    }
    const auto count = static_cast<uint16_t>(std::min<size_t>(commands.size(), 65535));
    const uint32_t n = core::motion::referenceSampleCount<double>(commands.data(), count);
    std::vector<core::motion::ReferenceSample<double>> ref(n);
    core::motion::reconstructReference<double>(commands.data(), count, ref.data(), n);
    m_refTime.reserve(n);
    for (const auto& s : ref) {
        m_refTime.push_back(s.time);
        m_refBase.push_back(s.base);
        m_refTop.push_back(s.top);
    }
}

void LiveFusion::setReferenceStart(double deviceTimeS) { m_refStart = deviceTimeS; }

bool LiveFusion::referenceAt(double t, Quat& q) const {
    if (m_refTime.empty() || m_refStart < 0.0) {
        return false;
    }
    const double tau = t - m_refStart;
    double base = 0.0;
    double top = 0.0;
    if (tau >= m_refTime.back()) {
        base = m_refBase.back();
        top = m_refTop.back();
    } else if (tau > m_refTime.front()) {
        const auto it = std::upper_bound(m_refTime.begin(), m_refTime.end(), tau);
        const auto k = static_cast<size_t>(it - m_refTime.begin());
        const double t0 = m_refTime[k - 1];
        const double t1 = m_refTime[k];
        const double a = t1 > t0 ? (tau - t0) / (t1 - t0) : 0.0;
        base = m_refBase[k - 1] + a * (m_refBase[k] - m_refBase[k - 1]);
        top = m_refTop[k - 1] + a * (m_refTop[k] - m_refTop[k - 1]);
    }
    q = sim::jigOrientation(base, top);
    return true;
}

void LiveFusion::initialise() {
    const double n = static_cast<double>(std::max(m_restCount, 1));
    m_biasDps = m_gyrSum / n;
    const Quat enu = triadEnu(m_accSum / n, m_magSum / n);
    for (auto& e : m_entries) {
        const Quat start = core::fusion::frameChange<double>(core::EarthFrame::Enu, e->filter->frame()) * enu;
        e->filter->reset(start);
        e->q0 = e->back * e->filter->quaternion();
    }
    m_initialised = true;
}

void LiveFusion::process(const std::vector<PhysicalSample>& samples, std::vector<FusionFrame>& out) {
    constexpr double kRadPerDeg = 1.0 / kDegPerRad;
    for (const PhysicalSample& s : samples) {
        if (!s.hasLsm || s.implausible) {
            continue;
        }
        const Vec3 mag = s.hasBno ? s.bnoMag : s.lisMag;
        if (m_firstT < 0.0) {
            m_firstT = s.t;
            m_lastT = s.t;
        }
        if (!m_initialised) {
            m_gyrSum += s.lsmGyrDps;
            m_accSum += s.lsmAccG;
            m_magSum += mag;
            ++m_restCount;
            if (s.hasQuat && !m_bnoQ0Set) {
                m_bnoQ0 = s.bnoQuat;
                m_bnoQ0Set = true;
            }
            if (s.t - m_firstT >= m_warmupS) {
                initialise();
            }
            m_lastT = s.t;
            continue;
        }
        double dt = s.t - m_lastT;
        m_lastT = s.t;
        if (!(dt > 0.0) || dt > 0.1) {
            continue;  // a gap or a repeated index: no integration across it
        }
        const Vec3 gyr = (s.lsmGyrDps - m_biasDps) * kRadPerDeg;
        FusionFrame f;
        f.t = s.t;
        f.eulerDeg.reserve(m_names.size());
        f.relative.reserve(m_names.size());
        // "bno": the BNO055's own quaternion relative to its first one.
        const Quat bno = s.hasQuat && m_bnoQ0Set ? m_bnoQ0.conjugate() * s.bnoQuat : Quat{1, 0, 0, 0};
        f.relative.push_back(bno);
        for (auto& e : m_entries) {
            e->filter->update(gyr, s.lsmAccG, mag, dt);
            f.relative.push_back(e->q0.conjugate() * (e->back * e->filter->quaternion()));
        }
        for (const Quat& q : f.relative) {
            f.eulerDeg.push_back(eulerDeg(q));
        }
        f.hasReference = referenceAt(s.t, f.reference);
        if (f.hasReference) {
            f.referenceDeg = eulerDeg(f.reference);
        }
        f.errorDeg.reserve(f.eulerDeg.size());
        for (const Vec3& e : f.eulerDeg) {
            Vec3 d{};
            if (f.hasReference) {
                for (uint8_t a = 0; a < 3; ++a) {
                    d[a] = core::angleDifference(f.referenceDeg[a] * kRadPerDeg, e[a] * kRadPerDeg) * kDegPerRad;
                }
            }
            f.errorDeg.push_back(d);
        }
        out.push_back(std::move(f));
    }
}

}  // namespace rimu::gui
