#include <QtTest>
#include <cmath>
#include <numbers>

#include "swaylab/core/analysis.h"
#include "swaylab/core/dsp.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;
using std::numbers::pi;

namespace {
double rmsDiff(const Series& a, const Series& b, const std::vector<std::uint8_t>* skip = nullptr) {
    double s = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (skip && (*skip)[i]) continue;
        s += (a[i] - b[i]) * (a[i] - b[i]);
        ++n;
    }
    return std::sqrt(s / static_cast<double>(n));
}
// 60 s of quiet stance on the plate at 100 Hz, without an IMU, from a fixed seed.
Recording sixtySecondPlateTrial() {
    SimulationParams p;
    p.duration_s = 60;
    p.fp_rate_hz = 100;
    p.seed = 42;
    p.imu = false;
    return simulate(p);
}
}  // namespace

class TestCom : public QObject {
    Q_OBJECT
  private slots:
    void closedFormCom() {
        // x_COM = A·sin(ωt) ⇒ x_COP = x − ẍ/k = A(1 + ω²/k)·sin(ωt); the pendulum filter k/(k+ω²)
        // must return x exactly (both implementations), away from the flagged edges.
        const double fs = 100, k = 9.0, w = 2 * pi * 0.3, A = 0.004;
        Series cop(6000), ml(6000, 0.0), truth(6000);
        for (std::size_t i = 0; i < cop.size(); ++i) {
            const double t = static_cast<double>(i) / fs;
            truth[i] = A * std::sin(w * t);
            cop[i] = truth[i] * (1 + w * w / k);
        }
        for (bool fft : {false, true}) {
            const ComEstimate c = comIpFilter(cop, ml, fs, k, k, fft);
            QVERIFY(c.edgeCount() > 0);
            const double e = rmsDiff(c.ap, truth, &c.edge);
            QVERIFY2(e < 2e-6, qPrintable(QString("fft=%1 rms %2 m").arg(fft).arg(e)));
        }
    }
    void simulatedPendulumGroundTruth() {
        // The simulator drives a pendulum with the known k of the Brenière model for this subject.
        const Recording rec = sixtySecondPlateTrial();
        AnalysisOptions o;
        const TrialResult r = analyze(rec, o);
        const ComEstimate* ip = r.comMethod("ip_filter");
        const ComEstimate* zp = r.comMethod("zero_point");
        QVERIFY(ip && zp);
        const double eIp = rmsDiff(ip->ap, rec.truth_com_ap, &ip->edge);
        const double eZp = rmsDiff(zp->ap, rec.truth_com_ap, &zp->edge);
        const double eIpMl = rmsDiff(ip->ml, rec.truth_com_ml, &ip->edge);
        qInfo("COM RMS error vs truth: ip_filter ap %.4f mm, ml %.4f mm; zero_point ap %.4f mm", eIp * 1e3,
              eIpMl * 1e3, eZp * 1e3);
        QVERIFY(eIp < 0.1e-3);
        QVERIFY(eIpMl < 0.1e-3);
        QVERIFY(eZp < 0.5e-3);
        // The other estimators are there and sensible (within 1 mm).
        for (const char* m : {"instantaneous", "lowpass"}) {
            const ComEstimate* c = r.comMethod(m);
            QVERIFY(c);
            QVERIFY2(rmsDiff(c->ap, rec.truth_com_ap, &c->edge) < 1e-3, m);
        }
    }
    // The IMU COM on a trimmed trial (or one restricted to its longest valid stretch) starts where
    // the COP analysis starts: against the simulated truth from that sample on, as close as on the
    // whole trial (it was taken from the IMU's first sample: 5 s off, several millimetres wrong).
    // The IMU's sway measures come from the same seconds.
    void imuComLinesUpWithTheAnalysedPart() {
        SimulationParams p;
        p.duration_s = 60;
        p.seed = 7;
        p.imu_rate_hz = 100;
        const Recording rec = simulate(p);
        auto error = [&](const TrialResult& r) {
            const ComEstimate* c = r.comMethod("imu");
            if (!c) qFatal("no IMU COM");
            const auto b = static_cast<std::size_t>(std::llround(r.start_time * rec.fs));
            const Series truth(rec.truth_com_ap.begin() + static_cast<std::ptrdiff_t>(b),
                               rec.truth_com_ap.begin() + static_cast<std::ptrdiff_t>(b + c->ap.size()));
            // Both about their means (the IMU COM is placed on the mean COP).
            Series a = c->ap, t = truth;
            const double ma = dsp::mean(a), mt = dsp::mean(t);
            for (double& v : a) v -= ma;
            for (double& v : t) v -= mt;
            return rmsDiff(a, t, &c->edge);
        };
        AnalysisOptions o;
        const TrialResult whole = analyze(rec, o);
        o.conventions.trim_s = 5;
        const TrialResult trimmed = analyze(rec, o);
        QCOMPARE(trimmed.start_time, 5.0);
        const double eWhole = error(whole), eTrimmed = error(trimmed);
        qInfo("IMU COM RMS error vs truth (ap): whole %.3f mm, trimmed by 5 s %.3f mm", eWhole * 1e3,
              eTrimmed * 1e3);
        QVERIFY(eWhole < 1e-3);
        QVERIFY(eTrimmed < 1.5 * eWhole + 0.1e-3);
        // The ISway measures of the trimmed trial are those of the IMU recording's 5–55 s.
        Recording cut = rec;
        cut.plates.clear();  // IMU alone: analysed whole
        cut.cop_ap.clear(), cut.cop_ml.clear();
        ImuData& imu = *cut.imu;
        for (Series* ch : {&imu.acc_ap, &imu.acc_ml, &imu.acc_v, &imu.gyro_ap, &imu.gyro_ml, &imu.gyro_v})
            *ch = Series(ch->begin() + 500, ch->begin() + 5500);
        imu.time.clear();
        AnalysisOptions io;
        io.imu_height_m = 0.53 * p.height_m;
        o.imu_height_m = io.imu_height_m;
        const TrialResult alone = analyze(cut, io), withPlate = analyze(rec, o);
        for (const char* id : {"imu.path_length.ap", "imu.sway_angle_rms.ml", "imu.acc_rms.ap"}) {
            QVERIFY2(alone.measures.value(id) && withPlate.measures.value(id), id);
            QCOMPARE(*withPlate.measures.value(id), *alone.measures.value(id));
        }
    }
    // A plate whose horizontal channels read an offset (not zeroed, or not level): the simulated
    // pendulum with +3 N on F_ap and -2 N on F_ml. The offset is removed by default (recorded as a
    // quality flag with its value) and the zero-point COM keeps its accuracy; with --force-offset none
    // the double integral drifts as t², and its measures are null with the reason instead of metres.
    void zeroPointComWithHorizontalForceOffset() {
        Recording rec = sixtySecondPlateTrial();
        QVERIFY(!rec.plates.empty());
        for (double& v : rec.plates[0].fx) v += 3.0;
        for (double& v : rec.plates[0].fy) v -= 2.0;
        AnalysisOptions o;
        const TrialResult r = analyze(rec, o);
        const QualityFlag* f = r.quality.find("force_offset");
        QVERIFY(f);
        QVERIFY2(f->message().find("-3 N ap, 2 N ml") != std::string::npos, f->message().c_str());
        const ComEstimate* zp = r.comMethod("zero_point");
        QVERIFY(zp);
        const double e = rmsDiff(zp->ap, rec.truth_com_ap, &zp->edge);
        qInfo("zero_point with a 3 N offset removed: RMS error vs truth %.4f mm", e * 1e3);
        QVERIFY(e < 0.5e-3);
        QVERIFY(r.measures.value("com_zero_point.rms.ap").has_value());

        o.conventions.set("force-offset", "none");
        const TrialResult raw = analyze(rec, o);
        QVERIFY(!raw.quality.has("force_offset"));
        QVERIFY(raw.quality.has("com_implausible"));
        for (const char* id :
             {"com_zero_point.rms.ap", "com_zero_point.range", "com_zero_point.sda_critical_time.ml"}) {
            const Measure* m = raw.measures.find(id);
            QVERIFY2(m && !m->value && m->reason.english().find("implausible") != std::string::npos, id);
        }
        // The estimators without forces are untouched, and the chosen method is refused the same way.
        QCOMPARE(*raw.measures.value("com.rms.ap"), *r.measures.value("com.rms.ap"));
        o.conventions.set("com-method", "zero_point");
        const TrialResult chosen = analyze(rec, o);
        QVERIFY(!chosen.measures.value("com.rms.ap").has_value());
        QVERIFY(!chosen.measures.value("com.equilibrium_score").has_value());
        QVERIFY(chosen.measures.find("com.equilibrium_score")->reason.english().find("implausible") !=
                std::string::npos);
    }
    void anthropometryModels() {
        const auto b = pendulumParams(Anthropometry::Breniere, 1.75, 70);
        QVERIFY(std::abs(b.k_ap() - 8.98) < 0.02);  // science.md §3
        // Winter (2009) Table 4.1, worked by hand for H = 1.75 m, m = 70 kg (joint heights ankle
        // 0.039H, knee 0.285H, greater trochanter 0.530H, glenohumeral 0.818H; COM from the proximal
        // end and radius of gyration as fractions of the segment's length):
        //   legs  2 × 0.0465 m, COM 0.433, ρ 0.302: z = 0.13948 H above the ankle, J = m(ρ² + z²)
        //   thighs 2 × 0.100 m, COM 0.433, ρ 0.323: z = 0.384915 H
        //   HAT    0.678 m,     COM 0.626, ρ 0.496: z = 0.671288 H
        // d = Σ mᵢzᵢ / Σ mᵢ = 0.545088 H / 0.971 = 0.561368 H = 0.98239 m; J₀ = Σ mᵢ(ρᵢ² + zᵢ²) scaled
        // to the whole body, 0.352568 m·H² / 0.971 = 77.839 kg·m²; k = m·g·d/J₀ = 8.6638 s⁻².
        const auto w = pendulumParams(Anthropometry::Winter, 1.75, 70);
        QVERIFY2(std::abs(w.d_m - 0.98239) < 1e-4, qPrintable(QString::number(w.d_m, 'g', 8)));
        QVERIFY2(std::abs(w.j0_ap - 77.839) < 1e-2, qPrintable(QString::number(w.j0_ap, 'g', 8)));
        QVERIFY2(std::abs(w.k_ap() - 8.6638) < 1e-3, qPrintable(QString::number(w.k_ap(), 'g', 8)));
        QCOMPARE(w.j0_ml, w.j0_ap);  // one segment table for both planes
        QVERIFY_THROWS_EXCEPTION(AnalysisError, pendulumParams(Anthropometry::Breniere, 3.0, 70));
    }
};

QTEST_APPLESS_MAIN(TestCom)
#include "tst_com.moc"
