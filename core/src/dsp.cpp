#include "swaylab/core/dsp.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

#include "swaylab/core/errors.h"

namespace swaylab::dsp {

using std::numbers::pi;

double mean(const Series& x) {
    if (x.empty()) return 0.0;
    double sum = 0.0;
    for (double v : x) sum += v;
    return sum / static_cast<double>(x.size());
}

std::pair<double, double> extremes(const Series& x) {
    // NaN compares false and is skipped by the first loop; an infinity is not, and is left out by
    // the second one, which runs only when there is one.
    double lo = INFINITY, hi = -INFINITY;
    for (double v : x) {
        lo = v < lo ? v : lo;
        hi = v > hi ? v : hi;
    }
    if (lo == -INFINITY || hi == INFINITY) {
        lo = INFINITY, hi = -INFINITY;
        for (double v : x)
            if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    return {lo, hi};
}

Series demeaned(const Series& x) {
    Series y = x;
    detrendInPlace(y, Detrend::Constant);
    return y;
}

namespace {
// The trend detrendInPlace removes: x[i] ≈ a + b·(i − ic) (b = 0, ic = 0 for a constant).
struct Trend {
    double a = 0, b = 0, ic = 0;
};
Trend trendOf(const double* x, std::size_t n, Detrend how) {
    Trend t;
    if (n == 0 || how == Detrend::None) return t;
    if (how == Detrend::Constant || n < 2) {
        double sum = 0.0;
        for (std::size_t i = 0; i < n; ++i) sum += x[i];
        t.a = sum / static_cast<double>(n);
        return t;
    }
    // Least squares line over index i.
    t.ic = 0.5 * static_cast<double>(n - 1);
    double sxx = 0.0, sxy = 0.0, sy = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double d = static_cast<double>(i) - t.ic;
        sxx += d * d;
        sxy += d * x[i];
        sy += x[i];
    }
    t.a = sy / static_cast<double>(n);
    t.b = sxy / sxx;
    return t;
}
}  // namespace

void detrendInPlace(Series& x, Detrend how) {
    const std::size_t n = x.size();
    if (n == 0 || how == Detrend::None) return;
    const Trend t = trendOf(x.data(), n, how);
    if (how == Detrend::Constant || n < 2) {
        for (double& v : x) v -= t.a;
        return;
    }
    for (std::size_t i = 0; i < n; ++i) x[i] -= t.a + t.b * (static_cast<double>(i) - t.ic);
}

Series cumulativeTrapezoid(const Series& x, double fs) {
    Series y(x.size(), 0.0);
    const double h = 0.5 / fs;
    for (std::size_t i = 1; i < x.size(); ++i) y[i] = y[i - 1] + h * (x[i] + x[i - 1]);
    return y;
}

Series derivative(const Series& x, double fs) {
    const std::size_t n = x.size();
    Series d(n, 0.0);
    if (n < 2) return d;
    d[0] = (x[1] - x[0]) * fs;
    d[n - 1] = (x[n - 1] - x[n - 2]) * fs;
    for (std::size_t i = 1; i + 1 < n; ++i) d[i] = 0.5 * (x[i + 1] - x[i - 1]) * fs;
    return d;
}

double SosFilter::dcGain() const {
    double g = 1.0;
    for (const auto& s : sections) g *= (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
    return g;
}

namespace {

SosFilter butterworth(int order, double fc, double fs, bool highpass) {
    if (order < 2 || order % 2 != 0) throw AnalysisError("Butterworth order must be even and >= 2");
    if (!(fc > 0) || !(fc < 0.5 * fs))
        throw AnalysisError("Butterworth cut-off must lie in (0, fs/2); got " + std::to_string(fc) +
                            " Hz at " + std::to_string(fs) + " Hz");
    const double k = std::tan(pi * fc / fs);  // pre-warped analogue cut-off (normalised)
    SosFilter f;
    for (int i = 0; i < order / 2; ++i) {
        // Analogue pole pair: s² + 2·sin(θ)·s + 1 with θ = π(2i+1)/(2·order) from the real axis.
        const double q = 2.0 * std::sin(pi * (2.0 * i + 1.0) / (2.0 * order));
        const double k2 = k * k;
        const double norm = 1.0 / (1.0 + q * k + k2);
        Biquad b{};
        if (!highpass) {
            b.b0 = k2 * norm;
            b.b1 = 2.0 * b.b0;
            b.b2 = b.b0;
        } else {
            b.b0 = norm;
            b.b1 = -2.0 * norm;
            b.b2 = norm;
        }
        b.a1 = 2.0 * (k2 - 1.0) * norm;
        b.a2 = (1.0 - q * k + k2) * norm;
        f.sections.push_back(b);
    }
    return f;
}

void runSos(const SosFilter& f, Series& x) {
    if (x.empty()) return;
    for (const auto& s : f.sections) {
        const double g = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
        const double x0 = x[0];
        // Steady state for a constant input x0 (the output then equals g·x0).
        double z2 = (s.b2 - s.a2 * g) * x0;
        double z1 = (s.b1 - s.a1 * g) * x0 + z2;
        for (double& v : x) {
            const double in = v;
            const double out = s.b0 * in + z1;
            z1 = s.b1 * in - s.a1 * out + z2;
            z2 = s.b2 * in - s.a2 * out;
            v = out;
        }
    }
}

}  // namespace

SosFilter butterworthLowpass(int order, double fc, double fs) {
    return butterworth(order, fc, fs, false);
}
SosFilter butterworthHighpass(int order, double fc, double fs) {
    return butterworth(order, fc, fs, true);
}

Series filtfilt(const SosFilter& f, const Series& x, double fs, double fc) {
    const std::size_t n = x.size();
    if (n < 2) return x;
    // Pad with an odd reflection about each end, long enough for the transient to decay.
    const std::size_t want = static_cast<std::size_t>(std::ceil(3.0 * fs / fc)) + 6;
    const std::size_t pad = std::min(n - 1, want);
    Series y;
    y.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i]);
    y.insert(y.end(), x.begin(), x.end());
    for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i]);
    runSos(f, y);
    std::reverse(y.begin(), y.end());
    runSos(f, y);
    std::reverse(y.begin(), y.end());
    return Series(y.begin() + static_cast<std::ptrdiff_t>(pad),
                  y.begin() + static_cast<std::ptrdiff_t>(pad + n));
}

