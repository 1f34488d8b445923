// The 12 real BDS trials reproduce the authors' published area, velocity and mean power frequency.
#include <QtTest>
#include <fstream>
#include <sstream>

#include "swaylab/core/analysis.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;

class TestBds : public QObject {
    Q_OBJECT
  private slots:
    void reproducesPublishedValues() {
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
};

QTEST_APPLESS_MAIN(TestBds)
#include "tst_bds.moc"
