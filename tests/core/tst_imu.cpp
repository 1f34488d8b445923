#include <QtTest>
#include <cmath>
#include <numbers>

#include "com_truth.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;
using com_truth::imuComRms;
using std::numbers::pi;

namespace {
// The recording with its IMU's first `k` samples gone (the IMU switched on later), the stamps of the
// rest kept.
Recording imuStartedLater(Recording rec, std::size_t k) {
    ImuData& m = *rec.imu;
    if (m.time.empty())
        for (std::size_t j = 0; j < m.size(); ++j) m.time.push_back(static_cast<double>(j) / m.fs);
    for (Series* s : {&m.time, &m.acc_ap, &m.acc_ml, &m.acc_v, &m.gyro_ap, &m.gyro_ml, &m.gyro_v,
                      &rec.truth_theta_ap, &rec.truth_theta_ml})
        s->erase(s->begin(), s->begin() + static_cast<std::ptrdiff_t>(k));
    return rec;
}
}  // namespace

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
    // An IMU switched on 3 s after the plate, both stamped on one clock: placed by the stamps, the
    // IMU COM follows the true COM where the IMU recorded; by sample index (the old placement) it
    // lags 3 s behind. The offset and the partial cover are said.
    void imuStartedLaterIsPlacedByItsStamps() {
        SimulationParams p;
        p.duration_s = 40;
        p.seed = 11;
        const Recording full = simulate(p);
        const Recording later = imuStartedLater(full, 300);  // 3 s at 100 Hz
        const TrialResult r = analyze(later, AnalysisOptions{});
        const QualityFlag* off = r.quality.find("imu_offset");
        QVERIFY(off);
        QVERIFY2(off->message().find("starts 3 s after") != std::string::npos, off->message().c_str());
        QCOMPARE(off->first_time, 3.0);
        const QualityFlag* part = r.quality.find("imu_partial");
        QVERIFY(part);
        QVERIFY2(part->message().find("covers 37 s of the 40 s") != std::string::npos,
                 part->message().c_str());
        const ComEstimate* c = r.comMethod("imu");
        QVERIFY(c);
        std::size_t held = 0;
        for (std::size_t i = 0; i < 300; ++i) held += c->edge[i];
        QCOMPARE(held, std::size_t{300});  // the first 3 s carry no IMU estimate
        const double byStamps = imuComRms(r, full);
        Recording byIndex = later;
        byIndex.imu->time.clear();
        const double old = imuComRms(analyze(byIndex, AnalysisOptions{}), full);
        // The IMU recorded alone from the start, as the reference for the same seconds.
        const double whole = imuComRms(analyze(full, AnalysisOptions{}), full);
        qInfo("IMU COM RMS error: by stamps %.3f mm, by index %.3f mm, IMU from the start %.3f mm",
              byStamps * 1e3, old * 1e3, whole * 1e3);
        QVERIFY(byStamps < 1e-3);
        QVERIFY(old > 5 * byStamps);
        // Trimmed (5 s at each end): the IMU is cut to the same seconds by its stamps, from its 200th
        // sample (3 s + 2 s), and needs no holding.
        AnalysisOptions trimmed;
        trimmed.conventions.trim_s = 5;
        const TrialResult t = analyze(later, trimmed);
        QVERIFY(!t.quality.has("imu_partial"));
        QCOMPARE(t.imu->start_s, 5.0);
        const double byStampsTrimmed = imuComRms(t, full);
        qInfo("trimmed: IMU COM RMS error %.3f mm", byStampsTrimmed * 1e3);
        QVERIFY(byStampsTrimmed < 1e-3);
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
