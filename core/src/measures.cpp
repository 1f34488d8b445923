#include "swaylab/core/measures.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "swaylab/core/geometry.h"
#include "swaylab/core/measure_catalog.h"
#include "swaylab/core/quality.h"

namespace swaylab {

using std::numbers::pi;

void MeasureSet::set(const std::string& id, double value) {
    if (!std::isfinite(value)) {
        null(id, coded(quality_text::kNotFinite));
        return;
    }
    items_.emplace_back(id, Measure{value, measureUnit(id), {}});
}
void MeasureSet::set(const std::string& id, double value, std::string unit) {
    if (!std::isfinite(value)) {
        null(id, coded(quality_text::kNotFinite));
        return;
    }
    items_.emplace_back(id, Measure{value, std::move(unit), {}});
}
void MeasureSet::null(const std::string& id, const Text& reason) {
    items_.emplace_back(id, Measure{std::nullopt, measureUnit(id), reason});
}
const Measure* MeasureSet::find(const std::string& id) const {
    for (const auto& [k, m] : items_)
        if (k == id) return &m;
    return nullptr;
}
std::optional<double> MeasureSet::value(const std::string& id) const {
    const Measure* m = find(id);
    return m ? m->value : std::nullopt;
}

Text tooShortReason(const char* code, double seconds, double minimum) {
    return coded(code, {numberText(seconds, 4), numberText(minimum, 4)});
}

double fQuantile2(double p, double m) {
    return 0.5 * m * (std::pow(1.0 - p, -2.0 / m) - 1.0);
}

namespace {

const char* kAxes[] = {"ap", "ml"};

}  // namespace

std::string measureId(const std::string& signal, const char* name, const char* axis) {
    std::string s = signal + "." + name;
    if (axis) s += std::string(".") + axis;
    return s;
}

void nullMeasures(MeasureSet& out, const std::string& signal, std::string_view domain, const Text& reason) {
    for (const MeasureInfo* m : measuresOf(MeasureFamily::Sway, domain)) {
        if (m->axes & kPerAxis)
            for (const char* ax : kAxes) out.null(measureId(signal, m->name, ax), reason);
        if (m->axes & kNoAxis) out.null(measureId(signal, m->name), reason);
    }
}

double ellipseAreaFromMoments(double sxx, double syy, double sxy, double N, const Conventions& c) {
    const double denom = N - c.moments_ddof;
    const double vap = sxx / denom, vml = syy / denom, cov = sxy / denom;
    const double det = std::max(0.0, vap * vml - cov * cov);  // λ1·λ2
    switch (c.ellipse) {
        case EllipseKind::Prediction: {
            const double k = fQuantile2(0.95, N - 2.0) * 2.0 * (N - 1.0) * (N + 1.0) / (N * (N - 2.0));
            return pi * k * std::sqrt(det);
        }
        case EllipseKind::Confidence:
            return 2.0 * pi * fQuantile2(0.95, N - 2.0) * std::sqrt(det);
        case EllipseKind::Chi2:
            return pi * 5.991464547107979 * std::sqrt(det);
    }
    return std::nan("");
}

double ellipseArea95(const Series& ap, const Series& ml, const Conventions& c) {
    const std::size_t n = ap.size();
    if (n < 3 || ml.size() != n) return std::nan("");
    const double ma = dsp::mean(ap), mm = dsp::mean(ml);
    double sxx = 0, syy = 0, sxy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double a = ap[i] - ma, m = ml[i] - mm;
        sxx += a * a;
        syy += m * m;
        sxy += a * m;
    }
    return ellipseAreaFromMoments(sxx, syy, sxy, static_cast<double>(n), c);
}

