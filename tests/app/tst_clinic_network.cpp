// A clinic network: several workstations (swaylab-cli processes with their own SWAYLAB_WORKSTATION)
// on one study whose registry is on a real PostgreSQL 15 server (a throw-away cluster). Labelled
// postgresql: scripts/run-tests fails a skip when the server is installed.
#include <signal.h>

#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QSet>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <memory>

#include "pg_cluster.h"
#include "swaylab/storage/trial_file.h"

namespace {
struct Run {
    int code;
    QByteArray out, err;
};
QProcessEnvironment envFor(const QString& workstation, const QString& role = {}) {
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.insert("SWAYLAB_WORKSTATION", workstation);
    if (!role.isEmpty()) e.insert("PGUSER", role);
    return e;
}
Run cli(const QString& workstation, const QStringList& args, const QString& role = {}) {
    QProcess p;
    p.setProcessEnvironment(envFor(workstation, role));
    p.start(SWAYLAB_CLI, args);
    p.waitForFinished(180000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}
QJsonArray json(const Run& r) {
    return QJsonDocument::fromJson(r.out).array();
}
// What a reader of a PDF sees: its text (pdftotext) and every page drawn at 60 dpi (pdftoppm), the
// pages' PNG bytes appended. (The PDF's own bytes differ between two processes: its creation time,
// and Qt writes the fonts' objects in an order of its own.)
QByteArray pdfAsSeen(const QString& path) {
    QProcess text;
    text.start("pdftotext", {"-layout", path, "-"});
    text.waitForFinished(60000);
    QByteArray seen = text.readAllStandardOutput();
    QTemporaryDir pages;
    QProcess draw;
    draw.start("pdftoppm", {"-r", "60", "-png", path, pages.filePath("p")});
    draw.waitForFinished(120000);
    for (const QString& png : QDir(pages.path()).entryList({"*.png"}, QDir::Files, QDir::Name)) {
        QFile f(pages.filePath(png));
        if (f.open(QIODevice::ReadOnly)) seen += png.toUtf8() + f.readAll();
    }
    return seen;
}
}  // namespace

class TestClinicNetwork : public QObject {
    Q_OBJECT
    std::unique_ptr<swaylab::test::PgCluster> pg_;
    QTemporaryDir files_;
    QString trialFile_;

    QString newStudy(const QString& name, QString* database = nullptr) {
        const QString s = files_.filePath(name);
        const QString db = pg_->createDatabase();
        if (database) *database = db;
        const Run r = cli("admin", {"study", "init", "--study", s, "--registry", pg_->url(db)});
        if (r.code != 0) qWarning("%s", r.err.constData());
        return r.code == 0 ? s : QString();
    }

    // A new study on the server with one patient (name and MRN `mrn`), added by room-a.
    QString studyWithPatient(const QString& name, const QString& mrn, QString* database = nullptr) {
        const QString s = newStudy(name, database);
        if (s.isEmpty()) return s;
        const Run r = cli("room-a", {"patients", "--study", s, "add", "--name", mrn, "--mrn", mrn,
                                     "--height-cm", "170", "--mass-kg", "70"});
        return r.code == 0 ? s : QString();
    }
    // `record` of a quiet stance of `seconds` by room-a, started and recording.
    bool startRecording(QProcess& rec, const QString& s, const QString& mrn, int seconds) {
        rec.setProcessEnvironment(envFor("room-a"));
        rec.start(SWAYLAB_CLI, {"record", "--study", s, "--patient", mrn, "--protocol", "quiet-stance",
                                "--duration", QString::number(seconds)});
        return rec.waitForReadyRead(20000) && rec.readLine().startsWith("recording ");
    }

