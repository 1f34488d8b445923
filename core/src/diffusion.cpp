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

namespace {
// The RMS residual of a line fitted to y[from, to) against x.
double rmsResidual(const Series& x, const Series& y, const LineFit& l) {
    double s = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const double r = y[i] - (l.intercept + l.slope * x[i]);
        s += r * r;
    }
    return std::sqrt(s / static_cast<double>(x.size()));
}

Series part(const Series& v, std::size_t from, std::size_t to) {
    return Series(v.begin() + static_cast<std::ptrdiff_t>(from), v.begin() + static_cast<std::ptrdiff_t>(to));
}

// SwayLab's minimum; without duration limits, what the regions need: lags to long_max_s (fixed),
// or a third of the trial beyond the largest boundary, ⌊2.5·fs⌋ + 1 lags (least-rmse).
double minimumSeconds(const DiffusionOptions& opt, const Conventions& c, double fs) {
    if (c.sda_regions == SdaRegions::Fixed)
        return c.duration_limits == DurationLimits::None
                   ? opt.long_max_s + 1.0 / fs
                   : std::max(kMinDiffusionSeconds, 2.0 * opt.long_max_s);
    return std::max(c.minimumSeconds(kMinDiffusionSeconds),
                    3.0 * (static_cast<double>(static_cast<std::size_t>(2.5 * fs) + 2) / fs));
}
}  // namespace

DiffusionFit diffusionFit(const Series& x, double fs, const DiffusionOptions& opt, const Conventions& c) {
    DiffusionFit d;
    const double dur = static_cast<double>(x.size()) / fs;
    if (!(fs > 0) || dur < minimumSeconds(opt, c, fs)) return d;
    double maxLagS = opt.long_max_s;
    if (c.sda_regions == SdaRegions::Fixed) {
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
        d.short_from_s = 1.0 / fs, d.short_to_s = opt.short_max_s;
        d.long_from_s = opt.long_min_s, d.long_to_s = opt.long_max_s;
    } else {
        // Quijoux et al. (2021)'s code: lags 1..⌊N/3⌋; the short region lags 1..i, the long one
        // i..⌊N/3⌋, each i in [⌊0.3·fs⌋ + 1, ⌊2.5·fs⌋] chosen for its own least RMS residual (the
        // last of equal ones) of the log–log fit.
        const auto maxLag = static_cast<std::size_t>(static_cast<double>(x.size()) * (1.0 / 3.0));
        const auto first = static_cast<std::size_t>(0.3 * fs) + 1, last = static_cast<std::size_t>(2.5 * fs);
        if (first < 2 || last + 1 > maxLag) return d;
        d.msd = meanSquareDisplacement(x, maxLag);
        Series lt(maxLag), lm(maxLag), t(maxLag), m(maxLag);  // index k: lag k + 1
        for (std::size_t k = 0; k < maxLag; ++k) {
            if (!(d.msd[k + 1] > 0)) return d;
            t[k] = static_cast<double>(k + 1) / fs;
            m[k] = d.msd[k + 1];
            lt[k] = std::log(t[k]);
            lm[k] = std::log(m[k]);
        }
        double bestS = INFINITY, bestL = INFINITY;
        std::size_t iS = first, iL = first;
        for (std::size_t i = first; i <= last; ++i) {
            const Series xs = part(lt, 0, i), ys = part(lm, 0, i);
            const LineFit s = fit(xs, ys);
            if (const double e = rmsResidual(xs, ys, s); s.ok && e <= bestS)
                bestS = e, iS = i, d.short_log = s;
            const Series xl = part(lt, i - 1, maxLag), yl = part(lm, i - 1, maxLag);
            const LineFit l = fit(xl, yl);
            if (const double e = rmsResidual(xl, yl, l); l.ok && e <= bestL)
                bestL = e, iL = i, d.long_log = l;
        }
        d.short_linear = fit(part(t, 0, iS), part(m, 0, iS));
        d.long_linear = fit(part(t, iL - 1, maxLag), part(m, iL - 1, maxLag));
        d.short_from_s = t[0], d.short_to_s = t[iS - 1];
        d.long_from_s = t[iL - 1], d.long_to_s = t[maxLag - 1];
        maxLagS = t[maxLag - 1];
    }
    d.ok = d.short_linear.ok && d.long_linear.ok && d.short_log.ok && d.long_log.ok;
    if (!d.ok) return d;
    if (c.sda_critical == SdaCritical::Linear) {
        const LineFit &s = d.short_linear, &l = d.long_linear;
        const double tc = s.slope != l.slope ? (l.intercept - s.intercept) / (s.slope - l.slope) : -1.0;
        if (tc > 0 && tc < maxLagS) {
            d.critical_time_s = tc;
            d.critical_msd = s.intercept + s.slope * tc;
        }
    } else {
        const LineFit &s = d.short_log, &l = d.long_log;
        if (s.slope != l.slope) {
            const double logTc =
                std::min((l.intercept - s.intercept) / (s.slope - l.slope), std::log(maxLagS));
            d.critical_time_s = std::exp(logTc);
            d.critical_msd = std::exp(s.intercept + s.slope * logTc);
        }
    }
    return d;
}

void diffusionMeasures(const Series& ap, const Series& ml, double fs, const DiffusionOptions& opt,
                       const Conventions& c, const std::string& signal, MeasureSet& out) {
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
        if (dur < minimumSeconds(opt, c, fs)) {
            nul(tooShortReason(quality_text::kTooShortDiffusion, dur, minimumSeconds(opt, c, fs)));
            continue;
        }
        const DiffusionFit d = diffusionFit(*xs[a], fs, opt, c);
        if (!d.ok) {
            nul(coded(quality_text::kDegenerateDiffusion));
            continue;
        }
        if (c.sda_diffusion == SdaDiffusion::Slope) {
            put(0, d.short_linear.slope / 2.0);
            put(1, d.long_linear.slope / 2.0);
        } else {  // the MSD at Δt = 1 s on each log–log line
            out.set(signal + "." + names[0] + "." + axes[a], std::exp(d.short_log.intercept), "m^2");
            out.set(signal + "." + names[1] + "." + axes[a], std::exp(d.long_log.intercept), "m^2");
        }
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
