// The quijoux2021 preset against the toolbox it names: the features of the Python toolbox of
// Quijoux et al. (2021, Physiol Rep 9:e15067), run outside the repository on the 12 BDS and the
// two PDS trials of ../shared/data (tests/core/data/quijoux2021_toolbox.csv: its numbers, and
// quijoux2021_toolbox.py: how they were made), equal SwayLab's under the preset to 1e-9, on the
// toolbox's raw pipeline and on its paper's (SWARII to 25 Hz, then scipy's 10-Hz Butterworth).
#include <QtTest>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "separate_entry.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/feature_names.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"

using namespace swaylab;

namespace {

struct Row {
    std::string trial, pipeline;
    std::map<std::string, double> values;
};

std::vector<Row> fixture(std::vector<std::string>& names, const char* file = "quijoux2021_toolbox.csv") {
    std::ifstream in(std::string(SWAYLAB_SOURCE_DIR) + "/tests/core/data/" + file);
    std::vector<Row> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
        if (names.empty()) {
            names.assign(cells.begin() + 2, cells.end());
            continue;
        }
        Row r{cells[0], cells[1], {}};
        for (std::size_t i = 2; i < cells.size(); ++i) r.values[names[i - 2]] = std::stod(cells[i]);
        rows.push_back(std::move(r));
    }
    return rows;
}

std::string trialPath(const std::string& trial) {
    const std::string data = SWAYLAB_SHARED_DATA;
    return trial.rfind("BDS", 0) == 0 ? data + "/bds/" + trial + ".txt" : data + "/pds/" + trial + ".txt";
}

// The samples of the raw recording where the 5-point Savitzky–Golay velocity (x[i−2] − 8x[i−1] +
// 8x[i+1] − x[i+2])/12 is exactly zero, from the file's decimals (6 in both data sets: µm in the
// PDS, 0.01 µm in the BDS) as integers: there the velocity's computed sign is rounding noise, which
// the toolbox counts as a sign (its zero crossings and velocity peaks then depend on it), per axis.
std::map<std::string, int> exactZeroVelocities(const std::string& trial) {
    std::ifstream in(trialPath(trial));
    const bool bds = trial.rfind("BDS", 0) == 0;
    const std::size_t apCol = bds ? 7 : 16, mlCol = bds ? 8 : 18;
    std::vector<long long> ap, ml;
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        for (std::string c; ss >> c;) cells.push_back(c);
        ap.push_back(std::llround(std::stod(cells[apCol]) * 1e6));
        ml.push_back(std::llround(std::stod(cells[mlCol]) * 1e6));
    }
    std::map<std::string, int> zeros;
    for (const auto& [axis, x] : {std::pair{"AP", &ap}, std::pair{"ML", &ml}})
        for (std::size_t i = 2; i + 2 < x->size(); ++i)
            if ((*x)[i - 2] - 8 * (*x)[i - 1] + 8 * (*x)[i + 1] - (*x)[i + 2] == 0) ++zeros[axis];
    return zeros;
}

// Every row of one pipeline: the worst relative error per feature, and a failure message for the
// first feature off by more than 1e-9.
void compare(const std::string& pipeline, const std::vector<std::pair<std::string, std::string>>& options) {
    std::vector<std::string> names;
    const std::vector<Row> rows = fixture(names);
    QCOMPARE(names.size(), std::size_t{72});
    QCOMPARE(rows.size(), std::size_t{28});
    if (!std::ifstream(trialPath("BDS00001")))
        QSKIP("../shared/data/bds is absent: the toolbox comparison needs the public BDS and PDS files");
    AnalysisOptions o;
    o.conventions = Conventions::fromPreset("quijoux2021");
    for (const auto& [k, v] : options) o.conventions.set(k, v);
    o.all_com_methods = false;
    QVERIFY(featureNameConflicts("quijoux2021", o.conventions).empty());
    std::map<std::string, double> worst;
    QStringList failures;
    int illPosed = 0;
    int trials = 0;
    for (const Row& row : rows) {
        if (row.pipeline != pipeline) continue;
        const TrialResult r = analyze(readRecording(trialPath(row.trial)), o);
        const auto named = namedFeatures("quijoux2021", r.measures);
        const auto zeros = pipeline == "raw" ? exactZeroVelocities(row.trial) : std::map<std::string, int>{};
        QCOMPARE(named.size(), std::size_t{72});
        for (const NamedFeature& f : named) {
            const double want = row.values.at(f.name);
            QVERIFY2(f.value,
                     qPrintable(QString("%1 %2: %3 is null (%4)")
                                    .arg(QString::fromStdString(row.trial), QString::fromStdString(f.name),
                                         QString::fromStdString(f.measure),
                                         QString::fromStdString(f.reason.english()))));
            const double rel = std::abs(*f.value - want) / std::max(std::abs(want), 1e-300);
            // An axis with k exactly-zero velocities: each may add or remove a crossing pair in
            // either tool's count (the sign of its rounding), so the counts agree within 2k and the
            // peaks between the crossings are not comparable; said, not hidden.
            const std::string axis = f.name.substr(f.name.size() - 2);
            const bool peaks = f.name.find("_SPD_") != std::string::npos;
            if (!(rel < 1e-9) && peaks && zeros.count(axis) && zeros.at(axis) > 0) {
                const int k = zeros.at(axis);
                if (f.name.rfind("zero_crossing", 0) == 0 && !(std::abs(*f.value - want) <= 2.0 * k))
                    failures << QString(
                                    "%1 %2: %3 crossings, the toolbox %4: more apart than 2 x %5 exact zeros")
                                    .arg(QString::fromStdString(row.trial), QString::fromStdString(f.name))
                                    .arg(*f.value)
                                    .arg(want)
                                    .arg(k);
                qInfo("%s %s: %d exactly-zero velocit%s, signs of rounding: %.17g here, %.17g the toolbox",
                      row.trial.c_str(), f.name.c_str(), k, k == 1 ? "y" : "ies", *f.value, want);
                ++illPosed;
                continue;
            }
            worst[f.name] = std::max(worst[f.name], rel);
            if (!(rel < 1e-9))
                failures << QString("%1 %2 (%3): %4 %5, the toolbox %6 (relative error %7)")
                                .arg(QString::fromStdString(row.trial), QString::fromStdString(f.name),
                                     QString::fromStdString(f.measure))
                                .arg(*f.value, 0, 'g', 17)
                                .arg(QString::fromStdString(f.unit))
                                .arg(want, 0, 'g', 17)
                                .arg(rel);
        }
        ++trials;
    }
    QCOMPARE(trials, 14);
    QVERIFY2(failures.isEmpty(), qPrintable(failures.join("\n")));
    double all = 0;
    std::string at;
    for (const auto& [n, e] : worst)
        if (e >= all) all = e, at = n;
    qInfo(
        "%s pipeline: 14 trials x 72 features, %d of them not comparable (above), the others' worst "
        "relative error %.3g (%s)",
        pipeline.c_str(), illPosed, all, at.c_str());
}