  private slots:
    void initTestCase() {
        if (const QString why = swaylab::test::PgCluster::unavailableReason(); !why.isEmpty())
            QSKIP(qPrintable(why));
        pg_ = std::make_unique<swaylab::test::PgCluster>();
        QVERIFY2(pg_->error().isEmpty(), qPrintable(pg_->error()));
        trialFile_ = files_.filePath("t.h5");
        QCOMPARE(
            cli("x", {"simulate", "--out", trialFile_, "--duration", "12", "--seed", "9", "--no-imu"}).code,
            0);
    }
    void cleanupTestCase() { pg_.reset(); }

    // Two workstations add patients, import and record at once, and both try the same MRN: every
    // row is there, each MRN once, every trial row has its file and every file its row.
    void twoWorkstationsAtOnce() {
        const QString s = newStudy("two");
        QVERIFY(!s.isEmpty());
        const int n = 6;
        QList<QProcess*> procs;
        for (const QString ws : {"room-a", "room-b"}) {
            // One shell per workstation, its commands in sequence; the two shells at the same time.
            QString script = "set -u\n";
            script +=
                QString(
                    "'%1' patients --study '%2' add --name 'Shared Mrn %3' --mrn SHARED-1 --height-cm 170 "
                    "--mass-kg 70 >/dev/null 2>>'%2.%3.err' || echo shared-refused >&2\n")
                    .arg(SWAYLAB_CLI, s, ws);
            for (int i = 0; i < n; ++i) {
                const QString mrn = QString("%1-%2").arg(ws).arg(i);
                script += QString(
                              "'%1' patients --study '%2' add --name 'Patient %3' --mrn %3 --height-cm 170 "
                              "--mass-kg 70 >/dev/null || exit 11\n"
                              "'%1' import --study '%2' --patient %3 --condition eo-firm '%4' >/dev/null || "
                              "exit 12\n")
                              .arg(SWAYLAB_CLI, s, mrn, trialFile_);
                if (i % 2 == 0)
                    script +=
                        QString(
                            "'%1' record --study '%2' --patient %3 --protocol quiet-stance --duration 2 "
                            "--seed %4 >/dev/null || exit 13\n")
                            .arg(SWAYLAB_CLI, s, mrn)
                            .arg(i + 1);
            }
            auto* p = new QProcess(this);
            p->setProcessEnvironment(envFor(ws));
            p->start("bash", {"-c", script});
            procs << p;
        }
        for (QProcess* p : procs) {
            QVERIFY(p->waitForFinished(300000));
            QVERIFY2(p->exitCode() == 0, p->readAllStandardError().constData());
        }
        const Run pl = cli("room-c", {"patients", "--study", s, "list", "--json"});
        QCOMPARE(pl.code, 0);
        const QJsonArray patients = json(pl);
        QCOMPARE(patients.size(), 2 * n + 1);  // the shared MRN once
        QSet<QString> mrns;
        for (const auto& p : patients) mrns.insert(p.toObject()["mrn"].toString());
        QCOMPARE(mrns.size(), 2 * n + 1);
        QVERIFY(mrns.contains("SHARED-1"));
        const Run tr = cli("room-c", {"trials", "--study", s, "--json"});
        QCOMPARE(tr.code, 0);
        const QJsonArray trials = json(tr);
        QCOMPARE(trials.size(), 2 * (n + n / 2));
        QSet<QString> rows;
        for (const auto& t : trials) {
            const QString uuid = t.toObject()["uuid"].toString();
            rows.insert(uuid);
            QVERIFY2(QFileInfo::exists(s + "/trials/" + uuid + ".h5"), qPrintable(uuid));
        }
        QCOMPARE(QDir(s + "/trials").entryList({"*.h5"}, QDir::Files).size(), rows.size());
        // Each workstation's name in the audit log, and no SQLite file anywhere.
        const Run info = cli("room-c", {"study", "info", "--study", s, "--json"});
        const QJsonObject o = QJsonDocument::fromJson(info.out).object();
        QCOMPARE(o["engine"].toString(), QString("postgresql"));
        const QStringList seen = o["workstations"].toVariant().toStringList();
        QVERIFY2(seen.contains("room-a") && seen.contains("room-b") && seen.contains("admin"),
                 qPrintable(seen.join(",")));
        QVERIFY(!QFile::exists(s + "/study.sqlite"));
    }

