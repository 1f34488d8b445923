// Every COP time-domain, area, spectral and diffusion measure and every ISway measure checked for its
// value against an independent source: closed forms of analytic signals (a circle traced at constant
// speed, white noise, a sinusoidal trunk acceleration) and reference implementations written here
// with plain loops from the papers' definitions (Prieto et al. 1996, IEEE Trans Biomed Eng 43:956;
// Collins & De Luca 1993, Exp Brain Res 95:308; Mancini et al. 2012, J NeuroEng Rehabil 9:59;
// Hufschmidt et al. 1980). Nothing here calls core code but the function under test.
#include <Eigen/Eigenvalues>
#include <QtTest>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include "closed_forms.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/diffusion.h"
#include "swaylab/core/measures.h"
#include "swaylab/core/sway_dynamics.h"

using namespace swaylab;
using std::numbers::pi;

namespace {
constexpr double kZ95 = 1.6448536269514722;  // one-sided normal 95 % quantile (Prieto's z.05)

using closed_form::f95TwoDf;

// The 95 % prediction ellipse's area for n samples and covariance determinant det (Schubert &
// Kirchner 2014): π·F(0.95; 2, n−2)·2(n−1)(n+1)/(n(n−2))·√det.
double predictionEllipseArea(double n, double det) {
    return pi * f95TwoDf(n - 2) * 2 * (n - 1) * (n + 1) / (n * (n - 2)) * std::sqrt(det);
}

// Compares every value of `got` whose id starts with `prefix` with `want`; each such id must have
// a reference, and each reference a value.
void compareAll(const MeasureSet& got, const std::map<std::string, double>& want, const std::string& prefix,
                double relTol, const std::map<std::string, double>& tolOf = {}) {
    std::set<std::string> seen;
    for (const auto& [id, m] : got.items()) {
        if (id.rfind(prefix, 0) != 0) continue;
        const auto w = want.find(id);
        QVERIFY2(w != want.end(), ("no reference value for " + id).c_str());
        QVERIFY2(m.value, (id + " is null").c_str());
        const double rel = tolOf.count(id) ? tolOf.at(id) : relTol;
        const double tol = rel * std::max(std::abs(w->second), 1e-300);
        QVERIFY2(std::abs(*m.value - w->second) <= tol, qPrintable(QString("%1: %2, reference %3")
                                                                       .arg(QString::fromStdString(id))
                                                                       .arg(*m.value, 0, 'g', 12)
                                                                       .arg(w->second, 0, 'g', 12)));
        seen.insert(id);
    }
    for (const auto& [id, v] : want) QVERIFY2(seen.count(id), ("not computed: " + id).c_str());
}

// Prieto et al. (1996) time-domain and area measures, and Hufschmidt's sway area, with plain loops;
// the resultant range and the fractal dimension's diameter by comparing every pair of points.
std::map<std::string, double> timeAndAreaReference(const Series& apIn, const Series& mlIn, double fs,
                                                   const Conventions& c) {
    const std::size_t n = apIn.size();
    const double N = static_cast<double>(n);
    double ma = 0, mm = 0;
    for (std::size_t i = 0; i < n; ++i) ma += apIn[i] / N, mm += mlIn[i] / N;
    Series ap(n), ml(n);
    for (std::size_t i = 0; i < n; ++i) ap[i] = apIn[i] - ma, ml[i] = mlIn[i] - mm;
    double mdA = 0, mdM = 0, mdR = 0, ssA = 0, ssM = 0, ssR = 0, sAM = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double r = std::hypot(ap[i], ml[i]);
        mdA += std::abs(ap[i]) / N, mdM += std::abs(ml[i]) / N, mdR += r / N;
        ssA += ap[i] * ap[i], ssM += ml[i] * ml[i], ssR += r * r, sAM += ap[i] * ml[i];
    }
    double pA = 0, pM = 0, pR = 0, sway = 0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        pA += std::abs(ap[i + 1] - ap[i]);
        pM += std::abs(ml[i + 1] - ml[i]);
        pR += std::hypot(ap[i + 1] - ap[i], ml[i + 1] - ml[i]);
        sway += std::abs(ap[i + 1] * ml[i] - ap[i] * ml[i + 1]);
    }
    double diam = 0;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j)
            diam = std::max(diam, std::hypot(ap[i] - ap[j], ml[i] - ml[j]));
    auto range = [](const Series& x) {
        double lo = x[0], hi = x[0];
        for (double v : x) lo = std::min(lo, v), hi = std::max(hi, v);
        return hi - lo;
    };
    const double d = N - c.moments_ddof, T = (N - c.velocity_divisor_ddof) / fs;
    const double Tf =
        (N - (c.mean_frequency_ddof < 0 ? c.velocity_divisor_ddof : c.mean_frequency_ddof)) / fs;
    std::map<std::string, double> w;
    w["cop.mean_position.ap"] = ma, w["cop.mean_position.ml"] = mm;
    w["cop.mean_distance.ap"] = mdA, w["cop.mean_distance.ml"] = mdM, w["cop.mean_distance"] = mdR;
    double farA = 0, farM = 0, farR = 0;
    for (std::size_t i = 0; i < n; ++i)
        farA = std::max(farA, std::abs(ap[i])), farM = std::max(farM, std::abs(ml[i])),
        farR = std::max(farR, std::hypot(ap[i], ml[i]));
    w["cop.max_distance.ap"] = farA, w["cop.max_distance.ml"] = farM, w["cop.max_distance"] = farR;
    w["cop.rms.ap"] = std::sqrt(ssA / d), w["cop.rms.ml"] = std::sqrt(ssM / d),
    w["cop.rms"] = std::sqrt(ssR / d);
    w["cop.range.ap"] = range(ap), w["cop.range.ml"] = range(ml), w["cop.range"] = diam;
    w["cop.path_length.ap"] = pA, w["cop.path_length.ml"] = pM, w["cop.path_length"] = pR;
    w["cop.mean_velocity.ap"] = pA / T, w["cop.mean_velocity.ml"] = pM / T, w["cop.mean_velocity"] = pR / T;
    // MFREQ = MVELO/(2π·MDIST) resultant, MVELO/(4√2·MDIST) per axis (MVELO with its own divisor).
    w["cop.mean_frequency.ap"] = pA / Tf / (4 * std::sqrt(2.0) * mdA);
    w["cop.mean_frequency.ml"] = pM / Tf / (4 * std::sqrt(2.0) * mdM);
    w["cop.mean_frequency"] = pR / Tf / (2 * pi * mdR);
    // The shape (Quijoux et al. 2021): range ratio, planar deviation, the sway direction
    // coefficient, and the principal axis' angle from ap by an eigen-decomposition.
    w["cop.range_ratio"] = range(ml) / range(ap);
    w["cop.planar_deviation"] = std::sqrt(ssA / d + ssM / d);
    w["cop.sway_direction_coefficient"] = (sAM / d) / std::sqrt((ssA / d) * (ssM / d));
    Eigen::Matrix2d cov;
    cov << ssM, sAM, sAM, ssA;  // (ml, ap)
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
    const Eigen::Vector2d major = eig.eigenvectors().col(1);  // the larger eigenvalue's
    w["cop.sway_direction_angle"] = std::acos(std::abs(major(1)) / major.norm());
    // The 95 % prediction ellipse (Schubert & Kirchner 2014) of the bds preset.
    const double det = (ssA / d) * (ssM / d) - (sAM / d) * (sAM / d);
    const double area = predictionEllipseArea(N, det);
    w["cop.ellipse_area_95"] = area;
    // 95 % confidence circle: π·(MDIST + z.05·sRD)², sRD² = RDIST² − MDIST².
    w["cop.circle_area_95"] = pi * std::pow(mdR + kZ95 * std::sqrt(ssR / d - mdR * mdR), 2);
    w["cop.sway_area_rate"] = sway / (2 * (N - c.area_rate_ddof) / fs);
    w["cop.length_over_area"] = pR / area;
    // Fractal dimension by the curve length (Katz 1988; Prieto 1996): log N / log(N·d/path), N steps
    // and d the diameter; or N samples and d the diameter of a circle of the ellipse's area.
    w["cop.fractal_dimension"] = c.fractal_dimension == FractalDimension::Diameter
                                     ? std::log(N - 1) / std::log((N - 1) * diam / pR)
                                     : std::log(N) / std::log(N * std::sqrt(4 * area / pi) / pR);
    return w;
}

