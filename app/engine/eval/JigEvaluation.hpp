// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file JigEvaluation.hpp
/// Evaluation of orientation filters on a jig run against the jig's reference, in two profiles:
/// - `dissertation`: the 2018 pipeline of `compare_orientation_v2.m` at HEAD, step by step with every quirk
///   (reference-method.md §5, §6, §8); it reproduces the slow-range table of §11.
/// - `default`: the same steps with the quirks fixed; `JigEvaluation::fixes()` names each fix.
///
/// A `JigEvaluation` prepares everything that does not depend on the filter once (calibrated and combined sensor
/// inputs, static references, the jig reference at the IMU sample times); `evaluate()` then runs one filter with one
/// parameter set and scores it. `evaluate()` is const and thread-safe, so an optimiser may call it from many threads.

#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"
#include "engine/eval/JigPipeline.hpp"
#include "engine/eval/ScenarioInputs.hpp"

#include "rimu/core/conventions.hpp"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace rimu::engine {

/// Which evaluation method.
enum class EvalProfile : uint8_t {
    Dissertation,  ///< the 2018 pipeline exactly, quirks included
    Default,       ///< the same steps with the quirks fixed
};

/// @brief "dissertation" or "default".
const char* profileName(EvalProfile profile);
/// @brief Parses a profile name; false when unknown.
bool profileFromName(const std::string& name, EvalProfile& profile);

/// Scenario number of the inverse-variance combination (beyond the dissertation's 1…8).
inline constexpr uint8_t kInverseVarianceScenario = 0;

/// @brief Parses "1".."8" or "iv" (inverse-variance weights learned at rest); false otherwise.
bool scenarioFromName(const std::string& name, uint8_t& scenario);
/// @brief "1".."8" or "iv".
std::string scenarioName(uint8_t scenario);

/// Filter parameters by full name (`madgwick.beta`, ...), dimensionless or in the registry's units.
using ParameterSet = std::map<std::string, double>;

/// How the nominal times of the jig reference are put on the time axis of the jig's replies.
enum class JigTimeModel : uint8_t {
    Ratio2,      ///< HEAD: t_jig = (t − t_S)·ratio(2), one spurious stretch for the whole run
    PerCommand,  ///< every command mapped onto its measured 'S'/'N'/'E' reply interval (the default profile)
    LinearFit,   ///< one clock rate and offset fitted to all replies by least squares
};

/// @brief "ratio2", "per-command" or "linear-fit".
const char* timeModelName(JigTimeModel model);

/// @brief The quirks of the dissertation pipeline that the `default` profile fixes, one switch each (all off in the
/// dissertation profile, all on in the default profile; studies may mix them).
struct ProfileFixes {
    /// Apply the cross-correlation lag whatever its sign (HEAD applies negative lags only).
    bool bothLagSigns = false;
    /// How the jig's nominal times are mapped to measured time (HEAD: ratio(2)).
    JigTimeModel timeModel = JigTimeModel::Ratio2;
    /// Leave invalid samples (the all-zero last sample) out of the filters, and invalid and lag-padded samples out
    /// of KTE/RMSE (HEAD feeds them and counts them as zero estimates).
    bool excludeInvalid = false;
    /// The corrected MEKF (`mekf.faithful` defaults to 0).
    bool correctedMekf = false;
    /// Static references, gyro bias and q0 from a detected rest window, and every filter started from the rest
    /// orientation (HEAD: samples 200–350 and hard-coded initial quaternions).
    bool restWindow = false;
    /// Estimate the rate of the IMU's sample clock against the jig's (replies') time axis from |ω| of the gyroscope
    /// and of the jig (`pipeline::estimateClockScale`) and put the IMU samples on that axis (HEAD assumes exactly
    /// 100 Hz; its ratio(2) stretch happens to absorb most of the RIMU's ≈0.3 % clock error).
    bool estimateImuClock = false;
    /// Take the lag from the normalised circular cross-correlation of yaw and pitch within ±`maxLagSeconds`
    /// (`pipeline::circularLag`). HEAD's xcorr of the raw wrapped yaw picks wrong peaks on periodic or wrapping
    /// profiles (+4.6 s on the yaw alignment run) and degenerates to −(N−1) when the jig yaw never moves.
    bool robustLag = false;
    /// Largest |lag| the robust search considers, s. Default 3 (the lab's lags were 0.04–0.9 s)
    double maxLagSeconds = 3.0;
    /// Apply alignment polynomials only from a file (HEAD's published §3.5 values otherwise).
    bool alignmentFromFileOnly = false;

