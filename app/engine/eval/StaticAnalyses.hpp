// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file StaticAnalyses.hpp
/// The dissertation's analyses of a resting board (reference-method.md §5.6 and §9), in the two evaluation profiles:
/// - the **quasi-static test**: yaw steps, yaw-only KTE/RMSE/σ against the nominal step angles;
/// - the **long-term stability**: noise energy after moving-median detrending, mean drift, temperature;
/// - the **magnetic disturbance**: each filter's peak deviation from its initial orientation.
///
/// `dissertation` follows `fusion/codeCompare_v2.m` step by step: LSM6DS33 gyro bias over samples 100:400 and gain
/// 1.1692104, LIS3MDL ellipsoid calibration, the scenario's sensor mean taken literally, bw/fn/mn over 100:400, the
/// script's hard-coded initial quaternions, q0 = Markley average over 500:700, 'ZXY' Euler angles of q0*⊗q, and for
/// the quasi-static test its fixed yaw windows (`ref(a*fs:b*fs)`), `angdiff` with NaNs removed. `default` takes the
/// same steps with the jig evaluation's fixes: bias, references and q0 from a detected rest window, every filter
/// started from the rest orientation, invalid samples left out, the corrected MEKF.
///
/// Angles are in degrees unless a name says rad; sample indices are 0-based (MATLAB's 100:400 is 99…399 here).

#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"
#include "engine/eval/JigEvaluation.hpp"
#include "engine/eval/JigPipeline.hpp"
#include "engine/eval/ScenarioInputs.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rimu::engine {

// ---------------------------------------------------------------------------------------------------------------
// Parameter sets and the prepared filter run

/// The dissertation's optimised parameter sets (`codeCompare_v2.m`, `compare_orientation_v2.m`).
enum class DissertationParameterSet : uint8_t {
    Slow,  ///< slow-range optima: β 0.21, Kp 2.63, CF crossover 0.977, the slow MEKF genes
    Mid,   ///< mid-range optima: β 0.10, Kp 1.72, CF crossover 0.987, the mid MEKF genes
};

/// @brief "slow" or "mid".
const char* parameterSetName(DissertationParameterSet set);
/// @brief Parses "slow" or "mid"; false otherwise.
bool parameterSetFromName(const std::string& name, DissertationParameterSet& set);

/// @brief The set's parameters of `filter` (full names), over the registry's defaults: Madgwick β, Mahony Kp (Ki 0),
/// CF crossover with acc/mag low-pass 0.5 (the static scripts' value; the jig scripts used 0.2), the MEKF genes.
/// Our own filters (vqf) keep the registry's defaults; `bno` has none.
/// @throws InputError for an unknown filter
ParameterSet dissertationParameterSet(DissertationParameterSet set, const std::string& filter);

/// Which of codeCompare_v2.m's blocks supplies the `dissertation` profile's hard-coded initial quaternions.
enum class StaticScript : uint8_t {
    QuasiStatic,   ///< the active block (open_space_90_degrees): CF [−0.7874 −0.0259 −0.0198 0.6155], ...
    MagneticTest,  ///< the commented "mag-test" block (5cm-trafo): CF [−0.6474 0.0078 −0.0005 −0.7621], ...
};

/// @brief What every static analysis needs besides the recording.
struct StaticAnalysisOptions {
    EvalProfile profile = EvalProfile::Dissertation;  ///< method. Default dissertation
    /// Sensor combination 1…8 (reference-method.md §6.6) or kInverseVarianceScenario. Default 8
    uint8_t scenario = 8;
    /// LIS3MDL calibration file; empty: `magCalibration`, else looked for next to the recording
    /// (Open_space_cal_mat.mat for aquireIMU_BNO_4 runs, LIS_cal_mat.mat or cal_LIS_cal_mat.csv otherwise)
    std::string magCalibrationPath;
    std::optional<MagCalibration> magCalibration;  ///< in-memory calibration, used when no path is given
    std::vector<std::string> filters;  ///< filters to run, names of `JigEvaluation::filterNames()`; empty: all
    /// Overrides applied on top of the parameter set; each must name a parameter of a filter that runs
    ParameterSet overrides;
    /// `default` profile: length of the initial rest window (gyro bias, references, q0), s, taken from the start of
    /// the first detected rest. Default 5
    double restSeconds = 5.0;
};

