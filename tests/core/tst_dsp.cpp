#include <QtTest>
#include <bit>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstring>
#include <numbers>
#include <random>
#include <set>
#include <string>
#include <thread>

#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"

using namespace swaylab;
using std::numbers::pi;

// Direct DFT in long double: the reference the FFT is checked against.
std::vector<std::complex<long double>> directDft(const std::vector<std::complex<double>>& x) {
    const std::size_t n = x.size();
    std::vector<std::complex<long double>> X(n), w(n);
    for (std::size_t t = 0; t < n; ++t) {
        const long double a = -2.0L * std::numbers::pi_v<long double> * static_cast<long double>(t) /
                              static_cast<long double>(n);
        w[t] = {std::cos(a), std::sin(a)};
    }
    for (std::size_t k = 0; k < n; ++k) {
        std::complex<long double> acc = 0;
        for (std::size_t t = 0, kt = 0; t < n; ++t, kt = (kt + k) % n)
            acc += std::complex<long double>(x[t]) * w[kt];
        X[k] = acc;
    }
    return X;
}
// max |a − b| / max |b|
template <class A, class B>
double relErr(const A& a, const B& b, std::size_t count) {
    long double e = 0, m = 0;
    for (std::size_t k = 0; k < count; ++k) {
        e = std::max(e, std::abs(std::complex<long double>(a[k]) - std::complex<long double>(b[k])));
        m = std::max(m, std::abs(std::complex<long double>(b[k])));
    }
    return static_cast<double>(e / m);
}
std::vector<double> noise(std::size_t n, unsigned seed) {
    std::mt19937_64 g(seed);
    std::normal_distribution<double> d;
    std::vector<double> x(n);
    for (auto& v : x) v = d(g);
    return x;
}