    /// @brief The set a profile applies: none for the dissertation, all for the default.
    static ProfileFixes forProfile(EvalProfile profile);
};

/// @brief What a jig evaluation needs besides the recording.
struct JigEvalOptions {
    EvalProfile profile = EvalProfile::Dissertation;  ///< method. Default dissertation
    /// Overrides the profile's fixes (for studies of one fix at a time); unset: `ProfileFixes::forProfile(profile)`
    std::optional<ProfileFixes> fixes;
    /// Sensor combination: 1…8 (reference-method.md §6.6) or kInverseVarianceScenario. Default 8 (mean/mean/mean)
    uint8_t scenario = 8;
    /// LIS3MDL calibration file (LIS_cal_mat.mat, cal_LIS_cal_mat.csv or our JSON); empty: looked for next to the
    /// recording. Needed by every scenario that uses the LIS3MDL; there is no built-in fallback.
    std::string magCalibrationPath;
    /// Alignment polynomials (alignment_polynomials.csv or our JSON); empty: looked for next to the recording. When
    /// none is found the dissertation profile uses the published §3.5 values and the default profile none.
    std::string alignmentPath;
};

/// @brief The score of one filter on one recording.
struct FilterEvaluation {
    std::string filter;             ///< filter name
    ParameterSet params;            ///< parameters used (the profile's defaults with the overrides applied)
    pipeline::AxisMetrics metrics;  ///< KTE/RMSE/σ per axis (yaw, roll, pitch) and their means, °
    int lag = 0;                    ///< cross-correlation lag found, samples (negative: the estimate led)
    bool lagApplied = false;        ///< whether the estimate was shifted by `lag`
    std::vector<Vec3> errorsDeg;    ///< per-sample wrapped errors (yaw, roll, pitch), °, when requested
    std::vector<uint8_t> counted;   ///< 1 for samples counted in the metrics, when requested
};

/// @brief A jig run prepared for evaluating filters.
class JigEvaluation {
public:
    /// @brief Prepares `recording` (a jig run with the RIMU streams) for `options`.
    /// @throws InputError naming the file and what is missing or wrong (no jig data, no reply times, no LIS
    ///         calibration for a scenario that needs it, too short for the static window, ...)
    JigEvaluation(const Recording& recording, const JigEvalOptions& options);

    /// @brief The filters that can be evaluated, in `rimu bench --list-filters` order: the dissertation's five (bno,
    /// madgwick, mahony, cf, mekf), then the registry's own filters, most accurate first.
    static const std::vector<std::string>& filterNames();

    /// @brief The profile's parameters of `filter`: the dissertation's slow-range sets (§11) for its five filters,
    /// the registry's defaults for ours. Empty for `bno`.
    /// @throws InputError for an unknown filter
    ParameterSet defaultParameters(const std::string& filter) const;

    /// @brief Runs `filter` with the profile's parameters overridden by `overrides` and scores it.
    /// @param filter a name of `filterNames()`
    /// @param overrides parameters by full name; each must belong to `filter`
    /// @param keepErrors also return the per-sample errors and the counted mask
    /// @throws InputError for an unknown filter, parameter or out-of-range value
    FilterEvaluation evaluate(const std::string& filter, const ParameterSet& overrides = {},
                              bool keepErrors = false) const;

    /// @brief The orientation estimate of `filter` per IMU sample (body → the filter's earth frame), before the
    /// pipeline (q0 removal, Euler angles, alignment, lag, errors).
    std::vector<Quat> runFilter(const std::string& filter, const ParameterSet& params) const;

