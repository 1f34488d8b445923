// The registry on a PostgreSQL 15 server at a clinic network's scale: 100,000 patients and
// 1,000,000 trials on a throw-away cluster (tests/support/pg_cluster.h; filled on the server with
// generate_series). The patient list as the GUI opens it (every live patient with the last visit,
// into the patients panel), the search as the examiner types (the panel's filter, and the
// registry's prefix search the CLI uses), a patient's trials, and a trial's registration.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QLineEdit>
#include <QTemporaryDir>
#include <cstdio>
#include <memory>

#include "fixtures.h"
#include "pg_cluster.h"
#include "swaylab/storage/study.h"
#include "swaylab/ui/patients_panel.h"

using namespace swaylab;

namespace {
constexpr int kPatients = 100000;
constexpr int kTrials = 1000000;

std::unique_ptr<test::PgCluster> cluster;
QTemporaryDir scratch;

QString clinicStudy() {
    static const QString path = [] {
        cluster = std::make_unique<test::PgCluster>();
        if (!cluster->error().isEmpty()) {
            std::fprintf(stderr, "bench_registry_server: %s\n", qPrintable(cluster->error()));
            return QString();
        }
        const QString db = cluster->createDatabase("clinic");
        const QString s = scratch.filePath("clinic");
        Study::initOnServer(s, RegistryServer::fromUrl(cluster->url(db)));
        // Italian surnames in turn, MRNs MRN100000…, ten trials a patient over a year.
        const bool ok =
            cluster->execute(
                QStringLiteral(
                    "INSERT INTO patients (mrn, name, birth_date, sex, height_cm, mass_kg, created_utc) "
                    "SELECT 'MRN' || (100000 + i), (ARRAY['Rossi','Russo','Ferrari','Esposito',"
                    "'Bianchi','Romano','Colombo','Ricci','Marino','Greco','Bruno','Gallo','Conti',"
                    "'De Luca','Mancini','Costa'])[1 + i % 16] || ' ' || i, '1950-01-01', 'F', "
                    "150 + i % 50, 50 + i % 40, '2026-01-01' FROM generate_series(0, %1) AS i")
                    .arg(kPatients - 1),
                db) &&
            cluster->execute(
                QStringLiteral(
                    "INSERT INTO trials (uuid, patient_id, protocol, condition, repetition, status, "
                    "recorded_utc, duration_s, samples, summary_json) SELECT "
                    "'00000000-0000-4000-8000-' || lpad(i::text, 12, '0'), 1 + i % %1, 'romberg', "
                    "'eo-firm', 1, 'complete', '2026-' || lpad((1 + i % 12)::text, 2, '0') || "
                    "'-01T10:00:00Z', 60, 6000, '{}' FROM generate_series(0, %2) AS i")
                    .arg(kPatients)
                    .arg(kTrials - 1),
                db) &&
            cluster->execute(
                QStringLiteral("SELECT setval(pg_get_serial_sequence('patients', 'id'), %1)").arg(kPatients),
                db) &&
            cluster->execute(QStringLiteral("VACUUM ANALYZE"), db);
        if (!ok) std::fprintf(stderr, "bench_registry_server: %s\n", qPrintable(cluster->error()));
        return ok ? s : QString();
    }();
    return path;
}

bool ready(benchmark::State& st) {
    if (const QString why = test::PgCluster::unavailableReason(); !why.isEmpty()) {
        st.SkipWithError(qPrintable(why));
        return false;
    }
    if (clinicStudy().isEmpty()) {
        st.SkipWithError("the cluster could not be filled");
        return false;
    }
    return true;
}
}  // namespace

// The registry's half of opening the patient list: every live patient with the last visit.
static void BM_ServerListAllPatients(benchmark::State& st) {
    if (!ready(st)) return;
    Study s(clinicStudy());
    std::size_t n = 0;
    for (auto _ : st) n = s.listPatients().size();
    st.counters["patients"] = static_cast<double>(n);
}
BENCHMARK(BM_ServerListAllPatients)->Unit(benchmark::kMillisecond)->UseRealTime();

// The patient list as the GUI opens it: the registry's rows into the patients panel's model.
static void BM_PatientListOpens(benchmark::State& st) {
    if (!ready(st)) return;
    Study s(clinicStudy());
    PatientsPanel panel;
    for (auto _ : st) {
        panel.setStudy(&s);
        benchmark::DoNotOptimize(panel.visibleRows());
    }
    st.counters["rows"] = panel.visibleRows();
}
BENCHMARK(BM_PatientListOpens)->Unit(benchmark::kMillisecond)->UseRealTime();

// Search as you type in the opened list, one keystroke at a time: "G" typed into the empty field,
// then "r", then "e", then the field cleared (the whole list back, sorted).
static void BM_SearchAsYouType(benchmark::State& st) {
    if (!ready(st)) return;
    Study s(clinicStudy());
    PatientsPanel panel;
    panel.setStudy(&s);
    const QStringList before{"", "G", "Gr", "Gre"}, after{"G", "Gr", "Gre", ""};
    const auto k = static_cast<qsizetype>(st.range(0));
    int shown = 0;
    for (auto _ : st) {
        st.PauseTiming();
        panel.searchField()->setText(before[k]);
        st.ResumeTiming();
        panel.searchField()->setText(after[k]);
        shown = panel.visibleRows();
        benchmark::DoNotOptimize(shown);
    }
    st.SetLabel(("'" + before[k] + "' -> '" + after[k] + "'").toStdString());
    st.counters["shown"] = shown;
}
BENCHMARK(BM_SearchAsYouType)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The registry's prefix search (the CLI's --patient lookup; name prefix, then an MRN).
static void BM_ServerPrefixSearch(benchmark::State& st) {
    if (!ready(st)) return;
    Study s(clinicStudy());
    std::size_t found = 0;
    for (auto _ : st) found = s.listPatients(st.range(0) ? "MRN123456" : "Greco 9999").size();
    st.counters["matches"] = static_cast<double>(found);
}
BENCHMARK(BM_ServerPrefixSearch)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// A patient's trials (the patient page) and one trial's registration (a serializable transaction).
static void BM_ServerPatientTrialsAndRegistration(benchmark::State& st) {
    if (!ready(st)) return;
    Study s(clinicStudy());
    int i = 0;
    for (auto _ : st) {
        benchmark::DoNotOptimize(s.listTrials(1 + (i * 7919) % kPatients).size());
        TrialInfo info;
        info.uuid = newUuid().toStdString();
        info.patient_id = std::to_string(1 + i % kPatients);
        info.condition = "ec-firm";
        info.status = "complete";
        info.recorded_utc = "2026-12-24T10:00:00Z";
        s.registerTrial(info, 30, 3000, nullptr);
        ++i;
    }
}
BENCHMARK(BM_ServerPatientTrialsAndRegistration)->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    cluster.reset();
    return 0;
}