Ellipse ellipse95(const Series& ap, const Series& ml, const Conventions& c) {
    Ellipse e;
    const std::size_t n = ap.size();
    if (n < 3 || ml.size() != n) return e;
    e.centre_ap = dsp::mean(ap);
    e.centre_ml = dsp::mean(ml);
    double sxx = 0, syy = 0, sxy = 0;  // ml–ml, ap–ap, ml–ap
    for (std::size_t i = 0; i < n; ++i) {
        const double a = ap[i] - e.centre_ap, m = ml[i] - e.centre_ml;
        sxx += m * m;
        syy += a * a;
        sxy += a * m;
    }
    const double tr = sxx + syy, det = sxx * syy - sxy * sxy;
    const double disc = std::sqrt(std::max(0.0, tr * tr / 4 - det));
    const double l1 = tr / 2 + disc, l2 = std::max(0.0, tr / 2 - disc);
    const double area = ellipseArea95(ap, ml, c);
    if (!(l1 > 0 && l2 > 0 && std::isfinite(area))) return e;
    const double s = std::sqrt(area / (3.14159265358979323846 * std::sqrt(l1 * l2)));
    e.a = s * std::sqrt(l1);
    e.b = s * std::sqrt(l2);
    e.angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
    e.valid = true;
    return e;
}

