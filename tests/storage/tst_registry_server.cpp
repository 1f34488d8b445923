// The registry on a real PostgreSQL 15 server (a throw-away cluster, tests/support/pg_cluster.h):
// study init, the same Study code as on SQLite, MRNs unique in the database, roles and their rights,
// the batch lock, a server stopped during a recording, and the migration of an SQLite study.
#include <sys/stat.h>

#include <QSqlDatabase>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "fixtures.h"
#include "pg_cluster.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/study.h"

using namespace swaylab;

namespace {
Patient person(const QString& name, const QString& mrn = {}) {
    Patient p;
    p.name = name;
    p.mrn = mrn;
    p.height_cm = 172;
    p.mass_kg = 68.5;
    p.birth_date = "1961-04-23";
    p.sex = "F";
    return p;
}
Recording shortTrial(unsigned seed) {
    SimulationParams sp;
    sp.duration_s = 6;
    sp.imu = false;
    sp.seed = seed;
    return simulate(sp);
}
TrialInfo infoFor(qint64 pid, const char* condition) {
    TrialInfo i;
    i.patient_id = std::to_string(pid);
    i.protocol = "romberg";
    i.condition = condition;
    i.repetition = 1;
    i.status = "complete";
    i.device = "sim";
    return i;
}
// Every row of a table, each as its fields' text, ordered by the first column.
QStringList rowsOf(QSqlDatabase db, const QString& table) {
    QSqlQuery q(db);
    if (!q.exec("SELECT * FROM " + table)) return {"error: " + q.lastError().text()};
    QStringList rows;
    while (q.next()) {
        QStringList f;
        const QSqlRecord r = q.record();
        for (int i = 0; i < r.count(); ++i) {
            const QVariant v = q.value(i);
            // Numbers by value (SQLite hands back integers and doubles, PostgreSQL the same as text).
            bool isNum = false;
            const double d = v.toString().toDouble(&isNum);
            f << r.fieldName(i) + "=" +
                     (v.isNull() ? "NULL"
                      : isNum    ? QString::number(d, 'g', 17)
                                 : v.toString());
        }
        f.sort();
        rows << f.join("|");
    }
    rows.sort();
    return rows;
}
}  // namespace

class TestRegistryServer : public QObject {
    Q_OBJECT
    std::unique_ptr<test::PgCluster> pg_;

    // A new study in `dir` whose registry is on a new database of the cluster.
    QString serverStudy(const QTemporaryDir& dir, QString* database = nullptr) {
        const QString s = dir.filePath("s");
        const QString db = pg_->createDatabase();
        if (database) *database = db;
        Study::initOnServer(s, RegistryServer::fromUrl(pg_->url(db)));
        return s;
    }

  private slots:
    void initTestCase() {
        if (const QString why = test::PgCluster::unavailableReason(); !why.isEmpty()) QSKIP(qPrintable(why));
        pg_ = std::make_unique<test::PgCluster>();
        QVERIFY2(pg_->error().isEmpty(), qPrintable(pg_->error()));
    }

