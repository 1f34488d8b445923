#include <QtTest>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <random>
#include <set>

#include "closed_forms.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/diffusion.h"
#include "swaylab/core/geometry.h"
#include "swaylab/core/measure_catalog.h"
#include "swaylab/core/measures.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;
using std::numbers::pi;

namespace {
double val(const MeasureSet& m, const char* id) {
    const Measure* x = m.find(id);
    if (!x || !x->value) qFatal("measure %s missing or null", id);
    return *x->value;
}
}  // namespace

class TestMeasures : public QObject {
    Q_OBJECT
  private slots:
    void circleOfKnownRadiusAndFrequency() {
        // COP on a circle of radius R at f0: resultant distance R, velocity 2πR·f0, range 2R,
        // mean frequency MVELO/(2π·MDIST) = f0.
        const double fs = 100, R = 0.01, f0 = 0.5;
        const std::size_t n = 6000;  // 60 s = 30 whole turns
        Series ap(n), ml(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) / fs;
            ap[i] = R * std::cos(2 * pi * f0 * t);
            ml[i] = R * std::sin(2 * pi * f0 * t);
        }
        MeasureSet m;
        Conventions c;
        timeDomainMeasures(ap, ml, fs, c, "cop", m);
        QVERIFY(std::abs(val(m, "cop.mean_distance") - R) < 1e-6 * R);
        const double chord = 2 * R * std::sin(pi * f0 / fs);  // exact polygon path per step
        QVERIFY(std::abs(val(m, "cop.path_length") - chord * (n - 1)) < 1e-9);
        QVERIFY(std::abs(val(m, "cop.mean_velocity") - chord * (n - 1) / (n / fs)) < 1e-9);
        QVERIFY(std::abs(val(m, "cop.range") - 2 * R) < 1e-6);
        QVERIFY(std::abs(val(m, "cop.mean_frequency") - f0) < 1e-3);
        // RMS per axis: R/√2 (ddof 1 changes it by a factor √(n/(n−1))).
        QVERIFY(std::abs(val(m, "cop.rms.ap") - R / std::sqrt(2.0) * std::sqrt(n / (n - 1.0))) < 1e-8);
        // Sway area per second: the circle's area swept f0 times per second.
        QVERIFY(std::abs(val(m, "cop.sway_area_rate") - pi * R * R * f0) / (pi * R * R * f0) < 1e-3);
    }
    void timeDomainSumsMatchPerSampleReference() {
        // Every length from 3 to 41 (odd and even: the two-sample loops' tails), random sway, against
        // the sums written out per sample (Prieto 1996 definitions, bds ddof conventions).
        std::mt19937 g(3);
        for (std::size_t n = 3; n <= 41; ++n) {
            Series ap(n), ml(n);
            for (std::size_t i = 0; i < n; ++i) {
                ap[i] = std::normal_distribution<double>(0.01, 0.004)(g);
                ml[i] = std::normal_distribution<double>(-0.02, 0.003)(g);
            }
            const double fs = static_cast<double>(n) / 4.0;  // 4 s: long enough for the measures
            const Conventions c;
            MeasureSet m;
            timeDomainMeasures(ap, ml, fs, c, "cop", m);
            const double N = static_cast<double>(n);
            const double ma = std::accumulate(ap.begin(), ap.end(), 0.0) / N;
            const double mm = std::accumulate(ml.begin(), ml.end(), 0.0) / N;
            double mdA = 0, mdM = 0, mdR = 0, ssA = 0, ssM = 0, pA = 0, pM = 0, pR = 0, sw = 0;
            for (std::size_t i = 0; i < n; ++i) {
                const double a = ap[i] - ma, b = ml[i] - mm;
                mdA += std::abs(a), mdM += std::abs(b), mdR += std::hypot(a, b);
                ssA += a * a, ssM += b * b;
                if (i + 1 < n) {
                    const double a1 = ap[i + 1] - ma, b1 = ml[i + 1] - mm;
                    pA += std::abs(a1 - a), pM += std::abs(b1 - b), pR += std::hypot(a1 - a, b1 - b);
                    sw += std::abs(a1 * b - a * b1);
                }
            }
            const double denom = N - c.moments_ddof;
            auto near = [&](const char* id, double expected) {
                const double v = val(m, id);
                if (!(std::abs(v - expected) <= 1e-12 * std::abs(expected)))
                    qFatal("n=%zu %s: %.17g, expected %.17g", n, id, v, expected);
            };
            near("cop.mean_distance.ap", mdA / N);
            near("cop.mean_distance.ml", mdM / N);
            near("cop.mean_distance", mdR / N);
            near("cop.rms.ap", std::sqrt(ssA / denom));
            near("cop.rms.ml", std::sqrt(ssM / denom));
            near("cop.rms", std::sqrt((ssA + ssM) / denom));
            near("cop.path_length.ap", pA);
            near("cop.path_length.ml", pM);
            near("cop.path_length", pR);
            near("cop.sway_area_rate", sw / (2.0 * N / fs));
        }
    }
    void spectralMeasuresOfAPureSine() {
        const double fs = 100, f0 = 1.0;
        Series ap(6000), ml(6000);
        for (std::size_t i = 0; i < ap.size(); ++i) {
            const double t = static_cast<double>(i) / fs;
            ap[i] = 0.005 * std::sin(2 * pi * f0 * t);
            ml[i] = 0.002 * std::sin(2 * pi * 2 * f0 * t);
        }
        MeasureSet m;
        spectralMeasures(ap, ml, fs, Conventions{}, "cop", m);
        QVERIFY(std::abs(val(m, "cop.mean_power_frequency.ap") - f0) < 0.01);
        QVERIFY(std::abs(val(m, "cop.mean_power_frequency.ml") - 2 * f0) < 0.02);
        QVERIFY(std::abs(val(m, "cop.centroid_frequency.ap") - f0) < 0.01);
        QVERIFY(std::abs(val(m, "cop.f50.ap") - f0) < 0.05);
        QVERIFY(val(m, "cop.frequency_dispersion.ap") < 0.1);
        QVERIFY(std::abs(val(m, "cop.total_power.ap") - 0.005 * 0.005 / 2) / (0.005 * 0.005 / 2) < 0.01);
    }
    void convexHullDiameterMatchesBruteForce() {
        std::mt19937 g(7);
        std::normal_distribution<double> d(0, 0.01);
        Series ap(700), ml(700);
        for (std::size_t i = 0; i < ap.size(); ++i) {
            ap[i] = d(g);
            ml[i] = 0.5 * d(g);
        }
        double brute = 0;
        for (std::size_t i = 0; i < ap.size(); ++i)
            for (std::size_t j = i + 1; j < ap.size(); ++j)
                brute = std::max(brute, std::hypot(ap[i] - ap[j], ml[i] - ml[j]));
        QVERIFY(std::abs(geometry::diameter(ap, ml) - brute) < 1e-15);
        // Every size from 1 to 60, quantised coordinates so that extremes tie, against the brute
        // force; a NaN anywhere gives NaN.
        for (std::size_t n = 1; n <= 60; ++n)
            for (int rep = 0; rep < 5; ++rep) {
                Series a(n), m(n);
                for (std::size_t i = 0; i < n; ++i) {
                    a[i] = static_cast<double>(g() % 9) * 0.25;
                    m[i] = static_cast<double>(g() % 7) * 0.5;
                }
                double b = 0;
                for (std::size_t i = 0; i < n; ++i)
                    for (std::size_t j = i + 1; j < n; ++j)
                        b = std::max(b, std::hypot(a[i] - a[j], m[i] - m[j]));
                QVERIFY2(std::abs(geometry::diameter(a, m) - b) < 1e-12, qPrintable(QString::number(n)));
                a[g() % n] = std::nan("");
                QVERIFY(std::isnan(geometry::diameter(a, m)));
            }
    }
    // Shapes whose octagon of extreme points has fewer than 8 corners (padded edges) or none.
    void diameterOfDegenerateShapes() {
        QCOMPARE(geometry::diameter({0.25}, {0.5}), 0.0);
        QCOMPARE(geometry::diameter({0, 3}, {0, 4}), 5.0);
        QCOMPARE(geometry::diameter({0, 1, 2, 3, 1.5}, {0, 1, 2, 3, 1.5}), std::sqrt(18.0));  // collinear
        // A square with points inside: the diagonal.
        Series ap = {0, 1, 1, 0}, ml = {0, 0, 1, 1};
        for (int i = 1; i < 50; ++i) {
            ap.push_back(0.02 * i);
            ml.push_back(0.5 + 0.01 * std::sin(i));
        }
        QCOMPARE(geometry::diameter(ap, ml), std::sqrt(2.0));
        // A triangle: its longest side.
        QCOMPARE(geometry::diameter({0, 4, 0, 1}, {0, 0, 3, 1}), 5.0);
    }
    void ellipseConventionsDifferAsPublished() {
        std::mt19937 g(3);
        std::normal_distribution<double> d(0, 0.004);
        Series ap(3000), ml(3000);
        for (std::size_t i = 0; i < ap.size(); ++i) {
            ap[i] = d(g);
            ml[i] = 0.6 * d(g);
        }
        Conventions c;
        MeasureSet pred, chi, conf;
        timeDomainMeasures(ap, ml, 100, c, "cop", pred);
        c.ellipse = EllipseKind::Chi2;
        timeDomainMeasures(ap, ml, 100, c, "cop", chi);
        c.ellipse = EllipseKind::Confidence;
        timeDomainMeasures(ap, ml, 100, c, "cop", conf);
        // Large n: the prediction factor 2·F(2,n−2)·(n²−1)/(n(n−2)) tends to χ²(2) = 5.991.
        const double r = val(pred, "cop.ellipse_area_95") / val(chi, "cop.ellipse_area_95");
        QVERIFY(std::abs(r - 1.0) < 0.003);
        // Prieto's confidence ellipse 2π·F·√det equals the χ² form up to F(2,n−2)·2/5.991.
        const double rc = val(conf, "cop.ellipse_area_95") / val(chi, "cop.ellipse_area_95");
        const double f95 = closed_form::f95TwoDf(2998);
        QVERIFY(std::abs(rc - 2.0 * f95 / 5.991464547107979) < 1e-9);
        // And the analytic area for the generating covariance: π·5.991·σ_ap·σ_ml.
        QVERIFY(std::abs(val(chi, "cop.ellipse_area_95") / (pi * 5.991464547107979 * 0.004 * 0.0024) - 1) <
                0.08);
    }
    void fQuantileMatchesTables() {
        // F(0.95; 2, 10) = 4.1028, F(0.95; 2, 30) = 3.3158 (standard tables).
        QVERIFY(std::abs(fQuantile2(0.95, 10) - 4.1028) < 1e-4);
        QVERIFY(std::abs(fQuantile2(0.95, 30) - 3.3158) < 1e-4);
    }
    void diffusionOfBrownianMotion() {
        // 1-D random walk with step variance s² per sample: MSD = s²·fs·Δt → D = s²·fs/2.
        std::mt19937 g(11);
        std::normal_distribution<double> d(0, 1e-4);
        const double fs = 100;
        Series x(60000), y(60000);
        for (std::size_t i = 1; i < x.size(); ++i) {
            x[i] = x[i - 1] + d(g);
            y[i] = y[i - 1] + d(g);
        }
        const Series msd = meanSquareDisplacement(x, 50);
        // Direct O(N·L) check of the FFT method at a few lags.
        for (std::size_t tau : {1u, 7u, 50u}) {
            const Series xm = dsp::demeaned(x);
            double s = 0;
            for (std::size_t i = 0; i + tau < x.size(); ++i)
                s += (xm[i + tau] - xm[i]) * (xm[i + tau] - xm[i]);
            QVERIFY(std::abs(msd[tau] - s / static_cast<double>(x.size() - tau)) < 1e-12 * (1 + s));
        }
        MeasureSet m;
        DiffusionOptions o;
        diffusionMeasures(x, y, fs, o, Conventions{}, "cop", m);
        const double D = 1e-8 * fs / 2;
        QVERIFY(std::abs(val(m, "cop.sda_short_diffusion.ap") / D - 1) < 0.1);
        QVERIFY(std::abs(val(m, "cop.sda_short_scaling.ap") - 0.5) < 0.05);
    }
    // NeuroCom-style ES = 100·(12.5° − (θmax − θmin))/12.5°, θ = atan((x − x̄)/(0.5527·H)) (science.md):
    // a COM sinusoid of amplitude A sways through 2·atan(A/h); NaN gives null with its reason.
    void equilibriumScoreOfAKnownSway() {
        const double H = 1.70, h = 0.5527 * H, A = 0.02;
        Series x(6000);
        for (std::size_t i = 0; i < x.size(); ++i)
            x[i] = 0.013 + A * std::sin(2 * std::numbers::pi * 0.25 * static_cast<double>(i) / 100.0 + 0.1);
        // The sampled extremes: the sine's peaks fall between samples by at most 0.1 rad of phase.
        double lo = 1e9, hi = -1e9;
        for (double v : x) lo = std::min(lo, v), hi = std::max(hi, v);
        const double m = std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
        const double expected =
            100.0 * (12.5 - (std::atan((hi - m) / h) - std::atan((lo - m) / h)) * 180.0 / std::numbers::pi) /
            12.5;
        MeasureSet out;
        swaylab::equilibriumScore(x, H, "com", out);
        QVERIFY(std::abs(val(out, "com.equilibrium_score") - expected) < 1e-9);
        const double closedForm = 100.0 * (12.5 - 2.0 * std::atan(A / h) * 180.0 / std::numbers::pi) / 12.5;
        QVERIFY2(std::abs(val(out, "com.equilibrium_score") - closedForm) < 1e-3,
                 qPrintable(QString::number(val(out, "com.equilibrium_score") - closedForm)));
        QVERIFY(std::abs(closedForm - 80.5) < 0.5);  // 2·atan(0.02/0.94) = 2.44°
        x[100] = std::nan("");
        MeasureSet bad;
        swaylab::equilibriumScore(x, H, "com", bad);
        QVERIFY(!bad.value("com.equilibrium_score"));
        QCOMPARE(bad.find("com.equilibrium_score")->reason.english(), std::string("non-finite COM"));
        swaylab::equilibriumScore(Series(2, 0.0), H, "short", bad);
        QVERIFY(!bad.value("short.equilibrium_score"));
    }
    // Every measure analyze gives is in the catalog, with the catalog's unit; every catalogued
    // measure of the sway and IMU families is given.
    void everyMeasureIsCatalogued() {
        SimulationParams p;
        p.duration_s = 30;
        const Recording rec = simulate(p);
        AnalysisOptions o;
        o.height_m = p.height_m;
        o.mass_kg = p.mass_kg;
        const TrialResult r = analyze(rec, o);
        std::set<std::string> names;
        for (const auto& [id, m] : r.measures.items()) {
            const MeasureInfo* info = measureInfo(id);
            QVERIFY2(info, id.c_str());
            QCOMPARE(m.unit, std::string(info->unit));
            names.insert(std::string(info->family == MeasureFamily::Imu ? "imu." : "") + info->name);
        }
        for (const MeasureInfo& m : measureCatalog())
            if (m.family != MeasureFamily::Los)
                QVERIFY2(names.count(std::string(m.family == MeasureFamily::Imu ? "imu." : "") + m.name),
                         m.name);
        const MeasureId los = parseMeasureId("los.forward_right.reaction_time");
        QCOMPARE(los.direction, std::string("forward_right"));
        QCOMPARE(los.name, std::string("reaction_time"));
        QCOMPARE(measureUnit("los.left.movement_velocity"), std::string("rad/s"));
        QCOMPARE(measureUnit("com_zero_point.sda_critical_time.ml"), std::string("s"));
        QVERIFY(!measureInfo("cop.no_such_measure"));
    }
    void rombergQuotient() {
        MeasureSet eo, ec;
        eo.set("cop.ellipse_area_95", 2.0e-4);
        ec.set("cop.ellipse_area_95", 3.0e-4);
        QCOMPARE(*swaylab::rombergQuotient(eo, ec, "cop.ellipse_area_95"), 1.5);
        QVERIFY(!swaylab::rombergQuotient(eo, ec, "cop.mean_velocity"));
    }
};

QTEST_APPLESS_MAIN(TestMeasures)
#include "tst_measures.moc"