void timeDomainMeasures(const Series& apIn, const Series& mlIn, double fs, const Conventions& c,
                        const std::string& signal, MeasureSet& out, std::optional<Origin> origin) {
    const std::size_t n = apIn.size();
    if (n < 3 || static_cast<double>(n) / fs < c.minimumSeconds(kMinTimeDomainSeconds)) {
        const Text why = tooShortReason(quality_text::kTooShortTimeDomain, static_cast<double>(n) / fs,
                                        c.minimumSeconds(kMinTimeDomainSeconds));
        nullMeasures(out, signal, "time", why);
        nullMeasures(out, signal, "area", why);
        return;
    }
    const Origin o = origin ? *origin : Origin{dsp::mean(apIn), dsp::mean(mlIn)};
    Series ap(n), ml(n);
    for (std::size_t i = 0; i < n; ++i) ap[i] = apIn[i] - o.ap, ml[i] = mlIn[i] - o.ml;
    const double N = static_cast<double>(n);
    const double denom = N - c.moments_ddof;
    const double T = (N - c.velocity_divisor_ddof) / fs;  // duration for velocities [s]
    const int mfDdof = c.mean_frequency_ddof < 0 ? c.velocity_divisor_ddof : c.mean_frequency_ddof;
    const double Tfreq = (N - mfDdof) / fs;            // ... for the mean frequency's velocity [s]
    const double Tarea = (N - c.area_rate_ddof) / fs;  // ... for the sway area per second [s]

    double md[3] = {0, 0, 0}, ss[3] = {0, 0, 0}, path[3] = {0, 0, 0}, far[3] = {0, 0, 0}, sapml = 0.0,
           swayArea = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double rd = std::sqrt(ap[i] * ap[i] + ml[i] * ml[i]);
        md[0] += std::abs(ap[i]);
        md[1] += std::abs(ml[i]);
        md[2] += rd;
        far[0] = std::max(far[0], std::abs(ap[i]));
        far[1] = std::max(far[1], std::abs(ml[i]));
        far[2] = std::max(far[2], rd);
        ss[0] += ap[i] * ap[i];
        ss[1] += ml[i] * ml[i];
        ss[2] += rd * rd;
        sapml += ap[i] * ml[i];
    }
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const double da = ap[i + 1] - ap[i], dm = ml[i + 1] - ml[i];
        path[0] += std::abs(da);
        path[1] += std::abs(dm);
        path[2] += std::sqrt(da * da + dm * dm);
        swayArea += std::abs(ap[i + 1] * ml[i] - ap[i] * ml[i + 1]);
    }
    for (double& v : md) v /= N;
    const auto [loAp, hiAp] = dsp::extremes(ap);
    const auto [loMl, hiMl] = dsp::extremes(ml);
    const double rangeAp = hiAp - loAp, rangeMl = hiMl - loMl;
    const double diam = geometry::diameter(ap, ml);
    const double ranges[3] = {rangeAp, rangeMl, diam};
    const char* axes3[] = {"ap", "ml", nullptr};
    out.set(measureId(signal, "mean_position", "ap"), o.ap);
    out.set(measureId(signal, "mean_position", "ml"), o.ml);
    double rms[3];
    for (int k = 0; k < 3; ++k) {
        rms[k] = std::sqrt(ss[k] / denom);
        const double vel = path[k] / T;
        out.set(measureId(signal, "mean_distance", axes3[k]), md[k]);
        out.set(measureId(signal, "max_distance", axes3[k]), far[k]);
        out.set(measureId(signal, "rms", axes3[k]), rms[k]);
        out.set(measureId(signal, "range", axes3[k]), ranges[k]);
        out.set(measureId(signal, "path_length", axes3[k]), path[k]);
        out.set(measureId(signal, "mean_velocity", axes3[k]), vel);
        // Prieto 1996: MFREQ = MVELO/(2π·MDIST) resultant, MVELO/(4√2·MDIST) per axis.
        const double v = path[k] / Tfreq;
        const double f = k == 2 ? v / (2.0 * pi * md[k]) : v / (4.0 * std::sqrt(2.0) * md[k]);
        if (ranges[k] > kConstantLimit)
            out.set(measureId(signal, "mean_frequency", axes3[k]), f);
        else
            out.null(measureId(signal, "mean_frequency", axes3[k]), coded(quality_text::kZeroMeanDistance));
    }
    // The shape of the sway (Quijoux et al. 2021): the ratio of the ranges, the planar deviation
    // √(σ_ap² + σ_ml²), the sway direction coefficient σ_apml/(σ_ap·σ_ml) about the origin, and the
    // angle between the principal axis (about the path's own mean, as a principal component
    // analysis takes it) and the ap axis, in [0, π/2].
    if (rangeAp > kConstantLimit)
        out.set(measureId(signal, "range_ratio"), rangeMl / rangeAp);
    else
        out.null(measureId(signal, "range_ratio"), coded(quality_text::kDegeneratePath));
    out.set(measureId(signal, "planar_deviation"), std::sqrt(rms[1] * rms[1] + rms[0] * rms[0]));
    if (rangeAp > kConstantLimit && rangeMl > kConstantLimit) {
        out.set(measureId(signal, "sway_direction_coefficient"), (sapml / denom) / (rms[1] * rms[0]));
        const double ma = dsp::mean(ap), mm = dsp::mean(ml);
        double caa = 0, cmm = 0, cam = 0;
        for (std::size_t i = 0; i < n; ++i) {
            caa += (ap[i] - ma) * (ap[i] - ma);
            cmm += (ml[i] - mm) * (ml[i] - mm);
            cam += (ap[i] - ma) * (ml[i] - mm);
        }
        const double fromMl = 0.5 * std::atan2(2.0 * cam, cmm - caa);  // the major axis, from ml to ap
        out.set(measureId(signal, "sway_direction_angle"), 0.5 * pi - std::abs(fromMl));
    } else {
        out.null(measureId(signal, "sway_direction_coefficient"), coded(quality_text::kDegeneratePath));
        out.null(measureId(signal, "sway_direction_angle"), coded(quality_text::kDegeneratePath));
    }
    const double area = ellipseAreaFromMoments(ss[0], ss[1], sapml, N, c);
    out.set(measureId(signal, "ellipse_area_95"), area);
    // 95 % confidence circle (Prieto 1996): π·(MDIST + z.05·sRD)², sRD = √(RDIST² − MDIST²).
    const double rdist2 = ss[2] / denom;
    const double srd = std::sqrt(std::max(0.0, rdist2 - md[2] * md[2]));
    out.set(measureId(signal, "circle_area_95"), pi * std::pow(md[2] + 1.6448536269514722 * srd, 2));
    // Sway area per second (Hufschmidt et al. 1980): Σ|ap(i+1)·ml(i) − ap(i)·ml(i+1)| / (2T).
    out.set(measureId(signal, "sway_area_rate"), swayArea / (2.0 * Tarea));
    // Length over area (LFS; Quijoux et al. 2021): the path over the 95 % ellipse's area [1/m].
    if (area > 0)
        out.set(measureId(signal, "length_over_area"), path[2] / area);
    else
        out.null(measureId(signal, "length_over_area"), coded(quality_text::kDegeneratePath));
    // Fractal dimension, curve length method (Prieto 1996 after Katz 1988): log n / log(n·d/path).
    if (c.fractal_dimension == FractalDimension::Diameter) {  // n = N − 1 steps, d the diameter
        const double steps = N - 1.0;
        if (diam > kConstantLimit && path[2] > diam)
            out.set(measureId(signal, "fractal_dimension"),
                    std::log(steps) / std::log(steps * diam / path[2]));
        else
            out.null(measureId(signal, "fractal_dimension"), coded(quality_text::kDegeneratePath));
    } else {  // n = N samples, d = √(4·A95/π) (Quijoux et al. 2021's code)
        const double d = std::sqrt(area * 4.0 / pi);
        if (d > kConstantLimit && path[2] > d)
            out.set(measureId(signal, "fractal_dimension"),
                    std::log(N) / (std::log(N) + std::log(d) - std::log(path[2])));
        else
            out.null(measureId(signal, "fractal_dimension"), coded(quality_text::kDegeneratePath));
    }
}

