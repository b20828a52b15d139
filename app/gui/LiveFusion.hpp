// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file LiveFusion.hpp
/// The filters running live on the decoded samples (rimu::bench, the same adapters the engine evaluates), the
/// BNO055's own quaternion, and the jig reference of the running profile (core ReferenceKinematics, timed from the
/// jig's 'S' reply), all as 'ZXY' Euler angles relative to the start as the dissertation shows them.
///
/// Inputs: the LSM6DS33 rate and acceleration, and the BNO055 magnetometer when present (the simulated and the
/// uncalibrated LIS3MDL have hard-iron offsets that only a calibration removes), else the LIS3MDL. The first
/// `warmupSeconds` of samples are a rest window: the gyro bias is their mean, and every filter starts from the TRIAD
/// orientation of the mean acceleration and field, so the live errors start at zero.

#include "bench/OrientationFilter.hpp"
#include "gui/LiveSample.hpp"

#include "rimu/core/motion/JigCommand.hpp"

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace rimu::gui {

/// @brief The live state after one sample.
struct FusionFrame {
    double t = 0.0;                      ///< device time, s
    std::vector<engine::Vec3> eulerDeg;  ///< per filter (yaw, roll, pitch) relative to the start, °
    std::vector<engine::Quat> relative;  ///< per filter, orientation relative to the start
    bool hasReference = false;           ///< a profile is running (or ran) and its 'S' was seen
    engine::Vec3 referenceDeg{};         ///< the jig reference (yaw, roll, pitch), °
    engine::Quat reference{1, 0, 0, 0};  ///< the jig reference orientation relative to the start
    std::vector<engine::Vec3> errorDeg;  ///< per filter, wrapped reference − estimate, ° (zero without reference)
};

/// @brief The filters of the live views.
class LiveFusion {
public:
    /// @brief All registry filters plus "bno" (first).
    LiveFusion();
    ~LiveFusion();

    /// @brief Filter names in output order: "bno", then `bench::filterNames()`.
    const std::vector<std::string>& filterNames() const { return m_names; }
    /// @brief Starts over: a new rest window, the filters reset.
    void reset();
    /// @brief Sets parameters by full name ("madgwick.beta", ...) on the filter `filter`.
    /// @return the number of parameters the filter accepted
    int setParameters(const std::string& filter, const std::map<std::string, double>& params);
    /// @brief The current value of a parameter of a filter (NaN when unknown).
    double parameter(const std::string& filter, const std::string& name) const;
    /// @brief The profile whose reference the errors are measured against (cleared by an empty list).
    void setProfile(const std::vector<core::motion::JigCommand>& commands);
    /// @brief The device time (s) at which the jig started the profile (its 'S' reply).
    void setReferenceStart(double deviceTimeS);
    /// @brief Rest window length, s (default 1).
    void setWarmupSeconds(double s) { m_warmupS = s; }
    /// @brief True once the rest window is over and the filters run.
    bool isRunning() const { return m_initialised; }

    /// @brief Runs the filters on `samples` and appends one frame per sample after the rest window.
    void process(const std::vector<PhysicalSample>& samples, std::vector<FusionFrame>& out);

private:
    struct Entry;
    void initialise();
    bool referenceAt(double t, engine::Quat& q) const;

    std::vector<std::string> m_names;
    std::vector<std::unique_ptr<Entry>> m_entries;  // registry filters (m_names[1..])
    double m_warmupS = 1.0;
    bool m_initialised = false;
    double m_firstT = -1.0;
    double m_lastT = 0.0;
    int m_restCount = 0;
    engine::Vec3 m_gyrSum{}, m_accSum{}, m_magSum{};
    engine::Vec3 m_biasDps{};
    engine::Quat m_bnoQ0{1, 0, 0, 0};
    bool m_bnoQ0Set = false;
    std::vector<double> m_refTime, m_refBase, m_refTop;  // 360 Hz reference, s and °
    double m_refStart = -1.0;                            // device time of 'S', s (< 0: not yet)
};

/// @brief The orientation (body → ENU) of a body whose accelerometer reads `acc` and magnetometer `mag` at rest.
engine::Quat triadEnu(const engine::Vec3& acc, const engine::Vec3& mag);

}  // namespace rimu::gui
