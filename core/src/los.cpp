#include "swaylab/core/los.h"

#include <algorithm>
#include <cmath>

#include "swaylab/core/dsp.h"
#include "swaylab/core/quality.h"

namespace swaylab {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::array<LosTarget, 8> losTargets(const LosLimits& lim, double percent) {
    static const char* ids[8] = {"forward",  "forward_right", "right", "backward_right",
                                 "backward", "backward_left", "left",  "forward_left"};
    std::array<LosTarget, 8> out;
    for (int i = 0; i < 8; ++i) {
        const double a = i * kPi / 4.0;  // clockwise from forward, seen from above
        LosTarget t;
        t.id = ids[i];
        t.dir_ap = std::abs(std::cos(a)) < 1e-12 ? 0.0 : std::cos(a);
        t.dir_ml = std::abs(std::sin(a)) < 1e-12 ? 0.0 : std::sin(a);
        const double la = t.dir_ap >= 0 ? lim.anterior_deg : lim.posterior_deg;
        const double lm = t.dir_ml >= 0 ? lim.right_deg : lim.left_deg;
        // Radius of the ellipse with semi-axes la (ap) and lm (ml) along the direction.
        t.limit_deg = 1.0 / std::sqrt(std::pow(t.dir_ap / la, 2) + std::pow(t.dir_ml / lm, 2));
        t.ap_deg = t.dir_ap * t.limit_deg * percent / 100.0;
        t.ml_deg = t.dir_ml * t.limit_deg * percent / 100.0;
        out[static_cast<std::size_t>(i)] = t;
    }
    return out;
}

void comAngles(const Series& com_ap, const Series& com_ml, double d_m, Series& ap_deg, Series& ml_deg) {
    ap_deg.resize(com_ap.size());
    ml_deg.resize(com_ml.size());
    for (std::size_t i = 0; i < com_ap.size(); ++i) ap_deg[i] = std::atan2(com_ap[i], d_m) * 180.0 / kPi;
    for (std::size_t i = 0; i < com_ml.size(); ++i) ml_deg[i] = std::atan2(com_ml[i], d_m) * 180.0 / kPi;
}

std::vector<LosDirectionResult> losMeasures(const Series& apIn, const Series& mlIn, double fs,
                                            const std::array<LosTarget, 8>& targets,
                                            const std::vector<double>& cues, const LosOptions& opt) {
    std::vector<LosDirectionResult> out;
    const std::size_t n = std::min(apIn.size(), mlIn.size());
    const bool usable = fs > 0 && n >= static_cast<std::size_t>(std::max(8.0, fs));
    Series ap, ml;
    if (usable) {
        ap = Series(apIn.begin(), apIn.begin() + static_cast<std::ptrdiff_t>(n));
        ml = Series(mlIn.begin(), mlIn.begin() + static_cast<std::ptrdiff_t>(n));
        if (opt.smoothing_hz > 0 && opt.smoothing_hz < 0.45 * fs) {
            ap = dsp::zeroPhaseLowpass(ap, fs, opt.smoothing_hz);
            ml = dsp::zeroPhaseLowpass(ml, fs, opt.smoothing_hz);
        }
        // Centre: the mean position before the first cue (quiet stance), else the first sample.
        const std::size_t pre =
            cues.empty() ? 0 : std::min(n, static_cast<std::size_t>(std::max(0.0, cues.front() * fs)));
        double c_ap = ap.front(), c_ml = ml.front();
        if (pre >= 2) {
            c_ap = c_ml = 0;
            for (std::size_t i = 0; i < pre; ++i) c_ap += ap[i], c_ml += ml[i];
            c_ap /= static_cast<double>(pre);
            c_ml /= static_cast<double>(pre);
        }
        for (std::size_t i = 0; i < n; ++i) ap[i] -= c_ap, ml[i] -= c_ml;
    }
    const Series vap = usable ? dsp::derivative(ap, fs) : Series{};
    const Series vml = usable ? dsp::derivative(ml, fs) : Series{};
    for (std::size_t d = 0; d < targets.size(); ++d) {
        LosDirectionResult r;
        r.target = targets[d];
        if (d >= cues.size()) {
            r.reason = coded(quality_text::kLosNoCue);
            out.push_back(r);
            continue;
        }
        r.cue_time = cues[d];
        if (!usable) {
            r.reason = coded(quality_text::kLosTooShort);
            out.push_back(r);
            continue;
        }
        const double c0d = std::round(cues[d] * fs);
        if (c0d < 0 || c0d >= static_cast<double>(n) - 2) {
            r.reason = coded(quality_text::kLosCueOutside);
            out.push_back(r);
            continue;
        }
        const std::size_t c0 = static_cast<std::size_t>(c0d);
        const std::size_t c1 = std::min(n, c0 + static_cast<std::size_t>(std::round(opt.window_s * fs)));
        const double ua = r.target.dir_ap, um = r.target.dir_ml;
        auto proj = [&](std::size_t i) { return ap[i] * ua + ml[i] * um; };
        auto perp = [&](std::size_t i) { return -ap[i] * um + ml[i] * ua; };
        auto speed = [&](std::size_t i) { return std::hypot(vap[i], vml[i]); };
        auto pvel = [&](std::size_t i) { return vap[i] * ua + vml[i] * um; };
        // Onset: the first sample of a run of at least 100 ms above the speed threshold while
        // approaching the target (sway noise crosses the threshold only briefly).
        std::size_t onset = c1;
        const std::size_t hold = std::max<std::size_t>(1, static_cast<std::size_t>(std::lround(0.1 * fs)));
        std::size_t run = 0;
        for (std::size_t i = c0; i < c1; ++i) {
            run = speed(i) >= opt.onset_speed_deg_s && pvel(i) > 0 ? run + 1 : 0;
            if (run >= hold) {
                onset = i + 1 - run;
                break;
            }
        }
        double maxP = proj(c0);
        for (std::size_t i = c0; i < c1; ++i) maxP = std::max(maxP, proj(i));
        r.maximum_excursion_pct = 100.0 * maxP / r.target.limit_deg;
        if (onset >= c1) {
            r.reason = coded(quality_text::kLosNoMovement);
            out.push_back(r);
            continue;
        }
        r.reaction_time_s = static_cast<double>(onset - c0) / fs;
        // Primary endpoint: the speed falls below 10 % of the peak reached since onset.
        std::size_t end = c1 - 1;
        double peak = 0;
        for (std::size_t i = onset; i < c1; ++i) {
            peak = std::max(peak, speed(i));
            if (peak > 2.0 * opt.onset_speed_deg_s && speed(i) < 0.1 * peak) {
                end = i;
                break;
            }
        }
        const double p0 = proj(onset), pe = proj(end);
        r.endpoint_excursion_pct = 100.0 * pe / r.target.limit_deg;
        const double dist = pe - p0;
        if (dist <= 0) {
            r.reason = coded(quality_text::kLosNotApproaching);
            out.push_back(r);
            continue;
        }
        std::size_t a = onset, b = end;
        while (a < end && proj(a) < p0 + 0.05 * dist) ++a;
        b = a;
        while (b < end && proj(b) < p0 + 0.95 * dist) ++b;
        if (b > a) r.movement_velocity_deg_s = (proj(b) - proj(a)) / (static_cast<double>(b - a) / fs);
        double on = 0, off = 0;
        for (std::size_t i = onset + 1; i <= end; ++i) {
            on += std::abs(proj(i) - proj(i - 1));
            off += std::abs(perp(i) - perp(i - 1));
        }
        if (on > 0) r.directional_control_pct = 100.0 * (on - off) / on;
        out.push_back(r);
    }
    return out;
}

void losMeasureSet(const std::vector<LosDirectionResult>& results, MeasureSet& out) {
    constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;
    for (const auto& d : results) {
        const std::string base = "los." + d.target.id + ".";
        auto put = [&](const char* name, const std::optional<double>& v, double scale) {
            if (v)
                out.set(base + name, *v * scale);
            else
                out.null(base + name, d.reason.empty() ? coded(quality_text::kLosNoMovement) : d.reason);
        };
        put("reaction_time", d.reaction_time_s, 1.0);
        put("movement_velocity", d.movement_velocity_deg_s, kRadPerDeg);
        put("endpoint_excursion", d.endpoint_excursion_pct, 1.0);
        put("maximum_excursion", d.maximum_excursion_pct, 1.0);
        put("directional_control", d.directional_control_pct, 1.0);
    }
}

}  // namespace swaylab