double correctedCutoff(double fc, double fs, int orderPerPass) {
    // Two passes square the magnitude: |H|² = 1/(1 + (w/wc)^(2n)) per pass, so the −3 dB point of
    // the pair sits at wc·(√2 − 1)^(1/(2n)). Correct in the pre-warped (tan) domain.
    const double c = std::pow(std::sqrt(2.0) - 1.0, 1.0 / (2.0 * orderPerPass));
    const double warped = std::tan(pi * fc / fs) / c;
    return std::atan(warped) * fs / pi;
}

Series zeroPhaseLowpass(const Series& x, double fs, double fc, int orderPerPass) {
    const double design = correctedCutoff(fc, fs, orderPerPass);
    if (!(design < 0.5 * fs))
        throw AnalysisError("low-pass cut-off " + std::to_string(fc) + " Hz is too close to Nyquist for " +
                            std::to_string(fs) + " Hz");
    return filtfilt(butterworthLowpass(orderPerPass, design, fs), x, fs, fc);
}

Series twoSidedExponential(const Series& xIn, double fs, double a) {
    // a²/(a² − s²) = (a/2)·(1/(a + s) + 1/(a − s)): a causal and an anti-causal first-order part,
    // each discretised with the bilinear transform (exact DC gain, zero phase overall, error
    // O((ωT)²) at frequency ω). The ends are extended by odd reflection over 6 time constants, as
    // for the FFT form, so that both treat the edges alike.
    const std::size_t n0 = xIn.size();
    if (n0 == 0) return {};
    const std::size_t pad = std::min(n0 - 1, static_cast<std::size_t>(std::ceil(6.0 / a * fs)));
    const std::size_t n = n0 + 2 * pad;
    Series x(n);
    for (std::size_t i = 0; i < pad; ++i) x[i] = 2.0 * xIn[0] - xIn[pad - i];
    std::copy(xIn.begin(), xIn.end(), x.begin() + static_cast<std::ptrdiff_t>(pad));
    for (std::size_t i = 1; i <= pad; ++i) x[pad + n0 - 1 + i] = 2.0 * xIn[n0 - 1] - xIn[n0 - 1 - i];
    const double T = 1.0 / fs;
    const double beta = T / (a * T + 2.0), gamma = (2.0 - a * T) / (2.0 + a * T);
    // The causal part forwards and the anti-causal part backwards over the padded series, each
    // from the steady state of a constant past (future); their sum over the original samples.
    Series out(n0);
    double y = x[0] / a;
    for (std::size_t i = 1; i < pad + n0; ++i) {
        y = beta * (x[i] + x[i - 1]) + gamma * y;
        if (i >= pad) out[i - pad] = y;
    }
    if (pad == 0) out[0] = x[0] / a;
    y = x[n - 1] / a;
    for (std::size_t j = n - 1; j-- > pad;) {
        y = beta * (x[j] + x[j + 1]) + gamma * y;
        if (j < pad + n0) out[j - pad] = 0.5 * a * (out[j - pad] + y);
    }
    if (pad == 0) out[n0 - 1] = 0.5 * a * (out[n0 - 1] + x[n - 1] / a);
    return out;
}

