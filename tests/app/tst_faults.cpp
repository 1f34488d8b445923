// Faults at the boundary: a full disk (RLIMIT_FSIZE in the child) and a corrupted trial file give a
// clear error, and nothing already stored is damaged.
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <QElapsedTimer>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QtTest>

#include "separate_entry.h"
#include "swaylab/core/simulation.h"
#include "swaylab/devices/replay_device.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/study.h"

#include "fixtures.h"

using namespace swaylab;

namespace {
struct Run {
    int code;
    QByteArray out, err;
};
Run cli(const QStringList& args, rlim_t fileLimit = RLIM_INFINITY, bool asNobody = false) {
    QProcess p;
    p.setChildProcessModifier([fileLimit, asNobody] {
        if (asNobody) {  // another user, who may read the study but not write it
            if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(99);
        }
        if (fileLimit != RLIM_INFINITY) {
            rlimit r{fileLimit, fileLimit};
            ::setrlimit(RLIMIT_FSIZE, &r);
        }
    });
    p.start(SWAYLAB_CLI, args);
    p.waitForFinished(120000);
    return {p.exitCode(), p.readAllStandardOutput(), p.readAllStandardError()};
}
// A study at `study` with one patient (MRN `mrn`) and one imported trial simulated into `trial`
// (`seconds` long), made through the CLI as a user would.
bool studyWithOneTrial(const QString& study, const QString& mrn, const QString& trial, int seconds = 5) {
    return cli({"patients", "--study", study, "add", "--name", "Test Patient", "--height-cm", "170",
                "--mass-kg", "70", "--mrn", mrn})
                   .code == 0 &&
           cli({"simulate", "--out", trial, "--duration", QString::number(seconds)}).code == 0 &&
           cli({"import", "--study", study, "--patient", mrn, trial}).code == 0;
}
}  // namespace