    // A workstation killed with SIGKILL mid-recording: another workstation opening the study leaves
    // its journal alone (it may be recording on an NFS mount where flock means nothing); the killed
    // one, opening the study again, recovers it. A SIGKILL mid-import leaves no row without a file.
    void aKilledWorkstationsJournalIsRecoveredByItAlone() {
        const QString s = studyWithPatient("killed", "K-1");
        QVERIFY(!s.isEmpty());
        QProcess rec;
        QVERIFY(startRecording(rec, s, "K-1", 20));
        QTest::qSleep(1500);
        ::kill(static_cast<pid_t>(rec.processId()), SIGKILL);
        QVERIFY(rec.waitForFinished(5000));
        QCOMPARE(QDir(s + "/journal/room-a").entryList({"*.part"}, QDir::Files).size(), 1);
        const Run other = cli("room-b", {"trials", "--study", s, "--json"});
        QCOMPARE(other.code, 0);
        QCOMPARE(json(other).size(), 0);
        QCOMPARE(QDir(s + "/journal/room-a").entryList({"*.part"}, QDir::Files).size(), 1);
        const Run own = cli("room-a", {"trials", "--study", s, "--json"});
        QCOMPARE(own.code, 0);
        const QJsonArray t = json(own);
        QCOMPARE(t.size(), 1);
        QCOMPARE(t[0].toObject()["status"].toString(), QString("recovered"));
        QCOMPARE(QDir(s + "/journal/room-a").entryList({"*.part"}, QDir::Files).size(), 0);

        // An import of 60 files killed after its fifth stored trial (it reads and analyses them all
        // first: minutes in the sanitizer build).
        QStringList args{"import", "--study", s, "--patient", "K-1", "--condition", "eo-firm"};
        for (int i = 0; i < 60; ++i) args << trialFile_;
        QProcess imp;
        imp.setProcessEnvironment(envFor("room-b"));
        imp.start(SWAYLAB_CLI, args);
        for (int lines = 0; lines < 5;) {
            QVERIFY(imp.waitForReadyRead(300000));
            while (imp.canReadLine()) imp.readLine(), ++lines;
        }
        ::kill(static_cast<pid_t>(imp.processId()), SIGKILL);
        QVERIFY(imp.waitForFinished(5000));
        const Run after = cli("room-b", {"trials", "--study", s, "--json"});
        QCOMPARE(after.code, 0);
        const QJsonArray rows = json(after);
        qInfo("import killed after its 5th trial: %lld rows (the recovered one and the imported)",
              static_cast<long long>(rows.size()));
        QVERIFY2(rows.size() >= 6 && rows.size() < 61, qPrintable(QString::number(rows.size())));
        for (const auto& r : rows)
            QVERIFY(QFileInfo::exists(s + "/trials/" + r.toObject()["uuid"].toString() + ".h5"));
    }