// The simulator's COP as `convert` writes it (the default analysis' COP), every keep-th sample, as a
// recording of the COP alone (quijoux2021_toolbox_simulated.py made the fixture from the same).
Recording simulatedCop(std::uint64_t seed, double rate, double duration, std::size_t keep) {
    SimulationParams p;
    p.seed = seed, p.fp_rate_hz = rate, p.duration_s = duration, p.imu = false;
    const TrialResult r = analyze(simulate(p), AnalysisOptions{});
    Recording rec;
    rec.fs = rate / static_cast<double>(keep);
    for (std::size_t i = 0; i < r.cop.ap.size(); i += keep) {
        rec.cop_ap.push_back(r.cop.ap[i]);
        rec.cop_ml.push_back(r.cop.ml[i]);
    }
    return rec;
}

}  // namespace

class TestQuijoux2021 : public QObject {
    Q_OBJECT
  private slots:
    // Other rates and lengths: the simulator's COP at 1000 Hz (30 s), at 20 Hz (SWARII then fills
    // empty windows) and a 10-s trial (which SwayLab's own limits would not give spectra after
    // SWARII: the preset lifts them), both pipelines, every feature to 1e-9.
    void simulatedRecordingsEqualTheToolbox() {
        std::vector<std::string> names;
        const std::vector<Row> rows = fixture(names, "quijoux2021_toolbox_simulated.csv");
        QCOMPARE(rows.size(), std::size_t{6});
        const std::map<std::string, Recording> recs = {{"sim1000", simulatedCop(11, 1000, 30, 1)},
                                                       {"sim20", simulatedCop(12, 100, 60, 5)},
                                                       {"sim10s", simulatedCop(13, 100, 10, 1)}};
        double worst = 0;
        QStringList failures;
        for (const Row& row : rows) {
            AnalysisOptions o;
            o.conventions = Conventions::fromPreset("quijoux2021");
            if (row.pipeline == "paper")
                o.conventions.set("resample", "25"), o.conventions.set("lowpass", "10");
            const TrialResult r = analyze(recs.at(row.trial), o);
            for (const NamedFeature& f : namedFeatures("quijoux2021", r.measures)) {
                const double want = row.values.at(f.name);
                const double rel =
                    f.value ? std::abs(*f.value - want) / std::max(std::abs(want), 1e-300) : INFINITY;
                worst = std::max(worst, rel);
                if (!(rel < 1e-9))
                    failures << QString("%1 %2 %3: %4, the toolbox %5")
                                    .arg(QString::fromStdString(row.trial),
                                         QString::fromStdString(row.pipeline), QString::fromStdString(f.name))
                                    .arg(f.value ? *f.value : NAN, 0, 'g', 17)
                                    .arg(want, 0, 'g', 17);
            }
        }
        QVERIFY2(failures.isEmpty(), qPrintable(failures.join("\n")));
        qInfo("simulated 1000 Hz, 20 Hz and 10 s, both pipelines: 6 x 72 features, worst relative error %.3g",
              worst);
    }
    void rawPipelineEqualsTheToolbox() {
        SWAYLAB_SEPARATE_ENTRY();
        compare("raw", {});
    }
    void paperPipelineEqualsTheToolbox() {
        SWAYLAB_SEPARATE_ENTRY();
        compare("paper", {{"resample", "25"}, {"resample-method", "swarii"}, {"lowpass", "10"}});
    }
};

QTEST_APPLESS_MAIN(TestQuijoux2021)
#include "tst_quijoux2021.moc"
