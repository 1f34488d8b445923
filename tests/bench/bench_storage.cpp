// Storage figures: a registry of 10,000 patients and 100,000 trials (open, prefix search), writing a
// 60-s trial (1000 Hz plate + 200 Hz IMU) and its size, and batch re-analysis throughput.
#include <benchmark/benchmark.h>

#include <QCoreApplication>
#include <QDir>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QVariant>
#include <filesystem>

#include "fixtures.h"
#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"

using namespace swaylab;

namespace {
QTemporaryDir& scratch() {
    static QTemporaryDir d;
    return d;
}
QString bigRegistry() {
    static const QString path = [] {
        const QString p = scratch().filePath("big");
        { Study s(p); }  // schema
        QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "fill");
        db.setDatabaseName(p + "/study.sqlite");
        db.open();
        db.transaction();
        QSqlQuery q(db);
        q.prepare(
            "INSERT INTO patients (mrn, name, height_cm, mass_kg, created_utc) VALUES (?, ?, ?, ?, "
            "'2026-01-01')");
        const char* surnames[] = {"Rossi",   "Russo",   "Ferrari", "Esposito", "Bianchi", "Romano",
                                  "Colombo", "Ricci",   "Marino",  "Greco",    "Bruno",   "Gallo",
                                  "Conti",   "De Luca", "Mancini", "Costa"};
        for (int i = 0; i < 10000; ++i) {
            q.addBindValue(QString("MRN%1").arg(100000 + i));
            q.addBindValue(QString("%1 %2").arg(surnames[i % 16]).arg(i));
            q.addBindValue(150 + i % 50);
            q.addBindValue(50 + i % 40);
            q.exec();
        }
        QSqlQuery t(db);
        t.prepare(
            "INSERT INTO trials (uuid, patient_id, protocol, condition, repetition, status, recorded_utc, "
            "duration_s,"
            " samples, summary_json) VALUES (?, ?, 'romberg', 'eo-firm', 1, 'complete', ?, 60, 6000, '{}')");
        for (int i = 0; i < 100000; ++i) {
            t.addBindValue(QString("00000000-0000-4000-8000-%1").arg(i, 12, 10, QChar('0')));
            t.addBindValue(1 + i % 10000);
            t.addBindValue(QString("2026-%1-01T10:00:00Z").arg(1 + i % 12, 2, 10, QChar('0')));
            t.exec();
        }
        db.commit();
        db.close();
        return p;
    }();
    return path;
}
}  // namespace

static void BM_RegistryOpen10kPatients100kTrials(benchmark::State& st) {
    const QString p = bigRegistry();
    for (auto _ : st) {
        Study s(p);
        benchmark::DoNotOptimize(s.schemaVersion());
    }
}
BENCHMARK(BM_RegistryOpen10kPatients100kTrials)->Unit(benchmark::kMillisecond);

static void BM_RegistryPrefixSearch(benchmark::State& st) {
    Study s(bigRegistry());
    std::size_t found = 0;
    for (auto _ : st) {
        found = s.listPatients(st.range(0) ? "MRN10234" : "Gre").size();
        benchmark::DoNotOptimize(found);
    }
    st.counters["matches"] = static_cast<double>(found);
}
BENCHMARK(BM_RegistryPrefixSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

static void BM_WriteTrial60s1000Hz(benchmark::State& st) {
    SimulationParams p;
    p.duration_s = 60;
    p.fp_rate_hz = 1000;
    p.imu_rate_hz = 200;
    // Raw channels only (the truth channels are the simulator's extra): 6 plate + 6 IMU channels.
    const Recording rec = test::deviceRecording(p);
    const std::string path = scratch().filePath("t.h5").toStdString();
    TrialInfo info;
    info.uuid = "bench";
    for (auto _ : st) writeTrialFile(path, rec, info, nullptr);
    st.counters["MB_per_minute"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
}
BENCHMARK(BM_WriteTrial60s1000Hz)->Unit(benchmark::kMillisecond);

// A guided trial as the workstation stores it when it ends: the analysis of 60 s of a 1 kHz plate
// and a 200 Hz IMU (every COM estimator, as the guided session runs it), the trial file (written
// atomically, fsync'd) and its registry row. A real device's recording: no simulated truth.
static void BM_StoreGuidedTrial(benchmark::State& st) {
    SimulationParams p;
    p.duration_s = 60;
    p.fp_rate_hz = 1000;
    p.imu_rate_hz = 200;
    const Recording rec = test::deviceRecording(p);
    const QString dir = scratch().filePath("guided");
    Study s(dir);
    const qint64 id = s.addPatient(test::patient("Guided"));
    for (auto _ : st) {
        const TrialResult r = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.patient_id = std::to_string(id);
        info.protocol = "quiet-stance";
        info.condition = "eo-firm";
        benchmark::DoNotOptimize(s.storeTrial(rec, info, &r));
    }
}
BENCHMARK(BM_StoreGuidedTrial)->Unit(benchmark::kMillisecond)->UseRealTime();

// 20 trials of 60 s: plate at st.range(0) Hz; with a 200 Hz IMU when st.range(1). Every COM
// estimator and its measures, as `batch --reanalyze` does.
static void BM_BatchReanalysis(benchmark::State& st) {
    const QString p = scratch().filePath(QString("batch-%1-%2").arg(st.range(0)).arg(st.range(1)));
    {
        Study s(p);
        const qint64 id = s.addPatient(test::patient("Batch"));
        for (int i = 0; i < 20; ++i) {
            SimulationParams sp;
            sp.seed = static_cast<std::uint64_t>(i + 1);
            sp.fp_rate_hz = static_cast<double>(st.range(0));
            sp.imu = st.range(1) != 0;
            sp.imu_rate_hz = 200;
            const Recording rec = simulate(sp);
            TrialInfo info;
            info.patient_id = std::to_string(id);
            s.storeTrial(rec, info, nullptr);
        }
    }
    Study s(p);
    std::size_t n = 0;
    for (auto _ : st) n += s.reanalyze(AnalysisOptions{});
    st.counters["trials/s"] = benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BatchReanalysis)->Args({100, 0})->Args({1000, 1})->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