/// @brief A recording of a resting (or hand-turned) board prepared for running filters: calibrated and combined
/// sensor inputs, the static references and the windows of the profile. Const members are thread-safe.
class StaticFilterRun {
public:
    /// @brief Prepares `recording` (any kind; the jig data, if any, are not used here).
    /// @param recording the recording
    /// @param options profile, scenario, calibration, filters, overrides
    /// @param script which dissertation block supplies the initial quaternions (dissertation profile only)
    /// @throws InputError naming the file: a stream the scenario needs is missing, no LIS3MDL calibration, too few
    ///         samples for the windows (the dissertation's need 700), no rest window (default), non-finite samples in
    ///         the bias window, an unknown filter or an override that names no parameter of a filter run
    StaticFilterRun(const Recording& recording, const StaticAnalysisOptions& options,
                    StaticScript script = StaticScript::QuasiStatic);

    /// @brief The filters to run, in `JigEvaluation::filterNames()` order when none were named.
    const std::vector<std::string>& filters() const { return m_filters; }
    /// @brief The parameters of `filter` for `set`: the set, the profile's quirk (dissertation: Mahony Kp hard-coded
    /// 2.630 and the faithful MEKF; default: the corrected MEKF), then the options' overrides of that filter.
    ParameterSet parameters(const std::string& filter, DissertationParameterSet set) const;
    /// @brief The orientation of `filter` per sample (body → the filter's earth frame), NaN where it has none.
    /// @throws InputError for a parameter out of range or `bno` without a BNO055 quaternion
    std::vector<Quat> run(const std::string& filter, const ParameterSet& params) const;
    /// @brief The initial orientation q0: the Markley average of q over the q0 window.
    Quat initialOrientation(const std::vector<Quat>& q) const;
    /// @brief 'ZXY' Euler angles of q0*⊗q per sample, ° (yaw, roll, pitch); NaN where q is not finite and, in the
    /// default profile, at invalid samples.
    /// @param q orientations, one per sample
    /// @param isBno renormalise q0*⊗q as the scripts do for the BNO055
    std::vector<Vec3> eulerDeg(const std::vector<Quat>& q, bool isBno) const;
    /// @brief The rotation angle of q0*⊗q per sample, ° (2·acos|w|); NaN as in `eulerDeg`.
    std::vector<double> rotationAngleDeg(const std::vector<Quat>& q) const;

    /// @brief Window of the gyro bias and the static references bw, fn, mn (0-based, inclusive).
    pipeline::SampleWindow biasWindow() const { return m_bias; }
    /// @brief Window of q0 (0-based, inclusive).
    pipeline::SampleWindow q0Window() const { return m_q0; }
    /// @brief Inputs used (calibration source, windows, quirks), one sentence each.
    const std::vector<std::string>& notes() const { return m_notes; }
    /// @brief The scenario's gyroscope per sample, °/s (LSM6DS33 gain and bias applied; bw not yet removed).
    const std::vector<Vec3>& gyroDps() const { return m_in.gyrDps; }
    /// @brief Static gyro mean bw over the bias window, °/s.
    Vec3 gyroBiasDps() const { return m_in.bwDps; }
    /// @brief 1 where every sensor of the sample is valid and finite.
    const std::vector<uint8_t>& valid() const { return m_valid; }
    /// @brief IMU sample times, s.
    const std::vector<double>& time() const { return m_time; }
    /// @brief IMU sample rate, Hz.
    double rateHz() const { return m_rateHz; }
    /// @brief Number of samples.
    size_t size() const { return m_time.size(); }
    /// @brief The options it was prepared with.
    const StaticAnalysisOptions& options() const { return m_options; }
    /// @brief The file it came from.
    const std::string& path() const { return m_path; }

private:
    [[noreturn]] void fail(const std::string& message) const;
    void prepare(const Recording& rec);
    Quat initialQuaternion(const std::string& filter, core::EarthFrame frame) const;
    pipeline::FilterRunRules runRules() const;

    StaticAnalysisOptions m_options;
    StaticScript m_script;
    std::string m_path;
    double m_rateHz = 100.0;
    std::vector<double> m_time;
    pipeline::ScenarioInputs m_in;  ///< combined sensors and static references
    std::vector<uint8_t> m_valid;
    std::vector<Quat> m_bno;
    pipeline::SampleWindow m_bias{99, 399};
    pipeline::SampleWindow m_q0{499, 699};
    std::vector<std::string> m_filters;
    std::vector<std::string> m_notes;
};

// ---------------------------------------------------------------------------------------------------------------
// Quasi-static test (§5.6, §9)