    // study init: the schema and registry.conf (0600, no password), no study.sqlite; then the same
    // Study as on SQLite: patients, trials, reviews, search, the audit naming user and workstation.
    void initCreatesAServerRegistryUsedByEveryCall() {
        QTemporaryDir dir;
        const QString s = dir.filePath("clinic");
        const QString db = pg_->createDatabase();
        QVERIFY_THROWS_EXCEPTION(StorageError, RegistryServer::fromUrl("postgresql://u:secret@h:1/x"));
        qputenv("SWAYLAB_WORKSTATION", "room-a");
        Study::initOnServer(s, RegistryServer::fromUrl(pg_->url(db)));
        QVERIFY(QFile::exists(s + "/registry.conf"));
        QVERIFY(!QFile::exists(s + "/study.sqlite"));
        struct stat st {};
        QCOMPARE(::stat(QFile::encodeName(s + "/registry.conf").constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        QFile conf(s + "/registry.conf");
        QVERIFY(conf.open(QIODevice::ReadOnly));
        const QByteArray text = conf.readAll();
        QVERIFY2(text.contains("database=" + db.toUtf8()) && text.contains("sslmode=prefer") &&
                     !text.toLower().contains("password="),
                 text.constData());
        // A second init on the same database is refused: it holds a registry.
        QTemporaryDir other;
        QVERIFY_THROWS_EXCEPTION(
            StorageError, Study::initOnServer(other.filePath("x"), RegistryServer::fromUrl(pg_->url(db))));
        {
            Study st(s);
            QCOMPARE(st.schemaVersion(), kRegistrySchemaVersion);
            QVERIFY(st.server().has_value());
            const qint64 a = st.addPatient(person("Müller, Anna", "MRN-1"));
            const qint64 b = st.addPatient(person("Moreau, Jean", "MRN-2"));
            QVERIFY(a > 0 && b > a);
            const Recording rec = shortTrial(3);
            const TrialResult r = analyze(rec, AnalysisOptions{});
            const QString uuid = st.storeTrial(rec, infoFor(a, "eo-firm"), &r);
            QVERIFY(QFile::exists(st.trialPath(uuid)));
            st.setReview(uuid, "rejected", "stepped off", "");
            const auto t = st.trial(uuid);
            QVERIFY(t);
            QCOMPARE(t->review_status, QString("rejected"));
            QCOMPARE(t->duration_s, rec.duration());                 // a double on the server, not a float
            QCOMPARE(st.listPatients("mü").size(), std::size_t{1});  // a prefix, regardless of case
            QCOMPARE(st.listPatients("M").size(), std::size_t{3 - 1});
            QCOMPARE(st.listPatients("MRN-2").front().id, b);
            QCOMPARE(st.listPatients("50%").size(), std::size_t{0});
            QCOMPARE(st.listPatients().front().name, QString("Moreau, Jean"));
            QCOMPARE(st.listPatients().back().last_visit.left(4),
                     QString::number(QDate::currentDate().year()));
            QCOMPARE(st.nextRepetition(a, "eo-firm",
                                       QString::fromStdString(t->recorded_utc.toStdString()).left(10)),
                     2);
            st.deleteTrial(uuid);
            QVERIFY(st.listTrials().empty());
            st.restoreTrial(uuid);
            QCOMPARE(st.listTrials().size(), std::size_t{1});
            QCOMPARE(st.integrityCheck(), QString("ok"));
            const RegistryInfo info = st.info();
            QCOMPARE(info.engine, QString("postgresql"));
            QCOMPARE(info.patients, 2);
            QCOMPARE(info.workstations, QStringList{"room-a"});
            QVERIFY(info.can_delete);
        }
        QSqlQuery q(pg_->connection(db));
        QVERIFY(q.exec("SELECT who, workstation, action FROM audit_log ORDER BY id"));
        QStringList actions;
        while (q.next()) {
            QVERIFY(!q.value(0).toString().isEmpty());
            QCOMPARE(q.value(1).toString(), QString("room-a"));
            actions << q.value(2).toString();
        }
        QCOMPARE(actions, (QStringList{"init", "create", "create", "create", "review", "delete", "restore"}));
        qunsetenv("SWAYLAB_WORKSTATION");
    }

    // The database itself refuses a second live patient with an MRN (the application's check can
    // be raced by another workstation): an insert past the check fails, and Study says so.
    void mrnsAreUniqueInTheDatabase() {
        QTemporaryDir dir;
        const QString db = pg_->createDatabase();
        Study::initOnServer(dir.filePath("s"), RegistryServer::fromUrl(pg_->url(db)));
        Study a(dir.filePath("s"));
        a.addPatient(person("First", "DUP-1"));
        QVERIFY(
            !pg_->execute("INSERT INTO patients (mrn, name, height_cm, mass_kg, created_utc) VALUES "
                          "('DUP-1', 'Racer', 170, 70, 'now')",
                          db));
        QVERIFY2(pg_->error().contains("patients_mrn_live"), qPrintable(pg_->error()));
        try {
            a.addPatient(person("Second", "DUP-1"));
            QFAIL("a duplicate MRN was stored");
        } catch (const StorageError& e) {
            QVERIFY2(QString(e.what()).contains("MRN DUP-1 already belongs to First"), e.what());
        }
        // Deleted patients free their MRN; patients without one are not constrained.
        a.deletePatient(a.listPatients().front().id);
        a.addPatient(person("Second", "DUP-1"));
        a.addPatient(person("No MRN 1"));
        a.addPatient(person("No MRN 2"));
        QCOMPARE(a.listPatients().size(), std::size_t{3});
    }

    // swaylab_examiner records and reviews; only swaylab_admin deletes and restores: the server
    // refuses the examiner's delete (a column privilege), and canDelete() says so for the GUI.
    void anExaminerCannotDeleteAnAdminCan() {
        QTemporaryDir dir;
        const QString s = serverStudy(dir);
        QVERIFY2(pg_->createRole("exam1", "swaylab_examiner") && pg_->createRole("boss1", "swaylab_admin"),
                 qPrintable(pg_->error()));
        qint64 pid = 0;
        QString uuid;
        {
            Study ex(s, {}, SignIn{"exam1", {}});
            QVERIFY(!ex.canDelete());
            QCOMPARE(ex.info().role, QString("exam1"));
            pid = ex.addPatient(person("Examined", "E-1"));
            const Recording rec = shortTrial(5);
            uuid = ex.storeTrial(rec, infoFor(pid, "ec-firm"), nullptr);
            ex.setReview(uuid, "accepted", "", "fine");
            Patient edited = *ex.patient(pid);
            edited.mass_kg = 70;
            ex.editPatient(pid, edited);
            try {
                ex.deleteTrial(uuid);
                QFAIL("an examiner deleted a trial");
            } catch (const StorageError& e) {
                QVERIFY2(QString(e.what()).contains("exam1 may not do this") &&
                             QString(e.what()).contains("swaylab_admin"),
                         e.what());
            }
            QVERIFY_THROWS_EXCEPTION(StorageError, ex.deletePatient(pid));
            QCOMPARE(ex.listTrials().size(), std::size_t{1});
        }
        Study boss(s, {}, SignIn{"boss1", {}});
        QVERIFY(boss.canDelete());
        boss.deleteTrial(uuid);
        boss.deletePatient(pid);
        QVERIFY(boss.listPatients().empty());
        boss.restorePatient(pid);
        QCOMPARE(boss.listPatients().size(), std::size_t{1});
    }

    // The batch lock is the server's advisory lock: a second holder (another workstation) is
    // refused, naming the holder; it is free again when the first goes.
    void theBatchLockIsHeldInTheDatabase() {
        QTemporaryDir dir;
        const QString s = serverStudy(dir);
        Study a(s), b(s);
        {
            const BatchLock held(a, "a re-analysis (test)");
            try {
                const BatchLock second(b, "an export");
                QFAIL("two batch locks at once");
            } catch (const StorageError& e) {
                QVERIFY2(QString(e.what()).contains("another batch operation is running") &&
                             QString(e.what()).contains("swaylab "),
                         e.what());
            }
            QVERIFY(!QFile::exists(s + "/.batch.lock"));
        }
        const BatchLock again(b, "an export");
    }

    // The server goes down during a recording: the trial file is written, its registration
    // fails (said, never reported done), the journal is kept; once the server is back, the trial is
    // registered from it, by this workstation.
    void aTrialRecordedWhileTheServerIsDownIsRegisteredLater() {
        QTemporaryDir dir;
        const QString s = serverStudy(dir);
        Study st(s);
        const qint64 pid = st.addPatient(person("Offline", "OFF-1"));
        const Recording rec = shortTrial(11);
        TrialInfo info = infoFor(pid, "eo-firm");
        info.uuid = newUuid().toStdString();
        const QString uuid = QString::fromStdString(info.uuid);
        {
            JournalWriter j(st.journalPath(uuid).toStdString(), rec, info);
            SampleBlock blk;
            blk.data = rec;
            j.append(blk);
            pg_->stop();
            try {
                st.storeTrial(rec, info, nullptr);
                QFAIL("a trial was reported stored while the server was down");
            } catch (const StorageError& e) {
                QVERIFY2(QString(e.what()).contains("PostgreSQL server 127.0.0.1:"), e.what());
            }
            try {
                (void)st.listPatients();
                QFAIL("a read succeeded with the server down");
            } catch (const StorageError& e) {
                const QString m = e.what();
                QVERIFY2(m.contains("PostgreSQL server 127.0.0.1:") && !m.contains('\n'), e.what());
            }
        }
        QVERIFY(QFile::exists(st.trialPath(uuid)));
        QVERIFY(QFile::exists(st.journalPath(uuid)));
        QCOMPARE(st.registerWaitingTrials(), std::size_t{1});  // still down: kept
        QVERIFY(pg_->start());
        QCOMPARE(st.registerWaitingTrials(), std::size_t{0});
        const auto trials = st.listTrials();
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].uuid, uuid);
        QCOMPARE(trials[0].samples, static_cast<qint64>(rec.recordedSamples()));
        QVERIFY(!QFile::exists(st.journalPath(uuid)));
    }