class TestFaults : public QObject {
    Q_OBJECT
  private slots:
    void fullDiskLeavesTheStudyIntact() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        const auto add = cli({"patients", "--study", study, "add", "--name", "Disk Test", "--height-cm",
                              "170", "--mass-kg", "70"});
        QCOMPARE(add.code, 0);
        const QString pid = QString::fromLatin1(add.out.trimmed());
        const QString small = dir.filePath("small.h5"), big = dir.filePath("big.h5");
        QCOMPARE(cli({"simulate", "--out", small, "--duration", "5"}).code, 0);
        QCOMPARE(cli({"simulate", "--out", big, "--duration", "300", "--fp-rate", "1000"}).code, 0);
        QCOMPARE(cli({"import", "--study", study, "--patient", pid, small}).code, 0);
        const QByteArray before = [&] {
            QFile f(study + "/study.sqlite");
            f.open(QIODevice::ReadOnly);
            return f.readAll();
        }();
        // 1 MB per file: the 300-s trial file cannot be written.
        const auto r = cli({"import", "--study", study, "--patient", pid, big}, 1 << 20);
        QCOMPARE(r.code, 1);
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY2(r.err.contains(".h5") && (r.err.contains("disk full") || r.err.contains("too large")),
                 r.err.constData());
        // No temporary file left, the registry still opens, passes its check, and holds the first trial only.
        QStringList leftovers = QDir(study + "/trials").entryList(QDir::Files | QDir::Hidden);
        QCOMPARE(leftovers.size(), 1);
        Study s(study);
        QCOMPARE(s.integrityCheck(), QString("ok"));
        QCOMPARE(s.listTrials().size(), std::size_t{1});
        QVERIFY(readTrialFile(s.trialPath(s.listTrials().front().uuid).toStdString()).recording.samples() ==
                500);
        // The registry file itself unchanged by the failed import (nothing half-written).
        QFile after(study + "/study.sqlite");
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), before);
    }
    // Under a file-size limit (ulimit -f) every writing command fails cleanly: one line, exit 1,
    // no temporary left beside its output (it was killed by SIGXFSZ, exit 153, with .tmp-PID files).
    void fileSizeLimitIsAWriteError() {
        QTemporaryDir dir;
        const QString out = dir.filePath("big.h5");
        const auto sim = cli({"simulate", "--out", out, "--duration", "300", "--fp-rate", "1000"}, 100 << 10);
        QCOMPARE(sim.code, 1);
        QCOMPARE(sim.err.count('\n'), 1);
        QVERIFY2(sim.err.contains("big.h5"), sim.err.constData());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList());
        const QString small = dir.filePath("small.h5");
        QCOMPARE(cli({"simulate", "--out", small, "--duration", "300", "--fp-rate", "1000"}).code, 0);
        const auto conv = cli({"convert", small, dir.filePath("out.csv")}, 100 << 10);
        QCOMPARE(conv.code, 1);
        QVERIFY2(conv.err.contains("out.csv"), conv.err.constData());
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot),
                 QStringList{"small.h5"});
    }
    // A zero-byte or garbage study.sqlite beside trial files was taken for a new, empty study (every
    // patient gone, exit 0): refused naming the file and the way out; --rebuild-index sets it aside
    // (saying where) and rebuilds the registry from the trial files.
    void damagedRegistryIsRefusedAndRebuilt() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s"), trial = dir.filePath("t.h5");
        QVERIFY(studyWithOneTrial(study, "R-1", trial));
        for (const QByteArray& damage : {QByteArray(), QByteArray("not a database\n")}) {
            for (const char* side : {"/study.sqlite-wal", "/study.sqlite-shm"}) QFile::remove(study + side);
            QFile db(study + "/study.sqlite");
            QVERIFY(db.open(QIODevice::WriteOnly | QIODevice::Truncate));
            db.write(damage);
            db.close();
            const auto list = cli({"patients", "--study", study, "list"});
            QCOMPARE(list.code, 1);
            QCOMPARE(list.err.count('\n'), 1);
            QVERIFY2(
                list.err.contains((study + "/study.sqlite").toUtf8()) && list.err.contains("--rebuild-index"),
                list.err.constData());
            QCOMPARE(QFileInfo(study + "/study.sqlite").size(), damage.size());  // nothing changed
            const auto rebuild = cli({"batch", "--study", study, "--rebuild-index"});
            QVERIFY2(rebuild.code == 0, rebuild.err.constData());
            QVERIFY2(rebuild.out.contains("set aside as") && rebuild.out.contains("study.sqlite.damaged-"),
                     rebuild.out.constData());
            QVERIFY(rebuild.out.contains("rebuilt 1 trial row(s)"));
            Study s(study);
            QCOMPARE(s.listTrials().size(), std::size_t{1});
            QCOMPARE(s.integrityCheck(), QString("ok"));
            QTest::qWait(1100);  // the next set-aside name has another second
        }
        QCOMPARE(QDir(study).entryList({"study.sqlite.damaged-*"}, QDir::Files).size(), 2);
    }
    // A real full filesystem (a loop-mounted 8-MB ext4 image): every writing command fails with one
    // line naming the path, prints no id, leaves no temporary, and what it said was not stored is
    // not there once space is back; what was stored before is intact.
    void realFullDiskNeverReportsWhatWasNotStored() {
        SWAYLAB_SEPARATE_ENTRY();
        QTemporaryDir dir;
        const QString image = dir.filePath("disk.ext4"), mnt = dir.filePath("mnt");
        QDir().mkpath(mnt);
        auto sh = [](const QString& program, const QStringList& args) {
            QProcess p;
            p.start(program, args);
            return p.waitForFinished(60000) && p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
        };
        if (::geteuid() != 0 || !sh("truncate", {"-s", "8M", image}) || !sh("mkfs.ext4", {"-q", image}) ||
            !sh("mount", {"-o", "loop", image, mnt}))
            QSKIP(
                "cannot loop-mount an ext4 image here (needs root and a loop device): no real full-disk "
                "test");
        struct Unmount {
            QString at;
            ~Unmount() { QProcess::execute("umount", {at}); }
        } unmount{mnt};
        const QString study = mnt + "/study", trial = dir.filePath("t.h5");
        QVERIFY(studyWithOneTrial(study, "F-1", trial, 20));
        // Fill the disk to the last block.
        {
            QFile filler(mnt + "/filler");
            QVERIFY(filler.open(QIODevice::WriteOnly));
            const QByteArray block(4096, 'x');
            while (filler.write(block) == block.size() && filler.flush()) {
            }
        }
        const auto add = cli({"patients", "--study", study, "add", "--name", "Second Patient", "--height-cm",
                              "160", "--mass-kg", "60", "--mrn", "S-2"});
        QVERIFY2(add.code == 1, add.out.constData());
        QVERIFY2(add.out.trimmed().isEmpty(), add.out.constData());  // no id for what was not stored
        QCOMPARE(add.err.count('\n'), 1);
        QVERIFY2(add.err.contains(study.toUtf8()), add.err.constData());
        const auto edit = cli({"patients", "--study", study, "edit", "F-1", "--name", "Renamed Patient"});
        QVERIFY2(edit.code == 1, edit.err.constData());
        const auto imp = cli({"import", "--study", study, "--patient", "F-1", trial});
        QVERIFY2(imp.code == 1, imp.out.constData());
        QCOMPARE(imp.err.count('\n'), 1);
        const auto sim = cli({"simulate", "--out", mnt + "/x.h5", "--duration", "60"});
        QCOMPARE(sim.code, 1);
        // Space back: the study opens, holds exactly what was stored before, and no temporaries.
        QVERIFY(QFile::remove(mnt + "/filler"));
        QCOMPARE(QDir(mnt).entryList({"*.h5", ".*tmp*"}, QDir::Files | QDir::Hidden), QStringList());
        QCOMPARE(QDir(study + "/trials").entryList(QDir::Files | QDir::Hidden).size(), 1);
        Study s(study);
        QCOMPARE(s.integrityCheck(), QString("ok"));
        const auto patients = s.listPatients();
        QCOMPARE(patients.size(), std::size_t{1});
        QCOMPARE(patients.front().name, QString("Test Patient"));
        QCOMPARE(s.listTrials().size(), std::size_t{1});
    }
    // An intact journal whose trial cannot be stored now (the file-size limit of a full disk) is
    // kept, and said; the next command without the limit recovers it. Only an unreadable journal is
    // set aside, and said (both were renamed .unreadable silently, with exit 0).
    void journalsAreKeptUnlessUnreadable() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        const auto add = cli({"patients", "--study", study, "add", "--name", "Journal Test", "--height-cm",
                              "170", "--mass-kg", "70"});
        QCOMPARE(add.code, 0);
        const QString uuid = newUuid();
        {
            SimulationParams sp;
            sp.duration_s = 40;
            sp.fp_rate_hz = 1000;
            const Recording rec = test::deviceRecording(sp);
            TrialInfo info;
            info.uuid = uuid.toStdString();
            info.patient_id = add.out.trimmed().toStdString();
            info.protocol = "quiet-stance";
            info.condition = "eo-firm";
            std::size_t imu = 0;
            JournalWriter j((study + "/journal/" + uuid + ".part").toStdString(),
                            sliceRecording(rec, 0, 0, imu), info);
            SampleBlock b;
            b.data = rec;
            j.append(b);
            j.flush();
        }  // the recording process died here: the journal stays
        const auto limited =
            cli({"trials", "--study", study}, 256 << 10);  // the trial file cannot be written
        QVERIFY2(limited.err.contains(uuid.toUtf8() + ".part") && limited.err.contains("kept"),
                 limited.err.constData());
        QVERIFY(QFileInfo::exists(study + "/journal/" + uuid + ".part"));
        const auto again = cli({"trials", "--study", study});
        QCOMPARE(again.code, 0);
        QVERIFY2(again.out.contains(uuid.toUtf8()) && again.out.contains("recovered"), again.out.constData());
        QVERIFY(!QFileInfo::exists(study + "/journal/" + uuid + ".part"));
        // A journal that is not one at all: set aside, and said.
        const QString junk = study + "/journal/" + newUuid() + ".part";
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not a journal");
        f.close();
        const auto bad = cli({"trials", "--study", study});
        QCOMPARE(bad.code, 0);
        QVERIFY2(bad.err.contains("unreadable") && bad.err.contains(".part.unreadable"), bad.err.constData());
        QVERIFY(QFileInfo::exists(junk + ".unreadable"));
    }
    // Batch operations take a study-wide lock: a second one (here the CLI while this process holds
    // it) refuses at once, naming the first; two re-analyses with different conventions both
    // exited 0 and left the registry disagreeing with the files. Temporaries of dead writers are
    // removed when the study is opened; a live writer's is left alone.
    void batchOperationsExcludeEachOtherAndStaleTemporariesGo() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s"), trial = dir.filePath("t.h5");
        QVERIFY(studyWithOneTrial(study, "L-1", trial));
        {
            const BatchLock held(study, "a re-analysis (test)");
            for (const QStringList& args :
                 {QStringList{"batch", "--study", study, "--reanalyze", "--preset", "prieto1996"},
                  QStringList{"batch", "--study", study, "--export", dir.filePath("out")},
                  QStringList{"batch", "--study", study, "--rebuild-index"}}) {
                const auto r = cli(args);
                QCOMPARE(r.code, 1);
                QCOMPARE(r.err.count('\n'), 1);
                QVERIFY2(r.err.contains("another batch operation is running") &&
                             r.err.contains("a re-analysis (test) by process"),
                         r.err.constData());
            }
            QVERIFY(!QFileInfo::exists(dir.filePath("out/results.json")));
        }
        QCOMPARE(cli({"batch", "--study", study, "--reanalyze", "--preset", "prieto1996"}).code, 0);
        // A dead writer's temporary (a finished child's pid) goes; a live one's (ours) stays.
        QProcess child;
        child.start("sleep", {"0.2"});
        QVERIFY(child.waitForStarted(10000));
        const qint64 dead = child.processId();
        QVERIFY(child.waitForFinished(10000));
        const QString stale = study + QString("/trials/.x.h5.tmp-%1").arg(dead),
                      live = study + QString("/trials/.y.h5.tmp-%1").arg(::getpid());
        for (const QString& f : {stale, live}) {
            QFile t(f);
            QVERIFY(t.open(QIODevice::WriteOnly));
            t.write("partial");
        }
        { Study s(study); }
        QVERIFY(!QFileInfo::exists(stale));
        QVERIFY(QFileInfo::exists(live));
    }
    // `batch --reanalyze` killed at random moments, each time with other conventions: once the study
    // is opened again, every trial's registry summary equals the results stored in its file (the
    // summaries of the files in flight were stale until the next re-analysis).
    void killedReanalysisLeavesRegistryAndFilesInStep() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        QVERIFY(studyWithOneTrial(study, "K-1", dir.filePath("t0.h5"), 30));
        QStringList more;
        for (int i = 1; i < 24; ++i) {
            more << dir.filePath(QString("t%1.h5").arg(i));
            QCOMPARE(cli({"simulate", "--out", more.last(), "--duration", "30", "--seed", QString::number(i)})
                         .code,
                     0);
        }
        QCOMPARE(cli(QStringList{"import", "--study", study, "--patient", "K-1"} + more).code, 0);
        const QStringList presets[] = {{"--preset", "prieto1996"},
                                       {"--preset", "bds"},
                                       {"--preset", "prieto1996", "--detrend", "linear"}};
        // The registry's summary (Study::listTrials().summary_json): these measures, when they have a value.
        const QSet<std::string> kSummary = {"cop.ellipse_area_95", "cop.mean_velocity",
                                            "cop.mean_power_frequency", "cop.path_length",
                                            "com.equilibrium_score"};
        // Kills spread over the length of a whole re-analysis, measured first (it varies by machine
        // and build).
        QElapsedTimer whole;
        whole.start();
        QCOMPARE(cli({"batch", "--study", study, "--reanalyze"}).code, 0);
        const qint64 wholeMs = whole.elapsed();
        int killed = 0;
        const int rounds = 14;
        for (int round = 0; round < rounds; ++round) {
            QProcess p;
            p.start(SWAYLAB_CLI, QStringList{"batch", "--study", study, "--reanalyze"} + presets[round % 3]);
            QVERIFY(p.waitForStarted(10000));
            QTest::qWait(static_cast<int>(wholeMs * (round + 1) / (rounds + 1)));
            if (p.state() == QProcess::Running) {
                ::kill(static_cast<pid_t>(p.processId()), SIGKILL);
                ++killed;
            }
            p.waitForFinished(60000);
            Study s(study);  // the opening after the kill
            QCOMPARE(s.listTrials().size(), std::size_t{24});
            for (const auto& row : s.listTrials()) {
                const auto c = readTrialFile(s.trialPath(row.uuid).toStdString(), false);
                const QJsonObject sum = QJsonDocument::fromJson(row.summary_json.toUtf8()).object();
                QVERIFY(!sum.isEmpty());
                for (const auto& m : c.measures)
                    if (sum.contains(QString::fromStdString(m.id)) || (m.value && kSummary.contains(m.id)))
                        QVERIFY2(m.value && sum[QString::fromStdString(m.id)].toDouble() == *m.value,
                                 qPrintable(QString("round %1, trial %2, %3: registry %4, file %5")
                                                .arg(round)
                                                .arg(row.uuid, QString::fromStdString(m.id))
                                                .arg(sum[QString::fromStdString(m.id)].toDouble())
                                                .arg(m.value.value_or(NAN))));
            }
        }
        QVERIFY2(killed >= rounds / 2, "the re-analysis finished before most kills");
    }
    void readOnlyStudyGivesAClearError() {
        QTemporaryDir dir;
        const QString study = dir.filePath("ro");
        QCOMPARE(cli({"patients", "--study", study, "add", "--name", "Read Only", "--height-cm", "170",
                      "--mass-kg", "70"})
                     .code,
                 0);
        const bool root = ::geteuid() == 0;
        // Readable by everyone, writable by nobody else (as root, the CLI runs as user 'nobody').
        for (const QString& d : {dir.path(), study, study + "/trials", study + "/journal"})
            QVERIFY(QFile::setPermissions(
                d, QFileDevice::ReadOwner | QFileDevice::ExeOwner | QFileDevice::ReadOther |
                       QFileDevice::ExeOther | QFileDevice::ReadGroup | QFileDevice::ExeGroup |
                       (root ? QFileDevice::WriteOwner : QFileDevice::Permissions{})));
        for (const QString& f : QDir(study).entryList(QDir::Files))
            QFile::setPermissions(study + "/" + f,
                                  QFileDevice::ReadOwner | QFileDevice::ReadOther | QFileDevice::ReadGroup |
                                      (root ? QFileDevice::WriteOwner : QFileDevice::Permissions{}));
        const auto r = cli({"patients", "--study", study, "add", "--name", "Should Fail", "--height-cm",
                            "170", "--mass-kg", "70"},
                           RLIM_INFINITY, root);
        QVERIFY2(r.code != 99, "cannot switch to user nobody");
        QCOMPARE(r.code, 1);
        QVERIFY2(r.err.contains("read-only") && r.err.contains(study.toUtf8()), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        // Nothing changed: the owner still opens it, with its one patient.
        QFile::setPermissions(study,
                              QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner);
        for (const QString& f : QDir(study).entryList(QDir::Files))
            QFile::setPermissions(study + "/" + f, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
        Study s(study);
        QCOMPARE(s.listPatients().size(), std::size_t{1});
        QCOMPARE(s.integrityCheck(), QString("ok"));
    }
    void twoImportersAtOnceBothSucceed() {
        QTemporaryDir dir;
        const QString study = dir.filePath("c");
        const auto add = cli({"patients", "--study", study, "add", "--name", "Two Importers", "--height-cm",
                              "170", "--mass-kg", "70"});
        QCOMPARE(add.code, 0);
        const QString pid = QString::fromLatin1(add.out.trimmed());
        QStringList a = {"import", "--study", study, "--patient", pid}, b = a;
        for (int i = 0; i < 6; ++i) {
            const QString f = dir.filePath(QString("t%1.h5").arg(i));
            QCOMPARE(cli({"simulate", "--out", f, "--duration", "20", "--seed", QString::number(i + 1)}).code,
                     0);
            (i % 2 ? b : a) << f;
        }
        // Both processes write the registry at the same moments (busy timeout and retries).
        QProcess p1, p2;
        p1.start(SWAYLAB_CLI, a);
        p2.start(SWAYLAB_CLI, b);
        QVERIFY(p1.waitForFinished(120000) && p2.waitForFinished(120000));
        QVERIFY2(p1.exitCode() == 0, p1.readAllStandardError().constData());
        QVERIFY2(p2.exitCode() == 0, p2.readAllStandardError().constData());
        Study s(study);
        QCOMPARE(s.listTrials().size(), std::size_t{6});
        QCOMPARE(s.integrityCheck(), QString("ok"));
    }
    void corruptTrialFileIsReportedAndTheRestWorks() {
        QTemporaryDir dir;
        const QString study = dir.filePath("s");
        const QString pid = QString::fromLatin1(
            cli({"patients", "--study", study, "add", "--name", "C", "--height-cm", "170", "--mass-kg", "70"})
                .out.trimmed());
        const QString t = dir.filePath("t.h5");
        QCOMPARE(cli({"simulate", "--out", t, "--duration", "12"}).code, 0);
        QCOMPARE(cli({"import", "--study", study, "--patient", pid, t, t}).code, 0);
        Study s(study);
        const auto trials = s.listTrials();
        QCOMPARE(trials.size(), std::size_t{2});
        const QString broken = s.trialPath(trials[0].uuid);
        {
            QFile f(broken);
            QVERIFY(f.open(QIODevice::ReadWrite));
            f.seek(f.size() / 2);
            f.write(QByteArray(4096, '\xAB'));  // damage the middle of the file
        }
        const auto bad = cli({"analyze", broken});
        QCOMPARE(bad.code, 1);
        QVERIFY2(bad.err.contains(trials[0].uuid.toLatin1()), bad.err.constData());
        QCOMPARE(cli({"analyze", s.trialPath(trials[1].uuid)}).code, 0);
        QCOMPARE(cli({"trials", "--study", study}).code, 0);
    }
};

QTEST_GUILESS_MAIN(TestFaults)
#include "tst_faults.moc"