dsp::Spectrum swaySpectrum(const Series& x, double fs, const Conventions& c) {
    const std::size_t n = x.size();
    std::size_t seg =
        c.welch_segment_s > 0 ? static_cast<std::size_t>(std::llround(c.welch_segment_s * fs)) : n / 2;
    seg = std::clamp<std::size_t>(seg, 2, n);
    const std::size_t overlap =
        static_cast<std::size_t>(std::floor(c.welch_overlap * static_cast<double>(seg)));
    std::size_t nfft = c.welch_nfft == 0  ? seg
                       : c.welch_nfft < 0 ? n
                                          : static_cast<std::size_t>(c.welch_nfft);
    nfft = std::max(nfft, seg);
    return dsp::welch(x, fs, seg, overlap, nfft, c.detrend);
}

namespace {
struct SpectralSummary {
    double mu0, mu1, mu2, f50, f95, plainSum, mode;
    double energy[3];   // in (0, 0.5], (0.5, 2], (2, ∞) Hz, within the band
    double quotientUp;  // in (2, 5] Hz, within the band
};

// The spectrum's bins in [lo, hi] (within 1e-12 Hz) summed by the rule: moments, quantiles, mode and
// the power in the sub-bands of Quijoux et al. (2021) (edges as theirs: (0, 0.5], (0.5, 2], (2, 5]).
SpectralSummary summarise(const dsp::Spectrum& s, double lo, double hi, const Conventions& c) {
    std::vector<std::size_t> idx;
    for (std::size_t k = 0; k < s.f.size(); ++k)
        if (s.f[k] >= lo - 1e-12 && s.f[k] <= hi + 1e-12) idx.push_back(k);
    const double nan = std::nan("");
    SpectralSummary r{0, 0, 0, nan, nan, 0, nan, {0, 0, 0}, 0};
    if (idx.size() < 2) return r;
    const double df = s.f[1] - s.f[0];
    Series cum(idx.size(), 0.0);
    // The sums in local variables: as members of `r` they were stored and reloaded every bin (the
    // stores to `cum` might have changed them), which lengthened each sum's chain of additions.
    double mu0 = 0, mu1 = 0, mu2 = 0, plainSum = 0, e[4] = {0, 0, 0, 0};
    // Which sub-band a frequency lies in: 0 (0, 0.5], 1 (0.5, 2], 2 (2, 5], 3 above 5 Hz, −1 at 0.
    auto band = [](double f) {
        constexpr double tol = 1e-12;
        return f <= tol ? -1 : f <= 0.5 + tol ? 0 : f <= 2.0 + tol ? 1 : f <= 5.0 + tol ? 2 : 3;
    };
    if (c.integration != SpectralIntegration::Trapezoid) {
        const double w = c.integration == SpectralIntegration::Sum ? df : 1.0;
        for (std::size_t j = 0; j < idx.size(); ++j) {
            const double f = s.f[idx[j]], p = s.p[idx[j]];
            plainSum += p;
            mu0 += p * w;
            mu1 += f * p * w;
            mu2 += f * f * p * w;
            cum[j] = mu0;
            if (const int b = band(f); b >= 0) e[b] += p * w;
        }
    } else {
        plainSum += s.p[idx[0]];
        for (std::size_t j = 1; j < idx.size(); ++j) {
            const double f = s.f[idx[j]], p = s.p[idx[j]];
            const double f0 = s.f[idx[j - 1]], p0 = s.p[idx[j - 1]];
            const double h = f - f0;
            plainSum += p;
            mu0 += 0.5 * h * (p + p0);
            mu1 += 0.5 * h * (f * p + f0 * p0);
            mu2 += 0.5 * h * (f * f * p + f0 * f0 * p0);
            cum[j] = mu0;
            // A trapezoid belongs to a sub-band when both its ends do (its edges are bins).
            if (const int b = band(f); b >= 0 && b == band(f0)) e[b] += 0.5 * h * (p + p0);
        }
    }
    r.mu0 = mu0, r.mu1 = mu1, r.mu2 = mu2, r.plainSum = plainSum;
    r.energy[0] = e[0], r.energy[1] = e[1], r.energy[2] = e[2] + e[3], r.quotientUp = e[2];
    auto quantile = [&](double q) {
        const double target = q * r.mu0;
        for (std::size_t j = 0; j < idx.size(); ++j) {
            if (cum[j] >= target) {
                if (j == 0 || c.power_quantile == PowerQuantile::Bin) return s.f[idx[j]];
                const double u = (target - cum[j - 1]) / (cum[j] - cum[j - 1]);
                return s.f[idx[j - 1]] + u * (s.f[idx[j]] - s.f[idx[j - 1]]);
            }
        }
        return s.f[idx.back()];
    };
    if (r.mu0 > 0) {
        r.f50 = quantile(0.5);
        r.f95 = quantile(0.95);
        std::size_t best = idx[0];
        for (std::size_t k : idx)
            if (s.p[k] > s.p[best]) best = k;
        r.mode = s.f[best];
    }
    return r;
}
}  // namespace

void spectralMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                      const std::string& signal, MeasureSet& out) {
    const double dur = static_cast<double>(ap.size()) / fs;
    if (ap.size() < 4 || dur < c.minimumSeconds(kMinSpectralSeconds)) {
        nullMeasures(
            out, signal, "frequency",
            tooShortReason(quality_text::kTooShortSpectrum, dur, c.minimumSeconds(kMinSpectralSeconds)));
        return;
    }
    const double hi = c.band_max_hz > 0 ? std::min(c.band_max_hz, 0.5 * fs) : 0.5 * fs;
    // Powers summed without the bin width are densities' sums: m²/Hz, not m².
    const std::string powerUnit = c.integration == SpectralIntegration::Bins ? "m^2/Hz" : "m^2";
    SpectralSummary sum[2];
    const Series* xs[2] = {&ap, &ml};
    for (int a = 0; a < 2; ++a) {
        const auto [lo, up] = dsp::extremes(*xs[a]);
        if (!(up - lo > kConstantLimit)) {
            for (const MeasureInfo* m : measuresOf(MeasureFamily::Sway, "frequency"))
                out.null(measureId(signal, m->name, kAxes[a]), coded(quality_text::kConstantNoSpectrum));
            sum[a] = {};
            continue;
        }
        const auto spec = swaySpectrum(*xs[a], fs, c);
        sum[a] = summarise(spec, c.band_min_hz, hi, c);
        const auto& s = sum[a];
        const std::string ax = kAxes[a];
        if (!(s.mu0 > 0)) {
            for (const MeasureInfo* m : measuresOf(MeasureFamily::Sway, "frequency"))
                out.null(measureId(signal, m->name, kAxes[a]), coded(quality_text::kNoPowerInBand));
            continue;
        }
        out.set(measureId(signal, "total_power", kAxes[a]), s.mu0, powerUnit);
        out.set(measureId(signal, "f50", kAxes[a]), s.f50);
        out.set(measureId(signal, "f95", kAxes[a]), s.f95);
        out.set(measureId(signal, "frequency_mode", kAxes[a]), s.mode);
        out.set(measureId(signal, "centroid_frequency", kAxes[a]), std::sqrt(s.mu2 / s.mu0));
        out.set(measureId(signal, "frequency_dispersion", kAxes[a]),
                std::sqrt(std::max(0.0, 1.0 - s.mu1 * s.mu1 / (s.mu0 * s.mu2))));
        out.set(measureId(signal, "mean_power_frequency", kAxes[a]), s.mu1 / s.mu0);
        out.set(measureId(signal, "energy_below_05", kAxes[a]), s.energy[0], powerUnit);
        out.set(measureId(signal, "energy_05_2", kAxes[a]), s.energy[1], powerUnit);
        out.set(measureId(signal, "energy_above_2", kAxes[a]), s.energy[2], powerUnit);
        const double below2 = s.energy[0] + s.energy[1];
        if (below2 > 0)
            out.set(measureId(signal, "frequency_quotient", kAxes[a]), s.quotientUp / below2);
        else
            out.null(measureId(signal, "frequency_quotient", kAxes[a]), coded(quality_text::kNoPowerInBand));
    }
    const double w = sum[0].plainSum + sum[1].plainSum;
    if (sum[0].mu0 > 0 && sum[1].mu0 > 0 && w > 0)
        out.set(measureId(signal, "mean_power_frequency"),
                (sum[0].mu1 / sum[0].mu0 * sum[0].plainSum + sum[1].mu1 / sum[1].mu0 * sum[1].plainSum) / w);
    else
        out.null(measureId(signal, "mean_power_frequency"), coded(quality_text::kNoPowerInBand));
}

