#include <QtTest>
#include <cmath>
#include <numbers>

#include "swaylab/core/dsp.h"

using namespace swaylab;
using std::numbers::pi;

class TestDsp : public QObject {
    Q_OBJECT
  private slots:
    void butterworthHalfPowerAtCorrectedCutoff() {
        // After forward–backward filtering the gain at the requested cut-off must be 1/√2.
        const double fs = 100, fc = 5;
        const std::size_t n = 20000;
        Series x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(2 * pi * fc * static_cast<double>(i) / fs);
        const Series y = dsp::zeroPhaseLowpass(x, fs, fc);
        double sx = 0, sy = 0;
        for (std::size_t i = 2000; i < n - 2000; ++i) {
            sx += x[i] * x[i];
            sy += y[i] * y[i];
        }
        QVERIFY(std::abs(std::sqrt(sy / sx) - 1 / std::sqrt(2.0)) < 0.005);
    }
    void filtfiltHasZeroPhaseAndUnityDc() {
        const double fs = 200;
        Series x(4000);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 3.0 + std::sin(2 * pi * 0.5 * static_cast<double>(i) / fs);
        const Series y = dsp::zeroPhaseLowpass(x, fs, 10);
        // 0.5 Hz is far below 10 Hz: the output equals the input (no lag) within 1e-4.
        for (std::size_t i = 400; i < x.size() - 400; ++i) QVERIFY(std::abs(y[i] - x[i]) < 1e-4);
    }
    void welchFindsSinusoidPowerAndFrequency() {
        const double fs = 100, f0 = 2.0, amp = 0.01;
        Series x(6000);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = amp * std::sin(2 * pi * f0 * static_cast<double>(i) / fs);
        const auto s = dsp::welch(x, fs, 3000, 1500, 3000, Detrend::Constant);
        std::size_t peak = 0;
        double total = 0;
        for (std::size_t k = 0; k < s.p.size(); ++k) {
            if (s.p[k] > s.p[peak]) peak = k;
            total += s.p[k] * (s.f[1] - s.f[0]);
        }
        QCOMPARE(s.f[peak], f0);
        // Parseval: total power equals the variance amp²/2 (Hann leakage stays inside the sum).
        QVERIFY(std::abs(total - amp * amp / 2) / (amp * amp / 2) < 1e-3);
    }
    void recursionAgreesWithFftPendulumFilterAwayFromEdges() {
        const double fs = 100, k = 8.98, a = std::sqrt(k);
        Series x(6000);
        std::uint64_t s = 12345;
        double v = 0;
        for (auto& xi : x) {  // a random walk-like signal with a deterministic generator
            s = s * 6364136223846793005ULL + 1442695040888963407ULL;
            v = 0.99 * v + (static_cast<double>(s >> 11) * 0x1.0p-53 - 0.5) * 1e-3;
            xi = v;
        }
        const Series r = dsp::twoSidedExponential(x, fs, a);
        const Series f = dsp::twoSidedExponentialFft(x, fs, a, 2.0);
        double err = 0, ref = 0;
        const auto edge = static_cast<std::size_t>(3.0 / a * fs) + 1;
        for (std::size_t i = edge; i < x.size() - edge; ++i) {
            err += (r[i] - f[i]) * (r[i] - f[i]);
            ref += (r[i] - dsp::mean(r)) * (r[i] - dsp::mean(r));
        }
        QVERIFY2(std::sqrt(err / ref) < 2e-3, qPrintable(QString::number(std::sqrt(err / ref))));
    }
    void pendulumFilterHasUnityDcGain() {
        const Series x(500, 0.042);
        const Series y = dsp::twoSidedExponential(x, 100, 3.0);
        for (double v : y) QVERIFY(std::abs(v - 0.042) < 1e-12);
    }
    void linearDetrendRemovesRamp() {
        Series x(101);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = 2.0 + 0.5 * static_cast<double>(i);
        dsp::detrendInPlace(x, Detrend::Linear);
        for (double v : x) QVERIFY(std::abs(v) < 1e-9);
    }
};

QTEST_APPLESS_MAIN(TestDsp)
#include "tst_dsp.moc"