    // study migrate: every table of an SQLite study with reviews, deletes and audit arrives on the
    // server with every field equal; the study then uses the server, the old file is kept aside.
    void migrationCopiesEveryFieldAndSwitchesOver() {
        QTemporaryDir dir;
        const QString s = dir.filePath("s");
        {
            Study st(s);
            const qint64 a = st.addPatient(person("Alpha", "A-1"));
            const qint64 b = st.addPatient(person("Beta", "B-1"));
            st.addPatient(person("Gamma"));
            QString last;
            for (unsigned i = 0; i < 3; ++i) {
                const Recording rec = shortTrial(20 + i);
                const TrialResult r = analyze(rec, AnalysisOptions{});
                last = st.storeTrial(rec, infoFor(i == 2 ? b : a, i ? "ec-firm" : "eo-firm"), &r);
            }
            st.setReview(last, "rejected", "arms moved", "noted by the examiner");
            st.deletePatient(b);
        }
        QSqlDatabase old = QSqlDatabase::addDatabase("QSQLITE", "old-registry");
        old.setDatabaseName(s + "/study.sqlite");
        QVERIFY(old.open());
        QMap<QString, QStringList> before;
        for (const char* t : {"patients", "sessions", "trials", "audit_log", "pending_results"})
            before[t] = rowsOf(old, t);
        old.close();
        const QString db = pg_->createDatabase();
        const auto counts = Study::migrateToServer(s, RegistryServer::fromUrl(pg_->url(db)));
        QCOMPARE(counts.size(), std::size_t{5});
        QCOMPARE(counts[0].second, 3);
        QCOMPARE(counts[2].second, 3);
        QVERIFY(!QFile::exists(s + "/study.sqlite"));
        QCOMPARE(QDir(s).entryList({"study.sqlite.migrated-*"}, QDir::Files).size(), 1);
        QVERIFY(QFile::exists(s + "/registry.conf"));
        QSqlDatabase server = pg_->connection(db);
        for (auto it = before.cbegin(); it != before.cend(); ++it) {
            QStringList after = rowsOf(server, it.key());
            if (it.key() == "audit_log") {  // plus the migration's own entry
                QCOMPARE(after.size(), it.value().size() + 1);
                after.erase(std::remove_if(after.begin(), after.end(),
                                           [](const QString& r) { return r.contains("action=migrate"); }),
                            after.end());
            }
            QCOMPARE(after, it.value());
        }
        Study st(s);
        QCOMPARE(st.listPatients().size(), std::size_t{2});
        QCOMPARE(st.listTrials().size(), std::size_t{3});
        const qint64 next = st.addPatient(person("Delta"));  // the ids continue after the copied ones
        QCOMPARE(next, 4);
        QVERIFY_THROWS_EXCEPTION(StorageError,
                                 Study::migrateToServer(s, RegistryServer::fromUrl(pg_->url(db))));
        QSqlDatabase::removeDatabase("old-registry");
    }
};

QTEST_GUILESS_MAIN(TestRegistryServer)
#include "tst_registry_server.moc"