/// @brief Settings of the quasi-static test's `default` profile (the dissertation profile uses its fixed windows).
struct StaticTestParams {
    /// Counted part of each step: its last `countSeconds` before the guard, s. Default 20 (§9)
    double countSeconds = 20.0;
    /// Left out at the end of each step, before the next move, s (host/IMU timing). Default 0.5
    double guardSeconds = 0.5;
    /// Left out after a move before any sample counts, s (when a step is shorter than settle + count + guard).
    /// Default 2
    double settleSeconds = 2.0;
    /// Shortest rest that is a step, s. Default 3 (the alignment runs rest 5 s between moves, which the jig's reply
    /// jitter can shorten by a few tens of ms)
    double minStepSeconds = 3.0;
    /// Without a jig command list: the nominal angle of the i-th rest (0-based) is firstDeg + i·stepDeg. Defaults
    /// 0° and −10° (the dissertation's 0, −10, …, −90° steps)
    double firstDeg = 0.0;
    double stepDeg = -10.0;  ///< see `firstDeg`
    /// Rest detection without a command list: sliding window, s. Default 0.5
    double restWindowSeconds = 0.5;
    /// Rest detection: largest |window mean of ω − bw|, °/s. Default 0.5
    double restRateDps = 0.5;
    /// Rest detection: largest per-axis σ of ω in a window, °/s. Default 1.5
    double restStdDps = 1.5;
};

/// @brief One step of the quasi-static test: its nominal yaw and the samples counted.
struct StaticStep {
    double nominalDeg = 0.0;    ///< nominal yaw (the reference), °
    double startSeconds = 0.0;  ///< first counted sample time, s
    double endSeconds = 0.0;    ///< last counted sample time, s
    size_t first = 0;           ///< first counted sample (0-based)
    size_t last = 0;            ///< last counted sample (0-based, inclusive)
};

/// @brief The quasi-static score of one filter (yaw only).
struct StaticFilterResult {
    std::string filter;
    ParameterSet params;
    double kteDeg = 0.0;        ///< √(mean|e|² + var_{N−1}(e)), °
    double rmseDeg = 0.0;       ///< √mean(e²), °
    double stdDeg = 0.0;        ///< σ_{N−1}(e), °
    double meanErrorDeg = 0.0;  ///< mean(e), e = angdiff(reference, yaw), °
    double maxAbsErrorDeg = 0.0;
    size_t samples = 0;                    ///< errors counted (finite)
    std::vector<double> stepMeanErrorDeg;  ///< mean error per step (NaN when a step has no finite error), °
    std::vector<double> yawDeg;            ///< yaw per sample, ° (for plots)
};

/// @brief Result of the quasi-static test on one recording.
struct StaticTestResult {
    std::string path;
    EvalProfile profile = EvalProfile::Dissertation;
    uint8_t scenario = 8;
    DissertationParameterSet parameterSet = DissertationParameterSet::Mid;
    std::string stepSource;  ///< "fixed windows", "jig commands" or "rest detection"
    std::vector<StaticStep> steps;
    std::vector<StaticFilterResult> filters;
    std::vector<double> time;          ///< s, per sample
    std::vector<double> referenceDeg;  ///< nominal yaw where counted, NaN elsewhere
    std::vector<std::string> notes;
};

/// @brief The dissertation's fixed windows (§5.6): `ref(a*fs:b*fs)` = 1-based samples a·fs … b·fs.
/// @param rateHz fs
/// @return the ten windows (0-based, inclusive) with their nominal angles 0, −10, …, −90°
std::vector<StaticStep> dissertationStaticSteps(double rateHz);

/// @brief The steps of a jig run: rests between moves (maximal runs of commands in which both motors wait), placed
/// on the IMU time axis at the 'S'/'N'/'E' reply times (nominal times when the replies are missing), nominal yaw =
/// wrapTo180(base angle). The counted part is the last `countSeconds` before the guard, or from `settleSeconds` after
/// the step start when the step is shorter. The last rest runs to the end of the recording.
/// @param jig the command list (non-empty) and replies
/// @param time IMU sample times, s
/// @param params counting rules
/// @param notes receives a note for each step skipped as too short
/// @throws InputError (without a file name) when the command list is empty or no step is long enough
std::vector<StaticStep> staticStepsFromCommands(const JigData& jig, const std::vector<double>& time,
                                                const StaticTestParams& params, std::vector<std::string>* notes);

/// @brief Rests of a hand-turned board: windows where |mean(ω)| < restRateDps and σ(ω) < restStdDps, merged across
/// gaps whose integrated rotation is below half |stepDeg|, at least `minStepSeconds` long.
/// @param gyroDps gyroscope with the bias removed, °/s, per sample
/// @param valid 0/1 per sample (empty: all valid); invalid samples are no rest
/// @param rateHz sample rate
/// @param params thresholds
std::vector<pipeline::SampleWindow> detectRests(const std::vector<Vec3>& gyroDps, const std::vector<uint8_t>& valid,
                                                double rateHz, const StaticTestParams& params);

