#include <QtTest>
#include <cmath>
#include <set>

#include "swaylab/core/analysis.h"
#include "swaylab/core/measure_catalog.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;

namespace {
// The measures (signal cop or imu, name without the axis, e.g. "cop.rms") whose value, unit or
// null-ness differ between two results, beyond a relative 1e-13 (rounding).
std::set<std::string> changedMeasures(const TrialResult& a, const TrialResult& b) {
    std::set<std::string> out;
    for (const auto& [id, m] : a.measures.items()) {
        if (id.rfind("cop.", 0) != 0 && id.rfind("imu.", 0) != 0) continue;
        const Measure* n = b.measures.find(id);
        const MeasureId parts = parseMeasureId(id);
        const std::string name = parts.signal + "." + parts.name;
        if (!n || m.unit != n->unit || m.value.has_value() != n->value.has_value()) {
            out.insert(name);
            continue;
        }
        if (m.value && std::abs(*m.value - *n->value) > 1e-13 * std::max(std::abs(*m.value), 1e-300))
            out.insert(name);
    }
    return out;
}

QString joined(const std::set<std::string>& s) {
    QStringList l;
    for (const auto& x : s) l << QString::fromStdString(x);
    return l.join(", ");
}
}  // namespace

class TestConventions : public QObject {
    Q_OBJECT
  private slots:
    void everyOptionParsesAndIsRecorded() {
        Conventions c;
        c.set("ellipse", "confidence");
        c.set("velocity-divisor", "n-1");
        c.set("welch-segment", "20");
        c.set("welch-nfft", "4096");
        c.set("band", "0.15:5");
        c.set("spectral-integration", "sum");
        c.set("detrend", "linear");
        c.set("com-method", "zero_point");
        c.set("anthropometry", "winter");
        c.set("force-offset", "none");
        const auto d = c.describe();
        auto get = [&](const char* k) {
            for (const auto& [n, v] : d)
                if (n == k) return v;
            return std::string("?");
        };
        QCOMPARE(get("ellipse"), std::string("confidence"));
        QCOMPARE(get("velocity_divisor"), std::string("n-1"));
        QCOMPARE(get("band"), std::string("0.15:5"));
        QCOMPARE(get("com_method"), std::string("zero_point"));
        QCOMPARE(get("anthropometry"), std::string("winter"));
        QCOMPARE(get("welch_nfft"), std::string("4096"));
        QCOMPARE(get("force_offset"), std::string("none"));
        QCOMPARE(std::string(toString(Conventions().force_offset)), std::string("mean"));  // the default
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("force-offset", "median"));
    }
    void badValuesNameTheOption() {
        Conventions c;
        try {
            c.set("ellipse", "oval");
            QFAIL("no exception");
        } catch (const AnalysisError& e) {
            QVERIFY(std::string(e.what()).find("--ellipse") != std::string::npos);
            QVERIFY(std::string(e.what()).find("prediction|confidence|chi2") != std::string::npos);
        }
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("band", "5:1"));
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("welch-overlap", "1.5"));
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("nonsense", "1"));
        try {
            c.set("sda-regions", "best");
            QFAIL("no exception");
        } catch (const AnalysisError& e) {
            QCOMPARE(std::string(e.what()),
                     std::string("--sda-regions: expected fixed|least-rmse, got 'best'"));
        }
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("sway-density-radius", "3"));  // metres: 3 m
        QVERIFY_THROWS_EXCEPTION(AnalysisError, c.set("mean-frequency-divisor", "n-2"));
    }
    void presetsChangeResultsAndRefuseComparison() {
        SimulationParams p;
        p.duration_s = 30;
        p.imu = false;
        const Recording rec = simulate(p);
        AnalysisOptions a, b;
        b.conventions = Conventions::fromPreset("prieto1996");
        const TrialResult ra = analyze(rec, a), rb = analyze(rec, b);
        QVERIFY(*ra.measures.value("cop.ellipse_area_95") != *rb.measures.value("cop.ellipse_area_95"));
        QVERIFY(!ra.conventions.sameMeasureConventions(rb.conventions));
        QVERIFY(ra.conventions.sameMeasureConventions(Conventions::preset_bds()));
    }
    // Each option added for the Quijoux et al. (2021) toolbox changes the measures its definition
    // names, and no other (COP and IMU measures of a simulated 60-s trial; docs/conventions.md).
    void eachToolboxOptionChangesExactlyItsMeasures() {
        SimulationParams p;
        p.duration_s = 60;
        const Recording rec = simulate(p);
        struct Case {
            std::vector<std::pair<std::string, std::string>> both, option;
            std::set<std::string> expected;
        };
        const std::set<std::string> none;
        const std::set<std::string> sda = {"cop.sda_short_diffusion", "cop.sda_long_diffusion",
                                           "cop.sda_critical_time",   "cop.sda_critical_msd",
                                           "cop.sda_short_scaling",   "cop.sda_long_scaling"};
        // Taken from the origin: the measures of position about it (and the mean frequency, from
        // the mean distance); not the range, the path, the shape's angle or the spectra.
        const std::set<std::string> aboutOrigin = {"cop.mean_position",
                                                   "cop.mean_distance",
                                                   "cop.max_distance",
                                                   "cop.rms",
                                                   "cop.mean_frequency",
                                                   "cop.planar_deviation",
                                                   "cop.sway_direction_coefficient",
                                                   "cop.ellipse_area_95",
                                                   "cop.circle_area_95",
                                                   "cop.sway_area_rate",
                                                   "cop.length_over_area",
                                                   "cop.phase_plane_parameter"};
        const std::vector<Case> cases = {
            {{}, {{"power-quantile", "bin"}}, {"cop.f50", "cop.f95", "imu.f95"}},
            {{{"spectral-integration", "sum"}},
             {{"spectral-integration", "bins"}},
             {"cop.total_power", "cop.energy_below_05", "cop.energy_05_2", "cop.energy_above_2"}},
            {{}, {{"fractal-dimension", "ellipse"}}, {"cop.fractal_dimension"}},
            {{}, {{"mean-frequency-divisor", "n-1"}}, {"cop.mean_frequency"}},
            {{}, {{"area-rate-divisor", "n-1"}}, {"cop.sway_area_rate"}},
            {{}, {{"centre", "recording"}}, none},  // nothing filtered: the same mean
            {{{"lowpass", "5"}}, {{"centre", "recording"}}, aboutOrigin},
            {{}, {{"sda-regions", "least-rmse"}}, sda},
            {{}, {{"sda-diffusion", "log-intercept"}}, {"cop.sda_short_diffusion", "cop.sda_long_diffusion"}},
            {{}, {{"sda-critical", "log-log"}}, {"cop.sda_critical_time", "cop.sda_critical_msd"}},
            {{},
             {{"sway-density-radius", "0.005"}},
             {"cop.sway_density_mean_peak", "cop.sway_density_peak_distance"}},
            {{}, {{"resample-method", "swarii"}}, none},  // acts with --resample only
            {{}, {{"lowpass-design", "scipy"}}, none},    // acts with --lowpass only
            {{}, {{"duration-limits", "none"}}, none},    // a 60-s trial is long enough for all
        };
        for (const Case& k : cases) {
            AnalysisOptions a;
            a.all_com_methods = false;
            for (const auto& [n, v] : k.both) a.conventions.set(n, v);
            AnalysisOptions b = a;
            for (const auto& [n, v] : k.option) b.conventions.set(n, v);
            const auto got = changedMeasures(analyze(rec, a), analyze(rec, b));
            QVERIFY2(got == k.expected, qPrintable(QString("--%1 %2: changed %3; expected %4")
                                                       .arg(QString::fromStdString(k.option[0].first),
                                                            QString::fromStdString(k.option[0].second),
                                                            joined(got), joined(k.expected))));
        }
        // A 9-s trial: without duration limits its spectra are computed (not the diffusion, whose
        // long-term region needs 10 s of lags), nothing else changes.
        {
            SimulationParams shortTrial = p;
            shortTrial.duration_s = 9;
            const Recording r9 = simulate(shortTrial);
            AnalysisOptions a;
            a.all_com_methods = false;
            AnalysisOptions b = a;
            b.conventions.set("duration-limits", "none");
            const TrialResult ra = analyze(r9, a);
            const auto got = changedMeasures(ra, analyze(r9, b));
            std::set<std::string> spectra;
            for (const MeasureInfo* m : measuresOf(MeasureFamily::Sway, "frequency"))
                spectra.insert(std::string("cop.") + m->name);
            QVERIFY2(got == spectra, qPrintable("changed " + joined(got)));
            QVERIFY(!ra.measures.value("cop.f50.ap"));
        }
        // With their pipeline step, the two pipeline options change the COP's measures (not the IMU's).
        for (const auto& [step, option] :
             {std::pair{std::pair{"resample", "25"}, std::pair{"resample-method", "swarii"}},
              std::pair{std::pair{"lowpass", "5"}, std::pair{"lowpass-design", "scipy"}}}) {
            AnalysisOptions a;
            a.all_com_methods = false;
            a.conventions.set(step.first, step.second);
            AnalysisOptions b = a;
            b.conventions.set(option.first, option.second);
            const TrialResult rb = analyze(rec, b);
            const auto got = changedMeasures(analyze(rec, a), rb);
            for (const char* m : {"cop.rms", "cop.mean_velocity", "cop.sda_short_scaling", "cop.f95"})
                QVERIFY2(got.count(m), qPrintable(QString("--%1: %2 unchanged").arg(option.first, m)));
            for (const auto& m : got) QVERIFY2(m.rfind("cop.", 0) == 0, m.c_str());
            if (std::string(option.first) == "resample-method") QVERIFY(rb.quality.find("resampled_swarii"));
        }
    }
    void defaultComMethodComesFirst() {
        SimulationParams p;
        p.duration_s = 20;
        AnalysisOptions o;
        o.conventions.set("com-method", "zero_point");
        const TrialResult r = analyze(simulate(p), o);
        QCOMPARE(r.com.front().method, std::string("zero_point"));
        QVERIFY(r.measures.find("com_ip_filter.rms.ap"));
    }
    void descriptionRoundTrips() {
        for (const auto& name : Conventions::presetNames()) {
            Conventions c = Conventions::fromPreset(name);
            QVERIFY(Conventions::fromDescription(c.describe()).describe() == c.describe());
        }
        Conventions c;
        c.set("ellipse", "confidence");
        c.set("velocity-divisor", "n-1");
        c.set("welch-segment", "20");
        c.set("welch-nfft", "signal");
        c.set("band", "0.15:5");
        c.set("lowpass", "10");
        c.set("trim", "2.5");
        c.fz_threshold_fraction = 0.1;
        const auto back = Conventions::fromDescription(c.describe());
        QVERIFY(back.describe() == c.describe());
        QVERIFY(!back.sameMeasureConventions(Conventions::preset_bds()));
        // The toolbox's options, away from the preset, come back as recorded.
        Conventions q = Conventions::fromPreset("quijoux2021");
        q.set("sway-density-radius", "0.0045");
        q.set("mean-frequency-divisor", "velocity");
        q.set("sda-critical", "linear");
        QVERIFY(Conventions::fromDescription(q.describe()).describe() == q.describe());
        // Options whose value is the word "none" (not a number 0) come back as recorded.
        Conventions n;
        n.set("detrend", "none");
        n.set("force-offset", "none");
        QVERIFY(Conventions::fromDescription(n.describe()).describe() == n.describe());
    }
};

QTEST_APPLESS_MAIN(TestConventions)
#include "tst_conventions.moc"
