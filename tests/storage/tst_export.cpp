// Study exports against a real study: results JSON, summary CSV and per-trial CSV; the anonymised
// research export has pseudonymous ids (stable, not the registry id), the age in years and days since
// the first visit, and no name, MRN, birth date or date anywhere; files 0600, folders 0700; a
// corrupted trial file is reported and the rest exported.
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

#include "swaylab/core/analysis.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/exports.h"
#include "swaylab/storage/study.h"

#include "fixtures.h"

using namespace swaylab;

namespace {
QByteArray readAll(const QString& f) {
    QFile in(f);
    in.open(QIODevice::ReadOnly);
    return in.readAll();
}
QString store(Study& s, qint64 pid, const char* utc, std::uint64_t seed) {
    SimulationParams sp;
    sp.duration_s = 20;
    sp.seed = seed;
    const Recording rec = simulate(sp);
    const TrialResult r = analyze(rec, AnalysisOptions{});
    TrialInfo info;
    info.patient_id = std::to_string(pid);
    info.protocol = "quiet-stance";
    info.condition = "eo-firm";
    info.recorded_utc = utc;
    return s.storeTrial(rec, info, &r);
}
}  // namespace

class TestExport : public QObject {
    Q_OBJECT
  private slots:
    void exportsAndAnonymisedResearchExport() {
        QTemporaryDir dir;
        Study s(dir.filePath("study"));
        Patient p;
        p.name = "Mario Bianchi";
        p.mrn = "MRN-7731";
        p.birth_date = "1950-06-15";
        p.sex = "M";
        p.height_cm = 175;
        p.mass_kg = 80;
        const qint64 pid = s.addPatient(p);
        const QString a = store(s, pid, "2026-03-01T09:00:00Z", 1);
        const QString b = store(s, pid, "2026-06-10T09:00:00Z", 2);
        const QString bad = store(s, pid, "2026-06-10T09:05:00Z", 3);
        {  // corrupt the third trial file
            QFile f(s.trialPath(bad));
            QVERIFY(f.open(QIODevice::ReadWrite));
            f.resize(100);
        }
        // Plain export.
        const QString out = dir.filePath("export");
        const auto r = exportStudy(s, out, ExportOptions{});
        QCOMPARE(r.trials, std::size_t{2});
        QCOMPARE(r.errors.size(), std::size_t{1});
        QVERIFY(QString::fromStdString(r.errors[0]).contains(bad));
        const QJsonObject root = QJsonDocument::fromJson(readAll(out + "/results.json")).object();
        QCOMPARE(root["trials"].toArray().size(), 2);
        const QJsonObject t0 = root["trials"].toArray()[0].toObject();
        QCOMPARE(t0["name"].toString(), QString("Mario Bianchi"));
        QVERIFY(t0["measures"].toObject()["cop.mean_velocity"].toObject()["value"].toDouble() > 0);
        QCOMPARE(t0["measures"].toObject()["cop.mean_velocity"].toObject()["unit"].toString(),
                 QString("m/s"));
        QCOMPARE(t0["age_years"].toInt(), 75);
        const QByteArray csv = readAll(out + "/trials/" + a + ".csv");
        QVERIFY(csv.startsWith("time[s],fx[N],fy[N],fz[N]"));
        QVERIFY(csv.contains("cop_ap[m]") && csv.contains("com_ap_ip_filter[m]"));
        QCOMPARE(csv.count('\n'), 20 * 100 + 1);
        QCOMPARE(QFileInfo(out + "/results.json").permissions() & QFileDevice::Permissions(0x0077),
                 QFileDevice::Permissions{});  // no group/other bits
        QCOMPARE(QFileInfo(out).permissions() & (QFileDevice::ReadOther | QFileDevice::ReadGroup),
                 QFileDevice::Permissions{});
        // Anonymised research export.
        const QString anon = dir.filePath("anon");
        ExportOptions o;
        o.anonymise = true;
        o.csv = false;
        QCOMPARE(exportStudy(s, anon, o).trials, std::size_t{2});
        const QByteArray json = readAll(anon + "/results.json"), summary = readAll(anon + "/summary.csv");
        for (const QByteArray& text : {json, summary}) {
            // The birth date in any form (a bare "1950" can occur inside a measure's digits).
            for (const char* secret : {"Mario", "Bianchi", "MRN-7731", "1950-06-15", "\"1950\"", "06-15",
                                       "2026-03-01", "2026-06-10"})
                QVERIFY2(!text.contains(secret), secret);
        }
        const QJsonArray trials = QJsonDocument::fromJson(json).object()["trials"].toArray();
        const QString pseudo = trials[0].toObject()["patient"].toString();
        QVERIFY(pseudo.startsWith("P-") && pseudo.size() == 12);
        QVERIFY(pseudo != QString::number(pid));
        QCOMPARE(trials[1].toObject()["patient"].toString(), pseudo);
        QCOMPARE(trials[0].toObject()["age_years"].toInt(), 75);
        QCOMPARE(trials[0].toObject()["days_since_first_visit"].toInt(), 0);
        QCOMPARE(trials[1].toObject()["days_since_first_visit"].toInt(), 101);
        QVERIFY(!QFileInfo::exists(anon + "/trials/" + a + ".csv"));
        // Stable across exports (the study's secret salt), different for another patient.
        QCOMPARE(patientPseudonym(s, pid), pseudo);
        QVERIFY(patientPseudonym(s, pid + 1) != pseudo);
        Q_UNUSED(b);
    }
    // Anonymised, a condition typed as free text (it may name the patient) is "other" unless the
    // user opts in; a deleted patient's trials are not exported at all.
    void anonymisedExportLeavesOutFreeTextAndDeletedPatients() {
        QTemporaryDir dir;
        Study s(dir.path());
        Patient keep = test::patient("Anna Verdi", 160, 60, "K-1"),
                gone = test::patient("Gino Rossi", 170, 70, "G-2");
        keep.birth_date = gone.birth_date = "1950-01-01";
        const qint64 k = s.addPatient(keep), g = s.addPatient(gone);
        SimulationParams sp;
        sp.duration_s = 10;
        const Recording rec = test::deviceRecording(sp);
        for (const auto& [pid, condition] :
             {std::pair{k, std::string("eo-firm")}, std::pair{k, std::string("after Mrs Verdi's fall")},
              std::pair{g, std::string("eo-firm")}}) {
            TrialInfo info;
            info.patient_id = std::to_string(pid);
            info.protocol = "import";
            info.condition = condition;
            info.status = "complete";
            const TrialResult r = analyze(rec, AnalysisOptions{});
            s.storeTrial(rec, info, &r);
        }
        s.deletePatient(g);
        ExportOptions o;
        o.anonymise = true;
        o.csv = false;
        const auto r = exportStudy(s, dir.filePath("anon"), o);
        QCOMPARE(r.trials, std::size_t{2});
        QCOMPARE(r.deletedPatientTrials, std::size_t{1});
        const QByteArray json = readAll(dir.filePath("anon/results.json")),
                         summary = readAll(dir.filePath("anon/summary.csv"));
        for (const QByteArray& text : {json, summary}) {
            QVERIFY(!text.contains("Verdi") && !text.contains("fall"));
            QVERIFY(text.contains("other") && text.contains("eo-firm"));
            QVERIFY(!text.contains(patientPseudonym(s, g).toUtf8()));
        }
        o.freeTextConditions = true;
        exportStudy(s, dir.filePath("anon2"), o);
        QVERIFY(readAll(dir.filePath("anon2/summary.csv")).contains("after Mrs Verdi's fall"));
    }
};

QTEST_APPLESS_MAIN(TestExport)
#include "tst_export.moc"
