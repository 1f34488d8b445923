#include <QtTest>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"

using namespace swaylab;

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
        // Options whose value is the word "none" (not a number 0) come back as recorded.
        Conventions n;
        n.set("detrend", "none");
        n.set("force-offset", "none");
        QVERIFY(Conventions::fromDescription(n.describe()).describe() == n.describe());
    }
};

QTEST_APPLESS_MAIN(TestConventions)
#include "tst_conventions.moc"
