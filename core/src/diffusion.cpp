#include "swaylab/core/diffusion.h"
#include "swaylab/core/quality.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <optional>

namespace swaylab {

Series meanSquareDisplacement(const Series& xIn, std::size_t maxLag) {
    const std::size_t n = xIn.size();
    maxLag = std::min(maxLag, n ? n - 1 : 0);
    Series msd(maxLag + 1, 0.0);
    if (n < 2) return msd;
    // Σ_{i<n−τ} (x[i+τ] − x[i])² = S2(τ..n) + S2(0..n−τ) − 2·R(τ), R by FFT autocorrelation.
    // Linear (not circular) correlation up to maxLag needs n + maxLag points of zero padding.
    const std::size_t len = dsp::fastFftSize(n + maxLag + 1);
    const double m = dsp::mean(xIn);
    dsp::RealTransform ft(len);  // the demeaned series, zero-padded; then its autocorrelation
    double* r = ft.real();
    for (std::size_t i = 0; i < n; ++i) r[i] = xIn[i] - m;
    std::fill(r + n, r + len, 0.0);
    ft.forward();
    std::complex<double>* spec = ft.spectrum();
    for (std::size_t k = 0; k < ft.bins(); ++k) spec[k] = std::norm(spec[k]);
    ft.inverse();
    // The two sums of squares for lag τ are the whole sum less its first τ (tail) or last τ (head)
    // terms. The whole sum is the correlation at lag 0: with the FFT's own rounding, which then
    // cancels at short lags, where the MSD is a small difference of large sums.
    const double total = r[0];
    double first = 0, last = 0;  // Σ_{i<τ} x[i]², Σ_{i≥n−τ} x[i]²
    for (std::size_t tau = 1; tau <= maxLag; ++tau) {
        const double a = xIn[tau - 1] - m, b = xIn[n - tau] - m;
        first += a * a;
        last += b * b;
        const double head = total - last;   // Σ_{i<n−τ} x[i]²
        const double tail = total - first;  // Σ_{i≥τ} x[i]²
        msd[tau] = std::max(0.0, (head + tail - 2.0 * r[tau]) / static_cast<double>(n - tau));
    }
    return msd;
}

namespace {
LineFit fit(const Series& x, const Series& y) {
    const std::size_t n = x.size();
    LineFit l;
    if (n < 2) return l;
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxx = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxx += (x[i] - mx) * (x[i] - mx);
        sxy += (x[i] - mx) * (y[i] - my);
    }
    if (sxx <= 0) return l;
    l.slope = sxy / sxx;
    l.intercept = my - l.slope * mx;
    l.ok = true;
    return l;
}
}  // namespace

DiffusionFit diffusionFit(const Series& x, double fs, const DiffusionOptions& opt) {
    DiffusionFit d;
    const double dur = static_cast<double>(x.size()) / fs;
    if (!(fs > 0) || dur < std::max(kMinDiffusionSeconds, 2.0 * opt.long_max_s)) return d;
    const auto maxLag = static_cast<std::size_t>(std::llround(opt.long_max_s * fs));
    d.msd = meanSquareDisplacement(x, maxLag);
    const Series& msd = d.msd;
    Series ts, ys, lts, lys, tl, yl, ltl, lyl;
    for (Series* v : {&ts, &ys, &lts, &lys, &tl, &yl, &ltl, &lyl}) v->reserve(maxLag);
    for (std::size_t tau = 1; tau <= maxLag; ++tau) {
        const double t = static_cast<double>(tau) / fs;
        if (t <= opt.short_max_s + 1e-12) {
            ts.push_back(t);
            ys.push_back(msd[tau]);
            if (msd[tau] > 0) {
                lts.push_back(std::log(t));
                lys.push_back(std::log(msd[tau]));
            }
        } else if (t >= opt.long_min_s - 1e-12) {
            tl.push_back(t);
            yl.push_back(msd[tau]);
            if (msd[tau] > 0) {
                ltl.push_back(std::log(t));
                lyl.push_back(std::log(msd[tau]));
            }
        }
    }
    d.short_linear = fit(ts, ys);
    d.long_linear = fit(tl, yl);
    d.short_log = fit(lts, lys);
    d.long_log = fit(ltl, lyl);
    d.ok = d.short_linear.ok && d.long_linear.ok && d.short_log.ok && d.long_log.ok;
    if (d.ok) {
        const LineFit &s = d.short_linear, &l = d.long_linear;
        const double tc = s.slope != l.slope ? (l.intercept - s.intercept) / (s.slope - l.slope) : -1.0;
        if (tc > 0 && tc < opt.long_max_s) {
            d.critical_time_s = tc;
            d.critical_msd = s.intercept + s.slope * tc;
        }
    }
    return d;
}

void diffusionMeasures(const Series& ap, const Series& ml, double fs, const DiffusionOptions& opt,
                       const std::string& signal, MeasureSet& out) {
    const char* names[] = {"sda_short_diffusion", "sda_long_diffusion", "sda_critical_time",
                           "sda_critical_msd",    "sda_short_scaling",  "sda_long_scaling"};
    const char* axes[] = {"ap", "ml"};
    const double dur = static_cast<double>(ap.size()) / fs;
    const Series* xs[] = {&ap, &ml};
    for (int a = 0; a < 2; ++a) {
        auto put = [&](int k, double v) { out.set(signal + "." + names[k] + "." + axes[a], v); };
        auto nul = [&](const Text& why) {
            for (const char* nm : names) out.null(signal + "." + nm + "." + axes[a], why);
        };
        if (dur < std::max(kMinDiffusionSeconds, 2.0 * opt.long_max_s)) {
            nul(tooShortReason(quality_text::kTooShortDiffusion, dur,
                               std::max(kMinDiffusionSeconds, 2.0 * opt.long_max_s)));
            continue;
        }
        const DiffusionFit d = diffusionFit(*xs[a], fs, opt);
        if (!d.ok) {
            nul(coded(quality_text::kDegenerateDiffusion));
            continue;
        }
        put(0, d.short_linear.slope / 2.0);
        put(1, d.long_linear.slope / 2.0);
        if (d.critical_time_s) {
            put(2, *d.critical_time_s);
            put(3, *d.critical_msd);
        } else {
            out.null(signal + "." + names[2] + "." + axes[a], coded(quality_text::kNoCrossing));
            out.null(signal + "." + names[3] + "." + axes[a], coded(quality_text::kNoCrossing));
        }
        put(4, d.short_log.slope / 2.0);
        put(5, d.long_log.slope / 2.0);
    }
}

}  // namespace swaylab
