// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Alignment.hpp
/// The misalignment polynomials of `yaw_compensation.m` / `pitch_compensation.m` (reference-method.md §5.7): on a
/// run of 10° moves of one jig axis, the mean error of the five dissertation estimators while the jig rests before
/// each move, fitted by a 4th-order polynomial of the jig angle (MATLAB `fit(..., 'poly4')`, ordinary least
/// squares). Angles and polynomial values are in rad.

#include "engine/Calibration.hpp"
#include "engine/Recording.hpp"
#include "engine/eval/JigEvaluation.hpp"

#include <QJsonObject>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace rimu::engine {

/// @brief A `poly4` least-squares fit with MATLAB's goodness-of-fit and 95 % intervals.
struct Poly4Fit {
    Poly4 poly;                               ///< p1 (x⁴) … p5, rad
    std::array<double, 5> ci95{};             ///< half-widths of the coefficients' 95 % intervals (MATLAB `confint`)
    double sse = 0.0;                         ///< Σ residual², rad²
    int dfe = 0;                              ///< residual degrees of freedom, n − 5
    double rmse = 0.0;                        ///< √(sse/dfe), rad (MATLAB's gof.rmse)
    double rSquared = 0.0;                    ///< coefficient of determination
    double xMin = 0.0, xMax = 0.0;            ///< range of the abscissae (MATLAB's xlim), rad
    std::vector<std::vector<double>> xtxInv;  ///< (XᵀX)⁻¹, 5×5, for the prediction band

    /// @brief Half-width of MATLAB's default `predint` band at x (95 %, non-simultaneous, new observation):
    /// t(0.975, dfe)·rmse·√(1 + v(x)ᵀ(XᵀX)⁻¹v(x)), v = [x⁴ x³ x² x 1], rad.
    double predictionHalfWidth(double x) const;
};

/// @brief Fits p1·x⁴ + … + p5 to (x[i], y[i]) by least squares (QR of the Vandermonde matrix).
/// @param x abscissae, rad, at least 6 values with at least 5 distinct ones
/// @param y ordinates, rad, same size
/// @throws InputError for too few points, different sizes or non-finite values
Poly4Fit fitPoly4(const std::vector<double>& x, const std::vector<double>& y);

/// @brief The rest points of an alignment run: per 10° move its jig angle and the estimators' mean error.
struct AlignmentPoints {
    std::vector<size_t> index;    ///< 0-based IMU sample nearest to reply t_rec(2i) (MATLAB `index` − 1)
    std::vector<double> angle;    ///< mean jig angle of the window (yaw or pitch), rad
    std::vector<Vec3> meanError;  ///< mean over the estimators of their window-mean error (yaw, roll, pitch), rad
};

/// @brief The loop of `yaw_compensation.m`: for i = 1 … ⌊numel(t_rec)/2⌋ (t_rec = `replyTimes`, without the
/// placeholder), index = argmin |t_rec(2i) − t_imu| (first minimum), then means over the MATLAB window
/// index−200 : index−100 (101 samples; 0-based index−200 … index−100 here).
/// @param replyTimes ['S', 'N'…, 'E'] reply times, s
/// @param imuTime IMU sample times, s
/// @param jigEuler jig 'ZXY' angles per IMU sample, rad
/// @param errorsRad per estimator, the per-sample wrapped errors (yaw, roll, pitch) per IMU sample, rad
/// @param axis jig axis of the abscissa: 0 yaw, 2 pitch
/// @throws InputError when a window falls outside the recording or the sizes differ
AlignmentPoints alignmentPoints(const std::vector<double>& replyTimes, const std::vector<double>& imuTime,
                                const std::vector<Vec3>& jigEuler, const std::vector<std::vector<Vec3>>& errorsRad,
                                uint8_t axis);

/// @brief One alignment set: the points and the three fits (yaw, roll, pitch errors vs the jig angle).
struct AlignmentSetFit {
    uint8_t axis = 0;                  ///< 0: yaw set (x = jig yaw), 2: pitch set (x = jig pitch)
    AlignmentPoints points;            ///< the fitted points
    std::array<Poly4Fit, 3> fits;      ///< yaw, roll, pitch
    std::vector<std::string> filters;  ///< estimators averaged
    std::vector<int> lags;             ///< their lags, samples
    std::vector<std::string> notes;    ///< the evaluation's notes and fixes
    std::string profile;               ///< evaluation profile used
};

