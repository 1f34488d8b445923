#include <QtTest>
#include <cmath>
#include <numbers>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;
using std::numbers::pi;

class TestImu : public QObject {
    Q_OBJECT
  private slots:
    void angleMatchesTruthWithBiasNoiseAndTilt() {
        SimulationParams p;
        p.duration_s = 60;
        p.imu_rate_hz = 100;
        p.imu_tilt_ap_deg = 4.0;
        p.imu_tilt_ml_deg = 1.5;
        p.seed = 5;
        const Recording rec = simulate(p);
        ImuSwayOptions o;
        o.sensor_height_m = p.imu_height_m > 0 ? p.imu_height_m : 0.53 * p.height_m;
        const ImuSway s = computeImuSway(*rec.imu, o);
        // Tilt is estimated from gravity (includes the bias and the mean lean): within 0.3°.
        QVERIFY(std::abs(s.tilt_ap * 180 / pi - 4.0) < 0.3);
        const Series ta = dsp::demeaned(rec.truth_theta_ap), tm = dsp::demeaned(rec.truth_theta_ml);
        double ea = 0, em = 0, eg = 0;
        const std::size_t edge = 100, n = ta.size();
        for (std::size_t i = edge; i < n - edge; ++i) {
            ea += std::pow(s.theta_ap[i] - ta[i], 2);
            em += std::pow(s.theta_ml[i] - tm[i], 2);
            eg += std::pow(s.theta_gyro_ap[i] - ta[i], 2);
        }
        const double rmsAp = std::sqrt(ea / (n - 2 * edge)) * 180 / pi;
        const double rmsMl = std::sqrt(em / (n - 2 * edge)) * 180 / pi;
        qInfo("IMU sway angle RMS error: ap %.4f°, ml %.4f° (gyro alone ap %.4f°)", rmsAp, rmsMl,
              std::sqrt(eg / (n - 2 * edge)) * 180 / pi);
        QVERIFY(rmsAp < 0.03);
        QVERIFY(rmsMl < 0.03);
    }
    void accelerometerModelInversion() {
        // a = h·θ̈ − g·θ for θ = A·sin ωt: the inversion returns θ (no gyroscope).
        const double fs = 100, h = 0.9, w = 2 * pi * 0.4, A = 0.01;
        ImuData d;
        d.fs = fs;
        for (int i = 0; i < 6000; ++i) {
            const double t = i / fs, th = A * std::sin(w * t);
            d.acc_ap.push_back(-h * w * w * th - kGravity * th);
            d.acc_ml.push_back(0.0);
            d.acc_v.push_back(kGravity);
        }
        ImuSwayOptions o;
        o.sensor_height_m = h;
        const ImuSway s = computeImuSway(d, o);
        double e = 0;
        for (int i = 300; i < 5700; ++i) e = std::max(e, std::abs(s.theta_ap[i] - A * std::sin(w * i / fs)));
        QVERIFY2(e < 2e-5, qPrintable(QString::number(e)));
    }
    void iswayMeasuresPresentPerAxis() {
        SimulationParams p;
        p.duration_s = 30;
        const TrialResult r = analyze(simulate(p), AnalysisOptions{});
        for (const char* id : {"imu.acc_rms.ap", "imu.jerk.ml", "imu.path_length.ap", "imu.mean_velocity.ml",
                               "imu.centroid_frequency.ap", "imu.f95.ml", "imu.sway_angle_rms.ap",
                               "imu.sway_angle_range.ml", "imu.ellipse_area_95"}) {
            const Measure* m = r.measures.find(id);
            QVERIFY2(m && m->value && *m->value > 0, id);
        }
        QVERIFY(r.comMethod("imu"));
    }
};

QTEST_APPLESS_MAIN(TestImu)
#include "tst_imu.moc"