class TestDsp : public QObject {
    Q_OBJECT
  private slots:
    // The FFT against a direct DFT: every length 1–64 (every radix path, primes 7–61 by the generic
    // butterfly or Bluestein), the lengths the analysis uses (3000, 7200: radices 4, 2, 3, 5) and
    // lengths with large prime factors (Bluestein).
    void complexFftMatchesDirectDft() {
        std::vector<std::size_t> sizes;
        for (std::size_t n = 1; n <= 64; ++n) sizes.push_back(n);
        for (std::size_t n : {96, 97, 121, 210, 243, 625, 1000, 1009, 2 * 1009, 3000, 3 * 37 * 4})
            sizes.push_back(n);
        for (std::size_t n : sizes) {
            const auto re = noise(n, 7 + n), im = noise(n, 1000 + n);
            std::vector<std::complex<double>> x(n), X;
            for (std::size_t i = 0; i < n; ++i) x[i] = {re[i], im[i]};
            dsp::complexFft(x, X);
            const double e = relErr(X, directDft(x), n);
            QVERIFY2(e < 1e-14 * std::max(1.0, std::log2(static_cast<double>(n))),
                     qPrintable(QString("n=%1 relative error %2").arg(n).arg(e)));
        }
    }
    void realFftMatchesDirectDftAndInverts() {
        for (std::size_t n :
             {1, 2, 3, 4, 5, 6, 7, 8, 15, 16, 30, 62, 97, 194, 1000, 1500, 2018, 3000, 7200, 6401}) {
            const auto x = noise(n, 99 + n);
            std::vector<std::complex<double>> xc(x.begin(), x.end()), half;
            dsp::realFft(x, half);
            QCOMPARE(half.size(), n / 2 + 1);
            const double e = relErr(half, directDft(xc), half.size());
            QVERIFY2(e < 2e-14 * std::max(1.0, std::log2(static_cast<double>(n))),
                     qPrintable(QString("n=%1 relative error %2").arg(n).arg(e)));
            std::vector<double> back;
            dsp::inverseRealFft(half, n, back);
            QCOMPARE(back.size(), n);
            double worst = 0;
            for (std::size_t i = 0; i < n; ++i) worst = std::max(worst, std::abs(back[i] - x[i]));
            QVERIFY2(worst < 1e-13, qPrintable(QString("n=%1 round trip %2").arg(n).arg(worst)));
        }
    }
    void fftOfKnownSignals() {
        // A cosine of 5 cycles in 3000 samples: two bins of n/2, everything else zero.
        const std::size_t n = 3000;
        std::vector<double> x(n);
        for (std::size_t i = 0; i < n; ++i) x[i] = std::cos(2 * pi * 5.0 * static_cast<double>(i) / n);
        std::vector<std::complex<double>> X;
        dsp::realFft(x, X);
        for (std::size_t k = 0; k < X.size(); ++k)
            QVERIFY2(std::abs(std::abs(X[k]) - (k == 5 ? n / 2.0 : 0.0)) < 1e-10,
                     qPrintable(QString::number(k)));
        // An impulse at t = 1: X[k] = e^{-2πik/n}.
        std::vector<double> d(7200, 0.0);
        d[1] = 1.0;
        dsp::realFft(d, X);
        for (std::size_t k = 0; k < X.size(); ++k) {
            const double a = -2 * pi * static_cast<double>(k) / 7200.0;
            QVERIFY(std::abs(X[k] - std::complex<double>(std::cos(a), std::sin(a))) < 1e-14);
        }
    }
    void fftIsThreadSafe() {
        // Plans are built by whichever thread asks first; all threads must get the same numbers.
        const auto x = noise(4420, 5);
        std::vector<std::complex<double>> ref;
        dsp::realFft(std::vector<double>(x.begin(), x.begin() + 4410), ref);
        std::vector<std::vector<std::complex<double>>> out(4);
        std::vector<std::thread> ts;
        for (std::size_t t = 0; t < out.size(); ++t)
            ts.emplace_back([&, t] {
                for (std::size_t n : {4412 + 2 * t, std::size_t{4410}})
                    dsp::realFft(std::vector<double>(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n)),
                                 out[t]);
            });
        for (auto& t : ts) t.join();
        for (const auto& o : out) QVERIFY(o == ref);
    }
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
    // The bin frequencies are k·fs/nfft for each call, whatever the calls before it (the thread keeps
    // the last ones): an even length and the odd one after it have as many bins, a new rate the same.
    void welchFrequenciesFollowEachCallsLengthAndRate() {
        Series x(6001);
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
        const std::pair<std::size_t, double> calls[] = {{3000, 100}, {3001, 100}, {3001, 1000}, {3000, 100}};
        for (const auto& [nfft, fs] : calls) {
            const auto s = dsp::welch(x, fs, 3000, 1500, nfft, Detrend::Constant);
            QCOMPARE(s.f.size(), nfft / 2 + 1);
            for (std::size_t k = 0; k < s.f.size(); ++k)
                QCOMPARE(s.f[k], static_cast<double>(k) * fs / static_cast<double>(nfft));
        }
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
    // extremes() against std::minmax_element, every length 0–40,
    // the extremes anywhere (first, last, in the tail); with NaN and ±∞ mixed in, of the finite values.
    void extremesMatchMinmaxElement() {
        const auto empty = dsp::extremes({});
        QVERIFY(empty.first == INFINITY && empty.second == -INFINITY);
        std::mt19937 g(11);
        for (std::size_t n = 1; n <= 40; ++n)
            for (int rep = 0; rep < 30; ++rep) {
                Series x(n);
                for (auto& v : x) v = std::uniform_real_distribution<double>(-1.0, 1.0)(g);
                if (rep % 3 == 0) x[g() % n] = 7.5;
                if (rep % 5 == 0) x[n - 1] = -9.25;
                const auto [lo, hi] = dsp::extremes(x);
                const auto [a, b] = std::minmax_element(x.begin(), x.end());
                QCOMPARE(lo, *a);
                QCOMPARE(hi, *b);
                // Non-finite values are skipped: NaN alone (the vector path skips those itself),
                // ±∞ alone and both (an infinite sample sends it to the exact scan), and NaN
                // everywhere.
                for (int kind = 0; kind < 4; ++kind) {
                    Series y = x;
                    if (kind == 0 || kind == 2) {
                        y[g() % n] = std::nan("");
                        y[g() % n] = -std::nan("");
                    }
                    if (kind == 1 || kind == 2) y[g() % n] = rep % 2 ? INFINITY : -INFINITY;
                    if (kind == 3) std::fill(y.begin(), y.end(), std::nan(""));
                    Series finite;
                    for (double v : y)
                        if (std::isfinite(v)) finite.push_back(v);
                    const auto [ly, hy] = dsp::extremes(y);
                    if (finite.empty()) {
                        QVERIFY(ly == INFINITY && hy == -INFINITY);
                    } else {
                        QCOMPARE(ly, *std::min_element(finite.begin(), finite.end()));
                        QCOMPARE(hy, *std::max_element(finite.begin(), finite.end()));
                    }
                }
            }
    }
    // A cubic's derivative is exact for a cubic Savitzky–Golay fit, at the ends too (mode interp).
    void savgolDerivativeIsExactForACubic() {
        const double fs = 50;
        Series x(200), want(200);
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double t = static_cast<double>(i) / fs;
            x[i] = 0.01 - 0.02 * t + 0.003 * t * t - 0.0004 * t * t * t;
            want[i] = -0.02 + 0.006 * t - 0.0012 * t * t;
        }
        const Series d = dsp::savgolDerivative(x, fs, 5, 3);
        QCOMPARE(d.size(), x.size());
        for (std::size_t i = 0; i < d.size(); ++i)
            QVERIFY2(std::abs(d[i] - want[i]) < 1e-12,
                     qPrintable(QString("sample %1: %2 vs %3").arg(i).arg(d[i]).arg(want[i])));
        QVERIFY_THROWS_EXCEPTION(AnalysisError, dsp::savgolDerivative(Series(4, 0.0), fs, 5, 3));
    }
    // scipy's butter(4, fc) run forward and back: the gain 1/(1 + (tan(πf/fs)/tan(πfc/fs))^8), 1/2
    // at fc (−6 dB); unity at DC.
    void scipyLowpassHasTheSquaredButterworthGain() {
        const double fs = 100, fc = 5;
        for (double f : {2.5, 5.0, 10.0}) {
            Series x(6000);
            for (std::size_t i = 0; i < x.size(); ++i)
                x[i] = std::sin(2 * pi * f * static_cast<double>(i) / fs) + 3.0;
            const Series y = dsp::scipyLowpass(x, fs, fc, 4);
            double sx = 0, sy = 0;
            for (std::size_t i = 1000; i < 5000; ++i)
                sx += (x[i] - 3) * (x[i] - 3), sy += (y[i] - 3) * (y[i] - 3);
            const double want = 1 / (1 + std::pow(std::tan(pi * f / fs) / std::tan(pi * fc / fs), 8));
            QVERIFY2(std::abs(std::sqrt(sy / sx) / want - 1) < 1e-6,
                     qPrintable(
                         QString("%1 Hz: gain %2, closed form %3").arg(f).arg(std::sqrt(sy / sx)).arg(want)));
        }
        const auto [b, a] = dsp::butterworthTransferFunction(4, fc, fs);
        QCOMPARE(b.size(), std::size_t{5});
        double sb = 0, sa = 0;
        for (std::size_t i = 0; i < 5; ++i) sb += b[i], sa += a[i];
        QVERIFY(std::abs(sb / sa - 1) < 1e-12);
        QCOMPARE(a[0], 1.0);
        QVERIFY_THROWS_EXCEPTION(AnalysisError, dsp::scipyLowpass(Series(15, 1.0), fs, fc, 4));  // pad 15
    }
    // SWARII (Audiffren & Contal 2016): each window's weighted average of a ramp is the ramp at the
    // window's centre; windows every 1/25 s from the first sample at or after 0.1 s; an isolated
    // spike is dropped; windows without a sample are filled in.
    void swariiAveragesWindowsAndDropsArtefacts() {
        const double fs = 100;
        Series t(1000), x(1000), y(1000);
        for (std::size_t i = 0; i < t.size(); ++i) {
            t[i] = static_cast<double>(i) / fs;
            x[i] = 0.01 * t[i];
            y[i] = -0.002 * t[i] + 0.05;
        }
        x[500] += 0.03;  // 3 cm for one sample, back within 0.5 cm after it
        const dsp::SwariiResult r = dsp::swarii(t, {&x, &y}, 25);
        QCOMPARE(r.artefacts, std::size_t{1});
        QCOMPARE(r.empty_windows, std::size_t{0});
        QCOMPARE(r.first_s, 0.1);
        QVERIFY(r.channels[0].size() >= 246 && r.channels[0].size() <= 248);
        // (The first and the last windows are cut by the first and last samples kept: not centred.)
        double tk = r.first_s + 1.0 / 25;
        for (std::size_t k = 1; k + 1 < r.channels[0].size(); ++k, tk += 1.0 / 25) {
            QVERIFY2(std::abs(r.channels[0][k] - 0.01 * tk) < 1e-12, qPrintable(QString("window %1").arg(k)));
            QVERIFY(std::abs(r.channels[1][k] - (-0.002 * tk + 0.05)) < 1e-12);
        }
        // 10 Hz to 25 Hz: windows of ±0.04 s between samples 0.1 s apart hold none, and are filled.
        Series t10(100), x10(100);
        for (std::size_t i = 0; i < t10.size(); ++i)
            t10[i] = static_cast<double>(i) / 10, x10[i] = 0.001 * static_cast<double>(i);
        const dsp::SwariiResult s = dsp::swarii(t10, {&x10, &x10}, 25);
        QVERIFY(s.empty_windows > 0);
        for (std::size_t k = 1; k < s.channels[0].size(); ++k)
            QVERIFY(s.channels[0][k] >= s.channels[0][k - 1]);
    }
};

QTEST_APPLESS_MAIN(TestDsp)
#include "tst_dsp.moc"