/// @brief The dissertation's five estimators, in its order: bno, madgwick, mahony, cf, mekf.
const std::vector<std::string>& alignmentFilters();

/// @brief Runs `yaw_compensation.m` (axis 0) or `pitch_compensation.m` (axis 2) on a prepared jig run: the five
/// estimators through `evaluation` (its alignment polynomials, if any, are applied first, as in the scripts), the
/// rest points and the poly4 fits.
/// @param recording the run (for its reply times and IMU times)
/// @param evaluation `recording` prepared for evaluation
/// @param axis 0 yaw, 2 pitch
/// @throws InputError when the run has no reply times, a window falls outside it, or an estimator's lag degenerated
///         to ±(N−1) (the dissertation profile on a run whose jig yaw never moves, e.g. the pitch run)
AlignmentSetFit fitAlignmentSet(const Recording& recording, const JigEvaluation& evaluation, uint8_t axis);

/// @brief The polynomial sets of a yaw and a pitch fit, as the evaluation applies them.
AlignmentPolynomials toAlignmentPolynomials(const AlignmentSetFit& yawSet, const AlignmentSetFit& pitchSet);

/// @brief The JSON of `rimu align`, in the shape `loadAlignmentPolynomials` reads: one object per polynomial
/// (`pol_yaw`, `pol_roll`, `pol_pitch`, `pitch_pol_yaw`, `pitch_pol_roll`, `pitch_pol_pitch`) with "coefficients"
/// [p1..p5] (rad), "ci95" (coefficient half-widths), "sse", "dfe", "sse_per_dfe", "rmse", "r_squared", "xlim" and
/// "prediction_band95_max" (largest predint half-width over xlim); then "yaw_run" and "pitch_run" (file, profile,
/// filters, lags, the points, notes) and "interval" (what the intervals are).
/// @param yawSet, pitchSet the two fits
/// @param yawFile, pitchFile the runs' file names, as shown
QJsonObject alignmentToJson(const AlignmentSetFit& yawSet, const AlignmentSetFit& pitchSet, const std::string& yawFile,
                            const std::string& pitchFile);

/// @brief Names of the polynomials, [set][axis]: set 0 yaw, 1 pitch; axis 0 yaw, 1 roll, 2 pitch.
extern const char* const kAlignmentPolynomialNames[2][3];

// ---------------------------------------------------------------------------------------------------------------
// Constant offset (product.md capability 7): the fixed rotation between the IMU body frame and the jig's top plate.
//
// Model: the estimate q (body → the filter's earth frame) is q = E ⊗ q_jig ⊗ q_off, with E the jig's home frame in
// the earth frame and q_off the IMU body in the top-plate frame. The pipeline removes q0 = E ⊗ q_off (the jig is at
// home during the q0 window), so the IMU orientation in the jig frame is q_J = q_off ⊗ q0* ⊗ q, and at rest
// q_jig⁻¹ ⊗ q_J = q_off. As q_J itself depends on q_off, q_off is the fixed point of
//   q_off ← Markley average over the static windows of q_jig⁻¹ ⊗ q_off ⊗ (q0* ⊗ q),
// iterated from the identity. A rotation about an axis the jig never turned about is not observable (it commutes
// with every q_jig); the iteration is projected off such axes and leaves the rotation about them at zero. Removing the
// offset turns the estimate into the top plate's: q ⊗ q_off⁻¹, which is what `JigEvaluation` applies when an alignment
// file carries an offset.

/// @brief Settings of `fitConstantOffset`.
struct OffsetOptions {
    std::string filter = "bno";   ///< estimator whose output is compared with the jig. Default the BNO055's own
    double trimSeconds = 0.5;     ///< left out at both ends of each rest (settling, lag uncertainty), s. Default 0.5
    double minSeconds = 0.5;      ///< shortest window kept after trimming, s. Default 0.5
    int maxIterations = 100000;   ///< of the fixed point (each one averages one quaternion per window)
    double toleranceRad = 1e-13;  ///< the iteration stops when q_off changes by less, rad
};

/// @brief One static window and the offset it shows.
struct OffsetWindow {
    pipeline::SampleWindow samples;  ///< IMU samples, 0-based, inclusive
    double jigYawDeg = 0.0;          ///< jig 'ZXY' yaw during the window, °
    double jigPitchDeg = 0.0;        ///< jig 'ZXY' pitch, °
    Quat offset;                     ///< q_jig⁻¹ ⊗ q_off ⊗ (window average of q0* ⊗ q), with the final q_off
};

