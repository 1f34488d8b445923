#include <sys/stat.h>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>

#include "swaylab/core/simulation.h"
#include "swaylab/storage/study.h"

using namespace swaylab;

class TestStudy : public QObject {
    Q_OBJECT
  private slots:
    void patientsTrialsAndAudit() {
        QTemporaryDir dir;
        const QString path = dir.filePath("s");
        {
            Study s(path, "tester");
            QCOMPARE(s.schemaVersion(), kRegistrySchemaVersion);
            Patient p;
            p.name = "Maria Rossi";
            p.mrn = "MRN-42";
            p.height_cm = 165;
            p.mass_kg = 60;
            p.birth_date = "1950-03-02";
            const qint64 id = s.addPatient(p);
            Patient q = p;
            q.name = "Luca Bianchi";
            q.mrn = "MRN-43";
            s.addPatient(q);
            QCOMPARE(s.listPatients("Mar").size(), std::size_t{1});
            QCOMPARE(s.listPatients("MRN-4").size(), std::size_t{2});
            Patient bad = p;
            bad.height_cm = 20;
            QVERIFY_THROWS_EXCEPTION(StorageError, s.addPatient(bad));
            SimulationParams sp;
            sp.duration_s = 5;
            const Recording rec = simulate(sp);
            const TrialResult r = analyze(rec, AnalysisOptions{});
            TrialInfo info;
            info.patient_id = std::to_string(id);
            info.condition = "eo-firm";
            const QString uuid = s.storeTrial(rec, info, &r);
            QVERIFY(QFile::exists(s.trialPath(uuid)));
            const auto trials = s.listTrials(id);
            QCOMPARE(trials.size(), std::size_t{1});
            QCOMPARE(trials[0].samples, qint64{500});
            QVERIFY(trials[0].summary_json.contains("cop.ellipse_area_95"));
            QVERIFY(!s.listPatients("Mar").front().last_visit.isEmpty());
        }
        // Reopen: persisted; audit rows for each change; private permissions.
        Study s(path);
        QCOMPARE(s.listPatients().size(), std::size_t{2});
        QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "audit-check");
        db.setDatabaseName(path + "/study.sqlite");
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY(q.exec("SELECT who, action, tbl FROM audit_log ORDER BY id"));
        int rows = 0;
        while (q.next()) {
            QCOMPARE(q.value(0).toString(), QString("tester"));
            ++rows;
        }
        QCOMPARE(rows, 3);  // two patients, one trial
        db.close();
        struct stat st;
        QCOMPARE(::stat((path + "/study.sqlite").toLocal8Bit().constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0700u);
    }
};

QTEST_GUILESS_MAIN(TestStudy)
#include "tst_study.moc"
