#pragma once
// Trunk-IMU sway (lecture §2, science.md §5).
#include "swaylab/core/types.h"

namespace swaylab {

struct ImuSwayOptions {
    double sensor_height_m = 1.0;      // h: sensor height above the ankle [m]
    double fusion_crossover_hz = 0.5;  // complementary crossover: accelerometer below, gyroscope above
    double isway_lowpass_hz = 3.5;     // acceleration low-pass before the ISway measures (Mancini 2012)
};

struct ImuSway {
    double fs = 0.0;                      // [Hz]
    double start_s = 0.0;                 // [s] where theta[0] lies from the plate's first sample
    double tilt_ap = 0.0;                 // estimated mounting tilt, forward + [rad]
    double tilt_ml = 0.0;                 // estimated mounting tilt, right + [rad]
    Series acc_ap, acc_ml, acc_v;         // tilt-corrected specific force [m/s²]
    Series theta_acc_ap, theta_acc_ml;    // angle from the accelerometer model [rad]
    Series theta_gyro_ap, theta_gyro_ml;  // angle from the integrated gyroscope [rad] (empty without gyro)
    Series theta_ap, theta_ml;            // fused sway angle about the mean posture [rad]
};

/// 1. Mounting tilt from the static gravity vector (Moe-Nilssen 1998, J Biomech 31:1007): the rotation
///    that brings the mean specific force onto the vertical, applied to accelerometer and gyroscope.
/// 2. Angle from the accelerometer by inverting a = h·θ̈ − g·sinθ in the linear range:
///    θ(ω) = −a(ω)/(g + hω²), the zero-phase filter (g/h)/(g/h + ω²) scaled by −1/g.
/// 3. Angle from the gyroscope by integration of the bias-removed rate.
/// 4. Fusion: θ = L(θ_acc) + (1 − L)(θ_gyro) with L a zero-phase Butterworth low-pass at the
///    crossover — drift-free from the accelerometer, wide-band from the gyroscope.
/// Throws AnalysisError on empty or inconsistent data.
ImuSway computeImuSway(const ImuData& imu, const ImuSwayOptions& opt);

/// Applies a mounting tilt (forward tilt_ap, right tilt_ml [rad]) to body-frame specific force and
/// angular rates, giving what a tilted sensor reads. Used by the simulator; inverse of step 1.
void applyMountingTilt(ImuData& imu, double tilt_ap, double tilt_ml);

}  // namespace swaylab