/// @brief The constant offset of a jig run.
struct ConstantOffsetFit {
    Quat offset;                      ///< q_off (w ≥ 0): IMU body frame in the top-plate frame, q_J = q_jig ⊗ q_off
    Vec3 eulerDeg{0, 0, 0};           ///< q_off as 'ZXY' angles (yaw, roll, pitch), °
    double angleDeg = 0.0;            ///< rotation angle of q_off, °
    Vec3 spreadDeg{0, 0, 0};          ///< σ (N − 1) over the windows of their offsets relative to q_off, 'ZXY', °
    Vec3 residualBeforeDeg{0, 0, 0};  ///< RMS 'ZXY' error against the jig over the window samples, as scored, °
    Vec3 residualAfterDeg{0, 0, 0};   ///< the same with the offset removed, °
    double residualBeforeAngleDeg = 0.0;          ///< RMS rotation angle between estimate and jig before, °
    double residualAfterAngleDeg = 0.0;           ///< after, °
    std::vector<OffsetWindow> windows;            ///< the static windows used
    int iterations = 0;                           ///< fixed-point iterations made
    bool converged = false;                       ///< the change fell below the tolerance
    bool yawTurned = false, pitchTurned = false;  ///< whether the windows span the jig's yaw and pitch axes
    /// IMU-frame axes (unit) the jig never turned about (a yaw-only run: the jig's z axis): the rotation about them
    /// is not determined and is left at zero
    std::vector<Vec3> unobservableAxes;
    std::string filter;              ///< estimator used
    std::string profile;             ///< evaluation profile
    int lag = 0;                     ///< the estimator's lag, samples
    bool lagApplied = false;         ///< whether the estimate was shifted by it
    std::vector<std::string> notes;  ///< the evaluation's notes and fixes
};

/// @brief The jig's rests on the IMU time axis: runs of samples whose jig angles do not change (the nearest
/// reference sample holds still), trimmed by `trimSeconds` at both ends and kept when at least `minSeconds` remain.
/// @param jigEuler jig 'ZXY' angles per IMU sample, rad
/// @param rateHz IMU sample rate
std::vector<pipeline::SampleWindow> jigRestWindows(const std::vector<Vec3>& jigEuler, double rateHz, double trimSeconds,
                                                   double minSeconds);

/// @brief The fixed point above on given data (the pure part of `fitConstantOffset`).
/// @param relative the estimate after q0 removal (q0* ⊗ q) and the lag shift, per IMU sample (NaN: none)
/// @param jigEuler jig 'ZXY' angles per IMU sample, rad
/// @param windows static windows (the q0 window excluded: it shows q_off by construction)
/// @param options iteration settings
/// @throws InputError when no window has a finite estimate or the sizes differ
ConstantOffsetFit estimateConstantOffset(const std::vector<Quat>& relative, const std::vector<Vec3>& jigEuler,
                                         const std::vector<pipeline::SampleWindow>& windows,
                                         const OffsetOptions& options);

/// @brief Estimates the constant offset of a prepared jig run with one estimator: its output, q0 removal over the
/// evaluation's rest window, the evaluation's lag, the static windows of `jigRestWindows` except the q0 window.
/// @param recording the run (its path for messages)
/// @param evaluation `recording` prepared for evaluation (without an offset of its own)
/// @throws InputError for an unknown filter, a run without static windows besides the q0 window, or a lag that
///         degenerated to ±(N − 1)
ConstantOffsetFit fitConstantOffset(const Recording& recording, const JigEvaluation& evaluation,
                                    const OffsetOptions& options);

/// @brief The JSON of `rimu align --offset`: {"offset": {"quaternion": [w, x, y, z], "euler_zxy_deg", "angle_deg",
/// "spread_deg", "residual_before_deg", "residual_after_deg", "windows", "file", "filter", "profile", "lag",
/// "lag_applied", "iterations", "converged", "unobservable_axes", "jig_axes_turned", "notes", "convention"}};
/// `loadAlignmentPolynomials` reads it (the offset alone, or next to polynomials), so it can be given to `rimu bench
/// --alignment`.
QJsonObject constantOffsetToJson(const ConstantOffsetFit& fit, const std::string& file);

}  // namespace rimu::engine
