#include "swaylab/core/sway_dynamics.h"

#include <cmath>

#include "swaylab/core/errors.h"
#include "swaylab/core/quality.h"

namespace swaylab {

namespace {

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
            out.null(measureId(signal, m, axis), coded(quality_text::kDegeneratePath));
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
    out.set(measureId(signal, "velocity_zero_crossings", axis), static_cast<double>(crossings));
    auto put = [&](const char* m, const std::vector<std::size_t>& at) {
        if (at.empty())
            out.null(measureId(signal, m, axis), coded(quality_text::kDegeneratePath));
        else
            out.set(measureId(signal, m, axis), meanAt(v, at));
    };
    put("peak_velocity_positive", positive);
    put("peak_velocity_negative", negative);
    put("peak_velocity", all);
}

// The first sample after t (or the last before it) farther than r from sample t, as a plain scan
// finds it, without testing every sample: the path in blocks of 32 samples, each with its bounding
// box; a block whose box's farthest corner lies within r of sample t (with a margin of 1e-9 of r²
// for rounding) holds no such sample and is passed over, the others are scanned sample by sample
// with the scan's own test. (A sample's distance is never above its box's farthest corner's:
// rounding is monotone.)
class PathBlocks {
  public:
    static constexpr std::size_t kBlock = 32;
    PathBlocks(const Series& ap, const Series& ml) : ap_(ap), ml_(ml), n_(ap.size()) {
        for (std::size_t b = 0; b < n_; b += kBlock) {
            Box x{ap[b], ap[b], ml[b], ml[b]};
            for (std::size_t i = b; i < std::min(n_, b + kBlock); ++i) {
                x.loA = std::min(x.loA, ap[i]), x.hiA = std::max(x.hiA, ap[i]);
                x.loM = std::min(x.loM, ml[i]), x.hiM = std::max(x.hiM, ml[i]);
            }
            box_.push_back(x);
        }
    }
    /// The first i in [from, n) farther than r from sample t; n when none.
    std::size_t firstFar(std::size_t from, std::size_t t, double r) const {
        const double r2 = r * r * (1.0 - 1e-9);
        std::size_t i = from;
        while (i < n_) {
            const std::size_t b = i / kBlock, end = std::min(n_, (b + 1) * kBlock);
            if (i == b * kBlock && within(box_[b], t, r2)) {
                i = end;
                continue;
            }
            for (; i < end; ++i)
                if (far(i, t, r, r2)) return i;
        }
        return n_;
    }
    /// The last i in [0, to) farther than r from sample t; n when none.
    std::size_t lastFar(std::size_t to, std::size_t t, double r) const {
        const double r2 = r * r * (1.0 - 1e-9);
        std::size_t i = to;  // one past the next sample to test
        while (i > 0) {
            const std::size_t b = (i - 1) / kBlock, begin = b * kBlock;
            if (i == std::min(n_, begin + kBlock) && within(box_[b], t, r2)) {
                i = begin;
                continue;
            }
            for (; i > begin; --i)
                if (far(i - 1, t, r, r2)) return i - 1;
        }
        return n_;
    }

  private:
    struct Box {
        double loA, hiA, loM, hiM;
    };
    bool within(const Box& b, std::size_t t, double r2) const {
        const double da = std::max(std::abs(b.loA - ap_[t]), std::abs(b.hiA - ap_[t]));
        const double dm = std::max(std::abs(b.loM - ml_[t]), std::abs(b.hiM - ml_[t]));
        return dm * dm + da * da <= r2;
    }
    // The scan's test, √(Δml² + Δap²) > r, after a cheaper one that it implies.
    bool far(std::size_t i, std::size_t t, double r, double r2) const {
        const double dm = ml_[i] - ml_[t], da = ap_[i] - ap_[t];
        const double d2 = dm * dm + da * da;
        return d2 > r2 && std::sqrt(d2) > r;
    }
    const Series &ap_, &ml_;
    std::size_t n_;
    std::vector<Box> box_;
};

}  // namespace

void velocityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                      const std::string& signal, MeasureSet& out, std::optional<Origin> origin) {
    const std::size_t n = ap.size();
    const double dur = static_cast<double>(n) / fs;
    if (n < 5 || dur < c.minimumSeconds(kMinTimeDomainSeconds)) {
        nullMeasures(
            out, signal, "velocity",
            tooShortReason(quality_text::kTooShortTimeDomain, dur, c.minimumSeconds(kMinTimeDomainSeconds)));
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
        out.set(measureId(signal, "phase_plane_parameter", axes[a]), std::sqrt(rms * rms + sv / denom));
        velocityPeaks(v, signal, axes[a], out);
    }
}

void swayDensityMeasures(const Series& ap, const Series& ml, double fs, const Conventions& c,
                         const std::string& signal, MeasureSet& out) {
    const std::size_t n = ap.size();
    const double dur = static_cast<double>(n) / fs;
    if (n < 32 || dur < c.minimumSeconds(kMinTimeDomainSeconds) || !(fs > 5.0)) {
        nullMeasures(
            out, signal, "density",
            tooShortReason(quality_text::kTooShortTimeDomain, dur, c.minimumSeconds(kMinTimeDomainSeconds)));
        return;
    }
    const double r = c.sway_density_radius_m;
    const PathBlocks boxes(ap, ml);
    Series density(n - 1);
    for (std::size_t t = 0; t + 1 < n; ++t) {
        // The contiguous samples within r of sample t: up to the first one after it farther away
        // (stop, n if none) and from the last one before it farther away (start, none: −1).
        const std::size_t stop = boxes.firstFar(t + 1, t, r);
        const std::size_t before = boxes.lastFar(t, t, r);
        const std::ptrdiff_t start = before == n ? -1 : static_cast<std::ptrdiff_t>(before);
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
    out.set(measureId(signal, "sway_density_mean_peak"), sum / static_cast<double>(peaks.size()));
    out.set(measureId(signal, "sway_density_peak_distance"), dist / static_cast<double>(peaks.size() - 1));
}

}  // namespace swaylab
