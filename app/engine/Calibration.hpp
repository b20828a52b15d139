// SPDX-License-Identifier: Apache-2.0
#pragma once
/// @file Calibration.hpp
/// Calibration results the engine applies and the wizards produce.

#include "rimu/core/math/Matrix3.hpp"
#include "rimu/core/math/Quaternion.hpp"

#include <array>
#include <optional>
#include <string>

namespace rimu::engine {

/// @brief Magnetometer "hard + soft iron" calibration: m_cal = Ca·m + Cb maps the field to the unit sphere
/// (reference-method.md §7.2). `Ca` is symmetric as the lab's method builds it.
struct MagCalibration {
    core::Matrix3<double> ca = core::Matrix3<double>::identity();
    core::Vector3<double> cb{0.0, 0.0, 0.0};
    double residual = 0.0;  ///< RMS of |m_cal| − 1 over the fitted samples (0 when unknown)
    std::string source;     ///< where it came from (file name, or "fit")

    core::Vector3<double> apply(const core::Vector3<double>& m) const { return ca * m + cb; }
};

/// @brief 4th-order misalignment polynomial p1·x⁴ + p2·x³ + p3·x² + p4·x + p5 (x and result in rad; MATLAB
/// `polyval` order: coefficients[0] = p1).
struct Poly4 {
    std::array<double, 5> p{0.0, 0.0, 0.0, 0.0, 0.0};
    double operator()(double x) const {
        double y = 0.0;
        for (double c : p) {
            y = y * x + c;
        }
        return y;
    }
};

/// @brief The alignment polynomial sets of reference-method.md §5.5 / reference-hardware.md §3.5: the yaw set
/// (x = jig yaw) and the pitch set (x = jig pitch), each adding to yaw, roll and pitch.
struct AlignmentPolynomials {
    Poly4 yawSetYaw, yawSetRoll, yawSetPitch;        ///< pol_yaw, pol_roll, pol_pitch
    Poly4 pitchSetYaw, pitchSetRoll, pitchSetPitch;  ///< pitch_pol_yaw, pitch_pol_roll, pitch_pol_pitch
    std::string source;
    /// Constant rotation q_off (unit, w x y z) of the IMU body frame in the jig's top-plate frame, from
    /// `rimu align --offset`: the evaluation removes it from every estimate (q ⊗ q_off⁻¹). Unset: none.
    std::optional<core::Quaternion<double>> constantOffset;
};

/// @brief Per-axis gyroscope bias and gain: ω_cal = gain ⊙ (ω − bias).
struct GyroCalibration {
    core::Vector3<double> bias{0.0, 0.0, 0.0};  ///< °/s
    core::Vector3<double> gain{1.0, 1.0, 1.0};
    std::string source;
};

}  // namespace rimu::engine