    // The server stops during a recording: the trial is kept (file and journal), the command says
    // so and fails; after the restart the same workstation registers it.
    void serverStoppedDuringARecording() {
        const QString s = studyWithPatient("down", "D-1");
        QVERIFY(!s.isEmpty());
        QProcess rec;
        QVERIFY(startRecording(rec, s, "D-1", 3));
        pg_->stop();
        QVERIFY(rec.waitForFinished(60000));
        const QByteArray err = rec.readAllStandardError();
        QCOMPARE(rec.exitCode(), 1);
        QVERIFY2(err.contains("not registered") && err.contains("PostgreSQL server 127.0.0.1"),
                 err.constData());
        QCOMPARE(QDir(s + "/trials").entryList({"*.h5"}, QDir::Files).size(), 1);
        QCOMPARE(QDir(s + "/journal/room-a").entryList({"*.part"}, QDir::Files).size(), 1);
        // Reads fail on one line naming the server.
        const Run down = cli("room-a", {"trials", "--study", s});
        QCOMPARE(down.code, 1);
        QVERIFY2(down.err.contains("PostgreSQL server 127.0.0.1") && down.err.count('\n') == 1,
                 down.err.constData());
        QVERIFY(pg_->start());
        const Run back = cli("room-a", {"trials", "--study", s, "--json"});
        QCOMPARE(back.code, 0);
        const QJsonArray t = json(back);
        QCOMPARE(t.size(), 1);
        QCOMPARE(t[0].toObject()["status"].toString(), QString("complete"));
        QCOMPARE(QDir(s + "/journal/room-a").entryList({"*.part"}, QDir::Files).size(), 0);
    }

    // A role without delete rights cannot delete: the CLI fails with one line naming the rule.
    void anExaminerCannotDeleteFromTheCli() {
        const QString s = newStudy("roles");
        QVERIFY(!s.isEmpty());
        QVERIFY2(pg_->createRole("exam2", "swaylab_examiner"), qPrintable(pg_->error()));
        const Run add = cli("room-a",
                            {"patients", "--study", s, "add", "--name", "R", "--mrn", "R-1", "--height-cm",
                             "170", "--mass-kg", "70"},
                            "exam2");
        QCOMPARE(add.code, 0);
        const Run del = cli("room-a", {"patients", "--study", s, "delete", add.out.trimmed()}, "exam2");
        QCOMPARE(del.code, 1);
        QVERIFY2(del.err.contains("exam2 may not do this") && del.err.count('\n') == 1, del.err.constData());
        const Run info = cli("room-a", {"study", "info", "--study", s}, "exam2");
        QVERIFY2(info.out.contains("signed in as:  exam2 (records and reviews; may not delete)"),
                 info.out.constData());
        QCOMPARE(cli("room-a", {"patients", "--study", s, "delete", add.out.trimmed()}).code,
                 0);  // the owner
    }

    // batch --reanalyze on two workstations at once: they share the study's trials through the
    // queue in the database (each trial once), and every trial file ends with the new conventions.
    void aReanalysisIsSharedByTwoWorkstations() {
        QString db;
        const QString s = studyWithPatient("shared-batch", "B-1", &db);
        QVERIFY(!s.isEmpty());
        QStringList args{"import", "--study", s, "--patient", "B-1", "--condition", "eo-firm"};
        const int n = 80;
        for (int i = 0; i < n; ++i) args << trialFile_;
        QCOMPARE(cli("room-a", args).code, 0);
        QList<QProcess*> procs;
        for (const QString ws : {"room-a", "room-b"}) {
            auto* p = new QProcess(this);
            p->setProcessEnvironment(envFor(ws));
            p->start(SWAYLAB_CLI, {"batch", "--study", s, "--reanalyze", "--preset", "prieto1996"});
            procs << p;
        }
        int sum = 0;
        QList<int> each;
        for (QProcess* p : procs) {
            QVERIFY(p->waitForFinished(300000));
            const QByteArray out = p->readAllStandardOutput();
            QVERIFY2(p->exitCode() == 0, p->readAllStandardError().constData());
            const QRegularExpressionMatch m =
                QRegularExpression("re-analysed (\\d+) trial").match(QString::fromUtf8(out));
            QVERIFY2(m.hasMatch(), out.constData());
            each << m.captured(1).toInt();
            sum += each.back();
        }
        qInfo("re-analysis of %d trials: room-a %d, room-b %d", n, each[0], each[1]);
        QCOMPARE(sum, n);  // each trial once
        QVERIFY2(each[0] > 0 && each[1] > 0,
                 qPrintable(QString("room-a %1, room-b %2").arg(each[0]).arg(each[1])));
        QSqlDatabase c = pg_->connection(db);
        QSqlQuery q(c);
        QVERIFY(q.exec("SELECT (SELECT COUNT(*) FROM work_queue), (SELECT COUNT(*) FROM work_job)") &&
                q.next());
        QCOMPARE(q.value(0).toInt(), 0);
        QCOMPARE(q.value(1).toInt(), 0);
        QVERIFY(q.exec("SELECT COUNT(DISTINCT workstation) FROM audit_log WHERE action = 'reanalyze'") &&
                q.next());
        QCOMPARE(q.value(0).toInt(), 2);
        for (const QString& f : QDir(s + "/trials").entryList({"*.h5"}, QDir::Files)) {
            const auto tf = swaylab::readTrialFile((s + "/trials/" + f).toStdString());
            bool prieto = false;
            for (const auto& [k, v] : tf.conventions) prieto |= (k == "preset" && v == "prieto1996");
            QVERIFY2(prieto, qPrintable(f));
        }
    }