// Mean square displacement by its definition, and a least-squares line, in plain loops.
Series msdByDefinition(const Series& x, std::size_t maxLag) {
    Series m(maxLag + 1, 0.0);
    for (std::size_t tau = 1; tau <= maxLag; ++tau) {
        double s = 0;
        for (std::size_t i = 0; i + tau < x.size(); ++i) s += (x[i + tau] - x[i]) * (x[i + tau] - x[i]);
        m[tau] = s / static_cast<double>(x.size() - tau);
    }
    return m;
}
std::pair<double, double> line(const Series& x, const Series& y) {  // slope, intercept
    const double n = static_cast<double>(x.size());
    double sx = 0, sy = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sx += x[i] / n, sy += y[i] / n;
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        sxy += (x[i] - sx) * (y[i] - sy), sxx += (x[i] - sx) * (x[i] - sx);
    return {sxy / sxx, sy - sxy / sxx * sx};
}
}  // namespace

class TestReferenceValues : public QObject {
    Q_OBJECT
  private slots:
    // A COP that traces a circle of radius R at f0: closed forms of the area measures.
    void circleTracedAtConstantSpeed() {
        const double fs = 100, f0 = 0.5, R = 0.01, T = 30;
        const std::size_t n = static_cast<std::size_t>(T * fs);
        Series ap(n), ml(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double ph = 2 * pi * f0 * static_cast<double>(i) / fs;
            ap[i] = R * std::cos(ph) + 0.003, ml[i] = R * std::sin(ph) - 0.02;  // off centre: demeaned
        }
        const Conventions c = Conventions::preset_bds();
        MeasureSet m;
        timeDomainMeasures(ap, ml, fs, c, "cop", m);
        const double N = static_cast<double>(n), step = 2 * pi * f0 / fs;
        const double chord = 2 * R * std::sin(step / 2);
        // Every point is R from the centre: MDIST = R; RDIST² = N·R²/(N − ddof).
        const double srd = R * std::sqrt(N / (N - c.moments_ddof) - 1);
        // (RDIST² − MDIST² cancels to rounding: 1e-6)
        QVERIFY(std::abs(*m.value("cop.circle_area_95") / (pi * std::pow(R + kZ95 * srd, 2)) - 1) < 1e-6);
        QVERIFY(std::abs(*m.value("cop.mean_distance") / R - 1) < 1e-12);
        QVERIFY(std::abs(*m.value("cop.range") / (2 * R) - 1) < 1e-12);  // antipodal samples exist
        QVERIFY(std::abs(*m.value("cop.path_length") / ((N - 1) * chord) - 1) < 1e-12);
        // Each step sweeps a triangle of area R²·sin(step)/2.
        QVERIFY(std::abs(*m.value("cop.sway_area_rate") / ((N - 1) * R * R * std::sin(step) / (2 * T)) - 1) <
                1e-12);
        // log N / log(N·2R/path) with path = N·chord: log N / log(1/sin(step/2)).
        QVERIFY(std::abs(*m.value("cop.fractal_dimension") /
                             (std::log(N - 1) / std::log(1 / std::sin(step / 2))) -
                         1) < 1e-12);
        // Per axis: a sinusoid of amplitude R; its mean |x| is 2R/π over whole cycles.
        QVERIFY(std::abs(*m.value("cop.mean_distance.ap") / (2 * R / pi) - 1) < 1e-3);
    }
    // A random COP: every time-domain and area measure equals the reference written here.
    void timeAndAreaMeasuresEqualTheDefinitions() {
        std::mt19937 g(7);
        std::normal_distribution<double> e(0, 1e-4);
        const double fs = 100;
        Series ap(3000), ml(3000);
        double a = 0, b = 0;
        for (std::size_t i = 0; i < ap.size(); ++i) {
            a = 0.995 * a + e(g), b = 0.99 * b + e(g) + 0.3 * e(g);
            ap[i] = a + 0.01, ml[i] = b - 0.4 * a;
        }
        for (const char* preset : {"bds", "prieto1996", "quijoux2021"}) {
            const Conventions c = Conventions::fromPreset(preset);
            MeasureSet m;
            timeDomainMeasures(ap, ml, fs, c, "cop", m);
            auto want = timeAndAreaReference(ap, ml, fs, c);
            if (c.ellipse == EllipseKind::Confidence) {  // Prieto's confidence ellipse: 2π·F·√det
                double sA = 0, sM = 0, sX = 0, mA = 0, mM = 0;
                const double N = static_cast<double>(ap.size()), d = N - c.moments_ddof;
                for (std::size_t i = 0; i < ap.size(); ++i) mA += ap[i] / N, mM += ml[i] / N;
                for (std::size_t i = 0; i < ap.size(); ++i)
                    sA += (ap[i] - mA) * (ap[i] - mA), sM += (ml[i] - mM) * (ml[i] - mM),
                        sX += (ap[i] - mA) * (ml[i] - mM);
                want["cop.ellipse_area_95"] =
                    2 * pi * f95TwoDf(N - 2) * std::sqrt(sA / d * sM / d - sX / d * sX / d);
                want["cop.length_over_area"] = want["cop.path_length"] / want["cop.ellipse_area_95"];
            }
            compareAll(m, want, "cop.", 1e-9);
        }
    }
    // Sinusoids (ap 0.5 Hz, ml 0.25 Hz, whole cycles, extremes on samples): the 5-point cubic
    // Savitzky–Golay velocity is Aω·g cos ωt with g = (8 sin ωΔ − sin 2ωΔ)/(6ωΔ); it changes sign
    // twice a cycle, at half-samples; its peaks between crossings are Aω·g; the phase plane
    // parameter √(σx² + σv²) with σx² = A²N/(2(N − ddof)) and σv² the same of Aω·g.
    void velocityMeasuresOfSinusoids() {
        const double fs = 100, T = 60, A = 0.01, B = 0.004;
        const std::size_t n = static_cast<std::size_t>(T * fs);
        const double f[2] = {0.5, 0.25}, amp[2] = {A, B};
        Series ap(n), ml(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / fs;
            ap[i] = A * std::sin(2 * pi * f[0] * t) + 0.02;
            ml[i] = B * std::sin(2 * pi * f[1] * t) - 0.01;
        }
        for (const char* preset : {"bds", "quijoux2021"}) {
            const Conventions c = Conventions::fromPreset(preset);
            MeasureSet m;
            velocityMeasures(ap, ml, fs, c, "cop", m);
            const double N = static_cast<double>(n);
            for (int k = 0; k < 2; ++k) {
                const std::string ax = k == 0 ? ".ap" : ".ml";
                const double w = 2 * pi * f[k], wd = w / fs;
                const double g = (8 * std::sin(wd) - std::sin(2 * wd)) / (6 * wd);
                const double peak = amp[k] * w * g;
                QCOMPARE(*m.value("cop.velocity_zero_crossings" + ax), 2 * f[k] * T);
                for (const char* id :
                     {"cop.peak_velocity_positive", "cop.peak_velocity_negative", "cop.peak_velocity"})
                    QVERIFY2(std::abs(*m.value(id + ax) / peak - 1) < 1e-9,
                             qPrintable(QString("%1%2: %3 vs %4")
                                            .arg(id)
                                            .arg(QString::fromStdString(ax))
                                            .arg(*m.value(id + ax))
                                            .arg(peak)));
                const double s = N / (2 * (N - c.moments_ddof));
                const double want = std::sqrt(amp[k] * amp[k] * s + peak * peak * s);
                QVERIFY2(std::abs(*m.value("cop.phase_plane_parameter" + ax) / want - 1) < 1e-6,
                         qPrintable(QString("phase plane%1: %2 vs %3")
                                        .arg(QString::fromStdString(ax))
                                        .arg(*m.value("cop.phase_plane_parameter" + ax))
                                        .arg(want)));
            }
        }
    }
    // A path that dwells 1 s at points 1 cm apart and moves between them at 10 cm/s: within a
    // radius of 3.5 mm each dwelling sample sees its 100 dwelling samples and 3 moving ones on each
    // side, 105 intervals: a sway density of 1.05 s on the plateaus, whose low-passed peaks come
    // within a few per cent of it (the 2.5-Hz filter's ripple); twice the radius sees more.
    void swayDensityOfADwellingPath() {
        const double fs = 100;
        Series ap, ml;
        for (int stop = 0; stop < 30; ++stop) {
            for (int i = 0; i < 100; ++i) ap.push_back(0.01 * stop), ml.push_back(0.0);
            for (int i = 1; i <= 10; ++i) ap.push_back(0.01 * stop + 0.001 * i), ml.push_back(0.0);
        }
        Conventions c;
        c.sway_density_radius_m = 0.0035;
        MeasureSet m;
        swayDensityMeasures(ap, ml, fs, c, "cop", m);
        const double peak = *m.value("cop.sway_density_mean_peak");
        QVERIFY2(peak > 0.95 && peak < 1.12, qPrintable(QString::number(peak)));
        c.sway_density_radius_m = 0.0065;  // 6 moving samples a side: 1.11 s
        MeasureSet wide;
        swayDensityMeasures(ap, ml, fs, c, "cop", wide);
        QVERIFY(*wide.value("cop.sway_density_mean_peak") > peak + 0.03);
        QCOMPARE(m.find("cop.sway_density_mean_peak")->unit, std::string("s"));
    }
    // White noise has a flat spectrum: in the band [lo, hi] the closed forms of F50, F95, the
    // centroid, the dispersion and the total power (one-sided PSD 2σ²/fs) follow. 20 min at 100 Hz.
    void whiteNoiseSpectrumHasItsClosedForms() {
        const double fs = 100, sigma = 1e-3;
        std::mt19937 g(3);
        std::normal_distribution<double> e(0, sigma);
        Series ap(120000), ml(120000);
        for (std::size_t i = 0; i < ap.size(); ++i) ap[i] = e(g), ml[i] = e(g);
        const Conventions c = Conventions::preset_bds();
        MeasureSet m;
        spectralMeasures(ap, ml, fs, c, "cop", m);
        const double lo = c.band_min_hz, hi = c.band_max_hz > 0 ? std::min(c.band_max_hz, fs / 2) : fs / 2;
        const double mu1 = (lo + hi) / 2, mu2 = (hi * hi + hi * lo + lo * lo) / 3;
        for (const char* ax : {"ap", "ml"}) {
            const std::string a = std::string(".") + ax;
            auto near = [&](const char* id, double want, double rel) {
                const double v = *m.value(std::string("cop.") + id + a);
                QVERIFY2(std::abs(v - want) <= rel * want, qPrintable(QString("%1%2: %3, closed form %4")
                                                                          .arg(id)
                                                                          .arg(QString::fromStdString(a))
                                                                          .arg(v)
                                                                          .arg(want)));
            };
            near("f50", (lo + hi) / 2, 0.01);
            near("f95", lo + 0.95 * (hi - lo), 0.01);
            near("centroid_frequency", std::sqrt(mu2), 0.01);
            near("mean_power_frequency", mu1, 0.01);
            near("frequency_dispersion", std::sqrt(1 - mu1 * mu1 / mu2), 0.02);
            near("total_power", 2 * sigma * sigma / fs * (hi - lo), 0.02);
        }
        QVERIFY(std::abs(*m.value("cop.mean_power_frequency") - mu1) < 0.01 * mu1);
        // The sub-bands of Quijoux et al. (2021): the flat PSD 2σ²/fs over (0, 0.5], (0.5, 2] and
        // (2, 50] Hz, and the quotient (2, 5] over (0, 2] = 3/2. 10-s Welch segments (0.1 Hz bins,
        // ~240 segments): about 3.5 % scatter in the 5 bins below 0.5 Hz, 10 % allowed (3σ); 5 %
        // for the wider bands. The three bands partition the band from 0.05 Hz (all but the DC
        // bin, which no sub-band holds): their sum is its total.
        Conventions sub = c;
        sub.welch_segment_s = 10;
        sub.band_min_hz = 0.05;
        sub.integration = SpectralIntegration::Sum;
        MeasureSet b;
        spectralMeasures(ap, ml, fs, sub, "cop", b);
        const double psd = 2 * sigma * sigma / fs;
        for (const char* ax : {".ap", ".ml"}) {
            auto rel = [&](const char* id, double want) {
                return std::abs(*b.value(std::string("cop.") + id + ax) / want - 1);
            };
            QVERIFY(rel("energy_below_05", psd * 0.5) < 0.10);
            QVERIFY(rel("energy_05_2", psd * 1.5) < 0.05);
            QVERIFY(rel("energy_above_2", psd * 48) < 0.05);
            QVERIFY(rel("frequency_quotient", 1.5) < 0.05);
            const double parts = *b.value(std::string("cop.energy_below_05") + ax) +
                                 *b.value(std::string("cop.energy_05_2") + ax) +
                                 *b.value(std::string("cop.energy_above_2") + ax);
            QVERIFY(std::abs(parts / *b.value(std::string("cop.total_power") + ax) - 1) < 1e-12);
            QCOMPARE(b.find(std::string("cop.energy_05_2") + ax)->unit, std::string("m^2"));
        }
        // Summed without the bin width (the toolbox's total power): the same divided by Δf, in m²/Hz.
        sub.integration = SpectralIntegration::Bins;
        MeasureSet bins;
        spectralMeasures(ap, ml, fs, sub, "cop", bins);
        QVERIFY(std::abs(*bins.value("cop.total_power.ap") * 0.1 / *b.value("cop.total_power.ap") - 1) <
                1e-12);
        QCOMPARE(bins.find("cop.total_power.ap")->unit, std::string("m^2/Hz"));
        QCOMPARE(bins.find("cop.energy_above_2.ml")->unit, std::string("m^2/Hz"));
    }
    // The stabilogram diffusion measures equal the MSD by its definition and least-squares lines in
    // the short (0, 0.5] s and long [2, 10] s regions, the critical point where the lines cross
    // (Collins & De Luca 1993), the scaling exponents half the log–log slopes (1994).
    void diffusionMeasuresEqualTheDefinitions() {
        std::mt19937 g(5);
        std::normal_distribution<double> e(0, 1e-4);
        const double fs = 50;
        Series ap(3000), ml(3000);  // 60 s: an Ornstein–Uhlenbeck-like sway, persistent then bounded
        double a = 0, b = 0;
        for (std::size_t i = 0; i < ap.size(); ++i) {
            a = 0.99 * a + e(g), b = 0.98 * b + e(g);
            ap[i] = a, ml[i] = b;
        }
        const DiffusionOptions o;
        MeasureSet m;
        diffusionMeasures(ap, ml, fs, o, Conventions{}, "cop", m);
        std::map<std::string, double> want;
        for (int k = 0; k < 2; ++k) {
            const Series& x = k == 0 ? ap : ml;
            const std::string ax = k == 0 ? ".ap" : ".ml";
            const auto maxLag = static_cast<std::size_t>(std::llround(o.long_max_s * fs));
            const Series msd = msdByDefinition(x, maxLag);
            Series ts, ys, tl, yl, lts, lys, ltl, lyl;
            for (std::size_t tau = 1; tau <= maxLag; ++tau) {
                const double t = static_cast<double>(tau) / fs;
                if (t <= o.short_max_s + 1e-12)
                    ts.push_back(t), ys.push_back(msd[tau]), lts.push_back(std::log(t)),
                        lys.push_back(std::log(msd[tau]));
                else if (t >= o.long_min_s - 1e-12)
                    tl.push_back(t), yl.push_back(msd[tau]), ltl.push_back(std::log(t)),
                        lyl.push_back(std::log(msd[tau]));
            }
            const auto [ss, si] = line(ts, ys);
            const auto [ls, li] = line(tl, yl);
            want["cop.sda_short_diffusion" + ax] = ss / 2;  // <Δx²> = 2DΔt
            want["cop.sda_long_diffusion" + ax] = ls / 2;
            const double tc = (li - si) / (ss - ls);
            want["cop.sda_critical_time" + ax] = tc;
            want["cop.sda_critical_msd" + ax] = si + ss * tc;
            want["cop.sda_short_scaling" + ax] = line(lts, lys).first / 2;  // <Δx²> ∝ Δt^(2H)
            want["cop.sda_long_scaling" + ax] = line(ltl, lyl).first / 2;
        }
        compareAll(m, want, "cop.", 1e-9);
    }
    // A trunk IMU swaying sinusoidally (ap: A·sin 2πf0t, ml: B·sin 2πf1t, f1 = 2f0; gravity on v, no
    // tilt) gives every ISway measure in closed form (Mancini et al. 2012), and the sway angle from
    // the pendulum model a = h·θ̈ − g·θ: |θ| = A/(g + h·ω²). The 3.5-Hz low-pass passes 0.5 and 1 Hz
    // with a gain taken into account here. Both axes start and end at a zero crossing: at an extreme, the
    // edge transient of the angle's filter (odd-reflection padding) doubles the angle in the first and last
    // second.
    void iswayMeasuresOfASinusoidalSway() {
        const double fs = 100, f0 = 0.5, A = 0.05, B = 0.03, T = 60, h = 1.0;
        const std::size_t n = static_cast<std::size_t>(T * fs);
        const double fr[2] = {f0, 2 * f0}, amp[2] = {A, B};
        Recording rec;
        ImuData d;
        d.fs = fs;
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / fs;
            d.acc_ap.push_back(A * std::sin(2 * pi * fr[0] * t));
            d.acc_ml.push_back(B * std::sin(2 * pi * fr[1] * t));
            d.acc_v.push_back(kGravity);
        }
        rec.imu = d;
        AnalysisOptions o;
        o.imu_height_m = h;
        const TrialResult r = analyze(rec, o);
        const Conventions c = Conventions::preset_bds();
        const double N = static_cast<double>(n), dd = N - c.moments_ddof;
        // Welch (periodic Hann, segments of whole cycles): a line's power in bins k − 1, k, k + 1 as
        // 1/6, 2/3, 1/6, so the centroid is √(f² + df²/3); F95 interpolated on the cumulative power,
        // by bin sums (1/6, 5/6, 1) 0.7 of a bin above f, by trapezoids (1/12, 1/2, 11/12, 1) 1.4.
        const double df = fs / (N / 2), up = c.integration == SpectralIntegration::Sum ? 0.7 : 1.4;
        std::map<std::string, double> want;
        double gain[2];
        for (int k = 0; k < 2; ++k) {
            const std::string ax = k == 0 ? ".ap" : ".ml";
            const double f = fr[k], w = 2 * pi * f, step = w / fs, cycles = f * T;
            // The ISway low-pass: a 2nd-order Butterworth run forward and back, designed at
            // fc/(√2 − 1)^(1/4) for an effective 3.5 Hz (Winter 2009 §3.4.4.3): gain 1/(1 + (f/fd)⁴).
            const double fd = 3.5 / std::pow(std::sqrt(2.0) - 1, 0.25);
            const double a = amp[k] / (1 + std::pow(f / fd, 4));
            gain[k] = a / amp[k];
            want["imu.acc_rms" + ax] = a / std::sqrt(2.0) * std::sqrt(N / dd);  // mean 0 over whole cycles
            // Path Σ|Δa| over N − 1 steps: 4a a cycle (the peaks are samples), less the missing
            // last step from a·sin(−step) back to 0.
            const double path = 4 * a * cycles - a * std::sin(step);
            want["imu.path_length" + ax] = path;
            want["imu.mean_velocity" + ax] = path / T;
            // Jerk ½·mean((da/dt)²): Δa_i = 2a·sin(step/2)·cos(step·(i + ½)), whose squares sum to
            // N·2a²·sin²(step/2) over whole cycles; the missing last step's square taken off.
            const double s2 = 4 * a * a * std::pow(std::sin(step / 2), 2);
            const double sum = N * s2 / 2 - s2 * std::pow(std::cos(step * (N - 0.5)), 2);
            want["imu.jerk" + ax] = 0.5 * sum * fs / T;
            want["imu.centroid_frequency" + ax] = std::sqrt(f * f + df * df / 3);
            want["imu.f95" + ax] = f + up * df;
            const double th = amp[k] / (kGravity + h * w * w);  // from the unfiltered acceleration
            want["imu.sway_angle_rms" + ax] = th / std::sqrt(2.0) * std::sqrt(N / dd);
            want["imu.sway_angle_range" + ax] = 2 * th;
        }
        // The prediction ellipse of two uncorrelated sinusoids: covariance diag(A²/2, B²/2).
        const double det =
            (A * A * gain[0] * gain[0] * N / 2 / dd) * (B * B * gain[1] * gain[1] * N / 2 / dd);
        want["imu.ellipse_area_95"] = predictionEllipseArea(N, det);
        // The range is the extremes, which the angle filter's edge transients raise (0.4 % at 0.5 Hz,
        // 6 % at 1 Hz here): 10 % allowed, which a half or double range still fails.
        compareAll(r.measures, want, "imu.", 3e-3,
                   {{"imu.sway_angle_range.ap", 0.1}, {"imu.sway_angle_range.ml", 0.1}});
    }
};

QTEST_APPLESS_MAIN(TestReferenceValues)
#include "tst_reference_values.moc"