/// @brief The quasi-static test: every filter's yaw against the nominal step angles over the counted samples.
/// Dissertation: the fixed windows of §5.6 (the recording must reach 399 s). Default: steps from the jig command list
/// when there is one, otherwise from `detectRests`, counted as `StaticTestParams` says.
/// @throws InputError naming the file (too short, empty command list, no step found, ...)
StaticTestResult analyzeStaticTest(const Recording& recording, const StaticAnalysisOptions& options,
                                   DissertationParameterSet set = DissertationParameterSet::Mid,
                                   const StaticTestParams& params = {});

// ---------------------------------------------------------------------------------------------------------------
// Long-term stability (§9)

/// @brief An interval of time, s from the start of the recording (begin inclusive, end exclusive).
struct TimeWindow {
    double begin = 0.0;
    double end = 0.0;
};

/// @brief Settings of the long-term analysis.
struct LongTermParams {
    double shortWindowSeconds = 30.0;  ///< short moving-median window, s. Default 30
    double longWindowSeconds = 900.0;  ///< long moving-median window, s. Default 900 (15 min)
    /// Drift windows: drift = mean over `driftSecond` − mean over `driftFirst`. Unset: hours 5–6 and 7.5–8.5 of the
    /// dissertation's 16 h run, or, when the recording ends before 8.5 h, the same fractions of its length
    /// (5/16–6/16 and 7.5/16–8.5/16); given windows must lie inside the recording
    std::optional<TimeWindow> driftFirst;
    std::optional<TimeWindow> driftSecond;  ///< see `driftFirst`
    double displaySeconds = 10.0;           ///< moving average of the display series, s. Default 10
    size_t displayPoints = 4000;            ///< at most this many display points (evenly decimated). Default 4000
};

/// @brief The windows of a long-term analysis in samples.
struct LongTermWindows {
    size_t shortSamples = 0;                             ///< short moving-median window
    size_t longSamples = 0;                              ///< long moving-median window
    TimeWindow first, second;                            ///< drift windows, s
    pipeline::SampleWindow firstSamples, secondSamples;  ///< drift windows, samples (0-based, inclusive)
    bool proportional = false;  ///< the default windows were scaled to a recording shorter than 8.5 h
    double rateHz = 0.0;        ///< sample rate the sample counts are for, Hz
};

/// @brief Places the windows of `params` on a recording of `time` (s, increasing).
/// @param notes receives a note when the windows are scaled or a median window exceeds the recording
/// @throws InputError (without a file name, naming the window) for a window outside the recording or one with no
///         sample, or a median window shorter than one sample
LongTermWindows resolveLongTermWindows(const std::vector<double>& time, double rateHz, const LongTermParams& params,
                                       std::vector<std::string>* notes);

/// @brief Long-term statistics of one orientation series.
struct LongTermSeriesResult {
    Vec3 noiseEnergyShortDeg2{0.0, 0.0, 0.0};  ///< var_{N−1}(x − movmedian(x, short)) per axis, °²
    Vec3 noiseEnergyLongDeg2{0.0, 0.0, 0.0};   ///< var_{N−1}(x − movmedian(x, long)) per axis, °²
    Vec3 driftDeg{0.0, 0.0, 0.0};              ///< mean over the second window − mean over the first, per axis, °
    /// Pearson correlation of the long-window trend movmedian(x, long) with that of the temperature, per axis
    /// (NaN without temperature or when either is constant)
    Vec3 temperatureCorrelation{0.0, 0.0, 0.0};
    size_t samples = 0;         ///< finite samples used (per axis the minimum)
    size_t removedSamples = 0;  ///< non-finite samples left out (per axis the maximum)
};

/// @brief MATLAB `movmedian(x, k)` with its default 'Endpoints','shrink': the median of the centred window of k
/// samples ((k−1)/2 before and after for odd k, k/2 before and k/2 − 1 after for even k) cut to the array at both
/// ends; an even-sized window gives the mean of its two middle values; a window holding a NaN gives NaN. O(n log n)
/// (core::metrics::movingMedian, a Fenwick tree of counts), so a 15-min window over 16 h at 100 Hz is cheap.
/// @param x values
/// @param window k ≥ 1 samples
std::vector<double> movingMedianShrink(const std::vector<double>& x, size_t window);

/// @brief MATLAB `movmean(x, k, 'omitnan')` ('shrink'): the mean of the finite values in the centred window of k
/// samples; NaN where the window has none. O(n) with prefix sums.
std::vector<double> movingMeanOmitNan(const std::vector<double>& x, size_t window);

