#include <sys/stat.h>
#include <QSqlDatabase>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QtTest>
#include <cstring>

#include "fixtures.h"
#include "swaylab/core/simulation.h"
#include "swaylab/storage/journal.h"
#include "swaylab/storage/study.h"

using namespace swaylab;

class TestStudy : public QObject {
    Q_OBJECT
  private slots:
    // A journal being recorded is locked: opening the study meanwhile (here a second Study, as a
    // `swaylab-cli trials` would while `record` runs) leaves it alone; once its writer is gone (the
    // kernel drops the lock of a killed process), the next open recovers it.
    // A crash after the trial file was written (the GUI's worker) but before its registry row: the
    // next open finds the journal and the complete file, registers the file and drops the journal.
    void storedFileWithoutRowIsRegisteredAtOpen() {
        QTemporaryDir dir;
        const QString path = dir.filePath("study");
        Study s(path);
        Patient p;
        p.name = "Half Stored";
        p.height_cm = 170;
        p.mass_kg = 70;
        const qint64 pid = s.addPatient(p);
        SimulationParams sp;
        sp.duration_s = 8;
        sp.imu = false;
        const Recording rec = simulate(sp);
        const TrialResult r = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.uuid = "22222222-3333-4444-8555-666666666666";
        info.patient_id = std::to_string(pid);
        info.protocol = "romberg";
        info.condition = "ec-firm";
        const QString uuid = QString::fromStdString(info.uuid);
        {
            JournalWriter j(s.journalPath(uuid).toStdString(), rec, info);
            SampleBlock b;
            b.data.fs = rec.fs;
            b.data.plates = rec.plates;
            b.data.geometry = rec.geometry;
            j.append(b);
        }
        writeTrialFile(s.trialPath(uuid).toStdString(), rec, info, &r);
        QVERIFY(s.listTrials().empty());
        Study again(path);
        const auto trials = again.listTrials();
        QCOMPARE(trials.size(), std::size_t{1});
        QCOMPARE(trials[0].uuid, uuid);
        QCOMPARE(trials[0].condition, QString("ec-firm"));
        QCOMPARE(trials[0].status, QString("complete"));  // the stored trial, not a recovered copy
        QVERIFY(trials[0].summary_json.contains("cop.ellipse_area_95"));
        QVERIFY(!QFile::exists(again.journalPath(uuid)));
    }
    // Damage in the middle of a journal (a bad sector, a torn write) costs only the blocks it
    // touches: the blocks before and after are recovered, the sample values exactly, the time axis
    // keeps the gap, and the user is told how much was lost. (Reading stopped at the first bad
    // block: 4 of 10 blocks kept.)
    void journalDamagedInTheMiddleKeepsWhatIsBeforeAndAfter() {
        QTemporaryDir dir;
        const QString path = dir.filePath("study");
        qint64 pid = 0;
        {
            Study s(path);
            Patient p;
            p.name = "Torn Journal";
            p.height_cm = 170;
            p.mass_kg = 70;
            pid = s.addPatient(p);
        }
        SimulationParams sp;
        sp.duration_s = 1;
        sp.imu = false;
        const Recording rec = simulate(sp);  // 100 samples: one block
        TrialInfo info;
        info.uuid = "33333333-4444-4555-8666-777777777777";
        info.patient_id = std::to_string(pid);
        info.protocol = "quiet-stance";
        const QString jpath = path + "/journal/" + QString::fromStdString(info.uuid) + ".part";
        const std::size_t n = rec.samples();
        std::vector<qint64> blockStart;
        {
            JournalWriter w(jpath.toStdString(), rec, info);
            for (std::uint64_t k = 0; k < 10; ++k) {
                SampleBlock b;
                b.sequence = k;
                b.data.fs = rec.fs;
                b.data.plates = rec.plates;
                b.data.geometry = rec.geometry;
                for (std::size_t i = 0; i < n; ++i) b.data.plates[0].fx[i] = 1000.0 * k + i;  // block, sample
                w.flush();
                blockStart.push_back(static_cast<qint64>(w.bytes()));
                w.append(b);
            }
        }
        QFile f(jpath);
        QVERIFY(f.open(QIODevice::ReadWrite));
        const qint64 headerEnd = QFileInfo(jpath).size() - 10 * (blockStart[1] - blockStart[0]);
        const qint64 blockLen = blockStart[1] - blockStart[0];
        f.seek(headerEnd + 4 * blockLen + 300);  // a flipped byte inside block 4
        QByteArray one = f.read(1);
        one[0] = static_cast<char>(one[0] ^ 0x10);
        f.seek(headerEnd + 4 * blockLen + 300);
        f.write(one);
        f.seek(headerEnd + 7 * blockLen - 20);  // zeros across the boundary of blocks 6 and 7
        f.write(QByteArray(40, '\0'));
        f.seek(headerEnd + 10 * blockLen);
        f.write(QByteArray("BLK1\x10\x00\x00"));  // a last block torn while being written
        f.close();

        const RecoveredJournal j = readJournal(jpath.toStdString());
        QCOMPARE(j.blocks, std::size_t{7});  // 0-3, 5, 8, 9
        QCOMPARE(j.recording.samples(), 7 * n);
        QCOMPARE(j.gaps.size(), std::size_t{2});
        QCOMPARE(j.gaps[0].at_sample, 4 * n);
        QCOMPARE(j.gaps[0].blocks, std::uint64_t{1});
        QCOMPARE(j.gaps[0].samples_estimate, n);
        QCOMPARE(j.gaps[1].at_sample, 5 * n);
        QCOMPARE(j.gaps[1].blocks, std::uint64_t{2});
        QVERIFY(j.truncated);
        const auto& fx = j.recording.plates[0].fx;
        const std::uint64_t kept[] = {0, 1, 2, 3, 5, 8, 9};
        for (std::size_t b = 0; b < 7; ++b)
            for (std::size_t i : {std::size_t{0}, n / 2, n - 1})
                QCOMPARE(fx[b * n + i], 1000.0 * kept[b] + i);
        QCOMPARE(j.recording.time[4 * n], 5.0 * n / rec.fs);  // the gap stays in the time axis
        QCOMPARE(j.recording.time[5 * n], 8.0 * n / rec.fs);
        QVERIFY(QString::fromStdString(j.lossText()).contains("1 block(s), about 100 samples (1.00 s) lost"));

        Study s(path);
        QCOMPARE(s.recovered().size(), std::size_t{1});
        QCOMPARE(s.listTrials().front().samples, qint64(7 * n));
        QCOMPARE(s.journalProblems().size(), qsizetype{1});
        QVERIFY2(s.journalProblems()[0].contains("with losses") && s.journalProblems()[0].contains(jpath),
                 qPrintable(s.journalProblems()[0]));
        QVERIFY(!QFile::exists(jpath));
    }
    // A serial device's blocks: plate stamps with a gap of the link, an IMU at another rate without a
    // gyroscope. The journal keeps both stamps and the accelerometer (it kept only IMUs with a
    // gyroscope, and rebuilt the time axis from the sample count).
    void journalKeepsTheDevicesStampsAndAnAccelerometerOnlyImu() {
        QTemporaryDir dir;
        TrialInfo info;
        info.uuid = "44444444-4444-4555-8666-777777777777";
        const std::string jpath = dir.filePath("j.part").toStdString();
        Recording layout;
        layout.fs = 80;
        layout.load_cells = LoadCells{};
        layout.imu = ImuData{};
        layout.imu->fs = 50;
        {
            JournalWriter w(jpath, layout, info);
            for (std::uint64_t k = 0; k < 3; ++k) {
                SampleBlock b;
                b.sequence = k;
                b.data = layout;
                for (int i = 0; i < 8; ++i) {
                    const int seq =
                        static_cast<int>(k) * 8 + i + (k == 2 ? 40 : 0);  // 40 lost before block 2
                    b.data.time.push_back(seq / 80.0);
                    for (Series* s : {&b.data.load_cells->tl, &b.data.load_cells->tr, &b.data.load_cells->bl,
                                      &b.data.load_cells->br})
                        s->push_back(100.0 + seq);
                }
                for (int i = 0; i < 5; ++i) {
                    const int seq = static_cast<int>(k) * 5 + i;
                    b.data.imu->time.push_back(seq / 50.0);
                    b.data.imu->acc_ap.push_back(0.01 * seq);
                    b.data.imu->acc_ml.push_back(0.0);
                    b.data.imu->acc_v.push_back(9.81);
                }
                w.append(b);
            }
        }
        const RecoveredJournal j = readJournal(jpath);
        const Recording& r = j.recording;
        QCOMPARE(r.samples(), std::size_t{24});
        QCOMPARE(r.time[15], 15 / 80.0);
        QCOMPARE(r.time[16], 56 / 80.0);  // the link's gap, as the device stamped it
        QCOMPARE(r.load_cells->br[16], 156.0);
        QVERIFY(r.imu);
        QCOMPARE(r.imu->size(), std::size_t{15});
        QVERIFY(!r.imu->hasGyro());
        QCOMPARE(r.imu->time[14], 14 / 50.0);
        QCOMPARE(r.imu->acc_ap[14], 0.14);
    }
    void liveJournalIsLeftAloneAndRecoveredAfterItsWriterDies() {
        QTemporaryDir dir;
        const QString path = dir.filePath("study");
        qint64 pid = 0;
        {
            Study s(path);
            Patient p;
            p.name = "Live Journal";
            p.height_cm = 170;
            p.mass_kg = 70;
            pid = s.addPatient(p);
        }
        Study first(path);
        SimulationParams sp;
        sp.duration_s = 5;
        sp.imu = false;
        const Recording rec = simulate(sp);
        TrialInfo info;
        info.uuid = "11111111-2222-4333-8444-555555555555";
        info.patient_id = std::to_string(pid);
        info.protocol = "quiet-stance";
        const QString jpath = first.journalPath(QString::fromStdString(info.uuid));
        auto writer = std::make_unique<JournalWriter>(jpath.toStdString(), rec, info);
        SampleBlock b;
        b.sequence = 0;
        b.data.fs = rec.fs;
        b.data.plates = rec.plates;
        b.data.geometry = rec.geometry;
        writer->append(b);
        writer->flush();
        QVERIFY(QFile::exists(jpath));
        QVERIFY(!QFile::exists(jpath + ".new"));
        {
            Study meanwhile(path);
            QVERIFY(meanwhile.recovered().empty());
            QVERIFY(meanwhile.listTrials().empty());
        }
        QVERIFY(QFile::exists(jpath));  // still there, still being written
        writer->append(b);
        writer.reset();  // the writer is gone without storing the trial, as after a kill
        Study after(path);
        QCOMPARE(after.recovered().size(), std::size_t{1});
        QCOMPARE(after.listTrials().size(), std::size_t{1});
        QCOMPARE(after.listTrials().front().samples, qint64(2 * rec.samples()));
        QVERIFY(!QFile::exists(jpath));
    }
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
            // Repetitions: the next per patient, condition and day.
            const QString day = trials[0].recorded_utc.left(10);
            QCOMPARE(s.nextRepetition(id, "eo-firm", day), 2);
            QCOMPARE(s.nextRepetition(id, "ec-firm", day), 1);
            QCOMPARE(s.nextRepetition(id, "eo-firm", "1999-01-01"), 1);
            QCOMPARE(s.nextRepetition(id + 1, "eo-firm", day), 1);
            info.uuid.clear();
            info.recorded_utc = (day + "T23:59:59Z").toStdString();
            info.repetition = s.nextRepetition(id, "eo-firm", day);
            s.storeTrial(rec, info, &r);
            QCOMPARE(s.nextRepetition(id, "eo-firm", day), 3);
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
        QCOMPARE(rows, 4);  // two patients, two trials
        db.close();
        struct stat st;
        QCOMPARE(::stat((path + "/study.sqlite").toLocal8Bit().constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        QCOMPARE(::stat(path.toLocal8Bit().constData(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0700u);
    }
    void migratesAVersion1Registry() {
        // A registry as the first release wrote it (schema 1), made here with plain SQL.
        QTemporaryDir dir;
        QDir().mkpath(dir.filePath("s/trials"));
        {
            QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "v1");
            db.setDatabaseName(dir.filePath("s/study.sqlite"));
            QVERIFY(db.open());
            QSqlQuery q(db);
            for (const char* sql :
                 {"CREATE TABLE patients (id INTEGER PRIMARY KEY AUTOINCREMENT, mrn TEXT, name TEXT NOT "
                  "NULL, birth_date TEXT,"
                  " sex TEXT, height_cm REAL NOT NULL, mass_kg REAL NOT NULL, notes TEXT, dominant_side TEXT,"
                  " deleted INTEGER NOT NULL DEFAULT 0, created_utc TEXT NOT NULL)",
                  "CREATE TABLE sessions (id INTEGER PRIMARY KEY AUTOINCREMENT, patient_id INTEGER NOT NULL "
                  "REFERENCES"
                  " patients(id), started_utc TEXT NOT NULL, examiner TEXT, notes TEXT, deleted INTEGER NOT "
                  "NULL DEFAULT 0)",
                  "CREATE TABLE trials (uuid TEXT PRIMARY KEY, patient_id INTEGER NOT NULL REFERENCES "
                  "patients(id),"
                  " session_id INTEGER REFERENCES sessions(id), protocol TEXT, condition TEXT, repetition "
                  "INTEGER,"
                  " status TEXT NOT NULL, device TEXT, recorded_utc TEXT, duration_s REAL, samples INTEGER,"
                  " summary_json TEXT, deleted INTEGER NOT NULL DEFAULT 0)",
                  "CREATE TABLE audit_log (id INTEGER PRIMARY KEY AUTOINCREMENT, at_utc TEXT NOT NULL, who "
                  "TEXT NOT NULL,"
                  " action TEXT NOT NULL, tbl TEXT NOT NULL, row_key TEXT, detail TEXT)",
                  "INSERT INTO patients (name, height_cm, mass_kg, created_utc) VALUES ('Old Patient', 170, "
                  "65, '2025-01-01')",
                  "INSERT INTO trials (uuid, patient_id, status, duration_s, samples) VALUES ('u-1', 1, "
                  "'complete', 60, 6000)",
                  "PRAGMA user_version = 1"})
                QVERIFY2(q.exec(sql), sql);
            db.close();
        }
        QSqlDatabase::removeDatabase("v1");
        Study s(dir.filePath("s"), "migrator");
        QCOMPARE(s.schemaVersion(), kRegistrySchemaVersion);
        QCOMPARE(s.listPatients().front().name, QString("Old Patient"));
        QCOMPARE(s.listTrials().front().samples, qint64{6000});
        QCOMPARE(s.integrityCheck(), QString("ok"));
        s.deleteTrial("u-1");  // uses the v2 column deleted_utc
        QVERIFY(s.listTrials().empty());
    }
    void editAuditAndSoftDelete() {
        QTemporaryDir dir;
        Study s(dir.filePath("s"), "examiner1");
        Patient p;
        p.name = "Giulia Neri";
        p.height_cm = 160;
        p.mass_kg = 55;
        const qint64 id = s.addPatient(p);
        p.mass_kg = 57.5;
        p.mrn = "M-9";
        s.editPatient(id, p);
        QCOMPARE(s.patient(id)->mass_kg, 57.5);
        Patient bad = p;
        bad.mass_kg = 500;
        QVERIFY_THROWS_EXCEPTION(StorageError, s.editPatient(id, bad));
        QCOMPARE(s.patient(id)->mass_kg, 57.5);  // nothing changed by the refused edit
        s.deletePatient(id);
        QVERIFY(s.listPatients().empty());
        QCOMPARE(s.deletedPatients().size(), std::size_t{1});
        s.restorePatient(id);
        QCOMPARE(s.listPatients().size(), std::size_t{1});
        QSqlDatabase db = QSqlDatabase::addDatabase("QSQLITE", "audit2");
        db.setDatabaseName(dir.filePath("s/study.sqlite"));
        QVERIFY(db.open());
        QSqlQuery q(db);
        QVERIFY(q.exec("SELECT action, detail, who FROM audit_log ORDER BY id"));
        QStringList actions, details;
        while (q.next()) {
            actions << q.value(0).toString();
            details << q.value(1).toString();
            QCOMPARE(q.value(2).toString(), QString("examiner1"));
        }
        QCOMPARE(actions, (QStringList{"create", "edit", "delete", "restore"}));
        QVERIFY2(details[1].contains("mass_kg: 55 → 57.5") && details[1].contains("mrn:  → M-9"),
                 qPrintable(details[1]));
        db.close();
    }
    // An MRN names one patient: a second patient with it, an edit to it, or restoring a deleted
    // patient whose MRN was meanwhile given to another are refused with the holder's name.
    void mrnBelongsToOnePatient() {
        QTemporaryDir dir;
        Study s(dir.filePath("s"));
        const Patient a = test::patient("Ada First", 170, 60, "MRN-1");
        const qint64 ida = s.addPatient(a);
        Patient b = a;
        b.name = "Bea Second";
        try {
            s.addPatient(b);
            QFAIL("a duplicate MRN was accepted");
        } catch (const StorageError& e) {
            QVERIFY2(QString(e.what()).contains("Ada First"), e.what());
        }
        b.mrn = "MRN-2";
        const qint64 idb = s.addPatient(b);
        Patient edit = b;
        edit.mrn = "MRN-1";
        QVERIFY_THROWS_EXCEPTION(StorageError, s.editPatient(idb, edit));
        QCOMPARE(s.patient(idb)->mrn, QString("MRN-2"));
        // Editing a patient without changing its own MRN is fine.
        Patient same = a;
        same.notes = "follow-up";
        s.editPatient(ida, same);
        // Deleted, its MRN is free for a new patient; it can then not be restored with it.
        s.deletePatient(ida);
        Patient c = a;
        c.name = "Cy Third";
        s.addPatient(c);
        QVERIFY_THROWS_EXCEPTION(StorageError, s.restorePatient(ida));
        QCOMPARE(s.deletedPatients().size(), std::size_t{1});
        // Blank MRNs are not duplicates of each other.
        Patient n1 = a, n2 = a;
        n1.mrn.clear();
        n2.mrn.clear();
        n1.name = "No Number One";
        n2.name = "No Number Two";
        s.addPatient(n1);
        s.addPatient(n2);
    }

    // Rebuilding the index never builds a path from a file's contents: a trial file whose uuid
    // attribute reads "../../x", or whose name is not a uuid, is refused with the file named.
    void rebuildIndexRefusesForeignUuids() {
        QTemporaryDir dir;
        const QString path = dir.filePath("s");
        Study s(path);
        const qint64 pid = s.addPatient(test::patient("Traversal"));
        SimulationParams sp;
        sp.duration_s = 5;
        sp.imu = false;
        const Recording rec = simulate(sp);
        TrialInfo info;
        info.patient_id = std::to_string(pid);
        info.uuid = "../../x";
        const QString named = s.trialPath("33333333-4444-4555-8666-777777777777");
        writeTrialFile(named.toStdString(), rec, info, nullptr);
        info.uuid = "44444444-5555-4666-8777-888888888888";
        const QString badName = QFileInfo(named).absolutePath() + "/notauuid.h5";
        writeTrialFile(badName.toStdString(), rec, info, nullptr);
        QVERIFY_THROWS_EXCEPTION(StorageError, s.trialPath("../../x"));
        std::vector<std::string> errors;
        QCOMPARE(s.rebuildIndex(&errors), std::size_t{0});
        QCOMPARE(errors.size(), std::size_t{2});
        const std::string all = errors[0] + "\n" + errors[1];
        QVERIFY2(all.find("../../x") != std::string::npos, all.c_str());
        QVERIFY2(all.find("notauuid.h5") != std::string::npos, all.c_str());
        QVERIFY(s.listTrials().empty());
        QVERIFY(!QFile::exists(dir.filePath("x")) && !QFile::exists(dir.filePath("x.h5")));
    }

    void rebuildIndexFromTrialFilesAlone() {
        QTemporaryDir dir;
        const QString path = dir.filePath("s");
        std::vector<QString> uuids;
        {
            Study s(path);
            Patient p;
            p.name = "Index Test";
            p.height_cm = 181;
            p.mass_kg = 77;
            const qint64 id = s.addPatient(p);
            SimulationParams sp;
            sp.duration_s = 12;
            sp.height_m = 1.81;
            sp.mass_kg = 77;
            for (const char* c : {"eo-firm", "ec-firm"}) {
                sp.condition = c;
                const Recording rec = simulate(sp);
                const TrialResult r = analyze(rec, AnalysisOptions{});
                TrialInfo info;
                info.patient_id = std::to_string(id);
                info.condition = c;
                info.protocol = "romberg";
                uuids.push_back(s.storeTrial(rec, info, &r));
            }
        }
        // The registry is lost entirely; only the trial files remain.
        for (const char* f : {"/study.sqlite", "/study.sqlite-wal", "/study.sqlite-shm"})
            QFile::remove(path + f);
        Study s(path);
        QVERIFY(s.listTrials().empty());
        std::vector<std::string> errors;
        QCOMPARE(s.rebuildIndex(&errors), std::size_t{2});
        QVERIFY(errors.empty());
        const auto trials = s.listTrials();
        QCOMPARE(trials.size(), std::size_t{2});
        for (const auto& t : trials) {
            QVERIFY(std::find(uuids.begin(), uuids.end(), t.uuid) != uuids.end());
            QCOMPARE(t.protocol, QString("romberg"));
            QCOMPARE(t.samples, qint64{1200});
            QVERIFY(t.summary_json.contains("cop.ellipse_area_95"));
        }
        const auto pts = s.listPatients();
        QCOMPARE(pts.size(), std::size_t{1});
        QCOMPARE(pts.front().height_cm, 181.0);  // from the subject snapshot in the file
        // Re-analysis with other conventions rewrites the results in place.
        const std::string file = s.trialPath(trials.front().uuid).toStdString();
        const auto before = readTrialFile(file);
        const auto sizeBefore = QFileInfo(QString::fromStdString(file)).size();
        AnalysisOptions o;
        o.conventions = Conventions::fromPreset("prieto1996");
        QCOMPARE(s.reanalyze(o), std::size_t{2});
        const auto c = readTrialFile(file);
        bool confidence = false;
        for (const auto& [k, v] : c.conventions) confidence |= k == "ellipse" && v == "confidence";
        QVERIFY(confidence);
        // The recording is carried over as stored (raw, truth, subject, metadata), bit for bit.
        auto same = [](const Series& a, const Series& b) {
            return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
        };
        QVERIFY(same(c.recording.plates[0].my, before.recording.plates[0].my));
        QVERIFY(same(c.recording.imu->acc_ap, before.recording.imu->acc_ap));
        QVERIFY(same(c.recording.truth_com_ap, before.recording.truth_com_ap));
        QVERIFY(same(c.recording.time, before.recording.time));
        QCOMPARE(c.info.uuid, before.info.uuid);
        QCOMPARE(*c.recording.subject.height_m, *before.recording.subject.height_m);
        QCOMPARE(c.recording.metadata, before.recording.metadata);
        // Results now follow the new conventions (prediction → confidence ellipse: smaller area), and
        // the registry summary with them.
        auto area = [](const TrialFileContents& t) {
            for (const auto& m : t.measures)
                if (m.id == "cop.ellipse_area_95") return m.value.value_or(-1);
            return -1.0;
        };
        QVERIFY(area(c) > 0 && area(c) < area(before));
        const QString summary = s.trial(trials.front().uuid)->summary_json;
        QVERIFY2(summary.contains(QString::number(area(c), 'g', 6).left(6)), qPrintable(summary));
        // Rewriting again does not grow the file.
        QCOMPARE(s.reanalyze(o), std::size_t{2});
        QVERIFY(std::abs(QFileInfo(QString::fromStdString(file)).size() - sizeBefore) < sizeBefore / 10);
    }

    // Cancelled at its first progress report, a re-analysis of 12 trials stops with the trials in
    // hand: fewer than 12 rewritten, exactly those have the new conventions, and every registry
    // summary is its file's.
    void cancelledReanalysisStopsEarlyAndStaysInStep() {
        QTemporaryDir dir;
        Study s(dir.filePath("s"));
        const qint64 id = s.addPatient(test::patient("Cancel Test"));
        const std::size_t total = 12;
        SimulationParams sp;
        sp.duration_s = 20;
        test::storeSimulatedTrials(s, id, static_cast<int>(total), sp, 1);
        AnalysisOptions o;
        o.conventions = Conventions::fromPreset("prieto1996");
        std::size_t calls = 0;
        const std::size_t n = s.reanalyze(o, [&](std::size_t done, std::size_t all) {
            ++calls;
            return done == all;  // cancel at the first report of work still to do
        });
        QVERIFY(calls >= 1);
        QVERIFY2(n >= 1 && n < total, qPrintable(QString::number(n)));
        std::size_t rewritten = 0;
        for (const auto& t : s.listTrials()) {
            const auto c = readTrialFile(s.trialPath(t.uuid).toStdString());
            bool confidence = false;
            for (const auto& [k, v] : c.conventions) confidence |= k == "ellipse" && v == "confidence";
            rewritten += confidence;
            double area = -1;
            for (const auto& m : c.measures)
                if (m.id == "cop.ellipse_area_95") area = m.value.value_or(-1);
            QVERIFY2(area > 0 && t.summary_json.contains(QString::number(area, 'g', 6).left(6)),
                     qPrintable(t.summary_json));
        }
        QCOMPARE(rewritten, n);
    }
};

QTEST_GUILESS_MAIN(TestStudy)
#include "tst_study.moc"