    /// @brief Scores an orientation series (one per IMU sample) as the profile scores a filter's output.
    /// @param q orientations, body → any earth frame
    /// @param isBno the BNO055's own quaternion (renormalised after q0 removal, as the dissertation does)
    /// @param keepErrors also return the per-sample errors and the counted mask
    FilterEvaluation score(const std::vector<Quat>& q, bool isBno, bool keepErrors = false) const;

    /// @brief Options the evaluation was prepared with.
    const JigEvalOptions& options() const { return m_options; }
    /// @brief The fixes in force.
    const ProfileFixes& profileFixes() const { return m_fix; }
    /// @brief The fixes of the `default` profile applied to this recording (empty for the dissertation profile),
    /// one sentence each.
    const std::vector<std::string>& fixes() const { return m_fixes; }
    /// @brief Inputs used (calibration and alignment sources, windows), one sentence each.
    const std::vector<std::string>& notes() const { return m_notes; }
    /// @brief The window of the static references and of q0 (0-based, inclusive).
    pipeline::SampleWindow restWindow() const { return m_rest; }
    /// @brief The estimated rate of the IMU's sample clock (`ProfileFixes::estimateImuClock`): the IMU sample stamped t
    /// was taken at t·scale on the jig's time axis; 1 when not estimated.
    double imuClockScale() const { return m_clockScale; }
    /// @brief The jig's 'ZXY' angles at the IMU sample times, rad.
    const std::vector<Vec3>& jigEuler() const { return m_jigEuler; }
    /// @brief Gyroscope input of the scenario per sample, °/s (the LSM6DS33 with its gain and static bias applied).
    const std::vector<Vec3>& gyroDps() const { return m_in.gyrDps; }
    /// @brief Accelerometer input of the scenario per sample, in the recording's unit (g for the lab files).
    const std::vector<Vec3>& acc() const { return m_in.acc; }
    /// @brief Magnetometer input of the scenario per sample (the LIS3MDL after its ellipsoid calibration).
    const std::vector<Vec3>& mag() const { return m_in.mag; }
    /// @brief Static gyro mean bw over the rest window, °/s (subtracted by the filters).
    Vec3 gyroBiasDps() const { return m_in.bwDps; }
    /// @brief Mean accelerometer input over the rest window (the MEKF's fn, not normalised).
    Vec3 gravityReference() const { return m_in.fn; }
    /// @brief Mean magnetometer input over the rest window (the MEKF's mn, not normalised).
    Vec3 fieldReference() const { return m_in.mn; }
    /// @brief Number of IMU samples.
    size_t size() const { return m_in.gyrDps.size(); }

private:
    void prepareSensors(const Recording& rec);
    void prepareJig(const Recording& rec);
    Quat initialQuaternion(const std::string& filter, core::EarthFrame frame) const;
    pipeline::FilterRunRules runRules() const;
    [[noreturn]] void fail(const std::string& message) const;

    JigEvalOptions m_options;
    ProfileFixes m_fix;
    std::string m_path;
    double m_rateHz = 100.0;
    pipeline::ScenarioInputs m_in;  ///< combined sensors and static references
    std::vector<uint8_t> m_valid;   ///< 1 = every sensor of the sample valid
    std::vector<Quat> m_bno;        ///< BNO055 quaternion (NaN where invalid), empty if absent
    pipeline::SampleWindow m_rest{199, 349};
    std::vector<Vec3> m_jigEuler;
    double m_clockScale = 1.0;
    std::optional<pipeline::ReferenceCorrelator> m_yawCorrelator;  ///< the dissertation's xcorr against the jig yaw
    std::optional<pipeline::CircularLagEstimator> m_circularLag;   ///< the default profile's lag search
    AlignmentPolynomials m_alignment;
    bool m_hasAlignment = false;
    std::optional<Quat> m_offsetInverse;  ///< q_off⁻¹ of the alignment file's constant offset, if any
    std::vector<std::string> m_fixes, m_notes;
};

/// @brief The alignment polynomials published in reference-hardware.md §3.5 (recovered from the dissertation's
/// stored fit objects): the `dissertation` profile's fallback when no alignment file is found.
AlignmentPolynomials dissertationAlignmentPolynomials();

}  // namespace rimu::engine
