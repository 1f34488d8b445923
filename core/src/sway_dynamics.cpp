#include "swaylab/core/sway_dynamics.h"

#include <cmath>

#include "swaylab/core/errors.h"
#include "swaylab/core/quality.h"

namespace swaylab {

namespace {

std::string id(const std::string& signal, const char* measure, const char* axis = nullptr) {
    std::string s = signal + "." + measure;
    if (axis) s += std::string(".") + axis;
    return s;
}

double sign(double v) {
    return v > 0 ? 1.0 : v < 0 ? -1.0 : 0.0;
}

double meanAt(const Series& v, const std::vector<std::size_t>& at) {
    double s = 0;
    for (std::size_t i : at) s += std::abs(v[i]);
    return at.empty() ? std::nan("") : s / static_cast<double>(at.size());
}

// The toolbox's velocity_peaks: a crossing where the velocity takes the other sign (zeros are
// skipped), the peak between two crossings the sample of largest |v| since the previous one.
void velocityPeaks(const Series& v, const std::string& signal, const char* axis, MeasureSet& out) {
    double side = 0;
    for (double x : v)
        if (x != 0) {
            side = sign(x);
            break;
        }
    if (side == 0) {
        for (const char* m :
             {"velocity_zero_crossings", "peak_velocity_positive", "peak_velocity_negative", "peak_velocity"})
            out.null(id(signal, m, axis), coded(quality_text::kDegeneratePath));
        return;
    }
    double peak = 0, past = 0;
    std::size_t peakAt = 0, crossings = 0;
    std::vector<std::size_t> positive, negative, all;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const double x = v[i];
        if (x * past <= 0 && i != 0 && x != 0 && sign(x) != side) {
            if (crossings > 0) {
                if (x < 0) positive.push_back(peakAt);
                if (x > 0) negative.push_back(peakAt);
            }
            ++crossings;
            side = sign(x);
            peak = 0;
        }
        if (std::abs(x) > std::abs(peak)) {
            peak = x;
            peakAt = i;
        }
        past = x;
    }
    all = positive;
    all.insert(all.end(), negative.begin(), negative.end());
    out.set(id(signal, "velocity_zero_crossings", axis), static_cast<double>(crossings));
    auto put = [&](const char* m, const std::vector<std::size_t>& at) {
        if (at.empty())
            out.null(id(signal, m, axis), coded(quality_text::kDegeneratePath));
        else
            out.set(id(signal, m, axis), meanAt(v, at));
    };
    put("peak_velocity_positive", positive);
    put("peak_velocity_negative", negative);
    put("peak_velocity", all);
}

}  // namespace

void velocityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                      const std::string& signal, MeasureSet& out, std::optional<Origin> origin) {
    const std::size_t n = ap.size();
    const double dur = static_cast<double>(n) / fs;
    if (n < 5 || dur < kMinTimeDomainSeconds) {
        nullMeasures(out, signal, "velocity",
                     tooShortReason(quality_text::kTooShortTimeDomain, dur, kMinTimeDomainSeconds));
        return;
    }
    const Series* xs[] = {&ap, &ml};
    const char* axes[] = {"ap", "ml"};
    const double o[] = {origin ? origin->ap : dsp::mean(ap), origin ? origin->ml : dsp::mean(ml)};
    const double denom = static_cast<double>(n) - c.moments_ddof;
    for (int a = 0; a < 2; ++a) {
        const Series& x = *xs[a];
        const Series v = dsp::savgolDerivative(x, fs, 5, 3);
        const double mv = dsp::mean(v);
        double sx = 0, sv = 0;
        for (std::size_t i = 0; i < n; ++i) {
            sx += (x[i] - o[a]) * (x[i] - o[a]);
            sv += (v[i] - mv) * (v[i] - mv);
        }
        const double rms = std::sqrt(sx / denom);
        out.set(id(signal, "phase_plane_parameter", axes[a]), std::sqrt(rms * rms + sv / denom));
        velocityPeaks(v, signal, axes[a], out);
    }
}

void swayDensityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                         const std::string& signal, MeasureSet& out) {
    const std::size_t n = ap.size();
    const double dur = static_cast<double>(n) / fs;
    if (n < 32 || dur < kMinTimeDomainSeconds || !(fs > 5.0)) {
        nullMeasures(out, signal, "density",
                     tooShortReason(quality_text::kTooShortTimeDomain, dur, kMinTimeDomainSeconds));
        return;
    }
    const double r = c.sway_density_radius_m;
    auto far = [&](std::size_t i, std::size_t j) {
        const double dm = ml[i] - ml[j], da = ap[i] - ap[j];
        return std::sqrt(dm * dm + da * da) > r;
    };
    Series density(n - 1);
    for (std::size_t t = 0; t + 1 < n; ++t) {
        std::size_t stop = t + 1;
        while (stop < n && !far(stop, t)) ++stop;
        std::ptrdiff_t start = static_cast<std::ptrdiff_t>(t) - 1;
        while (start >= 0 && !far(static_cast<std::size_t>(start), t)) --start;
        density[t] = static_cast<double>((static_cast<std::ptrdiff_t>(stop) - 1) - (start + 1)) / fs;
    }
    const Series s = dsp::scipyLowpass(density, fs, 2.5, 4);
    std::vector<std::size_t> peaks;
    for (std::size_t i = 1; i + 1 < s.size(); ++i)
        if (s[i] > s[i - 1] && s[i] > s[i + 1]) peaks.push_back(i);
    if (peaks.size() < 2) {
        nullMeasures(out, signal, "density", coded(quality_text::kDegeneratePath));
        return;
    }
    double sum = 0, dist = 0;
    for (std::size_t k = 0; k < peaks.size(); ++k) {
        sum += s[peaks[k]];
        if (k > 0) {
            const double dm = ml[peaks[k]] - ml[peaks[k - 1]], da = ap[peaks[k]] - ap[peaks[k - 1]];
            dist += std::sqrt(dm * dm + da * da);
        }
    }
    out.set(id(signal, "sway_density_mean_peak"), sum / static_cast<double>(peaks.size()));
    out.set(id(signal, "sway_density_peak_distance"), dist / static_cast<double>(peaks.size() - 1));
}

}  // namespace swaylab