    // study migrate: an SQLite study moves to the server; the report of a patient is the same
    // document before and after (but for its creation time), and `study info` says where it went.
    void migrationKeepsTheReport() {
        const QString s = files_.filePath("sqlite-study");
        QCOMPARE(cli("room-a",
                     {"patients", "--study", s, "add", "--name", "Mig Rated", "--mrn", "M-1", "--height-cm",
                      "165", "--mass-kg", "61", "--birth-date", "1950-02-03", "--sex", "F"})
                     .code,
                 0);
        QCOMPARE(
            cli("room-a", {"import", "--study", s, "--patient", "M-1", "--condition", "eo-firm", trialFile_})
                .code,
            0);
        QCOMPARE(
            cli("room-a", {"import", "--study", s, "--patient", "M-1", "--condition", "ec-firm", trialFile_})
                .code,
            0);
        QVERIFY(QFile::exists(s + "/study.sqlite"));
        const QString before = files_.filePath("before.pdf"), after = files_.filePath("after.pdf");
        QCOMPARE(cli("room-a", {"report", "--study", s, "--patient", "M-1", "--out", before}).code, 0);
        const QString db = pg_->createDatabase();
        const Run m = cli("room-a", {"study", "migrate", "--study", s, "--to", pg_->url(db)});
        QVERIFY2(m.code == 0, m.err.constData());
        QVERIFY2(m.out.contains("1 patients") && m.out.contains("2 trials"), m.out.constData());
        QVERIFY(!QFile::exists(s + "/study.sqlite"));
        const Run info = cli("room-b", {"study", "info", "--study", s, "--json"});
        const QJsonObject o = QJsonDocument::fromJson(info.out).object();
        QCOMPARE(o["engine"].toString(), QString("postgresql"));
        QCOMPARE(o["schema_version"].toInt(), 5);
        QCOMPARE(o["trials"].toInt(), 2);
        QCOMPARE(cli("room-b", {"report", "--study", s, "--patient", "M-1", "--out", after}).code, 0);
        const QByteArray a = pdfAsSeen(before), b = pdfAsSeen(after);
        QVERIFY2(a.contains("Mig Rated") && a.contains("p-1.png") && a.contains("p-2.png"),
                 a.left(300).constData());
        if (a != b) {
            QFile::copy(before, QDir::tempPath() + "/swaylab-migration-before.pdf");
            QFile::copy(after, QDir::tempPath() + "/swaylab-migration-after.pdf");
        }
        QVERIFY2(a == b, "the report changed with the migration (both kept in the temporary folder)");
        // A second migration is refused: the registry is on the server now.
        QCOMPARE(cli("room-a", {"study", "migrate", "--study", s, "--to", pg_->url(db)}).code, 1);
    }
};

QTEST_GUILESS_MAIN(TestClinicNetwork)
#include "tst_clinic_network.moc"
