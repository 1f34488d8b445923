#include "swaylab/core/analysis.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "swaylab/core/dsp.h"
#include "swaylab/core/errors.h"
#include "swaylab/core/sway_dynamics.h"

namespace swaylab {

std::size_t Recording::samples() const {
    if (!plates.empty()) return plates.front().size();
    if (load_cells) return load_cells->size();
    return cop_ap.size();
}

const ComEstimate* TrialResult::comMethod(const std::string& id) const {
    for (const auto& c : com)
        if (c.method == id) return &c;
    return nullptr;
}

namespace {

std::string fmt(double v, int prec = 4) {
    std::ostringstream os;
    os.precision(prec);
    os << v;
    return os.str();
}

// Indices [begin, end) of the longest run of valid samples.
std::pair<std::size_t, std::size_t> longestValidRun(const std::vector<std::uint8_t>& valid) {
    std::size_t best = 0, bestBegin = 0, begin = 0;
    for (std::size_t i = 0; i <= valid.size(); ++i) {
        if (i == valid.size() || !valid[i]) {
            if (i - begin > best) {
                best = i - begin;
                bestBegin = begin;
            }
            begin = i + 1;
        }
    }
    return {bestBegin, bestBegin + best};
}

// Interpolates runs of invalid samples no longer than maxGap inside valid data; returns how many.
std::size_t interpolateGaps(std::vector<Series*> ch, std::vector<std::uint8_t>& valid, std::size_t maxGap) {
    const std::size_t n = valid.size();
    std::size_t filled = 0;
    std::size_t i = 0;
    while (i < n) {
        if (valid[i]) {
            ++i;
            continue;
        }
        std::size_t j = i;
        while (j < n && !valid[j]) ++j;
        if (i > 0 && j < n && j - i <= maxGap) {
            for (Series* s : ch) {
                const double a = (*s)[i - 1], b = (*s)[j];
                for (std::size_t k = i; k < j; ++k)
                    (*s)[k] = a + (b - a) * static_cast<double>(k - i + 1) / static_cast<double>(j - i + 1);
            }
            for (std::size_t k = i; k < j; ++k) valid[k] = 1;
            filled += j - i;
        }
        i = j;
    }
    return filled;
}

Series slice(const Series& s, std::size_t b, std::size_t e) {
    if (s.empty()) return {};
    return Series(s.begin() + static_cast<std::ptrdiff_t>(b), s.begin() + static_cast<std::ptrdiff_t>(e));
}

// The IMU on the plate's time axis (seconds from the plate's first sample). Where the plate and the
// IMU both carry stamps (one clock within a recording, types.h), IMU sample j lies at
// imu.time[j] - rec.time[0]; without stamps, at j/fs, as the plate's samples.
double imuStartOnPlate(const Recording& rec) {
    const ImuData& imu = *rec.imu;
    if (rec.time.empty() || imu.time.empty() || imu.time.size() != imu.size()) return 0.0;
    const double o = imu.time.front() - rec.time.front();
    return std::isfinite(o) ? o : 0.0;
}

// The IMU samples recorded from `from` to `to` [s] on the plate's axis (the IMU starting `offset`
// after the plate, imuStartOnPlate), and where the first of them
// lies after `from` [s] (> 0: the IMU started later). Each channel is cut within its own length:
// channels of unequal length stay unequal (or empty) for computeImuSway to refuse, and none is read
// beyond its end.
struct ImuWindow {
    ImuData imu;
    double lead_s = 0;
};
ImuWindow sliceImu(const Recording& rec, double offset, double from, double to) {
    const ImuData& imu = *rec.imu;
    // Sample j (at offset + j/fs) is in the window when it rounds into [from, to), as the plate's do.
    const auto at = [&](double t) {
        const double j = std::round((t - offset) * imu.fs);
        return j > 0 && std::isfinite(j) ? static_cast<std::size_t>(std::min(j, 1e18)) : std::size_t{0};
    };
    const std::size_t b = at(from), e = std::max(b, at(to));
    const auto cut = [&](const Series& s) { return slice(s, std::min(b, s.size()), std::min(e, s.size())); };
    ImuData out;
    out.fs = imu.fs;
    out.time = cut(imu.time);
    out.acc_ap = cut(imu.acc_ap), out.acc_ml = cut(imu.acc_ml), out.acc_v = cut(imu.acc_v);
    out.gyro_ap = cut(imu.gyro_ap), out.gyro_ml = cut(imu.gyro_ml), out.gyro_v = cut(imu.gyro_v);
    return {std::move(out), offset + static_cast<double>(b) / imu.fs - from};
}

template <class V>
V sliceV(const V& s, std::size_t b, std::size_t e) {
    if (s.empty()) return {};
    return V(s.begin() + static_cast<std::ptrdiff_t>(b), s.begin() + static_cast<std::ptrdiff_t>(e));
}

// Every sway measure of one planar path, its positions taken from `origin` (nullopt: its mean).
void allMeasures(const Series& ap, const Series& ml, double fs, const AnalysisOptions& opt,
                 const std::string& signal, MeasureSet& out, std::optional<Origin> origin = std::nullopt) {
    const Conventions& c = opt.conventions;
    timeDomainMeasures(ap, ml, fs, c, signal, out, origin);
    velocityMeasures(ap, ml, fs, c, signal, out, origin);
    if (signal == "cop") swayDensityMeasures(ap, ml, fs, c, signal, out);  // the COP's (catalog)
    spectralMeasures(ap, ml, fs, c, signal, out);
    diffusionMeasures(ap, ml, fs, opt.diffusion, c, signal, out);
}

void nullSignal(const std::string& signal, double fs, const AnalysisOptions& opt, MeasureSet& out,
                const Text& reason) {
    // Compute on an empty series to get the full list of ids, then replace the reasons.
    MeasureSet tmp;
    allMeasures({}, {}, fs > 0 ? fs : 100.0, opt, signal, tmp);
    for (const auto& [k, m] : tmp.items()) out.null(k, reason);
    if (signal == "cop") {  // no COP means no COM either
        nullSignal("com", fs, opt, out, reason);
        out.null("com.equilibrium_score", reason);
    }
}

// The per-direction results of a limits-of-stability trial, from its cues and the default COM.
void limitsOfStability(const Recording& rec, TrialResult& r) {
    const auto cuesIt = rec.metadata.find("los.cues_s");
    if (cuesIt == rec.metadata.end() || r.com.empty() || !r.pendulum) return;
    auto number = [&](const char* key, double fallback) {
        const auto it = rec.metadata.find(key);
        if (it == rec.metadata.end()) return fallback;
        try {
            return std::stod(it->second);
        } catch (const std::exception&) {
            return fallback;
        }
    };
    std::vector<double> cues;  // relative to the analysed COM's first sample
    std::istringstream in(cuesIt->second);
    for (std::string c; std::getline(in, c, ',');) try {
            cues.push_back(std::stod(c) - r.start_time);
        } catch (const std::exception&) {
        }
    LosOptions lo;
    lo.target_percent = number("los.target_percent", 100.0);
    lo.window_s = number("los.window_s", 8.0);
    const auto targets = losTargets(lo.limits, lo.target_percent);
    Series ap, ml;
    comAngles(r.com.front().ap, r.com.front().ml, r.pendulum->d_m, ap, ml);
    r.los = losMeasures(ap, ml, r.fs, targets, cues, lo);
    losMeasureSet(r.los, r.measures);
}

}  // namespace

void imuMeasures(const ImuSway& s, const ImuSwayOptions& opt, const Conventions& c, MeasureSet& out) {
    const double fs = s.fs;
    const std::size_t n = s.acc_ap.size();
    const double T = static_cast<double>(n) / fs;
    const char* axes[] = {"ap", "ml"};
    if (T < kMinSpectralSeconds) {
        const Text why = coded(quality_text::kTooShortImu, {fmt(T)});
        for (const char* ax : axes)
            for (const char* m : {"acc_rms", "jerk", "path_length", "mean_velocity", "centroid_frequency",
                                  "f95", "sway_angle_rms", "sway_angle_range"})
                out.null(std::string("imu.") + m + "." + ax, why);
        out.null("imu.ellipse_area_95", why);
        return;
    }
    const double fc = std::min(opt.isway_lowpass_hz, 0.4 * fs);
    const Series accs[] = {dsp::demeaned(dsp::zeroPhaseLowpass(s.acc_ap, fs, fc)),
                           dsp::demeaned(dsp::zeroPhaseLowpass(s.acc_ml, fs, fc))};
    const Series* thetas[] = {&s.theta_ap, &s.theta_ml};
    const double denom = static_cast<double>(n) - c.moments_ddof;
    MeasureSet spec;  // both axes at once
    spectralMeasures(accs[0], accs[1], fs, c, "acc", spec);
    for (int a = 0; a < 2; ++a) {
        const Series& x = accs[a];
        const std::string ax = axes[a];
        double ss = 0, path = 0, jerk = 0;
        for (std::size_t i = 0; i < n; ++i) {
            ss += x[i] * x[i];
            if (i + 1 < n) {
                path += std::abs(x[i + 1] - x[i]);
                const double j = (x[i + 1] - x[i]) * fs;
                jerk += j * j / fs;
            }
        }
        out.set("imu.acc_rms." + ax, std::sqrt(ss / denom));
        out.set("imu.jerk." + ax, 0.5 * jerk / T);
        out.set("imu.path_length." + ax, path);
        out.set("imu.mean_velocity." + ax, path / T);
        for (const char* m : {"centroid_frequency", "f95"}) {
            const Measure* mm = spec.find(std::string("acc.") + m + "." + ax);
            if (mm && mm->value)
                out.set(std::string("imu.") + m + "." + ax, *mm->value);
            else
                out.null(std::string("imu.") + m + "." + ax,
                         mm ? mm->reason : coded(quality_text::kNoSpectrum));
        }
        const Series& th = *thetas[a];
        double tss = 0;
        for (double v : th) tss += v * v;
        out.set("imu.sway_angle_rms." + ax, std::sqrt(tss / denom));
        out.set("imu.sway_angle_range." + ax,
                *std::max_element(th.begin(), th.end()) - *std::min_element(th.begin(), th.end()));
    }
    out.set("imu.ellipse_area_95", ellipseArea95(accs[0], accs[1], c));
}

namespace {
// uniformOnStamps, and what analyze() says of it.
struct StampGrid {
    Recording recording;
    double medianRate = 0;  // [Hz] of the stamps
    std::size_t gaps = 0;   // grid points left missing
};

std::optional<StampGrid> gridOnStamps(const Recording& rec) {
    const std::size_t n = rec.samples();
    const Series& t = rec.time;
    if (!(rec.fs > 0) || n < 3 || t.size() != n) return std::nullopt;
    const double dt = 1.0 / rec.fs;
    bool irregular = false;
    for (std::size_t i = 1; i < n; ++i) {
        const double d = t[i] - t[i - 1];
        if (!(d > 0) || !std::isfinite(d)) return std::nullopt;  // duplicates: taken as uniform (flagged)
        irregular = irregular || std::abs(d - dt) > 0.1 * dt;
    }
    if (!irregular) return std::nullopt;
    // The grid's rate: the nominal one, unless the stamps' median rate is more than 10 % off it
    // (a Balance Board delivering 80 events a second at a nominal 100 Hz): then that, in whole hertz.
    const double medianRate = [&] {
        Series d(n - 1);
        for (std::size_t i = 1; i < n; ++i) d[i - 1] = t[i] - t[i - 1];
        std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
        return 1.0 / d[d.size() / 2];
    }();
    const double fs =
        std::abs(medianRate - rec.fs) > 0.1 * rec.fs ? std::max(1.0, std::round(medianRate)) : rec.fs;
    const double step = 1.0 / fs;
    const double span = (t.back() - t.front()) * fs;
    // Stamps spanning far more than the samples could fill are not resampled (a wrong stamp).
    if (!(span < 4.0 * static_cast<double>(n))) return std::nullopt;
    const std::size_t m = static_cast<std::size_t>(std::floor(span + 1e-9)) + 1;
    Recording u = rec;
    u.fs = fs;
    u.time.resize(m);
    std::vector<std::size_t> left(m);
    std::vector<double> w(m);
    std::size_t j = 0, gaps = 0;
    for (std::size_t k = 0; k < m; ++k) {
        const double tk = t.front() + static_cast<double>(k) * step;
        u.time[k] = tk;
        while (j + 2 < n && t[j + 1] < tk) ++j;
        left[k] = j;
        w[k] = std::clamp((tk - t[j]) / (t[j + 1] - t[j]), 0.0, 1.0);
        if (t[j + 1] - t[j] > 5 * std::max(dt, step)) {
            w[k] = std::nan("");  // inside a gap: missing
            ++gaps;
        }
    }
    auto onGrid = [&](Series& s) {
        if (s.size() != n) return;
        Series o(m);
        for (std::size_t k = 0; k < m; ++k) o[k] = s[left[k]] + w[k] * (s[left[k] + 1] - s[left[k]]);
        s = std::move(o);
    };
    for (SixAxis& p : u.plates)
        for (Series* s : {&p.fx, &p.fy, &p.fz, &p.mx, &p.my, &p.mz}) onGrid(*s);
    if (u.load_cells)
        for (Series* s : {&u.load_cells->tl, &u.load_cells->tr, &u.load_cells->bl, &u.load_cells->br})
            onGrid(*s);
    onGrid(u.cop_ap);
    onGrid(u.cop_ml);
    for (ExtraChannel& e : u.extra) onGrid(e.values);
    for (Series* s : {&u.truth_com_ap, &u.truth_com_ml, &u.truth_cop_ap, &u.truth_cop_ml}) onGrid(*s);
    if (u.imu && u.imu->time == t) {  // an IMU on the plate's own stamps (one text file): the same grid
        ImuData& m = *u.imu;
        for (Series* s : {&m.acc_ap, &m.acc_ml, &m.acc_v, &m.gyro_ap, &m.gyro_ml, &m.gyro_v,
                          &u.truth_theta_ap, &u.truth_theta_ml})
            onGrid(*s);
        m.time = u.time;
        m.fs = fs;
    }
    return StampGrid{std::move(u), medianRate, gaps};
}
}  // namespace

// The IMU's height above the ankle [m]: the option, else what the device declared (its header's
// IMU_HEIGHT, metadata imu.height_m), else 0.53·H (lecture §2), else 0.9 m.
static double imuHeight(const AnalysisOptions& opt, const Recording& rec, std::optional<double> height) {
    if (opt.imu_height_m) return *opt.imu_height_m;
    if (const auto it = rec.metadata.find("imu.height_m"); it != rec.metadata.end()) {
        char* end = nullptr;
        const double h = std::strtod(it->second.c_str(), &end);
        if (end != it->second.c_str() && std::isfinite(h) && h > 0.1 && h < 3) return h;
    }
    return height ? 0.53 * *height : 0.9;
}

std::optional<Recording> uniformOnStamps(const Recording& rec) {
    std::optional<StampGrid> g = gridOnStamps(rec);
    if (!g) return std::nullopt;
    return std::move(g->recording);
}

TrialResult analyze(const Recording& asGiven, const AnalysisOptions& opt) {
    // Irregular stamps: analysed on a uniform grid made on them, and said (with the raw check of
    // the stamps, which the grid no longer shows).
    const std::optional<StampGrid> grid = gridOnStamps(asGiven);
    const Recording& rec = grid ? grid->recording : asGiven;
    TrialResult r;
    if (grid) {
        checkTimestamps(asGiven.time, asGiven.fs, r.quality);
        r.quality.add(
            {"time_resampled", Severity::Info, 0, 0,
             coded(quality_text::kTimeResampled, {std::to_string(asGiven.samples()), fmt(grid->medianRate, 4),
                                                  fmt(rec.fs, 4), std::to_string(grid->gaps)})});
    }
    r.conventions = opt.conventions;
    const Conventions& conv = opt.conventions;
    const auto height = opt.height_m ? opt.height_m : rec.subject.height_m;
    const auto mass = opt.mass_kg ? opt.mass_kg : rec.subject.mass_kg;
    if (height) r.subject.emplace_back("height_m", fmt(*height, 6));
    if (mass) r.subject.emplace_back("mass_kg", fmt(*mass, 6));
    if (rec.subject.age_years) r.subject.emplace_back("age_years", fmt(*rec.subject.age_years, 4));
    if (!rec.subject.sex.empty()) r.subject.emplace_back("sex", rec.subject.sex);

    // A file the reader found cut short and read up to its last whole frame (C3D): said with every
    // result, so that a shorter trial is never taken for a complete one.
    if (const auto it = rec.metadata.find("source.frames_read"); it != rec.metadata.end())
        r.quality.add({"truncated", Severity::Warning, 0, 0,
                       coded(quality_text::kTruncatedSource,
                             {it->second, rec.metadata.count("source.frames_declared")
                                              ? rec.metadata.at("source.frames_declared")
                                              : std::string("?")})});
    // What the device's link lost or mangled (a serial device's counters), and an early end.
    checkLink(rec.metadata, r.quality);
    double fs = rec.fs;
    const std::size_t n = rec.samples();
    r.fs = fs;
    if ((!(fs > 0) || n == 0) && rec.imu && rec.imu->size() > 0) {
        // IMU-only recording: trunk sway without a plate.
        const Text why = coded(quality_text::kNoPlateData);
        nullSignal("cop", 100.0, opt, r.measures, why);
        ImuSwayOptions io;
        io.sensor_height_m = imuHeight(opt, rec, height);
        try {
            r.imu = computeImuSway(*rec.imu, io);
            r.fs = rec.imu->fs;
            imuMeasures(*r.imu, io, conv, r.measures);
        } catch (const AnalysisError& ex) {
            r.quality.add(
                {"imu_invalid", Severity::Error, 0, 0, coded(quality_text::kImuInvalid, {ex.text()})});
        }
        // The IMU COM, x = d·θ (science.md §2, 5), about the mean posture (no COP to place it on).
        if (r.imu && height) {
            try {
                r.pendulum = pendulumParams(conv.anthropometry, *height, mass.value_or(70.0));
                r.com.push_back(comFromImu(r.imu->theta_ap, r.imu->theta_ml, r.imu->fs, r.pendulum->d_m,
                                           r.imu->fs, r.imu->theta_ap.size(), 0.0, 0.0));
            } catch (const AnalysisError&) {  // a height out of the anthropometric range: no COM
            }
        }
        return r;
    }
    if (!(fs > 0) || n == 0) {
        const Text why = n == 0 ? coded(quality_text::kNoSamples) : coded(quality_text::kNoSampleRate);
        r.quality.add({"too_short", Severity::Error, n, 0, why});
        nullSignal("cop", fs, opt, r.measures, why);
        return r;
    }

    // ---- raw checks
    checkTimestamps(rec.time, fs, r.quality);
    std::vector<const Series*> raw;
    for (const auto& p : rec.plates)
        for (const Series* s : {&p.fx, &p.fy, &p.fz, &p.mx, &p.my, &p.mz}) raw.push_back(s);
    if (rec.load_cells)
        for (const Series* s :
             {&rec.load_cells->tl, &rec.load_cells->tr, &rec.load_cells->bl, &rec.load_cells->br})
            raw.push_back(s);
    const bool copOnly = raw.empty();  // zero is a legitimate COP value: no dropout check then
    if (copOnly) {
        raw.push_back(&rec.cop_ap);
        raw.push_back(&rec.cop_ml);
    }
    for (const Series* s : raw)
        if (s->size() != n) {
            r.quality.add(
                {"inconsistent_channels", Severity::Error, n, 0, coded(quality_text::kChannelsDiffer)});
            nullSignal("cop", fs, opt, r.measures, coded(quality_text::kChannelsDiffer));
            return r;
        }
    const auto nonFinite = findNonFinite(raw);
    const auto dropouts = copOnly ? std::vector<std::uint8_t>(n, 0) : findDropouts(raw);
    auto countOf = [](const std::vector<std::uint8_t>& m) {
        return static_cast<std::size_t>(std::count(m.begin(), m.end(), std::uint8_t{1}));
    };
    auto firstTime = [&](const std::vector<std::uint8_t>& m) {
        for (std::size_t i = 0; i < m.size(); ++i)
            if (m[i]) return static_cast<double>(i) / fs;
        return 0.0;
    };
    if (auto c = countOf(nonFinite))
        r.quality
            .add({"non_finite", Severity::Warning, c, firstTime(nonFinite),
                  coded(quality_text::kNonFinite, {std::to_string(c)})})
            .spans = spansOf(nonFinite, fs);
    if (auto c = countOf(dropouts))
        r.quality
            .add({"dropout", Severity::Warning, c, firstTime(dropouts),
                  coded(quality_text::kDropout, {std::to_string(c)})})
            .spans = spansOf(dropouts, fs);
    // ---- COP
    const double fzThreshold = mass ? conv.fz_threshold_fraction * *mass * kGravity : conv.fz_threshold_n;
    CopSeries cop;
    Series grfAp, grfMl;  // horizontal ground reaction on the body [N]
    if (!rec.plates.empty()) {
        std::vector<CopSeries> per;
        grfAp.assign(n, 0.0);
        grfMl.assign(n, 0.0);
        for (std::size_t p = 0; p < rec.plates.size(); ++p) {
            const PlateGeometry g = p < rec.geometry.size() ? rec.geometry[p] : PlateGeometry{};
            const double thr =
                rec.plates.size() > 1 ? std::min(fzThreshold, conv.fz_threshold_n) : fzThreshold;
            per.push_back(copFromSixAxis(rec.plates[p], g, thr));
            for (std::size_t i = 0; i < n; ++i) {
                grfAp[i] -= rec.plates[p].fx[i];
                grfMl[i] -= rec.plates[p].fy[i];
            }
        }
        cop = per.size() == 1 ? std::move(per.front()) : netCop(per, fzThreshold);
        if (rec.cop_ap.size() == n && rec.cop_ml.size() == n) {
            // The file's own COP is authoritative (as its authors computed their results from it);
            // the forces still give the load mask and the horizontal forces for the COM.
            for (std::size_t i = 0; i < n; ++i) {
                cop.ap[i] = rec.cop_ap[i];
                cop.ml[i] = rec.cop_ml[i];
            }
        }
    } else if (rec.load_cells) {
        cop = copFromLoadCells(*rec.load_cells, fzThreshold);
    } else {
        cop.ap = rec.cop_ap;
        cop.ml = rec.cop_ml;
        cop.valid.assign(n, 1);
    }
    for (std::size_t i = 0; i < n; ++i)
        if (nonFinite[i] || dropouts[i] || !std::isfinite(cop.ap[i]) || !std::isfinite(cop.ml[i]))
            cop.valid[i] = 0;
    // Too little vertical force (off the plate, stepping), where the sample is otherwise sound.
    std::vector<std::uint8_t> lowFzAt(cop.fz.empty() ? 0 : n, 0);
    for (std::size_t i = 0; i < lowFzAt.size(); ++i)
        lowFzAt[i] = !nonFinite[i] && !dropouts[i] && std::abs(cop.fz[i]) < fzThreshold;
    const std::size_t lowFz = countOf(lowFzAt);
    if (lowFz)
        r.quality
            .add({"low_fz", Severity::Warning, lowFz, firstTime(lowFzAt),
                  coded(quality_text::kLowFz, {std::to_string(lowFz), fmt(fzThreshold)})})
            .spans = spansOf(lowFzAt, fs);
    // Saturation: runs pinned at a channel's extreme while the subject is on the plate. A constant
    // reading off it (an unloaded load cell of a coarsely quantised device, a synthetic 3 N) is no
    // amplifier saturation: those samples are left out (NaN in a copy: they break runs, never count).
    const bool someOffPlate = lowFz > 0;
    const auto onPlate = [&](const Series& x) {
        Series c = x;
        for (std::size_t j = 0; j < c.size() && j < lowFzAt.size(); ++j)
            if (lowFzAt[j]) c[j] = std::nan("");
        return c;
    };
    std::size_t sat = 0;
    for (const Series* s : raw) sat += someOffPlate ? countSaturated(onPlate(*s)) : countSaturated(*s);
    if (sat) {  // (rare) where: the samples of any channel's runs
        std::vector<std::uint8_t> at(n, 0);
        for (const Series* s : raw) countSaturated(someOffPlate ? onPlate(*s) : *s, 5, &at);
        r.quality
            .add({"saturation", Severity::Warning, sat, firstTime(at),
                  coded(quality_text::kSaturation, {std::to_string(sat)})})
            .spans = spansOf(at, fs);
    }

    // ---- gaps: interpolate short ones, otherwise keep the longest valid stretch
    std::vector<Series*> chans = {&cop.ap, &cop.ml};
    if (!cop.tz.empty()) chans.push_back(&cop.tz);
    if (!grfAp.empty()) {
        chans.push_back(&grfAp);
        chans.push_back(&grfMl);
    }
    const auto maxGap = static_cast<std::size_t>(std::floor(opt.max_interpolated_gap_s * fs));
    if (auto filled = interpolateGaps(chans, cop.valid, maxGap))
        r.quality.add({"gap_interpolated", Severity::Info, filled, 0,
                       coded(quality_text::kGapInterpolated,
                             {std::to_string(filled), fmt(opt.max_interpolated_gap_s)})});
    auto [b, e] = longestValidRun(cop.valid);
    if (e - b < n) {
        if (e == b) {
            r.quality.add({"too_short", Severity::Error, n, 0, coded(quality_text::kNoValidSample)});
            nullSignal("cop", fs, opt, r.measures, coded(quality_text::kNoValidSampleLong));
            return r;
        }
        // The samples left out: before and after the stretch.
        auto& f =
            r.quality.add({"segment_analysed", Severity::Warning, n - (e - b), static_cast<double>(b) / fs,
                           coded(quality_text::kSegment,
                                 {fmt(static_cast<double>(b) / fs), fmt(static_cast<double>(e) / fs)})});
        if (b > 0) f.spans.push_back({0.0, static_cast<double>(b) / fs});
        if (e < n) f.spans.push_back({static_cast<double>(e) / fs, static_cast<double>(n) / fs});
    }
    // ---- trim
    const auto trim = static_cast<std::size_t>(std::llround(conv.trim_s * fs));
    if (trim > 0) {
        if (e - b <= 2 * trim + 2) {
            r.quality.add({"too_short", Severity::Error, n, 0, coded(quality_text::kNothingAfterTrim)});
            nullSignal("cop", fs, opt, r.measures, coded(quality_text::kTooShortForTrim, {fmt(conv.trim_s)}));
            return r;
        }
        b += trim;
        e -= trim;
    }
    r.start_time = static_cast<double>(b) / fs;
    const double analysedEnd = static_cast<double>(e) / fs;  // [s], on the recording's time axis
    const bool wholeRecording = b == 0 && e == n;
    if (b != 0 || e != n) {  // else the whole trial: nothing to copy
        for (Series* s : chans) *s = slice(*s, b, e);
        cop.fz = slice(cop.fz, b, e);
        cop.valid = sliceV(cop.valid, b, e);
    }
    // The origin of the position measures under --centre recording: the analysed stretch's mean
    // as recorded, before resampling and low-pass (the Quijoux et al. 2021 toolbox centres once).
    std::optional<Origin> origin;
    if (conv.centre == Centre::Recording) origin = Origin{dsp::mean(cop.ap), dsp::mean(cop.ml)};
    // ---- resample and pre-filter (a step the analysed stretch is too short for: every measure null)
    auto tooShortFor = [&](const Text& why) {
        r.quality.add({"too_short", Severity::Error, n, 0, why});
        nullSignal("cop", fs, opt, r.measures, why);
    };
    if (conv.resample_hz > 0 && conv.resample_method == ResampleMethod::Swarii) {
        // SWARII on the samples' times from the analysed stretch's start (i/fs: the recording is
        // uniform here, on its own grid if its stamps were not); every channel with the weights of
        // the COP's windows, and without the samples its purge dropped. At the recording's own
        // rate too: the windows and the purge change it (as the toolbox does).
        Series t(cop.ap.size());
        for (std::size_t i = 0; i < t.size(); ++i) t[i] = static_cast<double>(i) / fs;
        std::vector<const Series*> in(chans.begin(), chans.end());
        if (!cop.fz.empty()) in.push_back(&cop.fz);
        try {
            dsp::SwariiResult sw = dsp::swarii(t, in, conv.resample_hz);
            for (std::size_t k = 0; k < chans.size(); ++k) *chans[k] = std::move(sw.channels[k]);
            if (!cop.fz.empty()) cop.fz = std::move(sw.channels.back());
            r.start_time += sw.first_s;
            r.quality.add(
                {"resampled_swarii", Severity::Info, sw.artefacts, 0,
                 coded(quality_text::kSwarii, {fmt(conv.resample_hz), std::to_string(sw.artefacts),
                                               std::to_string(sw.empty_windows), fmt(sw.first_s, 4)})});
        } catch (const AnalysisError& ex) {
            tooShortFor(ex.text());
            return r;
        }
        cop.valid.assign(cop.ap.size(), 1);
        fs = conv.resample_hz;
    } else if (conv.resample_hz > 0 && conv.resample_hz != fs) {
        for (Series* s : chans) *s = dsp::resample(*s, fs, conv.resample_hz);
        if (!cop.fz.empty()) cop.fz = dsp::resample(cop.fz, fs, conv.resample_hz);
        cop.valid.assign(cop.ap.size(), 1);
        fs = conv.resample_hz;
    }
    if (conv.lowpass_hz > 0) {
        if (conv.lowpass_hz >= 0.45 * fs) {  // the trial's rate does not allow it: null, not a throw
            const Text why = coded(quality_text::kLowpassAboveRate, {fmt(conv.lowpass_hz), fmt(0.45 * fs)});
            r.quality.add({"lowpass_above_rate", Severity::Error, n, 0, why});
            nullSignal("cop", fs, opt, r.measures, why);
            return r;
        }
        try {
            for (Series* s : chans)
                *s = conv.lowpass_design == LowpassDesign::Scipy
                         ? dsp::scipyLowpass(*s, fs, conv.lowpass_hz, 4)
                         : dsp::zeroPhaseLowpass(*s, fs, conv.lowpass_hz);
        } catch (const AnalysisError& ex) {  // too few samples for scipy's padding
            tooShortFor(ex.text());
            return r;
        }
    }
    r.fs = fs;
    r.cop = std::move(cop);  // analysed from here on in the result (no copy)
    const std::size_t m = r.cop.ap.size();
    if (static_cast<double>(m) / fs < kMinTimeDomainSeconds)
        r.quality.add({"too_short", Severity::Warning, m, 0,
                       coded(quality_text::kShortAnalysed, {fmt(static_cast<double>(m) / fs)})});

    // ---- COP measures
    allMeasures(r.cop.ap, r.cop.ml, fs, opt, "cop", r.measures, origin);

    // ---- COM
    Text noCom;
    if (!height)
        noCom = coded(quality_text::kNoHeight);
    else {
        try {
            r.pendulum = pendulumParams(conv.anthropometry, *height, mass.value_or(70.0));
        } catch (const AnalysisError& ex) {
            noCom = ex.text();
        }
    }
    // IMU sway
    ImuSwayOptions imuOpt;
    if (rec.imu && rec.imu->size() > 0) {
        imuOpt.sensor_height_m = imuHeight(opt, rec, height);
        try {
            // The part of the trial the plate's analysis kept (longest valid stretch, trim): the
            // IMU's sway measures and the IMU COM from the same seconds, so that the COM lines up
            // with the COP and the trunk's stepping off is not in the ISway measures.
            // Placed by the time stamps where both streams carry them: an IMU started at another
            // moment than the plate is cut to the same seconds, and said.
            const double offset = imuStartOnPlate(rec);
            const bool shifted = std::abs(offset) >= 0.5 / rec.imu->fs;
            if (wholeRecording && !shifted) {
                r.imu = computeImuSway(*rec.imu, imuOpt);
                r.imu->start_s = r.start_time;
            } else {
                ImuWindow w = sliceImu(rec, offset, r.start_time, analysedEnd);
                r.imu = computeImuSway(w.imu, imuOpt);
                r.imu->start_s = r.start_time + w.lead_s;
            }
            if (shifted)
                r.quality.add({"imu_offset", Severity::Info, 0, std::max(0.0, offset),
                               coded(quality_text::kImuOffset, {fmt(offset, 4)})});
            const double analysed = analysedEnd - r.start_time;
            const double covered = static_cast<double>(r.imu->theta_ap.size()) / r.imu->fs;
            if (covered < analysed - 1.5 / rec.imu->fs) {
                const double from = std::max(r.start_time, r.imu->start_s), to = from + covered;
                auto& f =
                    r.quality.add({"imu_partial", Severity::Warning, 0, from,
                                   coded(quality_text::kImuPartial, {fmt(covered, 3), fmt(analysed, 3)})});
                if (from > r.start_time) f.spans.push_back({r.start_time, from});
                if (to < analysedEnd) f.spans.push_back({to, analysedEnd});
            }
            r.quality.add({"imu_tilt", Severity::Info, 0, 0,
                           coded(quality_text::kImuTilt, {fmt(r.imu->tilt_ap * 180 / std::numbers::pi, 3),
                                                          fmt(r.imu->tilt_ml * 180 / std::numbers::pi, 3)})});
        } catch (const AnalysisError& ex) {
            r.quality.add(
                {"imu_invalid", Severity::Warning, 0, 0, coded(quality_text::kImuInvalid, {ex.text()})});
        }
    }
    if (r.pendulum && m >= 3) {
        const auto& pp = *r.pendulum;
        std::vector<ComEstimate> all;
        const std::string want = toString(conv.com_method);
        // Every estimator when asked for (the default), else only the chosen one.
        auto needed = [&](const char* id) { return opt.all_com_methods || want == id; };
        // The force-based estimators integrate F/m (zero_point, twice) or add F/(m·k): a mean
        // horizontal force is an offset there (quiet stance has no mean horizontal acceleration),
        // removed first unless --force-offset none (science.md §4; Zatsiorsky & King 1998).
        const bool forceBased = !grfAp.empty() && mass && (needed("zero_point") || needed("instantaneous"));
        if (forceBased && conv.force_offset == ForceOffset::Mean) {
            const double oa = dsp::mean(grfAp), om = dsp::mean(grfMl);
            for (std::size_t i = 0; i < grfAp.size(); ++i) {
                grfAp[i] -= oa;
                grfMl[i] -= om;
            }
            r.quality.add({"force_offset", Severity::Info, 0, 0,
                           coded(quality_text::kForceOffset, {fmt(oa, 3), fmt(om, 3)})});
        }
        if (needed("ip_filter")) all.push_back(comIpFilter(r.cop.ap, r.cop.ml, fs, pp.k_ap(), pp.k_ml()));
        if (!grfAp.empty() && mass && needed("zero_point"))
            all.push_back(comZeroPoint(r.cop.ap, r.cop.ml, grfAp, grfMl, *mass, fs));
        if (!grfAp.empty() && mass && needed("instantaneous"))
            all.push_back(comInstantaneous(r.cop.ap, r.cop.ml, grfAp, grfMl, *mass, pp.k_ap(), pp.k_ml(), fs,
                                           std::min(1.0, 0.4 * fs)));
        const double corner = std::sqrt(pp.k_ap()) / (2.0 * std::numbers::pi);
        if (needed("lowpass")) all.push_back(comLowpass(r.cop.ap, r.cop.ml, fs, std::min(corner, 0.4 * fs)));
        if (r.imu && needed("imu"))
            all.push_back(comFromImu(r.imu->theta_ap, r.imu->theta_ml, r.imu->fs, pp.d_m, fs, m,
                                     dsp::mean(r.cop.ap), dsp::mean(r.cop.ml),
                                     r.imu->start_s - r.start_time));
        // Default method first.
        auto it =
            std::find_if(all.begin(), all.end(), [&](const ComEstimate& c) { return c.method == want; });
        if (it == all.end()) {
            noCom = coded(want == "imu" ? quality_text::kComNeedsImu : quality_text::kComNeedsForces, {want});
        } else {
            std::rotate(all.begin(), it, it + 1);
            r.com = std::move(all);
        }
    } else if (noCom.empty()) {
        noCom = coded(quality_text::kTooShort);
    }
    if (!r.com.empty()) {
        const auto& def = r.com.front();
        // On the recording's time axis: the analysed part starts at start_time (before resampling,
        // the COM has the analysed samples' rate; after it, fs is the new rate from start_time).
        auto& f =
            r.quality.add({"com_edges", Severity::Info, def.edgeCount(), r.start_time,
                           coded(quality_text::kComEdges, {std::to_string(def.edgeCount()), def.method})});
        f.spans = spansOf(def.edge, fs);
        for (auto& sp : f.spans) sp.start_s += r.start_time, sp.end_s += r.start_time;
        // A force-based estimate whose range is more than twice the COP's has drifted (the COM of
        // standing sways less than the COP): its measures are null with the reason, not numbers.
        double copRange[2];  // [m], ap and ml
        for (int a = 0; a < 2; ++a) {
            const auto [lo, hi] = dsp::extremes(a == 0 ? r.cop.ap : r.cop.ml);
            copRange[a] = hi - lo;
        }
        auto implausible = [&](const ComEstimate& c) -> Text {
            if (c.method != "zero_point" && c.method != "instantaneous") return {};
            for (int a = 0; a < 2; ++a) {
                const auto [lo, hi] = dsp::extremes(a == 0 ? c.ap : c.ml);
                if (!(hi - lo <= 2.0 * copRange[a] + 1e-3))
                    return coded(conv.force_offset == ForceOffset::None
                                     ? quality_text::kComImplausibleNoOffset
                                     : quality_text::kComImplausible,
                                 {c.method, std::string(a == 0 ? "ap" : "ml"), fmt((hi - lo) * 1e3, 6),
                                  fmt(copRange[a] * 1e3, 6)});
            }
            return {};
        };
        // The measures of one estimate under `signal`; returns why they are null ("" when computed).
        auto measuresOf = [&](const ComEstimate& c, const std::string& signal) {
            const Text why = implausible(c);
            if (why.empty()) {
                allMeasures(c.ap, c.ml, fs, opt, signal, r.measures, origin);
            } else {
                r.quality.add({"com_implausible", Severity::Warning, 0, 0, why});
                nullSignal(signal, fs, opt, r.measures, why);
            }
            return why;
        };
        if (const Text why = measuresOf(def, "com"); why.empty())
            equilibriumScore(def.ap, *height, "com", r.measures);
        else
            r.measures.null("com.equilibrium_score", why);
        if (opt.all_com_methods)
            for (std::size_t i = 1; i < r.com.size(); ++i) measuresOf(r.com[i], "com_" + r.com[i].method);
    } else {
        nullSignal("com", fs, opt, r.measures, noCom);
        r.measures.null("com.equilibrium_score", noCom);
    }
    if (r.imu) imuMeasures(*r.imu, imuOpt, conv, r.measures);
    limitsOfStability(rec, r);
    return r;
}

}  // namespace swaylab
