#include <QtTest>
#include <cmath>
#include <numbers>

#include "swaylab/core/analysis.h"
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
        SimulationParams p;
        p.duration_s = 60;
        p.fp_rate_hz = 100;
        p.seed = 42;
        p.imu = false;
        const Recording rec = simulate(p);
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
    void anthropometryModels() {
        const auto b = pendulumParams(Anthropometry::Breniere, 1.75, 70);
        QVERIFY(std::abs(b.k_ap() - 8.98) < 0.02);  // science.md §3
        const auto w = pendulumParams(Anthropometry::Winter, 1.75, 70);
        QVERIFY(w.d_m > 0.5 * 1.75 && w.d_m < 0.6 * 1.75);
        QVERIFY(w.k_ap() > 7 && w.k_ap() < 11);
        QVERIFY_THROWS_EXCEPTION(AnalysisError, pendulumParams(Anthropometry::Breniere, 3.0, 70));
    }
};

QTEST_APPLESS_MAIN(TestCom)
#include "tst_com.moc"