/// @brief Noise energy, drift and temperature correlation of one series. Non-finite samples are removed before the
/// detrending (the series is compacted, so a window spans k finite samples: MATLAB's 'omitnan' up to the removed
/// samples, which are rare) and from the window means. Angles are unwrapped per axis first, so that a series near
/// ±180° is not torn apart.
/// @param eulerDeg angles per sample (yaw, roll, pitch), °
/// @param temperatureC °C per sample (empty: none)
/// @param windows from `resolveLongTermWindows`
LongTermSeriesResult analyzeLongTermSeries(const std::vector<Vec3>& eulerDeg, const std::vector<double>& temperatureC,
                                           const LongTermWindows& windows);

/// @brief Temperature of a long-term recording.
struct TemperatureSummary {
    double minC = 0.0, maxC = 0.0, meanC = 0.0;  ///< over the recording, °C
    double firstWindowC = 0.0;                   ///< mean over the first drift window, °C
    double secondWindowC = 0.0;                  ///< mean over the second drift window, °C
};

/// @brief The long-term result of one filter.
struct LongTermFilterResult {
    std::string filter;
    ParameterSet params;
    LongTermSeriesResult series;
    std::vector<Vec3> displayDeg;  ///< 10 s moving average at `LongTermResult::displayTime`, °
};

/// @brief Result of the long-term analysis on one recording.
struct LongTermResult {
    std::string path;
    EvalProfile profile = EvalProfile::Dissertation;
    uint8_t scenario = 8;
    DissertationParameterSet parameterSet = DissertationParameterSet::Mid;
    double durationSeconds = 0.0;
    LongTermWindows windows;
    std::optional<TemperatureSummary> temperature;
    std::vector<LongTermFilterResult> filters;
    std::vector<double> displayTime;         ///< s
    std::vector<double> displayTemperature;  ///< °C (10 s moving average), empty without temperature
    std::vector<std::string> notes;
};

/// @brief The long-term analysis: every filter's noise energies, drift and temperature correlation.
/// @throws InputError naming the file (windows outside the recording, too short, ...)
LongTermResult analyzeLongTerm(const Recording& recording, const StaticAnalysisOptions& options,
                               DissertationParameterSet set = DissertationParameterSet::Mid,
                               const LongTermParams& params = {});

// ---------------------------------------------------------------------------------------------------------------
// Magnetic disturbance (§9)

/// @brief Settings of the disturbance analysis.
struct DisturbanceParams {
    size_t displayPoints = 4000;  ///< at most this many points of the deviation series. Default 4000
};

/// @brief Peak deviation of one filter from its initial orientation.
struct DisturbanceFilterResult {
    std::string filter;
    ParameterSet params;
    Vec3 peakDeg{0.0, 0.0, 0.0};          ///< max |Euler angle of q0*⊗q| per axis (yaw, roll, pitch), °
    Vec3 peakTimeSeconds{0.0, 0.0, 0.0};  ///< time of each axis' peak, s
    double peakTotalDeg = 0.0;            ///< max rotation angle of q0*⊗q, °
    double peakTotalTimeSeconds = 0.0;    ///< time of that peak, s
    std::vector<double> displayTotalDeg;  ///< rotation angle at `DisturbanceResult::displayTime`, °
};

/// @brief The filters with one parameter set.
struct DisturbanceSetResult {
    DissertationParameterSet set = DissertationParameterSet::Slow;
    std::vector<DisturbanceFilterResult> filters;
};

/// @brief Result of the disturbance analysis on one recording.
struct DisturbanceResult {
    std::string path;
    EvalProfile profile = EvalProfile::Dissertation;
    uint8_t scenario = 8;
    pipeline::SampleWindow restWindow;  ///< the initial rest window (q0), samples
    double searchFromSeconds = 0.0;     ///< the peaks are searched from this time on, s
    std::vector<DisturbanceSetResult> sets;
    std::vector<double> displayTime;  ///< s
    std::vector<std::string> notes;
};

/// @brief The disturbance analysis: for each parameter set and filter, the peak deviation (per axis and as a total
/// rotation angle) from the initial orientation and when it occurred. Dissertation: `max(abs(e))` over every sample
/// (`codeCompare_v2`'s mag test, with that block's initial quaternions); default: from the initial rest window on.
/// @param sets parameter sets to run (empty: slow and mid)
/// @throws InputError naming the file
DisturbanceResult analyzeDisturbance(const Recording& recording, const StaticAnalysisOptions& options,
                                     const std::vector<DissertationParameterSet>& sets = {},
                                     const DisturbanceParams& params = {});

}  // namespace rimu::engine