Series twoSidedExponentialFft(const Series& x, double fs, double a, double padSeconds) {
    const std::size_t n = x.size();
    if (n < 2) return x;
    const double m = mean(x);
    const std::size_t pad = std::min(n - 1, static_cast<std::size_t>(std::ceil(padSeconds * fs)));
    std::vector<double> y;
    y.reserve(n + 2 * pad);
    for (std::size_t i = pad; i >= 1; --i) y.push_back(2.0 * x[0] - x[i] - m);
    for (double v : x) y.push_back(v - m);
    for (std::size_t i = 1; i <= pad; ++i) y.push_back(2.0 * x[n - 1] - x[n - 1 - i] - m);
    const std::size_t len = y.size() + (y.size() % 2);  // even length for the half-spectrum transform
    y.resize(len, y.back());
    std::vector<std::complex<double>> spec;
    realFft(y, spec);
    const double a2 = a * a;
    for (std::size_t k = 0; k < spec.size(); ++k) {
        const double w = 2.0 * pi * static_cast<double>(k) * fs / static_cast<double>(len);
        spec[k] *= a2 / (a2 + w * w);
    }
    std::vector<double> back;
    inverseRealFft(std::move(spec), len, back);
    Series out(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = back[i + pad] + m;
    return out;
}

Spectrum welch(const Series& x, double fs, std::size_t nperseg, std::size_t noverlap, std::size_t nfft,
               Detrend detrend) {
    Spectrum out;
    const std::size_t n = x.size();
    if (n == 0) return out;
    nperseg = std::min(nperseg, n);
    if (nperseg < 2) return out;
    if (noverlap >= nperseg) noverlap = nperseg - 1;
    nfft = std::max(nfft, nperseg);
    const std::size_t step = nperseg - noverlap;
    const std::size_t segments = (n - noverlap) / step;
    // Periodic Hann window.
    Series w(nperseg);
    double wss = 0.0;
    for (std::size_t i = 0; i < nperseg; ++i) {
        w[i] = 0.5 - 0.5 * std::cos(2.0 * pi * static_cast<double>(i) / static_cast<double>(nperseg));
        wss += w[i] * w[i];
    }
    const double scale = 1.0 / (fs * wss);
    const std::size_t bins = nfft / 2 + 1;
    out.f.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) out.f[k] = static_cast<double>(k) * fs / static_cast<double>(nfft);
    out.p.assign(bins, 0.0);
    Series seg(nperseg);
    RealTransform ft(nfft);
    double* padded = ft.real();
    std::fill(padded + nperseg, padded + nfft, 0.0);  // the zero padding, the same for every segment
    for (std::size_t s = 0; s < segments; ++s) {
        std::copy_n(x.begin() + static_cast<std::ptrdiff_t>(s * step), nperseg, seg.begin());
        detrendInPlace(seg, detrend);
        for (std::size_t i = 0; i < nperseg; ++i) padded[i] = seg[i] * w[i];
        ft.forward();
        const std::complex<double>* spec = ft.spectrum();
        for (std::size_t k = 0; k < bins; ++k) out.p[k] += std::norm(spec[k]);
    }
    // One-sided: every bin but 0 and (for even nfft) Nyquist counts twice.
    const double segs = static_cast<double>(segments);
    for (std::size_t k = 0; k < bins; ++k) {
        const bool doubled = k > 0 && !(nfft % 2 == 0 && k == bins - 1);
        out.p[k] = out.p[k] * scale / segs * (doubled ? 2.0 : 1.0);
    }
    return out;
}

double roundToDecimals(double v, int decimals) {
    if (decimals < 0 || !std::isfinite(v)) return v;
    static constexpr double kPow10[] = {1e0, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    const double s = kPow10[std::min(decimals, 9)];
    return std::nearbyint(v * s) / s + 0.0;  // + 0.0: a device reads 0, not -0
}

std::size_t fastFftSize(std::size_t n) {
    if (n <= 8) return 8;
    std::size_t best = std::size_t{1} << 62;
    for (std::size_t p2 = 1; p2 < 2 * n; p2 *= 2)
        for (std::size_t p3 = p2; p3 < 2 * n; p3 *= 3)
            for (std::size_t p5 = p3; p5 < 2 * n; p5 *= 5)
                if (p5 >= n && p5 < best && p5 % 2 == 0) best = p5;
    return best;
}

double interpolate(const Series& t, const Series& y, double ti) {
    if (t.empty()) return 0.0;
    if (ti <= t.front()) return y.front();
    if (ti >= t.back()) return y.back();
    auto it = std::upper_bound(t.begin(), t.end(), ti);
    const std::size_t j = static_cast<std::size_t>(it - t.begin());
    const double u = (ti - t[j - 1]) / (t[j] - t[j - 1]);
    return y[j - 1] + u * (y[j] - y[j - 1]);
}

Series resample(const Series& x, double fs, double fsOut) {
    if (x.size() < 2 || fs == fsOut) return x;
    Series src = x;
    if (fsOut < fs) src = zeroPhaseLowpass(x, fs, 0.45 * fsOut);
    const double duration = static_cast<double>(x.size() - 1) / fs;
    const std::size_t m = static_cast<std::size_t>(std::floor(duration * fsOut + 1e-9)) + 1;
    Series y(m);
    for (std::size_t i = 0; i < m; ++i) {
        const double pos = static_cast<double>(i) / fsOut * fs;
        const std::size_t j = std::min(static_cast<std::size_t>(pos), x.size() - 2);
        const double u = pos - static_cast<double>(j);
        y[i] = src[j] + u * (src[j + 1] - src[j]);
    }
    return y;
}

}  // namespace swaylab::dsp