void equilibriumScore(const Series& comAp, double height_m, const std::string& signal, MeasureSet& out) {
    const std::string mid = signal + ".equilibrium_score";
    if (comAp.size() < 3) {
        out.null(mid, coded(quality_text::kTooShort));
        return;
    }
    // θ = atan2(x − x̄, h) is increasing in x, and so is the rounded x − x̄: the extreme angles are
    // those of the extreme positions (two atan2 calls instead of one per sample, same values).
    const double h = 0.5527 * height_m;
    const double m = dsp::mean(comAp);
    double lo = comAp[0], hi = comAp[0];
    for (double v : comAp) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    const double thHi = std::atan2(hi - m, h) * 180.0 / pi, thLo = std::atan2(lo - m, h) * 180.0 / pi;
    const double range = thHi - thLo;
    if (!std::isfinite(range)) {
        out.null(mid, coded(quality_text::kNonFiniteCom));
        return;
    }
    out.set(mid, 100.0 * (12.5 - range) / 12.5);
}

std::optional<double> rombergQuotient(const MeasureSet& eo, const MeasureSet& ec, const std::string& mid) {
    const auto a = eo.value(mid), b = ec.value(mid);
    if (!a || !b || *a == 0.0) return std::nullopt;
    return *b / *a;
}

}  // namespace swaylab
