// The 12 real BDS trials and the two PDS trials reproduce the authors' published area, velocity and
// mean power frequency, read as published with the default conventions.
#include <QtTest>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "separate_entry.h"
#include "swaylab/core/analysis.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;

class TestBds : public QObject {
    Q_OBJECT
  private slots:
    void reproducesPublishedValues() {
        SWAYLAB_SEPARATE_ENTRY();
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/bds";
        std::ifstream ref(dir + "/reference_values.csv");
        if (!ref) QSKIP("../shared/data/bds is absent: the BDS reference check needs the public BDS files");
        std::string line;
        std::getline(ref, line);
        int trials = 0;
        double worst = 0;
        while (std::getline(ref, line)) {
            std::vector<std::string> f;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) f.push_back(cell);
            QCOMPARE(f.size(), std::size_t{12});
            const Recording rec = readRecording(dir + "/" + f[0] + ".txt");
            AnalysisOptions o;  // default preset: bds
            o.height_m = std::stod(f[6]) / 100;
            o.mass_kg = std::stod(f[7]);
            const TrialResult r = analyze(rec, o);
            const double area = *r.measures.value("cop.ellipse_area_95") * 1e4;  // cm²
            const double velo = *r.measures.value("cop.mean_velocity") * 100;    // cm/s
            const double mpf = *r.measures.value("cop.mean_power_frequency");
            const double exp[3] = {std::stod(f[9]), std::stod(f[10]), std::stod(f[11])};
            const double got[3] = {area, velo, mpf};
            for (int k = 0; k < 3; ++k) {
                const double rel = std::abs(got[k] - exp[k]) / std::abs(exp[k]);
                worst = std::max(worst, rel);
                QVERIFY2(rel < 1e-9, qPrintable(QString("%1 measure %2: %3 vs %4 (rel %5)")
                                                    .arg(QString::fromStdString(f[0]))
                                                    .arg(k)
                                                    .arg(got[k], 0, 'g', 17)
                                                    .arg(exp[k], 0, 'g', 17)
                                                    .arg(rel)));
            }
            ++trials;
        }
        QCOMPARE(trials, 12);
        qInfo("BDS: 12 trials, worst relative error %.3g", worst);
    }
    // The PDS files as published (two plates, the net COP, Y-up lab frame): with no option but height
    // and mass, the authors' values (dos Santos et al. 2017) to 1e-9.
    void reproducesPdsPublishedValues() {
        SWAYLAB_SEPARATE_ENTRY();
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/pds";
        std::ifstream ref(dir + "/reference_values.csv");
        if (!ref) QSKIP("../shared/data/pds is absent: the PDS reference check needs its files");
        std::string line;
        std::getline(ref, line);
        int trials = 0;
        while (std::getline(ref, line)) {
            std::vector<std::string> f;
            std::stringstream ss(line);
            std::string cell;
            while (std::getline(ss, cell, ',')) f.push_back(cell);
            QCOMPARE(f.size(), std::size_t{10});
            const Recording rec = readRecording(dir + "/" + f[0] + "grf.txt");
            AnalysisOptions o;
            o.height_m = std::stod(f[5]);
            o.mass_kg = std::stod(f[6]);
            const TrialResult r = analyze(rec, o);
            const double got[3] = {*r.measures.value("cop.ellipse_area_95") * 1e4,
                                   *r.measures.value("cop.mean_velocity") * 100,
                                   *r.measures.value("cop.mean_power_frequency")};
            for (int k = 0; k < 3; ++k) {
                const double want = std::stod(f[7 + static_cast<std::size_t>(k)]);
                QVERIFY2(std::abs(got[k] - want) < 1e-9 * std::abs(want),
                         qPrintable(QString("%1 measure %2: %3 vs %4")
                                        .arg(QString::fromStdString(f[0]))
                                        .arg(k)
                                        .arg(got[k], 0, 'g', 17)
                                        .arg(want, 0, 'g', 17)));
            }
            ++trials;
        }
        QCOMPARE(trials, 2);
    }
    // On real quiet stance the zero-point (gravity-line) COM and the pendulum-filter COM agree within
    // a fraction of a millimetre (Lafond, Duarte & Prince 2004), once the plate's horizontal force
    // offset (0.1-8.6 N in these files) is removed: integrated twice, it made the zero-point COM
    // wander by tens of metres. Without the removal the estimate is refused (null, with the reason).
    void zeroPointComAgreesWithPendulumFilter() {
        SWAYLAB_SEPARATE_ENTRY();
        const std::string dir = std::string(SWAYLAB_SHARED_DATA) + "/bds";
        std::ifstream probe(dir + "/BDS00001.txt");
        if (!probe) QSKIP("../shared/data/bds is absent: this check needs the public BDS files");
        double worst = 0;
        for (int t = 1; t <= 12; ++t) {
            char name[32];
            std::snprintf(name, sizeof name, "/BDS%05d.txt", t);
            const Recording rec = readRecording(dir + name);
            AnalysisOptions o;
            o.height_m = 1.6;
            o.mass_kg = 60;
            const TrialResult r = analyze(rec, o);
            const ComEstimate* ip = r.comMethod("ip_filter");
            const ComEstimate* zp = r.comMethod("zero_point");
            QVERIFY(ip && zp && r.quality.has("force_offset"));
            QVERIFY(!r.quality.has("com_implausible"));
            for (int a = 0; a < 2; ++a) {
                const Series& x = a ? ip->ml : ip->ap;
                const Series& y = a ? zp->ml : zp->ap;
                double s = 0;
                for (std::size_t i = 0; i < x.size(); ++i) s += (x[i] - y[i]) * (x[i] - y[i]);
                const double rms = std::sqrt(s / static_cast<double>(x.size()));
                worst = std::max(worst, rms);
                QVERIFY2(rms < 1e-3,
                         qPrintable(QString("%1 %2: %3 mm").arg(name).arg(a ? "ml" : "ap").arg(rms * 1e3)));
            }
            QVERIFY(r.measures.value("com_zero_point.range").has_value());
            if (t == 1) {
                o.conventions.set("force-offset", "none");
                const TrialResult raw = analyze(rec, o);
                QVERIFY(raw.quality.has("com_implausible"));
                const auto* m = raw.measures.find("com_zero_point.range");
                QVERIFY(m && !m->value && m->reason.english().find("implausible") != std::string::npos);
                QVERIFY(raw.measures.value("com.range").has_value());  // ip_filter: no forces involved
            }
        }
        qInfo("BDS: zero_point vs ip_filter COM, largest RMS difference %.3f mm (12 trials, both axes)",
              worst * 1e3);
    }
};

QTEST_APPLESS_MAIN(TestBds)
#include "tst_bds.moc"
