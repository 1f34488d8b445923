#include "swaylab/core/imu.h"

#include <Eigen/Geometry>
#include <cmath>

#include "swaylab/core/anthropometry.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"
#include "swaylab/core/quality.h"

namespace swaylab {
namespace {

// Vectors are handled in the right-handed order (ap, v, ml) = ISB (X, Y, Z).
// A forward lean is a negative rotation about ml (Z); a lean to the right a positive rotation about ap (X).
// The gyroscope's named rates map to the angular-velocity vector as ω = (θ̇_ml, ω_yaw, −θ̇_ap).
Eigen::Vector3d accVec(const ImuData& d, std::size_t i) {
    return {d.acc_ap[i], d.acc_v[i], d.acc_ml[i]};
}
Eigen::Vector3d gyroVec(const ImuData& d, std::size_t i) {
    return {d.gyro_ml[i], d.gyro_v[i], -d.gyro_ap[i]};
}

void rotateAll(ImuData& d, const Eigen::Matrix3d& r) {
    for (std::size_t i = 0; i < d.size(); ++i) {
        const Eigen::Vector3d a = r * accVec(d, i);
        d.acc_ap[i] = a[0];
        d.acc_v[i] = a[1];
        d.acc_ml[i] = a[2];
        if (d.hasGyro()) {
            const Eigen::Vector3d w = r * gyroVec(d, i);
            d.gyro_ml[i] = w[0];
            d.gyro_v[i] = w[1];
            d.gyro_ap[i] = -w[2];
        }
    }
}

// Orientation of a sensor leaning forward by tilt_ap and right by tilt_ml, as a rotation matrix whose
// columns are the sensor axes in the body frame.
Eigen::Matrix3d tiltRotation(double tiltAp, double tiltMl) {
    return (Eigen::AngleAxisd(tiltMl, Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(-tiltAp, Eigen::Vector3d::UnitZ()))
        .toRotationMatrix();
}

}  // namespace

void applyMountingTilt(ImuData& imu, double tiltAp, double tiltMl) {
    // Readings in sensor axes = Rᵀ · body-frame vector.
    rotateAll(imu, tiltRotation(tiltAp, tiltMl).transpose());
}

ImuSway computeImuSway(const ImuData& in, const ImuSwayOptions& opt) {
    const std::size_t n = in.size();
    if (n < 8 || !(in.fs > 0)) throw AnalysisError(coded(quality_text::kImuTooFew));
    if (in.acc_ml.size() != n || in.acc_v.size() != n)
        throw AnalysisError(coded(quality_text::kImuAccLengths));
    if (in.hasGyro() && (in.gyro_ap.size() != n || in.gyro_ml.size() != n || in.gyro_v.size() != n))
        throw AnalysisError(coded(quality_text::kImuGyroLengths));
    if (!(opt.sensor_height_m > 0.1)) throw AnalysisError(coded(quality_text::kImuSensorHeight));
    ImuData d = in;
    if (!d.hasGyro()) {
        d.gyro_ap.clear();
        d.gyro_ml.clear();
        d.gyro_v.clear();
    }
    // 1. Mounting tilt from the mean specific force.
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) g += accVec(d, i);
    g /= static_cast<double>(n);
    if (g.norm() < 0.5 * kGravity)
        throw AnalysisError(coded(quality_text::kImuNotGravity, {std::to_string(g.norm())}));
    const Eigen::Matrix3d r =
        Eigen::Quaterniond::FromTwoVectors(g, Eigen::Vector3d::UnitY()).toRotationMatrix();
    ImuSway s;
    s.fs = d.fs;
    const Eigen::Vector3d gu = g.normalized();
    s.tilt_ap = std::asin(std::clamp(-gu[0], -1.0, 1.0));
    s.tilt_ml = std::asin(std::clamp(-gu[2], -1.0, 1.0));
    rotateAll(d, r);
    s.acc_ap = d.acc_ap;
    s.acc_ml = d.acc_ml;
    s.acc_v = d.acc_v;
    // 2. Accelerometer model inversion: θ = −(1/g)·[(g/h)/(g/h + ω²)]·a.
    const double a = std::sqrt(kGravity / opt.sensor_height_m);
    auto accAngle = [&](const Series& acc) {
        Series t = dsp::twoSidedExponential(dsp::demeaned(acc), d.fs, a);
        for (double& v : t) v = -v / kGravity;
        return t;
    };
    s.theta_acc_ap = accAngle(d.acc_ap);
    s.theta_acc_ml = accAngle(d.acc_ml);
    if (!d.hasGyro()) {
        s.theta_ap = s.theta_acc_ap;
        s.theta_ml = s.theta_acc_ml;
        return s;
    }
    // 3. Gyroscope: integrate the bias-removed rate; remove the residual linear drift.
    auto gyroAngle = [&](const Series& rate) {
        Series t = dsp::cumulativeTrapezoid(dsp::demeaned(rate), d.fs);
        dsp::detrendInPlace(t, Detrend::Linear);
        return t;
    };
    s.theta_gyro_ap = gyroAngle(d.gyro_ap);
    s.theta_gyro_ml = gyroAngle(d.gyro_ml);
    // 4. Complementary fusion with an exactly complementary zero-phase pair.
    auto fuse = [&](const Series& acc, const Series& gyr) {
        Series diff(n);
        for (std::size_t i = 0; i < n; ++i) diff[i] = acc[i] - gyr[i];
        const Series low = dsp::zeroPhaseLowpass(diff, d.fs, opt.fusion_crossover_hz);
        Series out(n);
        for (std::size_t i = 0; i < n; ++i) out[i] = gyr[i] + low[i];
        return dsp::demeaned(out);
    };
    s.theta_ap = fuse(s.theta_acc_ap, s.theta_gyro_ap);
    s.theta_ml = fuse(s.theta_acc_ml, s.theta_gyro_ml);
    return s;
}

}  // namespace swaylab
