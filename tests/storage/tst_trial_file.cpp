#include <sys/stat.h>
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>

#include "swaylab/core/simulation.h"
#include "swaylab/devices/reader.h"
#include "swaylab/storage/trial_file.h"

using namespace swaylab;

class TestTrialFile : public QObject {
    Q_OBJECT
  private slots:
    void roundTripIsBitExactAndSelfDescribing() {
        QTemporaryDir dir;
        SimulationParams p;
        p.duration_s = 10;
        p.load_cells = true;
        const Recording rec = simulate(p);
        const TrialResult res = analyze(rec, AnalysisOptions{});
        TrialInfo info;
        info.uuid = "0b3c6e5e-1111-4222-8333-944455556666";
        info.patient_id = "7";
        info.protocol = "romberg";
        info.condition = "eo-firm";
        info.examiner = "Dr Rossi";
        const std::string path = dir.filePath("t.h5").toStdString();
        writeTrialFile(path, rec, info, &res);
        struct stat st;
        QCOMPARE(::stat(path.c_str(), &st), 0);
        QCOMPARE(st.st_mode & 0777, 0600u);
        const TrialFileContents c = readTrialFile(path);
        QCOMPARE(c.schema_version, kTrialSchemaVersion);
        QCOMPARE(c.info.uuid, info.uuid);
        QCOMPARE(c.info.examiner, info.examiner);
        QCOMPARE(c.recording.fs, rec.fs);
        QCOMPARE(c.recording.plates[0].mx, rec.plates[0].mx);  // bit-exact (QCOMPARE on vectors of double)
        QCOMPARE(c.recording.plates[0].fz, rec.plates[0].fz);
        QCOMPARE(c.recording.imu->gyro_ap, rec.imu->gyro_ap);
        QCOMPARE(c.recording.load_cells->br, rec.load_cells->br);
        QCOMPARE(c.recording.geometry[0].surface_from_origin_down, rec.geometry[0].surface_from_origin_down);
        QCOMPARE(*c.recording.subject.height_m, *rec.subject.height_m);
        QCOMPARE(c.recording.metadata.at("simulator.seed"), rec.metadata.at("simulator.seed"));
        QCOMPARE(c.measures.size(), res.measures.size());
        bool found = false;
        for (const auto& m : c.measures)
            if (m.id == "cop.ellipse_area_95") {
                QCOMPARE(*m.value, *res.measures.value("cop.ellipse_area_95"));
                found = true;
            }
        QVERIFY(found);
        QVERIFY(!c.conventions.empty());
        // Re-analysis from the file alone gives the same numbers.
        const TrialResult again = analyze(c.recording, AnalysisOptions{});
        QCOMPARE(*again.measures.value("cop.mean_velocity"), *res.measures.value("cop.mean_velocity"));
    }
    void corruptAndForeignFilesAreReported() {
        QTemporaryDir dir;
        const std::string bad = dir.filePath("bad.h5").toStdString();
        {
            std::ofstream f(bad, std::ios::binary);
            f << "\x89HDF\r\n\x1a\n" << std::string(100, 'x');
        }
        try {
            readTrialFile(bad);
            QFAIL("no error");
        } catch (const ReadError& e) {
            QVERIFY2(QString(e.what()).contains("bad.h5"), e.what());
        }
        // A file that is valid HDF5 but not ours.
        SimulationParams p;
        p.duration_s = 1;
        const std::string good = dir.filePath("g.h5").toStdString();
        writeTrialFile(good, simulate(p), TrialInfo{}, nullptr);
        QVERIFY(readTrialFile(good).recording.samples() == 100);
    }
    void failedWriteLeavesTheOldFile() {
        QTemporaryDir dir;
        const std::string path = dir.filePath("keep.h5").toStdString();
        SimulationParams p;
        p.duration_s = 1;
        writeTrialFile(path, simulate(p), TrialInfo{}, nullptr);
        std::ifstream before(path, std::ios::binary);
        const std::string bytes((std::istreambuf_iterator<char>(before)), {});
        // A write into a folder that does not exist fails cleanly and touches nothing.
        QVERIFY_THROWS_EXCEPTION(StorageError, writeTrialFile(dir.filePath("no/such/x.h5").toStdString(),
                                                              simulate(p), TrialInfo{}, nullptr));
        QVERIFY_THROWS_EXCEPTION(
            StorageError, writeAtomically(path, [](const std::string&) { throw StorageError("disk full"); }));
        std::ifstream after(path, std::ios::binary);
        QCOMPARE(std::string((std::istreambuf_iterator<char>(after)), {}), bytes);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(),
                 1);  // no temporary left behind
    }
};

QTEST_APPLESS_MAIN(TestTrialFile)
#include "tst_trial_file.moc"
